#pragma once
// Rendezvous-radar error model and its named presets (R-446 Vol. II).
//
// Angles: each gimbal angle reads the line of sight plus a fixed bias plus a random tracking
// error. The random error is a first-order Gauss-Markov process with standard deviation
// angle_noise_mr and correlation time angle_noise_tau_s (0 = white, a new draw every frame), so
// the gimbal angles the CDUs count do not jitter by several counts every 10 ms; samples taken
// farther apart than a few tau (the 60 s mark interval of R-446 7.2) are independent.
// Range and range rate: white errors drawn per reading,
//   sigma = sqrt((frac * |value|)^2 + floor^2)
// i.e. a proportional part and a constant part, independent and added in quadrature. This is how
// we read Fig. 7.27's "0.33% +/- 1 fps" (a 1-sigma level). R-446 gives no range accuracy for
// Fig. 7.27; we use 0.33% of range, the level Tables 5.1 and 5.2 (case 2) use.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/config.hpp"

namespace radar {

// What the RR's angle bias and tracking error are fixed on (RrErrorConfig::angle_error_axes).
enum class AngleErrorAxes : std::int8_t { gimbal, line_of_sight };
constexpr auto enum_names(AngleErrorAxes) { return cfg::names("gimbal", "line_of_sight"); }

struct RrErrorConfig {
  std::string preset = "perfect";
  double angle_noise_mr = 0.0;
  double angle_noise_tau_s = 1.0;
  double shaft_bias_mr = 0.0;
  double trunnion_bias_mr = 0.0;
  double bias_sigma_mr = 0.0;
  double range_noise_frac = 0.0;
  double range_noise_floor_ft = 0.0;
  double range_bias_ft = 0.0;
  double range_rate_noise_frac = 0.0;
  double range_rate_noise_floor_fps = 0.0;
  double range_rate_bias_fps = 0.0;
  // What the angle bias and tracking error are fixed on. gimbal: each gimbal angle reads its own
  // offset (a resolver zero error); a shaft offset then moves the line of sight by only
  // offset x cos(trunnion), which changes as the trunnion angle does. line_of_sight: a deflection
  // of the boresight in the antenna's own frame (along the shaft and the trunnion directions, both
  // normal to the line of sight), so the shaft angle reads offset / cos(trunnion): R-446's biases
  // and noise on the measured line-of-sight angles (7.2.2, Fig. 7.27), which the filter's bias
  // states model (docs/lgc-rendezvous.md, "Fig. 7.22 on the bench").
  AngleErrorAxes angle_error_axes = AngleErrorAxes::gimbal;

  // Sets every value from a named preset; false if the name is unknown.
  bool apply_preset(const std::string& name);
  static std::vector<std::string> preset_names();
  static RrErrorConfig from_preset(const std::string& name);  // throws on an unknown name

  template <class A>
  void visit(A& a) {
    a.field("preset", preset, "perfect | r446_fig7_27 | r446_fig7_22_2mr | r446_fig7_22_1pct | "
                              "r446_fig7_30_bias15 | r446_fig7_30_bias30 | r446_fig7_30_3mr | "
                              "r446_table5_1 | r446_table5_1_2pct | r446_table5_2 | "
                              "r446_table5_2_2pct | r446_sec9_2_3");
    // The preset fills every value first; keys given after it override single values.
    if constexpr (A::loading) a.check(apply_preset(preset), "unknown preset '" + preset + "'");
    a.field("angle_noise_mr", angle_noise_mr, "random tracking error per gimbal angle, 1 sigma [mr]");
    a.check(angle_noise_mr >= 0.0, "must not be negative");
    a.field("angle_noise_tau_s", angle_noise_tau_s, "correlation time of the tracking error [s]");
    a.check(angle_noise_tau_s >= 0.0, "must not be negative");
    a.field("shaft_bias_mr", shaft_bias_mr, "fixed shaft-angle bias [mr]");
    a.field("trunnion_bias_mr", trunnion_bias_mr, "fixed trunnion-angle bias [mr]");
    a.field("bias_sigma_mr", bias_sigma_mr,
            "extra per-run random bias per angle, drawn once from the seed, 1 sigma [mr]");
    a.check(bias_sigma_mr >= 0.0, "must not be negative");
    a.field("range_noise_frac", range_noise_frac, "range error, proportional part, 1 sigma [-]");
    a.check(range_noise_frac >= 0.0, "must not be negative");
    a.field("range_noise_floor_ft", range_noise_floor_ft, "range error, constant part, 1 sigma [ft]");
    a.check(range_noise_floor_ft >= 0.0, "must not be negative");
    a.field("range_bias_ft", range_bias_ft, "fixed range bias [ft]");
    a.field("range_rate_noise_frac", range_rate_noise_frac,
            "range-rate error, proportional part, 1 sigma [-]");
    a.check(range_rate_noise_frac >= 0.0, "must not be negative");
    a.field("range_rate_noise_floor_fps", range_rate_noise_floor_fps,
            "range-rate error, constant part, 1 sigma [ft/s]");
    a.check(range_rate_noise_floor_fps >= 0.0, "must not be negative");
    a.field("range_rate_bias_fps", range_rate_bias_fps, "fixed range-rate bias [ft/s]");
    a.field("angle_error_axes", angle_error_axes,
            "gimbal (offsets of the gimbal angles) | line_of_sight (deflections of the boresight) [-]");
  }
};

}  // namespace radar
