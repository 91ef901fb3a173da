#pragma once
// The descent-orbit injection's pad load (scenario key `lem.lgc.doi`; program `doi`): R-446 6.1,
// "the ascent guidance equations could be used for the LEM Hohmann descent injection maneuver ...
// if no engine throttling is performed. No burnout altitude control is required." So the burn is
// P12's E guidance (ascent_program.cpp) in the free-altitude mode (6.2.4) with fixed insertion
// targets, on the descent engine at full thrust, lit from orbit at t_ignition_s, cut off from the
// Waitlist at the exact T_go (docs/descent-guidance.md 5.1-5.2). The targets are the descent
// orbit's radial rate and horizontal velocity at the injection point, in the orbit's own sense
// (v_theta positive along the motion); the ground (tools/ground/descent_case*) derives them.
#include <array>
#include <cmath>

#include "lgc/programs/arithmetic_choice.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

struct DoiConfig {
  Arithmetic arithmetic = Arithmetic::flight;
  double t_ignition_s = -1.0;   // TIG, sim time (negative: none; the program refuses to start)
  double rdot_d_fps = 0.0;      // radial rate after the burn (R-446 6.2.4's r'_D)
  double vtheta_d_fps = 5187.9;  // horizontal velocity after the burn, along the motion (v_theta_D)
  std::array<double, 3> n_orbit{0.0, 0.0, 1.0};  // unit normal of the orbit plane, r x v sense
  double r_injection_m = 1741.6e3 + 80.0 * sim::units::kNmToM;  // the first T_go pass's r_D
  // c1, c2 frozen below this T_go (6.2.2). The ascent's 10 s guards radius control's 1/T_go^2;
  // free altitude's c1 = (r'_D - r') / T_go has none, and over a frozen 10 s of the almost radial
  // equal-period burn sin(alpha) = c1 / a_T drifts as the LEM lightens, which turns the small
  // horizontal part: perilune +2,500 ft, 6 s early, against +0 ft, -0.1 s frozen only at cutoff_s.
  double freeze_s = 4.0;
  double cutoff_s = 4.0;    // cutoff put on the Waitlist once T_go falls below this
  double ve_nominal_mps = 301.0 * sim::units::kG0Mps2;  // the DPS (R-446 8.3.2): 1/a_T filter prior

  bool enabled() const { return t_ignition_s >= 0.0; }

  template <class A>
  void visit(A& a) {
    a.field("arithmetic", arithmetic, "flight (fixed point) or reference (double) [-]");
    a.field("t_ignition_s", t_ignition_s, "TIG: descent engine ignition, sim time; negative: none [s]");
    a.field("rdot_d_fps", rdot_d_fps, "radial rate target after the burn [fps]");
    a.check(std::abs(rdot_d_fps) < 2000.0, "must be within +-2,000 fps");
    a.field("vtheta_d_fps", vtheta_d_fps, "horizontal velocity target after the burn, along the motion [fps]");
    a.check(vtheta_d_fps > 3000.0 && vtheta_d_fps < 7000.0, "must be within 3,000..7,000 fps (an orbit)");
    a.field("n_orbit", n_orbit, "unit normal of the orbit plane (r x v) [-]");
    a.check(std::abs(n_orbit[0] * n_orbit[0] + n_orbit[1] * n_orbit[1] + n_orbit[2] * n_orbit[2] - 1.0) < 1e-6,
            "must be a unit vector");
    a.field("r_injection_m", r_injection_m, "radius of the injection (the first T_go pass's r_D) [m]");
    a.check(r_injection_m > 1.70e6 && r_injection_m < 2.0e6, "must be within 1.70e6..2.0e6 m");
    a.field("freeze_s", freeze_s, "T_go below which c1, c2 are frozen [s]");
    a.check(freeze_s >= cutoff_s && freeze_s <= 60.0, "must be within cutoff_s..60 s");
    a.field("cutoff_s", cutoff_s, "T_go below which the cutoff is put on the Waitlist [s]");
    a.check(cutoff_s >= 2.0 && cutoff_s <= 10.0, "must be within 2..10 s (one guidance cycle or more)");
    a.field("ve_nominal_mps", ve_nominal_mps, "exhaust velocity prior for the 1/a_T filter [m/s]");
    a.check(ve_nominal_mps > 1000.0 && ve_nominal_mps < 5000.0, "must be within 1000..5000 m/s");
  }
};

}  // namespace lgc::programs
