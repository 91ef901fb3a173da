#include "radar_model/rr_errors.hpp"

#include <stdexcept>

namespace radar {

namespace {
struct Preset {
  const char* name;
  double noise_mr, bias_mr, range_frac, rate_frac, rate_floor_fps;
};

// Every number below is R-446 Vol. II's.
constexpr Preset kPresets[] = {
    {"perfect", 0.0, 0.0, 0.0, 0.0, 0.0},
    // Fig. 7.27 (standard ascent rendezvous, "actual" radar): 1 mr random, 5 mr fixed bias,
    // range rate 0.33% +/- 1 fps. Range 0.33% (Tables 5.1/5.2).
    {"r446_fig7_27", 1.0, 5.0, 0.0033, 0.0033, 1.0},
    // Figs. 7.22 / 7.23 variants of the radar performance (2 mr; 1% range rate); the bias is
    // Fig. 7.27's.
    {"r446_fig7_22_2mr", 2.0, 5.0, 0.0033, 0.0033, 1.0},
    {"r446_fig7_22_1pct", 1.0, 5.0, 0.01, 0.01, 1.0},
    // Fig. 7.30 case 3 (15 mr fixed bias), cases 4 and 6 (30 mr), case 8 (3 mr random).
    {"r446_fig7_30_bias15", 1.0, 15.0, 0.0033, 0.0033, 1.0},
    {"r446_fig7_30_bias30", 1.0, 30.0, 0.0033, 0.0033, 1.0},
    {"r446_fig7_30_3mr", 3.0, 5.0, 0.0033, 0.0033, 1.0},
    // Table 5.1 (CSM tracks the LEM on the surface, 5.3.1): 1 mr angles with the biases
    // "estimated and effectively compensated" (so none here), 0.33% range and range rate;
    // cases 5 and 7 at 2.0%.
    {"r446_table5_1", 1.0, 0.0, 0.0033, 0.0033, 0.0},
    {"r446_table5_1_2pct", 1.0, 0.0, 0.02, 0.02, 0.0},
    // Table 5.2 (LEM on the surface tracks the CSM, 5.3.2): same levels; cases 4 and 6 at 2.0%.
    {"r446_table5_2", 1.0, 0.0, 0.0033, 0.0033, 0.0},
    {"r446_table5_2_2pct", 1.0, 0.0, 0.02, 0.02, 0.0},
    // 9.2.3 (CSM radar for LEM back-up aborts): 3-sigma 1% range rate and 3 mr angles.
    {"r446_sec9_2_3", 1.0, 0.0, 0.01 / 3.0, 0.01 / 3.0, 0.0},
};
}  // namespace

bool RrErrorConfig::apply_preset(const std::string& name) {
  for (const auto& p : kPresets) {
    if (name != p.name) continue;
    preset = name;
    angle_noise_mr = p.noise_mr;
    shaft_bias_mr = p.bias_mr;
    trunnion_bias_mr = p.bias_mr;
    bias_sigma_mr = 0.0;
    range_noise_frac = p.range_frac;
    range_noise_floor_ft = 0.0;
    range_bias_ft = 0.0;
    range_rate_noise_frac = p.rate_frac;
    range_rate_noise_floor_fps = p.rate_floor_fps;
    range_rate_bias_fps = 0.0;
    angle_error_axes = AngleErrorAxes::gimbal;
    return true;
  }
  return false;
}

std::vector<std::string> RrErrorConfig::preset_names() {
  std::vector<std::string> out;
  for (const auto& p : kPresets) out.emplace_back(p.name);
  return out;
}

RrErrorConfig RrErrorConfig::from_preset(const std::string& name) {
  RrErrorConfig c;
  if (!c.apply_preset(name)) throw std::invalid_argument("unknown RR error preset '" + name + "'");
  return c;
}

}  // namespace radar
