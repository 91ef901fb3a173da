#pragma once
// The powered-ascent program's pre-launch target load (scenario key `lem.lgc.ascent`, R-446
// Sec. 6.2 and 6.3): what the prelaunch targeting (R-446 5.4) or the ground gave P12 before
// lift-off. Sim times are seconds from the run's start; the guidance clock counts from the
// nominal ignition `t_ignition_nominal_s` (R-446 Eq. 6.70: the time of arrival is held fixed
// from it, so a launch delay shortens the free fall). The actual ignition is
// `lem.lgc.servicer.liftoff_s`.
#include <array>
#include <cmath>
#include <cstdint>

#include "lgc/guidance/e_guidance.hpp"
#include "lgc/programs/arithmetic_choice.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::guidance {
constexpr auto enum_names(AscentMode) { return cfg::names("radius_control", "free_altitude", "burnout_attitude"); }
}  // namespace lgc::guidance

namespace lgc::programs {

// P12's targeting (AscentConfig::targeting).
enum class AscentTargeting : std::int8_t { intercept, parking_orbit, emergency, insertion };
constexpr auto enum_names(AscentTargeting) {
  return cfg::names("intercept", "parking_orbit", "emergency", "insertion");
}

struct AscentConfig {
  // intercept: Lambert each cycle to the aim point (R-446 6.2.5). parking_orbit / emergency:
  // circular insertion at r_burnout_m (emergency adds a perilune-clearing overspeed, 6.2.1).
  // insertion: the fixed rdot_d_fps / vtheta_d_fps below.
  AscentTargeting targeting = AscentTargeting::intercept;
  // radius_control (6.2.2), free_altitude (6.2.4) or burnout_attitude (6.2.7).
  guidance::AscentMode mode = guidance::AscentMode::radius_control;
  // flight: the LGC's fixed point (every operation charges MCTs). reference: the double
  // instance of the same program source (no cycle cost), for the fixed-versus-double comparison.
  Arithmetic arithmetic = Arithmetic::flight;
  double t_ignition_nominal_s = 0.0;  // guidance clock origin (sim time)
  double t_arrival_s = 0.0;           // time of arrival at the aim point (sim time, intercept)
  std::array<double, 3> r_aim_mci_m{0.0, 0.0, 0.0};
  std::array<double, 3> n_plane{0.0, 0.0, 1.0};  // unit normal of the target plane (r x v sense)
  double r_burnout_m = 1741.6e3 + 60000.0 * sim::units::kFtToM;
  double rdot_d_fps = 0.0;     // insertion targets
  double vtheta_d_fps = 0.0;
  double sin_alpha_d = 0.0;    // burnout_attitude mode
  double overspeed_fps = 0.0;  // emergency
  double vertical_rise_s = 10.0;  // R-446 Sec. 6.3: vertical rise before the pitch-over
  double freeze_s = 10.0;         // c1, c2 frozen below this T_go (6.2.2)
  double cutoff_s = 4.0;          // cutoff scheduled on the Waitlist once T_go falls below this
  double ve_nominal_mps = 306.0 * sim::units::kG0Mps2;  // 1/a_T filter prior (App. B)

  template <class A>
  void visit(A& a) {
    a.field("targeting", targeting, "intercept | parking_orbit | emergency | insertion [-]");
    a.field("mode", mode, "radius_control | free_altitude | burnout_attitude [-]");
    a.field("arithmetic", arithmetic, "flight (fixed point) or reference (double) [-]");
    a.field("t_ignition_nominal_s", t_ignition_nominal_s, "nominal ignition, the guidance clock origin [s]");
    a.check(t_ignition_nominal_s >= 0.0, "must not be negative");
    a.field("t_arrival_s", t_arrival_s, "time of arrival at the aim point [s]");
    // 0 until a scenario's ascent_case fills it; P12 refuses to start without one.
    a.check(targeting != AscentTargeting::intercept || t_arrival_s == 0.0 ||
                (t_arrival_s > t_ignition_nominal_s + 60.0 && t_arrival_s < t_ignition_nominal_s + 5200.0),
            "must lie 60..5200 s after t_ignition_nominal_s (guidance clock B19 cs)");
    a.field("r_aim_mci_m", r_aim_mci_m, "aim point, Moon-centred inertial [m]");
    a.field("n_plane", n_plane, "unit normal of the target plane [-]");
    a.check(std::abs(n_plane[0] * n_plane[0] + n_plane[1] * n_plane[1] + n_plane[2] * n_plane[2] - 1.0) < 1e-6,
            "must be a unit vector");
    a.field("r_burnout_m", r_burnout_m, "target burnout radius [m]");
    a.check(r_burnout_m > 1.70e6 && r_burnout_m < 2.0e6, "must be within 1.70e6..2.0e6 m");
    a.field("rdot_d_fps", rdot_d_fps, "insertion: radial rate at burnout [fps]");
    a.field("vtheta_d_fps", vtheta_d_fps, "insertion: horizontal velocity at burnout [fps]");
    a.field("sin_alpha_d", sin_alpha_d, "burnout_attitude: sine of the thrust angle at burnout [-]");
    a.check(sin_alpha_d > -1.0 && sin_alpha_d < 1.0, "must be within -1..1");
    a.field("overspeed_fps", overspeed_fps, "emergency: terminal overspeed [fps]");
    a.check(overspeed_fps >= 0.0 && overspeed_fps < 500.0, "must be within 0..500 fps");
    a.field("vertical_rise_s", vertical_rise_s, "vertical rise before the pitch-over [s]");
    a.check(vertical_rise_s >= 2.0 && vertical_rise_s <= 60.0, "must be within 2..60 s");
    a.field("freeze_s", freeze_s, "T_go below which c1, c2 are frozen [s]");
    a.check(freeze_s >= cutoff_s && freeze_s <= 60.0, "must be within cutoff_s..60 s");
    a.field("cutoff_s", cutoff_s, "T_go below which the cutoff is put on the Waitlist [s]");
    a.check(cutoff_s >= 2.0 && cutoff_s <= 10.0, "must be within 2..10 s (one guidance cycle or more)");
    a.field("ve_nominal_mps", ve_nominal_mps, "exhaust velocity prior for the 1/a_T filter [m/s]");
    a.check(ve_nominal_mps > 1000.0 && ve_nominal_mps < 5000.0, "must be within 1000..5000 m/s");
  }
};

}  // namespace lgc::programs
