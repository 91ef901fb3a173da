// Scenario configuration: presets, per-value overrides, resolved dump, clear errors.
#include <gtest/gtest.h>

#include "imu_model/aot.hpp"
#include "imu_model/imu_config.hpp"
#include "sim/core/config.hpp"

namespace {
imu::ImuConfig load(const std::string& yaml) {
  imu::ImuConfig c;
  cfg::load(YAML::Load(yaml), "test.yaml", c);
  return c;
}
}  // namespace

TEST(ImuConfig, DefaultIsPerfect) {
  const imu::ImuConfig c = load("{}");
  EXPECT_EQ(c.preset, imu::ImuPreset::perfect);
  EXPECT_EQ(c.errors.gyro_bias_meru.sigma, 0.0);
  EXPECT_EQ(c.errors.misalignment_mrad.sigma, 0.0);
}

TEST(ImuConfig, Fig617PresetWithOverride) {
  const imu::ImuConfig c = load("preset: r446_fig6_17\nerrors:\n  accel_bias_cmps2: {sigma: 0.5}\n");
  // R-446 Vol. II Fig. 6.17 items 3-6.
  EXPECT_EQ(c.errors.misalignment_mrad.sigma, 1.0);
  EXPECT_EQ(c.errors.accel_nonorthogonality_mrad.sigma, 0.1);
  EXPECT_EQ(c.errors.accel_bias_cmps2.sigma, 0.5);  // overridden (preset 0.2)
  EXPECT_EQ(c.errors.accel_scale_factor_ppm.sigma, 100.0);
  EXPECT_EQ(c.errors.accel_scale_factor_ppm_per_g.sigma, 10.0);
  EXPECT_EQ(c.errors.gyro_bias_meru.sigma, 10.0);
  EXPECT_EQ(c.errors.gyro_accel_meru_per_g.sigma, 10.0);
  EXPECT_EQ(c.errors.gyro_accel2_meru_per_g2.sigma, 1.0);
  // The dump shows the resolved values, and loads back to the same configuration.
  imu::ImuConfig copy = c;
  const std::string text = cfg::dump(copy);
  EXPECT_NE(text.find("r446_fig6_17"), std::string::npos);
  const imu::ImuConfig again = load(text);
  EXPECT_EQ(again.errors.accel_bias_cmps2.sigma, 0.5);
  EXPECT_EQ(again.errors.gyro_bias_meru.sigma, 10.0);
}

TEST(ImuConfig, OneMeruIs0015DegPerHour) {
  EXPECT_NEAR(imu::kMeruRadps * 3600.0 * 180.0 / 3.14159265358979323846, 0.015, 1e-15);
}

TEST(ImuConfig, BadInputNamesTheKey) {
  try {
    load("preset: r446\n");
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "preset");
  }
  try {
    load("errors:\n  gyro_bias_meru: {sigma: -1}\n");
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "errors.gyro_bias_meru.sigma");
  }
  try {
    load("errors:\n  gyro_drift: {sigma: 1}\n");
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "errors.gyro_drift");
    EXPECT_EQ(e.reason(), "unknown key");
  }
  EXPECT_THROW(load("initial_mode: standby\n"), cfg::Error);
}

TEST(AotConfig, PresetAndOverride) {
  imu::AotConfig a;
  cfg::load(YAML::Load("preset: r446_fig7_32\n"), "t.yaml", a);
  EXPECT_EQ(a.reticle_noise_mrad, 1.0);
  imu::AotConfig b;
  cfg::load(YAML::Load("preset: r446_fig7_32\nreticle_noise_mrad: 0.3\n"), "t.yaml", b);
  EXPECT_EQ(b.reticle_noise_mrad, 0.3);
}
