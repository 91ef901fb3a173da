#pragma once
// The CSM's retrieval (scenario key `csm.cmc.retrieval`, program cmc_retrieval, R-446 9.3.2;
// docs/csm-computer.md). The midcourse and terminal logic themselves are P20's, configured under
// csm.cmc.rendezvous.midcourse and csm.cmc.rendezvous.terminal; these are what the retrieval adds.
#include "sim/core/config.hpp"

namespace lgc::programs {

struct RetrievalConfig {
  // R-446 9.3.2: "the minimum midcourse correction this system [the SPS] can provide is on the
  // order of 10 fps (approximately 0.5 seconds thrust time) ... a velocity correction was not made
  // by the CSM unless it was over 10 fps".
  double min_correction_fps = 10.0;
  // The braking attitude (SPS +X against the line of sight) is taken this long before the next
  // terminal thrust point, at the estimated closing rate; between, the CSM tracks the LEM.
  double terminal_lead_s = 30.0;
  int burn_priority = 27;  // the midcourse burn's job (above the monitoring's mark job, 26)

  template <class A>
  void visit(A& a) {
    a.field("min_correction_fps", min_correction_fps, "no CSM midcourse correction below this [fps] (R-446 9.3.2: 10, the SPS's minimum)");
    a.check(min_correction_fps >= 0.0 && min_correction_fps <= 100.0, "must be within 0..100 fps");
    a.field("terminal_lead_s", terminal_lead_s, "take the braking attitude this long before a terminal thrust point [s]");
    a.check(terminal_lead_s >= 0.0 && terminal_lead_s <= 300.0, "must be within 0..300 s");
    a.field("burn_priority", burn_priority, "Executive priority of the midcourse burn's job [-]");
    a.check(burn_priority >= 1 && burn_priority <= 40, "must be within 1..40");
  }
};

}  // namespace lgc::programs
