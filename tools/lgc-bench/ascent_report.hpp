#pragma once
// The powered ascent judged from the truth, for summary.json's `lem_ascent` (R-446 Figs. 6.8-6.13
// quantities): ignition and cutoff seen on LEM_TRUTH, the injection conic, and at the time of
// arrival the relative velocity to the CSM (Delta V2) and the miss. Alongside, the LGC's duty
// cycle during the burn from its own downlink (running average, lgc.computer.duty_average_s).
#include <array>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

struct AscentJudge {
  bool enabled = false;
  double t_arrival_s = 0;                // when Delta V2 and the miss are taken (0: not)
  std::array<double, 3> r_aim_mci_m{};   // for "perilune before/after the aim point"
  std::array<double, 3> n_plane{0, 0, 1};
};

class AscentReport {
 public:
  AscentReport(AscentJudge j, sim::MoonProfile moon) : judge_(j), moon_(std::move(moon)) {}
  void on_lem(const lgcb::truth_state_t& m);
  void on_csm(const lgcb::truth_state_t& m);
  void on_downlink(const lgcb::lgc_downlink_t& d);
  bool enabled() const { return judge_.enabled; }
  nlohmann::ordered_json json() const;

 private:
  void navigation_error(const lgcb::lgc_downlink_t& d);
  AscentJudge judge_;
  sim::MoonProfile moon_;
  std::optional<lgcb::truth_state_t> previous_, ignition_, last_on_, injection_, lem_arrival_, csm_arrival_;
  double mass_ignition_kg_ = 0;
  double duty_sum_ = 0, duty_max_ = 0;
  int duty_n_ = 0;
  // The LGC's navigated injection state against the truth at the same time (PIPTIME of the first
  // downlink after cutoff): R-446 Fig. 6.18's injection errors, in range, altitude and track.
  struct TruthAt {
    std::int64_t t_ns = -1;
    std::array<double, 3> r{}, v{};
  };
  static constexpr std::size_t kPast = 512;
  std::array<TruthAt, kPast> past_{};
  std::optional<std::array<double, 6>> nav_error_;  // range, altitude, track [m], then [m/s]
};

}  // namespace bench
