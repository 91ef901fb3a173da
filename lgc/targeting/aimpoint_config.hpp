#pragma once
// Configuration of the prelaunch aim point and launch window program (R-446 Sec. 5.4, Fig. 5.6).
// Plain struct with one visit() (sim/core/config.hpp); R-446 units (ft, fps, deg, s) in the names.
// The program converts these to its own scaled units once, at its start.
#include <cstdint>

#include "sim/core/config.hpp"

namespace lgc::targeting {

// The families of transfers searched (AimpointConfig::family).
enum class FamilySearch : std::int8_t { above, below, both };
constexpr auto enum_names(FamilySearch) { return cfg::names("above", "below", "both"); }

struct AimpointConfig {
  // Acceptance criteria of Fig. 5.6: both "arbitrarily" set by R-446 Sec. 5.4.
  double dv_limit_fps = 5900.0;        // Delta V_T = |Delta V1| + |Delta V2| limit (Sec. 5.4 list)
  double perilune_min_ft = 35000.0;    // clear-perilune criterion (Sec. 5.4)
  // Known powered-ascent characteristics used to predict the injection point R'_LEM (Fig. 5.5):
  // the ascent covers about 10 deg, lasts about 420 s and ends at the injection altitude. Fig. 5.5
  // states 50,000 ft and Chapter 6 flies to 60,000 ft; the scenario picks.
  double ascent_arc_deg = 10.0;
  double ascent_time_s = 420.0;
  double injection_altitude_ft = 60000.0;
  // First guess of the separation angle theta_0 at injection (CSM ahead of the LEM), "typically
  // 8 to 9 degrees" (Sec. 5.4); Fig. 5.7's worked example uses 8.5 deg.
  double theta0_initial_deg = 8.5;
  // The family of transfers searched: "above" (central angle phi > 180 deg), "below" (< 180 deg)
  // or "both". Each family is solved independently; Fig. 5.7 shows one zone for each.
  FamilySearch family = FamilySearch::both;
  // The sequencer's first aim point, as a central angle from R'_LEM. Sec. 5.4: the initial t_A is
  // larger than expected for the above-180 family (Point 1 of Fig. 5.7 is at 270 deg) and less than
  // expected for the below-180 family; the sequencer then walks t_A toward 180 deg.
  double phi_start_above_deg = 270.0;
  double phi_start_below_deg = 90.0;
  // The band around 180 deg the sequencer never enters: there the transfer plane through R'_LEM
  // and the aim point is undefined (R-446 Sec. 7.5.2).
  double phi_exclusion_deg = 5.0;
  // Step of the sequencer in t_A, expressed as CSM travel, and of the theta_0 sweep.
  double phi_step_deg = 1.0;
  double theta0_step_deg = 0.25;
  // Refinement tolerances: the minimum's t_A and the window limits' theta_0.
  double t_a_tolerance_s = 0.5;
  double theta0_tolerance_deg = 0.005;
  double theta0_sweep_max_deg = 30.0;  // the window sweep gives up beyond this distance
  // t_lpo: "about 12 minutes after t_ndl" (Sec. 5.4, Fig. 5.4); R-446 gives no formula.
  double parking_orbit_limit_after_ndl_s = 720.0;

  template <class A>
  void visit(A& a) {
    a.field("dv_limit_fps", dv_limit_fps, "Delta V_T limit, R-446 Sec. 5.4 [fps]");
    a.check(dv_limit_fps > 0.0 && dv_limit_fps < 10000.0, "must be in (0, 10000)");
    a.field("perilune_min_ft", perilune_min_ft, "perilune altitude limit, R-446 Sec. 5.4 [ft]");
    a.check(perilune_min_ft > -500000.0 && perilune_min_ft < 500000.0, "must be within +/-500,000");
    a.field("ascent_arc_deg", ascent_arc_deg, "central angle of the powered ascent, Fig. 5.5 [deg]");
    a.check(ascent_arc_deg >= 0.0 && ascent_arc_deg < 45.0, "must be in [0, 45)");
    a.field("ascent_time_s", ascent_time_s, "powered ascent time, Fig. 5.5 [s]");
    a.check(ascent_time_s > 0.0 && ascent_time_s < 2000.0, "must be in (0, 2000)");
    a.field("injection_altitude_ft", injection_altitude_ft, "injection altitude [ft]");
    a.check(injection_altitude_ft > 0.0 && injection_altitude_ft < 1000000.0, "must be in (0, 1e6)");
    a.field("theta0_initial_deg", theta0_initial_deg, "first separation angle theta_0 [deg]");
    a.check(theta0_initial_deg > -60.0 && theta0_initial_deg < 60.0, "must be within +/-60");
    a.field("family", family, "above | below | both (central angle vs 180 deg)");
    a.field("phi_start_above_deg", phi_start_above_deg, "first aim point, above-180 family [deg]");
    a.check(phi_start_above_deg > 180.0 && phi_start_above_deg < 355.0, "must be in (180, 355)");
    a.field("phi_start_below_deg", phi_start_below_deg, "first aim point, below-180 family [deg]");
    a.check(phi_start_below_deg > 5.0 && phi_start_below_deg < 180.0, "must be in (5, 180)");
    a.field("phi_exclusion_deg", phi_exclusion_deg, "half-width of the band kept clear of 180 deg [deg]");
    a.check(phi_exclusion_deg > 0.0 && phi_exclusion_deg < 60.0, "must be in (0, 60)");
    a.field("phi_step_deg", phi_step_deg, "sequencer step in t_A, as CSM travel [deg]");
    a.check(phi_step_deg > 0.01 && phi_step_deg <= 10.0, "must be in (0.01, 10]");
    a.field("theta0_step_deg", theta0_step_deg, "step of the theta_0 sweep [deg]");
    a.check(theta0_step_deg > 0.001 && theta0_step_deg <= 5.0, "must be in (0.001, 5]");
    a.field("t_a_tolerance_s", t_a_tolerance_s, "refinement of the minimum-Delta V t_A [s]");
    a.check(t_a_tolerance_s > 0.0 && t_a_tolerance_s <= 60.0, "must be in (0, 60]");
    a.field("theta0_tolerance_deg", theta0_tolerance_deg, "refinement of the window limits [deg]");
    a.check(theta0_tolerance_deg > 0.0 && theta0_tolerance_deg <= 1.0, "must be in (0, 1]");
    a.field("theta0_sweep_max_deg", theta0_sweep_max_deg, "largest theta_0 excursion searched [deg]");
    a.check(theta0_sweep_max_deg > 0.0 && theta0_sweep_max_deg <= 90.0, "must be in (0, 90]");
    a.field("parking_orbit_limit_after_ndl_s", parking_orbit_limit_after_ndl_s,
            "t_lpo - t_ndl, 'about 12 minutes' (Sec. 5.4) [s]");
    a.check(parking_orbit_limit_after_ndl_s >= 0.0, "must not be negative");
  }
};

}  // namespace lgc::targeting
