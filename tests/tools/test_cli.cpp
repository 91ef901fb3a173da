// The lgc-bench command line as a user meets it: exit codes, error messages, transports.
#include <gtest/gtest.h>

#include <unistd.h>

#include "tests/tools/bench_cli.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using Result = bench_test::CliResult;

Result bench(const std::string& args) { return bench_test::bench_cli(args); }

std::string scen(const std::string& name) { return std::string(LGCB_SOURCE_DIR) + "/scenarios/" + name; }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

void expect_bad_input(const std::string& yaml, const std::string& expected_message) {
  write_file("bad.yaml", yaml);
  fs::remove_all("bad_out");
  const Result r = bench("run bad.yaml --out bad_out --quiet");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(expected_message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists("bad_out/summary.json"));
}

TEST(Cli, BadInputNamesFileKeyAndReason) {
  expect_bad_input("sim: {csm: {orbit: {altitud_nm: 60}}}\n", "bad.yaml: sim.csm.orbit.altitud_nm: unknown key");
  expect_bad_input("duration_s: soon\n", "bad.yaml: duration_s: expected a number, got 'soon'");
  expect_bad_input("sim: {lem: {mass: {ascent_dry_lb: -5}}}\n", "bad.yaml: sim.lem.mass.ascent_dry_lb: must be positive");
  expect_bad_input("sim: {csm: {orbit: {altitude_nm: -10}}}\n", "bad.yaml: sim.csm.orbit.altitude_nm");
}

TEST(Cli, MissingScenarioFile) {
  const Result r = bench("run /nonexistent/x.yaml --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent/x.yaml: (top level): cannot open the scenario file"), std::string::npos) << r.output;
}

TEST(Cli, BadSetIsNamed) {
  const Result r = bench("run " + scen("default.yaml") + " --set sim.csm.orbit.altitude_nm=high --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("sim.csm.orbit.altitude_nm: expected a number, got 'high'"), std::string::npos) << r.output;
}

TEST(Cli, UnknownFlagIsUsageError) {
  const Result r = bench("run " + scen("default.yaml") + " --bogus");
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Cli, ScenarioShowPrintsEveryDefault) {
  const Result r = bench("scenario show " + scen("default.yaml") + " --set duration_s=5");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("duration_s: 5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("thrust_termination_sigma_fps"), std::string::npos);
}

TEST(Cli, RunPrintsReadableSummary) {
  fs::remove_all("cli_out");
  const Result r = bench("run " + scen("default.yaml") + " --set duration_s=20 --out cli_out");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("csm  final"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("real time"), std::string::npos);
  EXPECT_TRUE(fs::exists("cli_out/summary.json"));
  EXPECT_TRUE(fs::exists("cli_out/run.lcmlog"));
  EXPECT_TRUE(fs::exists("cli_out/scenario.resolved.yaml"));
}

TEST(Cli, ResolvedScenarioRerunsIdentically) {
  fs::remove_all("rerun_a");
  fs::remove_all("rerun_b");
  ASSERT_EQ(bench("run " + scen("engines.yaml") + " --set duration_s=30 --seed 11 --out rerun_a --quiet").code, 0);
  ASSERT_EQ(bench("run rerun_a/scenario.resolved.yaml --out rerun_b --quiet").code, 0);
  EXPECT_EQ(read_file("rerun_a/summary.json"), read_file("rerun_b/summary.json"));
  EXPECT_TRUE(read_file("rerun_a/run.lcmlog") == read_file("rerun_b/run.lcmlog"));
}

TEST(Cli, UdpmMultiProcessSummaryEqualsMemq) {
  fs::remove_all("tr_memq");
  fs::remove_all("tr_udpm");
  const Result a = bench("run " + scen("engines.yaml") + " --set duration_s=30 --out tr_memq --quiet");
  ASSERT_EQ(a.code, 0) << a.output;
  const Result b = bench("run " + scen("engines.yaml") + " --set duration_s=30 --transport udpm --set 'bus.udpm_url=udpm://239.255.76.67:7711?ttl=0' --out tr_udpm --quiet");
  // Waits for the loopback multicast route, which tools/setup.sh adds as root: as root (CI) a
  // missing route is a failure, not a skip.
  if (b.code != 0 && b.output.find("multicast") != std::string::npos && geteuid() != 0)
    GTEST_SKIP() << "no multicast route and not root (tools/setup.sh adds it as root): " << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  // The summaries agree except the transport named in the resolved scenario (not in the summary).
  EXPECT_EQ(read_file("tr_memq/summary.json"), read_file("tr_udpm/summary.json"));
}

TEST(Cli, MonteCarloAggregatesAndRunKReruns) {
  fs::remove_all("mc");
  const Result r = bench("montecarlo " + scen("engines.yaml") + " --runs 4 --jobs 2 --out mc --set duration_s=28");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in("mc/montecarlo.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string mc = ss.str();
  EXPECT_NE(mc.find("\"vehicles.lem.final.speed_fps\""), std::string::npos);
  EXPECT_NE(mc.find("\"p95\""), std::string::npos);
  // Run 2 rerun alone from its seed gives the same summary.
  const auto pos = mc.find("\"run\": 2");
  ASSERT_NE(pos, std::string::npos);
  const auto spos = mc.find("\"seed\": ", pos);
  const std::string seed = mc.substr(spos + 8, mc.find_first_of(",\n", spos + 8) - spos - 8);
  fs::remove_all("mc_rerun");
  ASSERT_EQ(bench("run " + scen("engines.yaml") + " --set duration_s=28 --seed " + seed + " --out mc_rerun --quiet").code, 0);
  EXPECT_EQ(read_file("mc_rerun/summary.json"), read_file("mc/run_0002/summary.json"));
}

}  // namespace

namespace {

TEST(Cli, LgcInItsOwnProcessGivesTheSameSummary) {
  // The emulator as its own process on udpm (lgc-bench node lgc) against the same run in one
  // process: the LGC's downlink and the truth agree to the byte.
  fs::remove_all("lgc_memq");
  fs::remove_all("lgc_udpm");
  const std::string args = " --set duration_s=30 --set lem.lgc.enabled=true --quiet";
  const Result a = bench("run " + scen("default.yaml") + args + " --out lgc_memq");
  ASSERT_EQ(a.code, 0) << a.output;
  const Result b = bench("run " + scen("default.yaml") + args +
                         " --transport udpm --set 'bus.udpm_url=udpm://239.255.76.67:7712?ttl=0' --out lgc_udpm");
  // Waits for the loopback multicast route, which tools/setup.sh adds as root: as root (CI) a
  // missing route is a failure, not a skip.
  if (b.code != 0 && b.output.find("multicast") != std::string::npos && geteuid() != 0)
    GTEST_SKIP() << "no multicast route and not root (tools/setup.sh adds it as root): " << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string sa = read_file("lgc_memq/summary.json");
  EXPECT_NE(sa.find("\"lem_lgc\""), std::string::npos);
  EXPECT_EQ(sa, read_file("lgc_udpm/summary.json"));
}

}  // namespace

namespace {

TEST(Cli, LandingRadarTerrainFromAnyDirectoryAndMissingMeshNamed) {
  // The test runs in the build tree: the shipped mesh path resolves against the source tree.
  const Result ok = bench("run " + scen("default.yaml") + " --set duration_s=5 --set lem.lr.enabled=true --quiet");
  EXPECT_EQ(ok.code, 0) << ok.output;
  const Result bad = bench("run " + scen("default.yaml") + " --set lem.lr.enabled=true --set lem.lr.terrain_file=nope.obj --quiet");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("lem.lr.terrain_file: no file 'nope.obj'"), std::string::npos) << bad.output;
  const Result moved = bench("run " + scen("default.yaml") + " --set lem.lr.enabled=true --set sim.lem.site.latitude_deg=1 --quiet");
  EXPECT_EQ(moved.code, 2);
  EXPECT_NE(moved.output.find("lem.lr.site"), std::string::npos) << moved.output;
}

}  // namespace
