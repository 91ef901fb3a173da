// R-446 Fig. 7.22's first row on the bench: the standard ascent rendezvous flown by the emulated
// LGC (P20's navigation and midcourse corrections, scenarios/r446/p20_fig7_22.yaml) as a Monte
// Carlo over seeds in R-446's statistical setting: the injection errors drawn per seed from
// Fig. 7.27's (E_LEM)_0 (sim.lem.state.dispersion), the RR angle biases from the filter's 10 mr
// prior, 1 mr angles, 0.33 % RSS 1 fps range rate, the 10 mr pointing error drawn per seed.
//
// Truth: R-446 Fig. 7.22 (0.33 %, 1 mr): corrections at 540, 1380 and 2050 s, rms 13.8, 7.7 and
// 5.5 fps, "total Delta-V requirement" 27 fps. That total is the sum of the three rms values (on
// every row of the figure, docs/lgc-rendezvous.md "Readings" 8), so the statistic compared is the
// sum of the per-correction rms over the runs, with a 95 % percentile-bootstrap interval over
// the runs (tools/lgc-bench/midcourse_statistics.cpp): R-446's 27 must lie inside it. It does not
// (the bench is 8-10 % above R-446 on every row of the figure): reported as a known disagreement,
// the reason as far as traced below. The mean of the per-run totals is a different, lower number
// (the double harness: 23.1 fps for a sum of rms of 27.0), printed with its own interval.
// Times: an SVC decision falls on a mark, so within one mark interval (60 s) of R-446's; the
// final correction within 30 s of 2050 s (tests/acceptance/test_rndz_mid_fig7_22.cpp's bands).
// 100 runs: the bootstrap interval of the sum is then about +/- 8 %, narrower than the 10 % the
// harness holds its 200-run sum to; the campaign takes about 35 s on 2 cores (label slow).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/montecarlo.hpp"

namespace {

constexpr int kRuns = 100;
// R-446 Fig. 7.22, 0.33 % range rate, 1 mr angles.
constexpr double kR446TimeS[3] = {540, 1380, 2050}, kR446RmsFps[3] = {13.8, 7.7, 5.5}, kR446TotalFps = 27.0;

TEST(LgcRendezvousMonteCarlo, Fig7_22FirstRowOnTheBench) {
  // A directory of this process's own: two builds' suites may run this test at once.
  const std::string out =
      (std::filesystem::temp_directory_path() / ("lgcb_fig7_22_mc_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(out);
  bench::MonteCarloOptions opt;
  opt.scenario_path = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_fig7_22.yaml";
  opt.sets = {"log.enabled=false"};
  opt.runs = kRuns;
  opt.jobs = 2;
  opt.out_dir = out;
  ASSERT_EQ(bench::run_montecarlo(opt), 0);
  std::ifstream in(out + "/montecarlo.json");
  const auto mc = nlohmann::json::parse(in);
  ASSERT_TRUE(mc.contains("lem_rendezvous_midcourse"));
  const auto& m = mc["lem_rendezvous_midcourse"];
  const auto& per = m["per_correction"];
  const double sum = m["sum_rms_dv_fps"], lo = m["sum_rms_dv_fps_95"][0], hi = m["sum_rms_dv_fps_95"][1];
  const auto& tot = m["total_dv_commanded_fps"];
  const auto& miss = m["final_miss_ft"];
  std::printf("Fig. 7.22 on the bench (0.33 %%, 1 mr), %d runs: %d corrections in %.0f %% of them\n", kRuns,
              m["modal_corrections"].get<int>(), 100 * m["modal_fraction"].get<double>());
  for (std::size_t k = 0; k < per.size(); ++k)
    std::printf("  correction %zu (%s): decision %.0f s (R-446 %.0f), rms %.1f fps (R-446 %.1f)\n", k + 1,
                per[k]["kind"].get<std::string>().c_str(), per[k]["t_decision_median_s"].get<double>(),
                k < 3 ? kR446TimeS[k] : 0.0, per[k]["rms_dv_fps"].get<double>(), k < 3 ? kR446RmsFps[k] : 0.0);
  std::printf("  sum of rms %.1f fps, 95 %% %.1f..%.1f (R-446 %.1f)\n", sum, lo, hi, kR446TotalFps);
  std::printf("  mean total per run %.1f fps, 95 %% %.1f..%.1f; final miss median %.0f ft (95 %% of runs %.0f..%.0f)\n",
              tot["mean"].get<double>(), tot["mean_95"][0].get<double>(), tot["mean_95"][1].get<double>(),
              miss["p50"].get<double>(), miss["p025"].get<double>(), miss["p975"].get<double>());
  std::printf("  navigation at the last mark: rms error/sigma %.2f (position), %.2f (velocity)\n",
              m["last_mark_position_error_over_sigma_rms"].get<double>(),
              m["last_mark_velocity_error_over_sigma_rms"].get<double>());

  ASSERT_EQ(m["modal_corrections"].get<int>(), 3);
  EXPECT_GT(m["modal_fraction"].get<double>(), 0.9);
  EXPECT_EQ(miss["n"].get<int>(), kRuns);  // every run flew its final correction before the end
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(per[k]["t_decision_median_s"].get<double>(), kR446TimeS[k], 60.0) << "SVC correction " << k + 1;
  EXPECT_NEAR(per[2]["t_decision_median_s"].get<double>(), kR446TimeS[2], 30.0) << "final correction (25 nm)";
  // The flight covariance stayed positive definite at every mark cycle of every run.
  EXPECT_GT(mc["statistics"]["lem_rendezvous.log2_eigmin_correlation_min"]["min"].get<double>(), -40.0);  // lambda_min > 1e-12, far above a double eigen-solve's 2^-53
  std::filesystem::remove_all(out);
  // R-446's 27 fps inside the bench's 95 % interval of the sum of rms. The bench runs about 10 %
  // above it (and above the double harness's 27.0 on the same reading): its navigation is 1.4 x
  // its own sigma at the last mark before the 25 nm correction (0.9 without an RR angle bias), and
  // the third correction pays for it. Traced as far as the RR bias: the RR's antenna frame (its
  // shaft and trunnion directions, set by P20's attitude with +Y along minus the LEM's orbit
  // normal) turns against the filter's beta/theta frame (j toward the CSM's orbit normal) as the
  // line of sight leaves the LEM's plane, so the drawn 10 mr biases are not quite constant on
  // beta/theta (docs/lgc-rendezvous.md, "Fig. 7.22 on the bench").
  r446::check_inside("fig7_22.row1.sum_rms.lgc", sum, kR446TotalFps, lo, hi);
}

}  // namespace
