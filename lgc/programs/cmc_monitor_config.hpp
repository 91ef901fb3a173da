#pragma once
// The CMC's comparison of its LEM estimate with the LGC's (scenario key `csm.cmc.monitor`, program
// cmc_monitor, R-446 7.7; docs/csm-computer.md, "The disagreement flag"). R-446 leaves the
// monitoring criteria to a later report; this threshold is the bench's: the two estimates are
// independent, so their difference has the covariance E_CMC + E_LGC, and k of its RSS sigma
// flags it.
#include "sim/core/config.hpp"

namespace lgc::programs {

struct MonitorConfig {
  bool compare = false;           // compare at each mark with the LGC's last report (lem_report load)
  double flag_k_sigma = 3.0;      // flag when |r_CMC - r_LGC| > k sqrt(SIGP_CMC^2 + SIGPOS_LGC^2)
  double report_max_age_s = 120.0;  // an older report (or none) is not compared
  // Take the LEM's burns the LGC reports (a `maneuver` load: UPDELV, UPTIG) into the LEM estimate
  // (the flown CMC's P76, docs/csm-computer.md "The LEM's burns reported to the CMC"). The CMC's
  // own maneuver pad (uplink_send's, present at the start) is not taken: only a UPTIG that changes.
  bool take_maneuvers = false;

  template <class A>
  void visit(A& a) {
    a.field("compare", compare, "compare with the LGC's reported LEM state at each mark [-]");
    a.field("flag_k_sigma", flag_k_sigma, "flag beyond k RSS sigmas of the two estimates [-]");
    a.check(flag_k_sigma >= 1.0 && flag_k_sigma <= 10.0, "must be within 1..10");
    a.field("report_max_age_s", report_max_age_s, "the LGC's report is compared only if younger than this [s]");
    a.check(report_max_age_s > 0.0 && report_max_age_s <= 600.0, "must be within 0..600 s");
    a.field("take_maneuvers", take_maneuvers, "take the LEM's reported burns (maneuver loads) into the LEM estimate [-]");
  }
};

}  // namespace lgc::programs
