#pragma once
// The abort programs' pad load (scenario key `lem.lgc.abort`; program `abort`, P70 and P71):
// R-446 8.3.2's precomputed aim point scheme. Before the landing the ground fits a polynomial to
// the time of arrival on the CSM orbit, t_A, of a staged abort from each abort time on the
// reference landing (tools/proto/abort_polynomial.py); at an abort the LGC evaluates it, advances
// its stored CSM state to t_A (Kepler) and flies the E guidance (R-446 6.2) on that aim point to a
// burnout at r_burnout (R-446 8.3.1: 50,000 ft; 8.4.1: 60,000 ft from the equal-period landing).
// Past the polynomial's last abort time, or without a CSM state, the abort flies to a parking
// orbit at the burnout radius (R-446 8.3.2, "the emergency launch to parking orbit guidance").
//
// Sim times are seconds of the run; the polynomial's argument is the abort time from the landing's
// TIG (lem.lgc.landing.t_ignition_s), as R-446's abort times are.
#include <array>
#include <cmath>

#include "lgc/programs/arithmetic_choice.hpp"
#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

// R-446 8.2: an abort in the coast of a Hohmann descent, earlier than the last minute before the
// landing's TIG, finds its own aim point: "the CSM and LEM position and velocity vectors ... are
// then used in the network of Fig. 8.1 in order to determine an appropriate aim point based on
// Delta V and perilune requirements" (the Ch. 5 walk in t_A at one injection,
// lgc/targeting/abort_aimpoint.hpp), then "the explicit guidance technique described in Section 6.2
// is used in order to control the first powered maneuver". The search is a background job (below
// SERVICER's priority, which pre-empts it) planning an impulsive injection at t1 = the abort +
// lead_s, predicted from SERVICER's state by Kepler; the engine is lit at t1 (or at the search's
// end, if later) once the LEM has turned along Delta V1.
struct CoastAbortSearchConfig {
  bool enabled = true;
  // The search's LGC time at a 5 deg walk is 34-49 s with the CPU to itself (docs/lgc-abort-targeting.md:
  // 2.9-4.2 M MCT); SERVICER's share of the coast comes on top. 90 s leaves room for both.
  double lead_s = 90.0;
  int priority = 10;  // below SERVICER's 20
  double moon_radius_m = 1741.6e3;  // the perilune's reference radius (profile r446)
  // The walk's step: 5 deg finds Fig. 8.2's free minima within 0.02 fps of the 1 deg walk at a
  // third of its cost (docs/lgc-abort-targeting.md, "Cost").
  lgc::targeting::AbortAimConfig aim = [] {
    lgc::targeting::AbortAimConfig c;
    c.phi_step_deg = 5.0;
    return c;
  }();

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "an abort in the Hohmann coast finds its aim point by R-446 8.2's search (else a parking orbit) [-]");
    a.field("lead_s", lead_s, "the search plans the injection this long after the abort [s]");
    a.check(lead_s >= 10.0 && lead_s <= 1200.0, "must be within 10..1,200 s");
    a.field("priority", priority, "the search job's Executive priority (SERVICER's is 20) [-]");
    a.check(priority >= 1 && priority <= 19, "must be within 1..19 (below SERVICER's 20)");
    a.field("moon_radius_m", moon_radius_m, "lunar reference radius of the perilune altitude [m]");
    a.check(moon_radius_m > 1.6e6 && moon_radius_m < 1.9e6, "must be within 1.6e6..1.9e6 m");
    a.child("aim", aim);
  }
};

struct AbortConfig {
  // flight: the LGC's fixed point (every operation charges MCTs); reference: the double instance
  // of the same program (the fixed-versus-double comparison).
  Arithmetic arithmetic = Arithmetic::flight;
  double arm_s = 0.0;  // the abort discretes are sampled from this sim time on (Luminary's LETABORT)
  // t_A(t) = c0 + c1 x + c2 x^2 + c3 x^3, x = t / toa_span_s, t the abort time from TIG [s]; t_A
  // likewise from TIG. All zero: no polynomial (a parking orbit).
  std::array<double, 4> toa_poly_s{0.0, 0.0, 0.0, 0.0};
  double toa_span_s = 600.0;  // the polynomial's last abort time (x = 1)
  double r_burnout_m = 1741.6e3 + 50000.0 * sim::units::kFtToM;
  // R-446 8.3.2: at the abort "the thrust vector at a preselected attitude such as 45 degrees
  // above the horizontal in the direction of the trajectory" while the LEM turns (10-12 s at
  // the maximum rate) and the E guidance cycles on the aim point.
  double preselected_pitch_deg = 45.0;
  double preselected_hold_s = 12.0;
  double freeze_s = 10.0;  // c1, c2 frozen below this T_go (6.2.2)
  double cutoff_s = 4.0;   // cutoff put on the Waitlist once T_go falls below this
  double ve_descent_mps = 301.0 * sim::units::kG0Mps2;  // R-446 8.3.2: the DPS's Isp, 301 s
  double ve_ascent_mps = 306.0 * sim::units::kG0Mps2;   // R-446 8.3.1: the APS's Isp, 306 s
  // The LGC calls itself landed (an abort is then refused: that is a launch, P12) in P66 below
  // this height above the site (Luminary: P68, the landing confirmation).
  double landed_height_ft = 10.0;
  // R-446 8.2, the equal-period descent's natural abort: an abort in the coast before the landing's
  // TIG makes no burn; the LEM falls back to the injection point, reached with the CSM at this sim
  // time (the ground's: the DOI's midpoint plus one period; descent_case fills it). Negative: none.
  double free_fall_arrival_s = -1.0;
  CoastAbortSearchConfig coast_search;
  // A coast abort's burn, for the burnout predicted until the E guidance has its T_go (R-446 Fig.
  // 8.4 case 1: 11 s from perilune; Fig. 8.2's 100-145 fps at the descent engine's 10,500 lb on the
  // ~26,000 lb LEM: 8-11 s).
  double coast_burn_s = 11.0;

  bool has_polynomial() const { return toa_poly_s[0] != 0.0 || toa_poly_s[1] != 0.0 || toa_poly_s[2] != 0.0 || toa_poly_s[3] != 0.0; }

  template <class A>
  void visit(A& a) {
    a.field("arithmetic", arithmetic, "flight (fixed point) or reference (double) [-]");
    a.field("arm_s", arm_s, "the abort discretes are sampled from this sim time on (LETABORT) [s]");
    a.check(arm_s >= 0.0, "must not be negative");
    a.field("toa_poly_s", toa_poly_s,
            "time of arrival on the CSM orbit from TIG, c0 + c1 x + c2 x^2 + c3 x^3, x = abort time from TIG / toa_span_s [s]");
    bool in_range = true;
    for (double c : toa_poly_s) in_range = in_range && std::abs(c) < 10000.0;
    a.check(in_range, "each coefficient must be within +-10,000 s (B20 cs)");
    a.field("toa_span_s", toa_span_s, "the polynomial's last abort time from TIG (x = 1) [s]");
    a.check(toa_span_s >= 10.0 && toa_span_s <= 2000.0, "must be within 10..2,000 s");
    a.field("r_burnout_m", r_burnout_m, "burnout radius of the powered abort [m] (R-446 8.3.1: 50,000 ft altitude)");
    a.check(r_burnout_m > 1.70e6 && r_burnout_m < 2.0e6, "must be within 1.70e6..2.0e6 m");
    a.field("preselected_pitch_deg", preselected_pitch_deg, "thrust above the horizontal while the LEM turns [deg] (R-446: 45)");
    a.check(preselected_pitch_deg >= 0.0 && preselected_pitch_deg <= 90.0, "must be within 0..90 deg");
    a.field("preselected_hold_s", preselected_hold_s, "the preselected attitude is held this long after the abort [s]");
    a.check(preselected_hold_s >= 0.0 && preselected_hold_s <= 60.0, "must be within 0..60 s");
    a.field("freeze_s", freeze_s, "T_go below which c1, c2 are frozen [s]");
    a.check(freeze_s >= cutoff_s && freeze_s <= 60.0, "must be within cutoff_s..60 s");
    a.field("cutoff_s", cutoff_s, "T_go below which the cutoff is put on the Waitlist [s]");
    a.check(cutoff_s >= 2.0 && cutoff_s <= 10.0, "must be within 2..10 s (one guidance cycle or more)");
    a.field("ve_descent_mps", ve_descent_mps, "exhaust velocity prior with the descent engine (P70) [m/s]");
    a.check(ve_descent_mps > 1000.0 && ve_descent_mps < 5000.0, "must be within 1000..5000 m/s");
    a.field("ve_ascent_mps", ve_ascent_mps, "exhaust velocity prior with the ascent engine (P71) [m/s]");
    a.check(ve_ascent_mps > 1000.0 && ve_ascent_mps < 5000.0, "must be within 1000..5000 m/s");
    a.field("landed_height_ft", landed_height_ft, "in P66 below this height above the site the LGC is landed [ft]");
    a.check(landed_height_ft >= 0.0 && landed_height_ft <= 100.0, "must be within 0..100 ft");
    a.field("free_fall_arrival_s", free_fall_arrival_s,
            "equal period: a coast abort makes no burn and meets the CSM at the injection point at this time; < 0 none [s]");
    a.child("coast_search", coast_search);
    a.field("coast_burn_s", coast_burn_s, "a coast abort's expected burn: its burnout predicted this long after ignition [s]");
    a.check(coast_burn_s >= 1.0 && coast_burn_s <= 60.0, "must be within 1..60 s");
  }
};

}  // namespace lgc::programs
