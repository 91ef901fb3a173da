// Bench runs in-process: determinism, transports, events, and the summary against analytic truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/truth/moon.hpp"
#include "sim/core/units.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bench::Scenario scenario(const std::string& name, const std::vector<std::string>& sets) {
  return bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/" + name, sets);
}

bench::RunResult run(bench::Scenario sc, const std::string& out) {
  bench::RunOptions ro;
  ro.out_dir = out;
  return bench::run_scenario(sc, ro);
}

TEST(Runner, SameSeedGivesByteIdenticalLog) {
  auto a = run(scenario("engines.yaml", {"duration_s=40"}), "det_a");
  auto b = run(scenario("engines.yaml", {"duration_s=40"}), "det_b");
  const std::string la = read_file("det_a/run.lcmlog"), lb = read_file("det_b/run.lcmlog");
  ASSERT_GT(la.size(), 1000u);
  EXPECT_TRUE(la == lb) << "run.lcmlog differs between two runs of the same seed";
  EXPECT_EQ(read_file("det_a/summary.json"), read_file("det_b/summary.json"));
}

TEST(Runner, OtherSeedChangesTheDispersedCutoff) {
  // The descent-engine cutoff at 25 s carries R-446 Fig. 6.17's 0.5 fps termination dispersion.
  auto a = run(scenario("engines.yaml", {"duration_s=28"}), "seed_a");
  auto b = run(scenario("engines.yaml", {"duration_s=28", "seed=8"}), "seed_b");
  EXPECT_NE(a.summary["vehicles"]["lem"]["final"]["speed_fps"], b.summary["vehicles"]["lem"]["final"]["speed_fps"]);
}

TEST(Runner, BenchMemqAndLiblcmMemqGiveIdenticalLogs) {
  run(scenario("engines.yaml", {"duration_s=30"}), "memq_bench");
  run(scenario("engines.yaml", {"duration_s=30", "bus.transport=lcm-memq"}), "memq_lcm");
  EXPECT_TRUE(read_file("memq_bench/run.lcmlog") == read_file("memq_lcm/run.lcmlog"));
  EXPECT_EQ(read_file("memq_bench/summary.json"), read_file("memq_lcm/summary.json"));
}

TEST(Runner, CsmSpeedIsCircularAndLemMovesWithTheMoon) {
  auto r = run(scenario("default.yaml", {"duration_s=60"}), "");
  const auto moon = sim::moon_profile("r446");
  const double r_m = moon.radius_m + sim::units::nm_to_m(80.0);
  const double v_circ_fps = sim::units::m_to_ft(std::sqrt(moon.mu_m3ps2 / r_m));
  const auto& csm = r.summary["vehicles"]["csm"];
  EXPECT_NEAR(csm["initial"]["speed_fps"].get<double>(), v_circ_fps, 1e-6);
  EXPECT_NEAR(csm["final"]["speed_fps"].get<double>(), v_circ_fps, 1e-4);
  EXPECT_NEAR(csm["final"]["altitude_ft"].get<double>(), 80.0 * 1852.0 / 0.3048, 0.1);
  const auto& lem = r.summary["vehicles"]["lem"];
  const double v_surface_fps = sim::units::m_to_ft(moon.rotation_rate_radps * moon.radius_m);
  EXPECT_NEAR(lem["final"]["speed_fps"].get<double>(), v_surface_fps, 1e-6);
  EXPECT_NEAR(lem["final"]["altitude_ft"].get<double>(), 0.0, 1e-3);
  EXPECT_EQ(lem["final"]["phase"], "surface");
  EXPECT_EQ(r.stats.frames, 6001);
}

TEST(Runner, SurfaceImpactEndsTheRunCleanly) {
  // A LEM dropped from rest 1000 ft up falls for t = sqrt(2 h / g) (h << R).
  const auto moon = sim::moon_profile("r446");
  const double r0 = moon.radius_m + sim::units::ft_to_m(1000.0);
  char r_set[96];
  std::snprintf(r_set, sizeof r_set, "sim.lem.state.r_mci_m=[%.17g, 0, 0]", r0);
  auto sc = scenario("default.yaml", {"duration_s=200", "sim.lem.initial=state", r_set});
  auto r = run(sc, "");
  EXPECT_EQ(r.summary["end_reason"], "surface_impact");
  const auto& fin = r.summary["vehicles"]["lem"]["final"];
  EXPECT_EQ(fin["phase"], "impact");
  const double g = moon.mu_m3ps2 / (r0 * r0);
  const double t_fall = std::sqrt(2.0 * sim::units::ft_to_m(1000.0) / g);
  EXPECT_NEAR(fin["t_s"].get<double>(), t_fall, 0.5);
  EXPECT_TRUE(std::isfinite(fin["altitude_ft"].get<double>()));
  EXPECT_LT(r.stats.frames, 200 * 100);
}

TEST(Runner, TouchdownIsInTheSummaryAndTheRunGoesOn) {
  // A LEM 5 ft above the default site (lat 0, lon 23.5 deg), turning with the Moon and sinking at
  // 3 fps: it lands at about sqrt(v0^2 + 2 g h) on the site, and rests there to the end.
  const auto moon = sim::moon_profile("r446");
  const double h = sim::units::ft_to_m(5.0), v0 = sim::units::ft_to_m(3.0);
  const double r0 = moon.radius_m + h, w = moon.rotation_rate_radps;
  const double c = std::cos(23.5 * M_PI / 180.0), s = std::sin(23.5 * M_PI / 180.0);
  char r_set[128], v_set[128];
  std::snprintf(r_set, sizeof r_set, "sim.lem.state.r_mci_m=[%.17g, %.17g, 0]", r0 * c, r0 * s);
  std::snprintf(v_set, sizeof v_set, "sim.lem.state.v_mci_mps=[%.17g, %.17g, 0]", -v0 * c - w * r0 * s,
                -v0 * s + w * r0 * c);
  auto sc = scenario("default.yaml", {"duration_s=10", "sim.lem.initial=state", r_set, v_set});
  auto r = run(sc, "touchdown_run");
  EXPECT_EQ(r.summary["end_reason"], "duration");
  EXPECT_EQ(r.summary["vehicles"]["lem"]["final"]["phase"], "surface");
  ASSERT_TRUE(r.summary.contains("lem_touchdown")) << r.summary.dump(2);
  const auto& td = r.summary["lem_touchdown"];
  std::printf("lem_touchdown: %s\n", td.dump().c_str());
  // Energy in the rotating frame (the LEM starts at rest in it but for the sink): gravity's
  // potential less the centrifugal one, w^2 rho^2 / 2 (8.7e-6 m/s over these 5 ft).
  const double R = moon.radius_m;
  const double v_fps = sim::units::m_to_ft(
      std::sqrt(v0 * v0 + 2.0 * moon.mu_m3ps2 * (1.0 / R - 1.0 / r0) - w * w * (r0 * r0 - R * R)));
  EXPECT_NEAR(td["vertical_fps"].get<double>(), -v_fps, 1e-5);
  EXPECT_LT(td["horizontal_fps"].get<double>(), 1e-3);
  EXPECT_NEAR(td["latitude_deg"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(td["longitude_deg"].get<double>(), 23.5, 1e-6);
  EXPECT_LT(td["distance_ft"].get<double>(), 0.01);
  EXPECT_FALSE(td.contains("downrange_ft"));  // a vertical descent has no track
  EXPECT_EQ(td["engine_stop_t_s"].get<double>(), td["t_s"].get<double>());
  EXPECT_NEAR(td["descent_propellant_lb"].get<double>(), sc.sim.lem.mass.descent_propellant_lb, 1e-9);
  EXPECT_NEAR(td["mass_lb"].get<double>(), r.summary["vehicles"]["lem"]["final"]["mass_lb"].get<double>(), 1e-9);
}

TEST(Runner, TouchdownMissIsSplitAlongTheTrack) {
  // From 5 ft above the site, sinking at 3 fps and drifting east at 2 fps over the surface: the
  // contact lies u t east of the site (the arc to 1e-6), downrange, on the track.
  const auto moon = sim::moon_profile("r446");
  const double h = sim::units::ft_to_m(5.0), v0 = sim::units::ft_to_m(3.0), u = sim::units::ft_to_m(2.0);
  const double r0 = moon.radius_m + h, w = moon.rotation_rate_radps;
  const double c = std::cos(23.5 * M_PI / 180.0), s = std::sin(23.5 * M_PI / 180.0);
  const double east = w * r0 + u;  // inertial eastward speed
  char r_set[128], v_set[128];
  std::snprintf(r_set, sizeof r_set, "sim.lem.state.r_mci_m=[%.17g, %.17g, 0]", r0 * c, r0 * s);
  std::snprintf(v_set, sizeof v_set, "sim.lem.state.v_mci_mps=[%.17g, %.17g, 0]", -v0 * c - east * s,
                -v0 * s + east * c);
  auto r = run(scenario("default.yaml", {"duration_s=3", "sim.lem.initial=state", r_set, v_set}), "");
  ASSERT_TRUE(r.summary.contains("lem_touchdown"));
  const auto& td = r.summary["lem_touchdown"];
  std::printf("lem_touchdown: %s\n", td.dump().c_str());
  // The ground track's speed at the site radius is u R / r0 (the same angular rate).
  const double miss_ft = sim::units::m_to_ft(u * moon.radius_m / r0 * td["t_s"].get<double>());
  EXPECT_NEAR(td["horizontal_fps"].get<double>(), 2.0, 1e-3);
  EXPECT_NEAR(td["east_ft"].get<double>(), miss_ft, 1e-3);
  EXPECT_NEAR(td["north_ft"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(td["distance_ft"].get<double>(), miss_ft, 1e-3);
  EXPECT_NEAR(td["downrange_ft"].get<double>(), miss_ft, 1e-3);
  EXPECT_NEAR(td["crossrange_ft"].get<double>(), 0.0, 1e-6);
}

TEST(Runner, FailedRunLeavesNoSummary) {
  // A sequence that commands a CSM in a scenario without one fails inside the run.
  auto sc = scenario("engines.yaml", {"duration_s=100", "sim.csm.enabled=false"});
  EXPECT_ANY_THROW(run(sc, "failed_run"));
  EXPECT_FALSE(fs::exists("failed_run/summary.json"));
  EXPECT_FALSE(fs::exists("failed_run/run.lcmlog"));
}

}  // namespace

namespace {

TEST(Runner, PacedRunGivesTheSameResult) {
  // Pacing only sleeps between frames: the summary is that of the lockstep run, plus the paced
  // run's own `pacing` block (overruns and lateness), which is wall-clock and comes last.
  auto fast = run(scenario("engines.yaml", {"duration_s=2"}), "paced_fast");
  auto paced = run(scenario("engines.yaml", {"duration_s=2", "realtime=50"}), "paced_slow");
  nlohmann::ordered_json slow = nlohmann::ordered_json::parse(read_file("paced_slow/summary.json"));
  ASSERT_TRUE(slow.contains("pacing"));
  EXPECT_EQ(slow["pacing"]["realtime"].get<double>(), 50.0);
  EXPECT_TRUE(slow["pacing"].contains("late_p99_ms"));
  slow.erase("pacing");
  EXPECT_EQ(read_file("paced_fast/summary.json"), slow.dump(2) + "\n");
  EXPECT_GE(paced.stats.wall_s, 2.0 / 50.0 * 0.99);
}

}  // namespace
