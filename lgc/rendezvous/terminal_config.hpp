#pragma once
// Configuration of the terminal rendezvous phase (R-446 Vol. II 7.2.4.2, 7.6): the R-Rdot
// criterion, the engine choice, the thrust guidance and the navigation changes. Plain structs with
// the project's visitor (sim/core/config.hpp); fields in R-446's units, with the unit in the name.
#include <cstdint>
#include <vector>

#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::rendezvous::terminal {

// The braking criteria (CriteriaConfig::kind, 7.2.4.2).
enum class CriteriaKind : std::int8_t { fixed_schedule, parabolic };
constexpr auto enum_names(CriteriaKind) { return cfg::names("fixed_schedule", "parabolic"); }
// The engines of a correction above the RCS capability (Fig. 7.45 cases 1, 2, 3).
enum class EnginePlanChoice : std::int8_t { ascent, ascent_rcs_x, ascent_rcs_z };
constexpr auto enum_names(EnginePlanChoice) { return cfg::names("ascent", "ascent_rcs_x", "ascent_rcs_z"); }
// How a thrust period is steered and cut off (BurnConfig::steering).
enum class Steering : std::int8_t { explicit_guidance, delta_v };
constexpr auto enum_names(Steering) { return cfg::names("explicit", "delta_v"); }

using sim::units::kFtToM;
using sim::units::kNmToM;
using sim::units::kLbToKg;
using sim::units::kG0Mps2;
using sim::units::kLbfToN;

// The R-Rdot criterion (7.2.4.2 "LEM controlled terminal rendezvous", 7.6.2).
struct CriteriaConfig {
  CriteriaKind kind = CriteriaKind::fixed_schedule;
  // Fixed range-range rate schedule (7.2.4.2; 7.6.2, Fig. 7.43): thrust at each range to the
  // desired range rate.
  std::vector<double> schedule_range_nm{5.0, 1.5, 0.25};
  std::vector<double> schedule_rdot_fps{-100.0, -20.0, -5.0};
  // A schedule point is skipped when the closing rate is already no faster than the desired one
  // plus this (Fig. 8.18 text: "the first terminal rendezvous thrust maneuver would not be
  // applied since the closing velocity is lower than the desired ... 100 ft/sec").
  double skip_margin_fps = 1.0;
  // Parabolic criterion (7.6.2, Fig. 7.44), referenced to the docking conditions:
  // engine on when (Rdot - Rdot_dock)^2 / 2 (R - R_dock) >= a_on, off when it is <= a_off.
  double a_on_fps2 = 1.0 / 3.0;
  double a_off_fps2 = 1.0 / 6.0;
  // The last thrust period is left on to Rdot_dock (7.6.2: "the seventh or final thrust period
  // was left on until the desired -5 fps terminal velocity was achieved"). Our rule (R-446 gives
  // none): a thrust period is the final one when the coast it would leave before the next
  // engine-on, at the engine-off range rate, is shorter than this.
  double min_coast_s = 15.0;
  // The docking conditions that end the phase (7.2.4.2, 7.6.1): 500 ft at -5 +/- 1 fps.
  double dock_range_ft = 500.0;
  double dock_rdot_fps = -5.0;
  double dock_rdot_tolerance_fps = 1.0;

  template <class V>
  void visit(V& a) {
    a.field("kind", kind, "fixed_schedule | parabolic (R-446 7.2.4.2)");
    a.field("schedule_range_nm", schedule_range_nm, "thrust points of the fixed schedule [nm], decreasing");
    a.field("schedule_rdot_fps", schedule_rdot_fps, "desired range rate at each thrust point [fps] (< 0 closing)");
    bool ok = schedule_range_nm.size() == schedule_rdot_fps.size() && !schedule_range_nm.empty() &&
              schedule_range_nm.size() <= 8;
    for (std::size_t i = 0; ok && i < schedule_range_nm.size(); ++i)
      ok = schedule_range_nm[i] > 0.0 && schedule_rdot_fps[i] < 0.0 &&
           (i == 0 || schedule_range_nm[i] < schedule_range_nm[i - 1]);
    a.check(ok, "schedule: 1 to 8 points, ranges positive and decreasing, range rates negative");
    a.field("skip_margin_fps", skip_margin_fps, "skip a schedule point closing slower than desired + this [fps]");
    a.check(skip_margin_fps >= 0.0, "must not be negative");
    a.field("a_on_fps2", a_on_fps2, "parabolic engine-on level of (Rdot - Rdot_dock)^2 / 2 (R - R_dock) [fps^2]");
    a.field("a_off_fps2", a_off_fps2, "parabolic engine-off level [fps^2]");
    a.check(a_off_fps2 > 0.0 && a_on_fps2 > a_off_fps2, "need a_on > a_off > 0");
    a.check(a_on_fps2 <= 1.5, "must be at most 1.5 fps^2 (the criterion's B-13 m/cs^2 word, terminal_criteria.hpp)");
    a.field("min_coast_s", min_coast_s, "parabolic: final thrust period when the next coast would be shorter [s]");
    a.check(min_coast_s >= 0.0, "must not be negative");
    a.field("dock_range_ft", dock_range_ft, "range that ends the phase [ft] (7.6.1: 500)");
    a.check(dock_range_ft > 0.0, "must be positive");
    a.field("dock_rdot_fps", dock_rdot_fps, "desired closing rate at the docking range [fps] (-5)");
    a.check(dock_rdot_fps < 0.0, "must be negative (closing)");
    a.field("dock_rdot_tolerance_fps", dock_rdot_tolerance_fps, "accepted error of it [fps] (+/- 1)");
    a.check(dock_rdot_tolerance_fps > 0.0, "must be positive");
  }
};

// A thrust from the pad (lbf) as the terminal phase's thrust word takes it: 1e-4 kg m/cs^2 at
// B2, which holds up to 40,000 N (the LEM's engines and jets, shift 0). The CSM's SPS (20,500
// lbf, 91,188 N, R-446 9.3.2's retrieval) is loaded as F / 2^shift (shift 2), and a_T = F / m and
// tau = m v_e / F take the factor back exactly by doublings and halvings (terminal_burn.hpp). A
// load conversion, so it is here among the configuration's doubles, off the flight path
// (tests/lgc/compile/p20_terminal_flight_path.cpp). The reference arithmetic's word has no range
// limit: shift 0 there.
struct ThrustLoad {
  double scaled_kgm_cs2;  // F / 2^shift, 1e-4 kg m/cs^2 (the word's unit before its B2 scaling)
  int shift;
};
inline ThrustLoad thrust_load(double thrust_lbf, bool fit_b2_word) {
  ThrustLoad l{thrust_lbf * kLbfToN * 1e-4, 0};
  while (fit_b2_word && l.scaled_kgm_cs2 >= 3.999) {
    l.scaled_kgm_cs2 *= 0.5;
    ++l.shift;
  }
  return l;
}

// Engines and the engine choice (7.2.4.2, 7.6.1, 7.6.2 and Fig. 7.45). Thrust and Isp are what
// the LGC assumes (pad loads); the truth simulation has its own.
struct EngineChoiceConfig {
  double rcs_capability_fps = 200.0;  // 7.2.4.2 (Ref. 7.5): the RCS capability for terminal rendezvous
  // Above the capability the ascent engine makes the first correction (Fig. 7.45):
  //   ascent          Case 1: the ascent engine makes the whole correction (if its propellant suffices)
  //   ascent_rcs_x    Case 2: ascent engine to -capability, then the four -X axis jets, same attitude
  //   ascent_rcs_z    Case 3: ascent engine to -capability, reorient 90 deg, then the two +Z axis jets
  EnginePlanChoice high_rate_plan = EnginePlanChoice::ascent;
  // Case 1 falls back to this plan when the ascent propellant the LGC believes is left would not
  // cover the correction (7.6.2: "When insufficient ascent engine propellant is available ...").
  EnginePlanChoice fallback_plan = EnginePlanChoice::ascent_rcs_z;
  double rcs_jet_thrust_lbf = 100.0;  // docs/sim.md: 16 x 100 lbf
  double rcs_isp_s = 270.0;           // 7.6.2: "effective exhaust velocity ... 8700 fps (Isp = 270 seconds)"
  double ascent_thrust_lbf = 3500.0;  // 7.6.2: "3500 pounds thrust, Isp = 306 seconds"
  double ascent_isp_s = 306.0;
  double ascent_propellant_lb = 1.0e9;  // what the LGC believes is in the ascent tanks (default: enough)

  template <class V>
  void visit(V& a) {
    // 0: no RCS translation at all, every thrust period by the main engine along body +X (R-446
    // 9.3.2, the CSM: "No translation capability in the CSM RCS was assumed for the mid-course or
    // terminal rendezvous phases"; the ascent_* figures are then the SPS's).
    a.field("rcs_capability_fps", rcs_capability_fps, "closing rate the RCS handles [fps] (7.2.4.2: 200; 0: none, the main engine only)");
    a.check(rcs_capability_fps >= 0.0, "must not be negative");
    a.field("high_rate_plan", high_rate_plan, "ascent | ascent_rcs_x | ascent_rcs_z (Fig. 7.45 cases 1, 2, 3)");
    a.field("fallback_plan", fallback_plan, "plan when the ascent propellant would not cover case 1");
    a.check(fallback_plan != EnginePlanChoice::ascent, "must be ascent_rcs_x or ascent_rcs_z");
    a.field("rcs_jet_thrust_lbf", rcs_jet_thrust_lbf, "thrust of one RCS jet [lbf]");
    a.check(rcs_jet_thrust_lbf > 0.0, "must be positive");
    a.field("rcs_isp_s", rcs_isp_s, "RCS specific impulse [s]");
    a.check(rcs_isp_s > 0.0, "must be positive");
    a.field("ascent_thrust_lbf", ascent_thrust_lbf, "ascent engine thrust [lbf]");
    a.check(ascent_thrust_lbf > 0.0, "must be positive");
    a.field("ascent_isp_s", ascent_isp_s, "ascent engine specific impulse [s]");
    a.check(ascent_isp_s > 0.0, "must be positive");
    a.field("ascent_propellant_lb", ascent_propellant_lb, "ascent propellant the LGC believes is left [lb]");
    a.check(ascent_propellant_lb >= 0.0, "must not be negative");
  }
};

// The thrust guidance of a thrust period (7.6.1: the explicit equations of 6.2 simplified).
struct BurnConfig {
  // explicit: 7.6.1, the thrust period steers through the aim point at T'_A (terminal_burn.hpp);
  // delta_v: 7.2.4.2's last paragraph, Delta-V-hat "presented ... as an attitude command, an
  // engine-on signal, followed by an engine-off signal after the desired velocity correction had
  // been achieved as measured by the IMU" (the finite burn then arrives early, 7.2.4.2).
  Steering steering = Steering::explicit_guidance;
  double cycle_s = 2.0;     // guidance cycle (the ascent guidance's, docs/lgc-ascent.md)
  int lambert_cycles = 3;   // 7.6.1 item 2: Lambert interrogated in the first few cycles only
  double freeze_s = 4.0;    // 6.2.2: steering not recomputed in the last seconds
  // The cutoff is set (a Waitlist task at t + T_go) at the first cycle that finds T_go below this,
  // so that it is set before it is due: the guidance step completes 0.1-1.4 s after PIPTIME in the
  // LGC (a thrust point's Kepler and Lambert), and a cutoff computed for PIPTIME + 0.1 s by a step
  // that completes 0.3 s later burns 0.2 s too long (7 fps on the ascent engine). Below freeze_s,
  // so that the steering is already held and the cutoff time is the count-down's either way.
  double cutoff_window_s = 3.0;
  double ignition_attitude_deg = 2.0;  // thrust axis within this of the command before ignition
  // R-446 7.2.4.2 names each thrust point by its range. The LGC's step that finds one completes
  // 1.2-1.5 s after PIPTIME (the aim point's Kepler and Lambert), and a thruster lit at the step's
  // completion starts 130-200 ft inside the range. With this on, each coast cycle tests the
  // criterion on the range predicted at the next PIPTIME (t + cycle_s), the aim point is computed
  // from both states carried there (Average-G), and the thrust period is lit at that PIPTIME by a
  // Waitlist task: on the range the schedule names, as a computer without latency would light it.
  bool thrust_point_ahead = true;
  // The steering hold (freeze_s) and the cutoff (cutoff_window_s) counted from the first cycle
  // that has sensed the thrust, not from the ignition's PIPTIME. A thrust period lit at the step's
  // completion (not found ahead: the CMC's SPS lights 1.5 s after PIPTIME) whose T_go at ignition
  // is already below freeze_s otherwise counts that latency down as thrust: R-446 Fig. 9.9's
  // second period (74 fps, T_go 3.99 s) was cut off at 47 fps. False: the LGC's P20 as it was.
  bool countdown_from_sensed = false;

  template <class V>
  void visit(V& a) {
    a.field("steering", steering, "explicit (7.6.1) | delta_v (7.2.4.2): how a thrust period is steered and cut off");
    a.field("cycle_s", cycle_s, "guidance cycle [s]");
    a.check(cycle_s > 0.0, "must be positive");
    a.field("lambert_cycles", lambert_cycles, "cycles that re-solve Lambert from the predicted burnout point [-]");
    a.check(lambert_cycles >= 1, "must be at least 1");
    a.field("freeze_s", freeze_s, "T_go below which the steering is held [s]");
    a.check(freeze_s >= 0.0, "must not be negative");
    a.field("cutoff_window_s", cutoff_window_s, "set the cutoff at the first cycle with T_go below this [s]");
    a.check(cutoff_window_s >= cycle_s && cutoff_window_s <= freeze_s,
            "must be at least cycle_s (a cutoff inside every cycle) and at most freeze_s (steering held)");
    a.field("ignition_attitude_deg", ignition_attitude_deg, "attitude error allowed at ignition [deg]");
    a.check(ignition_attitude_deg > 0.0, "must be positive");
    a.field("thrust_point_ahead", thrust_point_ahead,
            "find each thrust point a cycle ahead and light it at that PIPTIME (true), or at the step's completion (false)");
    a.field("countdown_from_sensed", countdown_from_sensed,
            "hold the steering and set the cutoff only from the first cycle with sensed thrust (true), or from the ignition's cycle (false)");
  }
};

// The navigation changes at the start of the phase (7.2.4.2).
struct TerminalNavConfig {
  double start_range_nm = 5.0;    // 7.6.1: "initiated at a relative range of 5 nm"
  double inflate_range_nm = 5.0;  // 7.2.4.2: "at the start of the terminal phase (or possibly earlier when the range = 25 nm)"
  double inflate_pos_factor = 10.0;  // position variances x100, velocity x9, cross terms x30
  double inflate_vel_factor = 3.0;

  template <class V>
  void visit(V& a) {
    a.field("start_range_nm", start_range_nm, "range that starts the terminal phase [nm]");
    a.check(start_range_nm > 0.0, "must be positive");
    a.field("inflate_range_nm", inflate_range_nm, "range at which E_LEM is inflated [nm] (5 or 25)");
    a.check(inflate_range_nm >= start_range_nm, "must not be below the start range");
    a.field("inflate_pos_factor", inflate_pos_factor, "position sigma factor (10: variances x100)");
    a.field("inflate_vel_factor", inflate_vel_factor, "velocity sigma factor (3: variances x9)");
    a.check(inflate_pos_factor >= 1.0 && inflate_vel_factor >= 1.0, "must be at least 1");
  }
};

struct TerminalConfig {
  CriteriaConfig criteria;
  EngineChoiceConfig engines;
  BurnConfig burn;
  TerminalNavConfig nav;
  double mu_m3ps2 = 4.904e12;  // profile r446 (DESIGN.md)

  template <class V>
  void visit(V& a) {
    a.child("criteria", criteria);
    a.child("engines", engines);
    a.child("burn", burn);
    a.child("nav", nav);
    a.field("mu_m3ps2", mu_m3ps2, "lunar gravitational parameter [m^3/s^2]");
    a.check(mu_m3ps2 > 0.0, "must be positive");
  }
};

}  // namespace lgc::rendezvous::terminal
