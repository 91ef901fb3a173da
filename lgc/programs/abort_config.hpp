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
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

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
  }
};

}  // namespace lgc::programs
