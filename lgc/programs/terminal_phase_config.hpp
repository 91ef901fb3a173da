#pragma once
// Configuration of P20's terminal rendezvous phase in the LGC (lem.lgc.rendezvous.terminal; R-446
// 7.2.4.2, 7.6; docs/lgc-rendezvous.md "The terminal phase in the LGC"). The guidance logic's own
// settings (criterion, engines, thrust guidance, navigation changes) are
// lgc::rendezvous::terminal::TerminalConfig; this adds how the LGC flies it.
#include "lgc/rendezvous/terminal_config.hpp"

namespace lgc::programs {

struct TerminalExecConfig {
  bool enabled = false;
  rendezvous::terminal::TerminalConfig program;
  // The LEM mass at the start of the phase as the LGC believes it [lb]. 0: from the midcourse
  // corrections' PIPA-measured acceleration and the jets' rated thrust (m = n F / a), which needs
  // at least one correction that burned a whole SERVICER period. The CMC's retrieval: the CSM's
  // mass at the retrieval's start, the first value of RTMASS, which the phase reads instead.
  double mass_lb = 0.0;
  // Effector bit masks (sim/truth/rcs.hpp: jet 4q+3 of quads 0 and 1 thrusts -Z, jets 4q+0 thrust +X):
  // R-446's "two +Z axis jets" (exhaust along +Z, thrust -Z) and "four -X axis jets".
  int jets_2z = 0x0088;
  int jets_4x = 0x1111;
  // The program starts this long before the estimated range reaches the start range (at the
  // estimated closing rate), in coast: it turns the LEM to the braking attitude of the engine it
  // expects, so that the first thrust point (at the start range) finds it there. Otherwise the
  // reorientation (up to 18 s at 10 deg/s) falls between the thrust point and the ignition, whose
  // aim point and T'_A were fixed at the thrust point: Fig. 7.45's ascent-engine burn then has to
  // take out 9 fps more and ends at -91 instead of -100 fps.
  double lead_s = 30.0;
  // Range marks replace range rate (7.2.4.2): sigma 0.33 % (the radar preset's; Fig. 7.27 gives
  // none for range) RSS the low-scale word's quantization, 9.38 ft / sqrt(12).
  double range_pct = 0.33;
  double range_floor_ft = 2.7;

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "fly the terminal phase after the midcourse phase [-]");
    a.child("program", program);
    a.field("mass_lb", mass_lb, "LEM mass at the start of the phase [lb]; 0 = from the measured RCS acceleration (the CMC: the CSM mass at the retrieval's start, RTMASS's first value)");
    a.check(mass_lb >= 0.0, "must not be negative");
    a.field("jets_2z", jets_2z, "the two +Z axis jets (thrust -Z), effector bit mask [-]");
    a.check(jets_2z > 0 && jets_2z <= 0xFFFF, "must name at least one of the 16 jets");
    a.field("jets_4x", jets_4x, "the four -X axis jets (thrust +X), effector bit mask [-]");
    a.check(jets_4x > 0 && jets_4x <= 0xFFFF, "must name at least one of the 16 jets");
    a.field("lead_s", lead_s, "start the program this long before the start range, to orient [s]");
    a.check(lead_s >= 0.0, "must not be negative");
    a.field("range_pct", range_pct, "range mark sigma, proportional part [%]");
    a.check(range_pct >= 0.0, "must not be negative");
    a.field("range_floor_ft", range_floor_ft, "range mark sigma floor, RSS [ft]");
    a.check(range_floor_ft > 0.0, "must be positive (a mark needs a noise variance)");
  }
};

}  // namespace lgc::programs
