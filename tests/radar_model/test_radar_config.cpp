// Presets plus per-value overrides through the scenario visitor; errors name the key path.
#include <gtest/gtest.h>

#include "radar_model/lr_config.hpp"
#include "radar_model/rr_config.hpp"
#include "sim/core/config.hpp"

using namespace radar;

TEST(RadarConfig, PresetThenOverride) {
  RrConfig c;
  cfg::load(YAML::Load("errors: {preset: r446_fig7_27, angle_noise_mr: 2.0}\nmax_range_nm: 300"), "s.yaml", c);
  EXPECT_EQ(c.errors.preset, "r446_fig7_27");
  EXPECT_EQ(c.errors.angle_noise_mr, 2.0);   // overridden
  EXPECT_EQ(c.errors.shaft_bias_mr, 5.0);    // from the preset
  EXPECT_EQ(c.errors.range_rate_noise_floor_fps, 1.0);
  EXPECT_EQ(c.max_range_nm, 300.0);
  // The dump reloads to the same values.
  RrConfig again;
  cfg::load(YAML::Load(cfg::dump(c)), "dump.yaml", again);
  EXPECT_EQ(again.errors.angle_noise_mr, 2.0);
  EXPECT_EQ(again.errors.shaft_bias_mr, 5.0);
}

TEST(RadarConfig, UnknownPresetAndBadFaultAreErrors) {
  RrConfig c;
  try {
    cfg::load(YAML::Load("errors: {preset: fig99}"), "s.yaml", c);
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "errors.preset");
    EXPECT_NE(std::string(e.what()).find("unknown preset 'fig99'"), std::string::npos);
  }
  try {
    RrConfig fresh;
    cfg::load(YAML::Load("faults: [{kind: melt, start_s: 1, end_s: 2}]"), "s.yaml", fresh);
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "faults[0].kind");
  }
  LrConfig l;
  cfg::load(YAML::Load("noise: {preset: nominal}\nsite: {latitude_deg: 0.67, longitude_deg: 23.47}"), "s.yaml", l);
  EXPECT_EQ(l.noise.altitude_noise_frac, 0.005);
  EXPECT_EQ(l.site.longitude_deg, 23.47);
}
