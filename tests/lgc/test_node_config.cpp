// lgc::LgcConfig through the config visitor (scenario key lem.lgc): defaults, overrides, and
// errors that name the key path and the reason.
#include <gtest/gtest.h>

#include "lgc/lgc_component.hpp"
#include "sim/core/config.hpp"

namespace {

lgc::LgcConfig load(const std::string& yaml) {
  lgc::LgcConfig c;  // as a scenario loader builds it: the member defaults
  cfg::Loader l(YAML::Load(yaml), "scenario.yaml", "lem.lgc");
  c.visit(l);
  l.finish();
  return c;
}

}  // namespace

TEST(NodeConfig, DefaultsAndOverrides) {
  const lgc::LgcConfig d = load("{}");
  EXPECT_TRUE(d.enabled);
  ASSERT_EQ(d.programs.size(), 1u);
  EXPECT_EQ(d.programs[0], "servicer");
  EXPECT_EQ(d.servicer.period_cs, 200);
  EXPECT_DOUBLE_EQ(d.moon.mu_m3ps2, 4.904e12);
  EXPECT_TRUE(d.bus.require_imu);
  EXPECT_EQ(d.downlink.period_cs, 100);
  const lgc::LgcConfig c = load("moon: {mu_m3ps2: 4.9e12}\nservicer: {period_cs: 100, reference_shadow: true}\n"
                                "load: {from_scenario: false, lem: {r_mci_m: [1.8e6, 0, 0]}}");
  EXPECT_DOUBLE_EQ(c.moon.mu_m3ps2, 4.9e12);
  EXPECT_EQ(c.servicer.period_cs, 100);
  EXPECT_TRUE(c.servicer.reference_shadow);
  EXPECT_FALSE(c.load.from_scenario);
  EXPECT_DOUBLE_EQ(c.load.lem.r_mci_m[0], 1.8e6);
}

TEST(NodeConfig, ErrorsNameTheKey) {
  try {
    load("servicer: {period_cs: 5}");
    FAIL() << "no error";
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "lem.lgc.servicer.period_cs");
  }
  try {
    load("programs: [servicer, p99]");
    FAIL() << "no error";
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "lem.lgc.programs");
    EXPECT_NE(e.reason().find("p99"), std::string::npos);
  }
  EXPECT_THROW(load("servicer: {perod_cs: 100}"), cfg::Error);  // unknown key
}

// The state-vector epoch is the first READACCS: a load for another time is refused (no conic
// extrapolation in SERVICER), with the key named.
TEST(NodeConfig, LoadEpochMustBeTheFirstReading) {
  bus::Bus b("memq://");
  lgc::LgcConfig c = lgc::default_lgc_config();
  c.load.lem.r_mci_m = {1.8e6, 0, 0};
  c.load.lem.epoch_s = 5;
  try {
    lgc::LgcComponent lgc_c(b, c);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lgc.load.lem.epoch_s"), std::string::npos);
  }
}
