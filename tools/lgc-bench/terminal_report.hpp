#pragma once
// P20's terminal rendezvous phase judged against the truth of both vehicles, for summary.json's
// `lem_rendezvous.terminal` (R-446 7.6, Fig. 7.43): the truth's crossings of the start range
// (5 nm) and the docking range (500 ft) with the range rate there, each thrust period as the LGC
// recorded it (TRMCNT, TRMTIG, TRMTCUT, TRMDV, TRMKIND on the downlink), the end of the phase
// (TRMFLAG's ended bit) with the truth's range and range rate at it, and the closest approach
// seen. Present when the downlink carries TRMFLAG.
#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"

namespace bench {

class TerminalReport {
 public:
  void on_lem(const lgcb::truth_state_t& m);
  void on_csm(const lgcb::truth_state_t& m);
  void on_downlink(const lgcb::lgc_downlink_t& d);
  bool enabled() const { return seen_; }
  nlohmann::ordered_json json() const;

  struct ThrustPeriod {
    double t_ignition_s = 0, t_cutoff_s = -1, dv_fps = 0;
    double t_call_s = -1;  // TRMTCALL: the thrust point, where the orientation for it began
    int thruster = 0;  // 1 rcs_2z, 2 rcs_4x, 3 ascent (terminal_engine.hpp)
    // The truth's range and range rate at the ignition and the cutoff.
    double range_ignition_ft = 0, rdot_ignition_fps = 0, range_cutoff_ft = 0, rdot_cutoff_fps = 0;
    bool ignition_judged = false, cutoff_judged = false;
  };

 private:
  struct Twin {  // TWT* (lgc/programs/terminal_twin.hpp)
    bool seen = false;
    int cycles = 0, mismatches = 0, straddles = 0;
    double first_mismatch_s = -1, stopped_s = -1, worst_cutoff_s = 0, worst_cutoff_ratio = 0;
  } twin_;
  struct Truth {
    std::int64_t t_ns = -1;
    double r[3]{}, v[3]{};
  };
  void on_pair();  // both vehicles' truth at the same time
  struct RangeAt {
    double t_s = -1, range_ft = 0, rdot_fps = 0;
  };
  // The truth's range and range rate at t (the last 10 s are kept, every frame).
  const RangeAt* truth_at(double t_s) const;
  static constexpr std::size_t kPast = 1024;
  std::array<RangeAt, kPast> past_{};
  std::size_t n_past_ = 0;

  Truth lem_, csm_;
  double range_prev_m_ = -1, rdot_prev_mps_ = 0, t_prev_s_ = 0;
  double t_start_range_s_ = -1, rdot_start_range_fps_ = 0;
  double t_dock_range_s_ = -1, rdot_dock_range_fps_ = 0;
  double closest_ft_ = -1, t_closest_s_ = 0;
  double range_now_ft_ = 0, rdot_now_fps_ = 0;

  bool seen_ = false, ended_ = false;
  double t_phase_start_s_ = -1, t_end_s_ = -1, range_end_ft_ = 0, rdot_end_fps_ = 0, mass_start_lb_ = 0;
  // The LGC's load over the phase (start to the docking range), from its downlink: the duty
  // (running average) and TRMMCT, the MCTs the last guidance cycle of the phase counted.
  double duty_sum_ = 0, duty_max_ = 0, mct_sum_ = 0, mct_max_ = 0;
  int duty_n_ = 0;
  std::vector<ThrustPeriod> periods_;
};

}  // namespace bench
