#pragma once
// The CMC's first midcourse correction for a LEM flown by its back-up G&N (scenario key
// `csm.cmc.backup_targeting`, program cmc_backup_targeting; R-446 9.2.3, 9.2.3.1, Figs. 9.3/9.4;
// docs/emergency-launch.md, "Figs. 9.3/9.4 in the loop").
//
// R-446 9.2.3: "first to determine the LEM orbit as in the midcourse navigation scheme, and then to
// use the aim point determination program to determine the best aim point and time for the first
// midcourse correction (Delta V_1)", with "the total Delta V for rendezvous ... not to exceed the
// assumed Delta V budget (630 fps) and ... the perilune altitude after the first midcourse
// correction ... not to be below 50,000 feet". R-446 does not say how its t_phi1 were chosen (no
// criterion tried reproduces them, docs/emergency-launch.md): the time is the pad's, t1_s.
#include "lgc/programs/arithmetic_choice.hpp"
#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/config.hpp"

namespace lgc::programs {

struct BackupTargetingConfig {
  // t_phi1: the time of the impulse Delta V1 (sim time; the runs start at injection, so R-446's
  // t_phi1 after injection). Figs. 9.3/9.4 rows: 780, 1200, 1200, 600, 1380, 2400, 800, 1200 s.
  double t1_s = 780.0;
  // The CMC computes at t1 - lead_s on its navigated LEM state of then (the marks after it are not
  // in the pad): time for the search (the two walks, ~280 Fig. 5.6 trials at ~1.3 s of the CMC's
  // cycles each: ~6 min behind the marks), the voice pad and the back-up G&N's attitude slew.
  // R-446 gives none; ours.
  double lead_s = 500.0;
  // The aim point search of R-446 8.2 / 5.4 (lgc/targeting/abort_aimpoint.hpp). Its phi_start_deg
  // and phi_stop_deg are not used: the program walks both of Fig. 5.7's families, 340 -> 185 and
  // 10 -> 175 deg, and keeps the lower Delta V_T (R-446 names no family; the double harness,
  // tests/acceptance/test_backup_abort_fig9_3.cpp, reproduces R-446 so).
  targeting::AbortAimConfig aim = [] {
    targeting::AbortAimConfig c;
    c.dv_limit_fps = 630.0;        // R-446 9.2.3: the assumed Delta V budget
    c.perilune_min_ft = 50000.0;   // R-446 9.2.3: the perilune after Delta V1
    return c;
  }();
  double moon_radius_m = 1741.6e3;  // the perilune's datum (profile r446, DESIGN.md)
  int priority = 20;                // a background job: the monitor's marks (26) pre-empt it
  Arithmetic arithmetic = Arithmetic::flight;

  template <class A>
  void visit(A& a) {
    a.field("t1_s", t1_s, "time of Delta V1, R-446's t_phi1 after injection (the run's start) [s]");
    a.check(t1_s > 0.0 && t1_s < 40000.0, "must be within (0, 40000) s");
    a.field("lead_s", lead_s, "the pad is computed this long before t1_s [s]");
    a.check(lead_s > 0.0 && lead_s < t1_s, "must be positive and less than t1_s (computed after injection)");
    a.child("aim", aim);
    a.field("moon_radius_m", moon_radius_m, "the perilune altitude's datum [m]");
    a.check(moon_radius_m > 1.0e6 && moon_radius_m < 2.0e6, "must be within 1e6..2e6 m");
    a.field("priority", priority, "the search job's priority [-]");
    a.check(priority >= 1 && priority <= 37, "must be within 1..37");
    a.field("arithmetic", arithmetic, "flight (fixed point, MCTs charged) or reference (double) [-]");
  }
};

}  // namespace lgc::programs
