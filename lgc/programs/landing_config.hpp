#pragma once
// The powered landing's pad load (scenario key `lem.lgc.landing`; programs `p63`): what the ground
// gave the LGC before the descent (docs/descent-guidance.md sections 6-7; Luminary 099's W-matrix
// overlay: RBRFG ... JBRFG*, RAPFG ... JAPFG*, TENDBRAK, TENDAPPR, ZOOMTIME, V2FG, TAUVERT, TAUROD,
// HIGHESTF, the ignition time TIG). The site is the load's `site_fixed_m` (RLS). Targets are in the
// guidance frame (x up at the site, y cross-range, z downrange toward the site), R-446's units
// (ft, fps, ft/s^2), converted to the LGC's scales when loaded. Sim times are seconds of the run.
#include <array>
#include <cmath>

#include "lgc/programs/arithmetic_choice.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

// One phase's targets (RBRFG, VBRFG, ABRFG, JBRFG*; RAPFG ...) and its end (TENDBRAK, TENDAPPR).
struct LandingTargetsConfig {
  std::array<double, 3> r_ft{0.0, 0.0, 0.0};      // RD, relative to the site
  std::array<double, 3> v_fps{0.0, 0.0, 0.0};     // VD
  std::array<double, 3> a_fps2{0.0, 0.0, 0.0};    // AD, the total acceleration (gravity included)
  double j_z_fps3 = 0.0;                          // JD_z, downrange jerk: fixes T_go (eq. D3)
  double t_end_s = 12.0;                          // the phase ends when T_go falls below this
  double t_cgf_s = 20.0;                          // the guidance frame is frozen below this T_go

  template <class A>
  void visit(A& a) {
    a.field("r_ft", r_ft, "position target RD in the guidance frame (x up, y cross, z downrange) [ft]");
    for (double x : r_ft) a.check(std::abs(x) < 100000.0, "each component must be within +-100,000 ft");
    a.field("v_fps", v_fps, "velocity target VD [fps]");
    for (double x : v_fps) a.check(std::abs(x) < 3000.0, "each component must be within +-3,000 fps");
    a.field("a_fps2", a_fps2, "acceleration target AD, gravity included [ft/s^2]");
    for (double x : a_fps2) a.check(std::abs(x) < 60.0, "each component must be within +-60 ft/s^2");
    a.field("j_z_fps3", j_z_fps3, "downrange jerk target JD_z [ft/s^3]");
    a.check(std::abs(j_z_fps3) < 0.5, "must be within +-0.5 ft/s^3");
    a.field("t_end_s", t_end_s, "T_go at which the phase ends (TENDBRAK, TENDAPPR) [s]");
    a.check(t_end_s >= 8.0 && t_end_s <= 120.0, "must be within 8..120 s (1/T_go^2 stays inside its scale)");
    a.field("t_cgf_s", t_cgf_s, "T_go below which the guidance frame is frozen (TCGFBRAK) [s]");
    a.check(t_cgf_s >= 0.0 && t_cgf_s <= 200.0, "must be within 0..200 s");
  }
};

struct LandingConfig {
  // flight: the LGC's fixed point (every operation charges MCTs). reference: the double instance
  // of the same program source (no cycle cost), for the fixed-versus-double touchdown difference.
  Arithmetic arithmetic = Arithmetic::flight;
  double t_ignition_s = -1.0;  // TIG, the DPS lights at its minimum setting (negative: no landing)
  double zoom_s = 26.0;        // ZOOMTIME: at TIG + zoom_s the guidance starts and the DPS goes up
  double mass_ignition_lb = 26290.0;   // the LGC's LEM weight at TIG (MASS), decremented from the PIPAs
  double isp_s = 301.0;                // the exhaust velocity the mass decrement assumes (R-446 8.3.2)
  double thrust_max_lbf = 10500.0;     // HIGHESTF: the full thrust the D6 limit and THROTTLE assume
  double thrust_min_lbf = 1050.0;      // the throttle's lower stop the LGC assumes (10 %)
  LandingTargetsConfig braking;        // P63 (braking phase) to the high gate
  LandingTargetsConfig approach;       // P64 (approach phase) to the low gate (the hover point)
  double lead_time_s = 0.0;            // LEADTIME: the profile is evaluated this much later (negative)
  double tau_vert_s = 5.0;             // P65: velocity nulling time constant (TAUVERT)
  double hover_speed_fps = 1.0;        // P65: the hover is reached below this speed
  double hover_s = 60.0;               // R-446 Ch. 8: "after 60 sec hover"
  double rod_fps = -5.0;               // P66: rate of descent above rod_low_below_ft
  double rod_low_fps = -3.0;           // P66: rate of descent below rod_low_below_ft
  double rod_low_below_ft = 30.0;
  double tau_rod_s = 1.5;              // P66: rate-of-descent time constant (TAUROD)

  bool enabled() const { return t_ignition_s >= 0.0; }

  template <class A>
  void visit(A& a) {
    a.field("arithmetic", arithmetic, "flight (fixed point) or reference (double) [-]");
    a.field("t_ignition_s", t_ignition_s, "TIG: descent engine ignition, sim time; negative: none [s]");
    a.field("zoom_s", zoom_s, "ZOOMTIME: minimum thrust from TIG, then the guidance [s]");
    a.check(zoom_s >= 2.0 && zoom_s <= 120.0, "must be within 2..120 s");
    a.field("mass_ignition_lb", mass_ignition_lb, "the LGC's LEM weight at TIG [lb]");
    a.check(mass_ignition_lb >= 11000.0 && mass_ignition_lb <= 40000.0, "must be within 11,000..40,000 lb");
    a.field("isp_s", isp_s, "descent engine specific impulse the LGC assumes [s]");
    a.check(isp_s >= 200.0 && isp_s <= 400.0, "must be within 200..400 s");
    a.field("thrust_max_lbf", thrust_max_lbf, "full thrust the LGC assumes (HIGHESTF) [lbf]");
    a.field("thrust_min_lbf", thrust_min_lbf, "lowest thrust the LGC assumes [lbf]");
    a.check(thrust_min_lbf > 0.0 && thrust_min_lbf < thrust_max_lbf && thrust_max_lbf <= 20000.0,
            "must satisfy 0 < thrust_min_lbf < thrust_max_lbf <= 20,000 lbf (a throttle range in order)");
    a.child("braking", braking);
    a.child("approach", approach);
    a.field("lead_time_s", lead_time_s, "LEADTIME: the guidance aims |lead_time_s| ahead of the pass's epoch (negative) [s]");
    a.check(lead_time_s <= 0.0 && lead_time_s >= -5.0, "must be within -5..0 s");
    a.field("tau_vert_s", tau_vert_s, "P65 velocity-nulling time constant [s]");
    a.check(tau_vert_s >= 1.0 && tau_vert_s <= 30.0, "must be within 1..30 s");
    a.field("hover_speed_fps", hover_speed_fps, "speed below which the hover is reached [fps]");
    a.check(hover_speed_fps > 0.0 && hover_speed_fps <= 10.0, "must be within 0..10 fps");
    a.field("hover_s", hover_s, "hover duration before the vertical descent [s]");
    a.check(hover_s >= 0.0 && hover_s <= 300.0, "must be within 0..300 s");
    a.field("rod_fps", rod_fps, "P66 rate of descent [fps]");
    a.check(rod_fps < 0.0 && rod_fps > -30.0, "must be within -30..0 fps");
    a.field("rod_low_fps", rod_low_fps, "P66 rate of descent near the surface [fps]");
    a.check(rod_low_fps < 0.0 && rod_low_fps > -30.0, "must be within -30..0 fps");
    a.field("rod_low_below_ft", rod_low_below_ft, "height below which rod_low_fps holds [ft]");
    a.check(rod_low_below_ft >= 0.0 && rod_low_below_ft <= 500.0, "must be within 0..500 ft");
    a.field("tau_rod_s", tau_rod_s, "P66 rate-of-descent time constant (TAUROD) [s]");
    a.check(tau_rod_s >= 0.5 && tau_rod_s <= 10.0, "must be within 0.5..10 s");
  }
};

}  // namespace lgc::programs
