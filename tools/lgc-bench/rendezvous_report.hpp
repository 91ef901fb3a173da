#pragma once
// P20's rendezvous navigation judged against the truth, for summary.json's `lem_rendezvous`:
// at each mark cycle the LGC's estimate after the marks (RNMARK, VNMARK at TMARK, from its
// downlink) against the LEM's truth at TMARK, beside the filter's own sigmas (SIGPOS, SIGVEL:
// sqrt of the position and velocity traces of its covariance). Present when the downlink carries
// MARKCNT (the LGC flies P20). With midcourse corrections (MCCNT on the downlink), each
// correction as the LGC recorded it: the ignition time, what called for it (svc / final_range),
// Delta-V-hat as last computed before ignition (DVCMD) and the change the PIPAs measured (DVMEAS),
// and the angle between the two (the pointing error the attitude path left, plus any added).
// The RR acquisition's counts (RRSRCH, RRLOSS, RRACQ) and each event at the time of the look that
// saw it (rr_events: [t_s, search | loss_of_lock | reacquired]).
#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "tools/lgc-bench/downlink_values.hpp"

namespace bench {

class RendezvousReport {
 public:
  void on_lem(const lgcb::truth_state_t& m);
  void on_downlink(const lgcb::lgc_downlink_t& d);
  bool enabled() const { return seen_; }
  // The final (25 nm) midcourse correction has been flown: what the truth does after the run is a
  // coast, and its closest approach is the final miss.
  bool final_correction_done() const {
    return !corrections_.empty() && corrections_.back().kind == 3;
  }
  nlohmann::ordered_json json() const;

  struct Mark {
    double t_s, position_error_ft, velocity_error_fps, sigma_position_ft, sigma_velocity_fps;
    // Fixed point against double (lgc/programs/rendezvous_instruments.hpp): log2 of the smallest
    // eigenvalue of the flight E's correlation matrix; the double twin's |estimate - flight|,
    // its sigma and its log2 eigenvalue (zeros without lem.lgc.rendezvous.twin).
    double log2_eigmin, twin_position_diff_ft, twin_velocity_diff_fps, twin_sigma_position_ft, twin_log2_eigmin;
    double update_position_ft, update_velocity_fps;  // |DELRN|, |DELVN|: this cycle's state change
    double twin_w_diff_lsb, twin_bound_position_ft, twin_bound_velocity_fps;  // TWDW, TWBNDR, TWBNDV
  };
  struct Correction {
    double t_decision_s, t_s;  // the decision (mark cycle or 25 nm crossing), the ignition
    int kind;  // lgc::rendezvous::CorrectionKind: 1 svc, 2 scheduled, 3 final_range
    double dv_cmd_fps, dv_meas_fps, pointing_mr;
    double twin_dv_diff_fps;  // |Delta-V-hat flight - double twin| at ignition (TWDVMC), -1 without the twin
  };

 private:
  struct TruthAt {
    std::int64_t t_ns = -1;
    std::array<double, 3> r{}, v{};
  };
  static constexpr std::size_t kPast = 1024;
  std::array<TruthAt, kPast> past_{};
  DownlinkValues values_;  // this downlink's values by name
  bool seen_ = false;
  int marks_ = 0, misses_ = 0;
  struct RrEvent {
    double t_s;
    const char* what;
  };
  int searches_ = 0, losses_ = 0, reacquisitions_ = 0;
  std::vector<RrEvent> rr_events_;
  std::vector<Mark> history_;
  int corrections_seen_ = 0, marks_skipped_ = 0;
  bool midcourse_ = false;
  bool twin_ = false;
  std::vector<Correction> corrections_;
  // The SVC decisions (MCDCNT), with the double twin's when it is fed (TWAPPLY bit 4).
  struct Decision {
    double t_s, ratio, twin_ratio, cstar_rel;
    int bits;
    double x_rel;  // TWXREL: X flight - twin entering the decision
  };
  int decisions_seen_ = 0, decisions_late_ = 0;
  std::vector<Decision> decisions_;
};

}  // namespace bench
