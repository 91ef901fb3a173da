#pragma once
// A downlink's values by name, for the reports that read many of them each second
// (rendezvous_report.cpp). It answers as the std::map<name, value> built per downlink did (a name
// listed twice: its last value; a name not listed: 0 from operator[], false from count) without
// building that map each time: the name -> index table is rebuilt only when the downlink's list
// of names changes, which in a run is a handful of times (the list follows the program), so a
// downlink costs one comparison of the list instead of a map of a hundred strings (issue 19
// item 1: the rendezvous report was 3 % of a chain run's instructions).
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lgcb/lgc_downlink_t.hpp"

namespace bench {

class DownlinkValues {
 public:
  // Points the lookup at d (kept by reference: use within the handler that received d).
  void bind(const lgcb::lgc_downlink_t& d) {
    d_ = &d;
    if (names_ == d.names && n_values_ == d.n_values) return;
    names_ = d.names;
    n_values_ = d.n_values;
    index_.clear();
    for (int i = 0; i < d.n_values && static_cast<std::size_t>(i) < d.names.size(); ++i)
      index_[d.names[static_cast<std::size_t>(i)]] = i;  // a repeated name: its last index
  }
  bool count(std::string_view name) const { return index_.find(name) != index_.end(); }
  double operator[](std::string_view name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? 0.0 : d_->values[static_cast<std::size_t>(it->second)];
  }

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  const lgcb::lgc_downlink_t* d_ = nullptr;
  std::vector<std::string> names_;
  int n_values_ = -1;
  std::unordered_map<std::string, int, Hash, std::equal_to<>> index_;
};

}  // namespace bench
