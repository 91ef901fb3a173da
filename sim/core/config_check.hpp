#pragma once
// Holds a config struct already in memory to the rules cfg::Loader applies to a YAML file: every
// `check` its visit names, and every number finite. For values written after loading: a
// scenario's ascent and descent cases derive an arrival time, a site and an orbit into the
// config, and a derived value must meet the same checks as a loaded one, or the resolved
// scenario a run writes would not load again (fuzz_scenario, 2026-12-25: an ascent case whose
// phi_ff gave an arrival 6,522 s after ignition, outside P12's 60..5200 s).
//
// The visit sees `loading` false, as cfg::Dumper does: nothing is applied (no preset), only
// checked. Times are not range-checked here: the Loader bounds every loaded time to +-1e9 s, and
// what the cases derive from loaded values stays within orbital periods of them.
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "sim/core/config.hpp"

namespace cfg {

class Checker {
 public:
  Checker(std::string file, std::string path = "") : file_(std::move(file)), path_(std::move(path)) {}
  static constexpr bool loading = false;

  template <class T>
  void field(const char* key, const T& value, const char* /*doc*/) {
    last_ = detail::join(path_, key);
    check_finite(value, last_);
  }
  template <class S>
  void child(const char* key, S& sub) {
    last_ = detail::join(path_, key);
    Checker inner(file_, last_);
    sub.visit(inner);
  }
  template <class S>
  void list(const char* key, std::vector<S>& items) {
    last_ = detail::join(path_, key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      Checker inner(file_, last_ + "[" + std::to_string(i) + "]");
      items[i].visit(inner);
    }
  }
  void check(bool ok, const std::string& reason) const {
    if (!ok) throw Error(file_, last_.empty() ? path_ : last_, reason);
  }
  void check_struct(bool ok, const std::string& reason) const {
    if (!ok) throw Error(file_, path_, reason);
  }

 private:
  template <class T>
  void check_finite(const T& value, const std::string& path) const {
    if constexpr (detail::is_std_array<T>::value || detail::is_std_vector<T>::value) {
      for (std::size_t i = 0; i < value.size(); ++i) check_finite(value[i], path + "[" + std::to_string(i) + "]");
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) throw Error(file_, path, "must be a finite number");
    }
  }

  std::string file_;
  std::string path_;
  std::string last_;
};

// Checks `s` (a struct in memory) as cfg::load would check it from YAML.
template <class S>
void check(S& s, const std::string& file) {
  Checker c(file);
  s.visit(c);
}

}  // namespace cfg
