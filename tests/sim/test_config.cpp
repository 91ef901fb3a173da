// Bad configurations stop with a message naming the field; the visitor loads and dumps.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/core/config.hpp"
#include "sim_test_util.hpp"

namespace {

std::string error_of(const sim::SimConfig& cfg) {
  try {
    sim::TruthSim sim(cfg, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

}  // namespace

TEST(Config, NegativeMassNamesTheField) {
  sim::SimConfig cfg;
  cfg.lem.mass.ascent_propellant_lb = -5.0;
  const std::string m = error_of(cfg);
  EXPECT_TRUE(starts_with(m, "sim.lem.mass.ascent_propellant_lb: must not be negative")) << m;
  cfg = sim::SimConfig{};
  cfg.csm.mass.dry_lb = 0.0;
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.csm.mass.dry_lb: must be positive")) << error_of(cfg);
}

TEST(Config, OrbitBelowTheSurfaceNamesTheField) {
  sim::SimConfig cfg;
  cfg.csm.orbit.altitude_nm = -3.0;
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.csm.orbit.altitude_nm: orbit at or below"))
      << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.csm.initial = sim::CsmInitial::state;
  cfg.csm.state.r_mci_m = {1700e3, 0.0, 0.0};
  cfg.csm.state.v_mci_mps = {0.0, 1600.0, 0.0};
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.csm.state.r_mci_m: position at or below"))
      << error_of(cfg);
  // Above the surface but on a path through it.
  cfg.csm.state.r_mci_m = {1841.6e3, 0.0, 0.0};
  cfg.csm.state.v_mci_mps = {0.0, 800.0, 0.0};
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.csm.state.v_mci_mps: orbit perilune below"))
      << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.lem.initial = sim::LemInitial::state;
  cfg.lem.state.r_mci_m = {0.0, 0.0, 1741.0e3};
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.lem.state.r_mci_m: position at or below"))
      << error_of(cfg);
}

TEST(Config, OtherBadValuesNameTheirFields) {
  sim::SimConfig cfg;
  // A mode names its choices when loaded (an enum field cannot hold a bad value once built).
  const auto load_error = [](const char* yaml) {
    sim::SimConfig c;
    try {
      cfg::load(YAML::Load(yaml), "s.yaml", c);
    } catch (const cfg::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(load_error("profile: flat\n"), "s.yaml: profile: must be one of r446, modern");
  EXPECT_EQ(load_error("lem: {initial: hovering}\n"), "s.yaml: lem.initial: must be one of on_surface, orbit, state, injection");
  cfg.lem.descent.thrust_min_lbf = 0.0;
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.lem.descent.thrust_min_lbf:")) << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.csm.attitude.q_body_to_mci = {2.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.csm.attitude.q_body_to_mci: must be a unit"))
      << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.lem.site.latitude_deg = 91.0;
  EXPECT_TRUE(starts_with(error_of(cfg), "sim.lem.site.latitude_deg:")) << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.lem.enabled = false;
  cfg.csm.enabled = false;
  EXPECT_TRUE(starts_with(error_of(cfg), "sim: the scenario has neither")) << error_of(cfg);
}

TEST(Config, YamlLoadsThroughTheVisitorAndDumpsEveryDefault) {
  sim::SimConfig cfg;
  cfg::load(YAML::Load("profile: modern\ncsm: {orbit: {altitude_nm: 60}}\n"), "s.yaml", cfg);
  EXPECT_EQ(cfg.profile, sim::LunarProfile::modern);
  EXPECT_EQ(cfg.csm.orbit.altitude_nm, 60.0);
  sim::SimConfig bad;
  try {
    cfg::load(YAML::Load("lem: {mass: {ascent_dry_lb: -1}}\n"), "s.yaml", bad);
    FAIL() << "no error";
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "lem.mass.ascent_dry_lb");
  }
  const std::string dump = cfg::dump(cfg);
  for (const char* key : {"profile", "rtol", "thrust_termination_sigma_fps", "rate_limit_dps",
                          "descent_propellant_lb", "sps_propellant_lb", "heading_deg"})
    EXPECT_NE(dump.find(key), std::string::npos) << key;
}

TEST(Config, OnlyOneVehicle) {
  sim::TruthSim sim(simtest::csm_only(), 1);
  EXPECT_TRUE(sim.has(sim::Vehicle::csm));
  EXPECT_FALSE(sim.has(sim::Vehicle::lem));
  lgcb::truth_state_t t{};
  EXPECT_THROW(sim.fill_truth(sim::Vehicle::lem, t), std::invalid_argument);
}
