// Scenario loading: every default printable, overrides by key path, and bad input named.
#include <gtest/gtest.h>

#include "tools/lgc-bench/scenario.hpp"

namespace {

bench::Scenario parse(const std::string& text, const std::vector<std::string>& sets = {}) {
  return bench::parse_scenario(text, "test.yaml", sets);
}

// Expects a cfg::Error at `key_path` whose reason contains `reason`.
void expect_error(const std::string& text, const std::string& key_path, const std::string& reason,
                  const std::vector<std::string>& sets = {}) {
  try {
    parse(text, sets);
    FAIL() << "no error for: " << text;
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.key_path(), key_path) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(Scenario, EmptyMappingGivesDefaults) {
  bench::Scenario sc = parse("{}");  // an empty file is refused (test_bad_input.cpp)
  EXPECT_EQ(sc.sim.profile, sim::LunarProfile::r446);
  EXPECT_EQ(sc.frame_ns(), 10'000'000);
  EXPECT_EQ(sc.bus.transport, bench::Transport::memq);
}

TEST(Scenario, ShowRoundTripsEveryField) {
  bench::Scenario sc = parse("name: x\nduration_s: 12.5\nsim: {csm: {orbit: {altitude_nm: 60}}}\n");
  const std::string dumped = bench::dump_scenario(sc);
  EXPECT_NE(dumped.find("altitude_nm: 60"), std::string::npos) << dumped;
  EXPECT_NE(dumped.find("rate_limit_dps"), std::string::npos) << "defaults are printed";
  bench::Scenario again = parse(dumped);
  EXPECT_EQ(bench::dump_scenario(again), dumped);
}

// The URL the bus opens (BusConfig::url): an unpaced udpm run bundles unless its URL says; a
// paced one, watched live with lcm-spy, sends LCM's one message a datagram; memq is memq.
TEST(Scenario, UnpacedUdpmBundlesUnlessTheUrlSays) {
  bench::BusConfig b;
  b.transport = bench::Transport::udpm;
  b.udpm_url = "udpm://239.255.76.67:7667?ttl=0";
  EXPECT_EQ(b.url(0.0), "udpm://239.255.76.67:7667?ttl=0&bundle=1");
  EXPECT_EQ(b.url(1.0), "udpm://239.255.76.67:7667?ttl=0");
  b.udpm_url = "udpm://239.255.76.67:7667";
  EXPECT_EQ(b.url(0.0), "udpm://239.255.76.67:7667?bundle=1");
  b.udpm_url = "udpm://239.255.76.67:7667?ttl=0&bundle=0";
  EXPECT_EQ(b.url(0.0), b.udpm_url);
  b.udpm_url = "udpm://239.255.76.67:7667?bundle=1&ttl=0";
  EXPECT_EQ(b.url(2.0), b.udpm_url);
  b.transport = bench::Transport::memq;
  EXPECT_EQ(b.url(0.0), "memq://");
}

TEST(Scenario, SetOverridesByPath) {
  bench::Scenario sc = parse("sim: {csm: {orbit: {altitude_nm: 60}}}\n",
                             {"sim.csm.orbit.altitude_nm=80.5", "duration_s=3", "sim.lem.initial=orbit"});
  EXPECT_DOUBLE_EQ(sc.sim.csm.orbit.altitude_nm, 80.5);
  EXPECT_DOUBLE_EQ(sc.duration_s, 3.0);
  EXPECT_EQ(sc.sim.lem.initial, sim::LemInitial::orbit);
}

TEST(Scenario, SetIntoListElement) {
  bench::Scenario sc = parse("sequence: [{t_s: 1, action: stage}]\n", {"sequence[0].t_s=2"});
  ASSERT_EQ(sc.sequence.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.sequence[0].t_s, 2.0);
  expect_error("sequence: [{t_s: 1, action: stage}]\n", "sequence[3]", "no such list element", {"sequence[3].t_s=2"});
}

TEST(Scenario, UnknownKeyIsNamed) {
  expect_error("sim: {csm: {orbit: {altitud_nm: 60}}}\n", "sim.csm.orbit.altitud_nm", "unknown key");
  expect_error("{}", "sim.csm.orbt", "unknown key", {"sim.csm.orbt.altitude_nm=1"});
}

TEST(Scenario, WrongTypeIsNamed) {
  expect_error("duration_s: soon\n", "duration_s", "expected a number");
  expect_error("sim: {lem: {enabled: 3}}\n", "sim.lem.enabled", "expected a boolean");
  expect_error("sim: {csm: {state: {r_mci_m: [1, 2]}}}\n", "sim.csm.state.r_mci_m", "list of 3");
}

TEST(Scenario, NegativeMassIsNamed) {
  expect_error("sim: {lem: {mass: {ascent_dry_lb: -5}}}\n", "sim.lem.mass.ascent_dry_lb", "positive");
}

TEST(Scenario, OrbitBelowSurfaceIsNamed) {
  try {
    parse("sim: {csm: {orbit: {altitude_nm: -10}}}\n");
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path().rfind("sim.csm", 0), 0u) << e.what();
  }
}

TEST(Scenario, MissingFileIsNamed) {
  try {
    bench::load_scenario("/nonexistent/dir/none.yaml", {});
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/none.yaml");
    EXPECT_NE(e.reason().find("cannot open"), std::string::npos);
  }
}

TEST(Scenario, MalformedYamlIsNamed) {
  expect_error("name: [unclosed\n", "", "not valid YAML");
}

TEST(Scenario, SequenceActionChecked) {
  expect_error("sequence: [{t_s: 1, action: warp_drive}]\n", "sequence[0].action", "must be one of \"\", ascent_engine_on, ascent_engine_off");
}

}  // namespace

// The vehicle must carry what its computer's programs need (lgc/programs/program_registry.hpp).
TEST(Scenario, AProgramWhoseUnitTheVehicleLacksIsNamed) {
  expect_error("lem: {imu: {enabled: true}, cdu: {enabled: true},\n"
               "      lgc: {enabled: true, programs: [servicer, p20], bus: {publish_effectors: true, publish_rr_cmd: true}}}\n",
               "lem.lgc", "p20 needs the rendezvous radar: enable lem.rr");
  expect_error("lem: {lgc: {enabled: true, programs: [servicer]}}\n", "lem.lgc",
               "servicer needs the IMU's PIPA pulses: enable lem.imu");
  // P00 needs nothing: a computer wired to the frame clock alone is a valid vehicle.
  EXPECT_NO_THROW(parse("lem: {lgc: {enabled: true, programs: [], bus: {require_imu: false, require_cdu: false}}}\n"));
}
