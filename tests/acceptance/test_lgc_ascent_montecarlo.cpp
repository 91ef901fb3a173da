// R-446 Fig. 6.18 (Fig. 6.16's first row): 1-sigma injection errors of the powered ascent from the
// IMU errors of Fig. 6.17, as a Monte Carlo of the Fig. 6.8 ascent flown by the LGC on the bench
// (scenarios/r446/fig6_18.yaml, 200 seeds). The error is the LGC's navigated state minus the truth
// at the first reading after cutoff. R-446's numbers come from a linear covariance analysis; a
// 200-sample standard deviation carries about +/-10% sampling error (2 sigma), and the IMU models
// differ in detail (our drift and scale-factor terms are drawn per run, R-446's are a covariance),
// so "comparable" is taken as within a factor of 1.5 either way, and the ratios are printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tools/lgc-bench/montecarlo.hpp"

namespace {

TEST(LgcAscentMonteCarlo, Fig6_18InjectionErrors) {
  // A directory of this process's own: two builds' suites may run this test at once.
  const std::string out =
      (std::filesystem::temp_directory_path() / ("lgcb_fig6_18_mc_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(out);
  bench::MonteCarloOptions opt;
  opt.scenario_path = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/fig6_18.yaml";
  opt.runs = 200;
  opt.jobs = 2;
  opt.out_dir = out;
  ASSERT_EQ(bench::run_montecarlo(opt), 0);
  std::ifstream in(out + "/montecarlo.json");
  const auto stats = nlohmann::json::parse(in)["statistics"];
  struct Row {
    const char* key;
    double r446;
  };
  // R-446 Fig. 6.18, R.S.S. of all sources: range, altitude, track.
  const Row rows[] = {{"range_ft", 638}, {"altitude_ft", 1015}, {"track_ft", 1086},
                      {"range_rate_fps", 3.5}, {"altitude_rate_fps", 6.5}, {"track_rate_fps", 6.6}};
  // Every run must be a whole ascent: an early cutoff (a bad filter estimate, say) would hide
  // inside small injection errors.
  const auto& burn = stats["lem_ascent.burn_s"];
  std::printf("burn: min %.2f max %.2f s over %d runs\n", burn["min"].get<double>(), burn["max"].get<double>(),
              burn["n"].get<int>());
  EXPECT_GT(burn["min"].get<double>(), 415.0);
  EXPECT_LT(burn["max"].get<double>(), 430.0);
  for (const Row& r : rows) {
    const auto& s = stats[std::string("lem_ascent.nav_error_at_injection.") + r.key];
    ASSERT_EQ(s["n"].get<int>(), 200) << r.key;
    const double sd = s["std"], mean = s["mean"];
    std::printf("Fig. 6.18 %-18s 1-sigma %8.2f (R-446 %7.1f, ratio %.2f), mean %+8.2f\n", r.key, sd, r.r446, sd / r.r446, mean);
    EXPECT_GT(sd, r.r446 / 1.5) << r.key;
    EXPECT_LT(sd, r.r446 * 1.5) << r.key;
  }
  std::filesystem::remove_all(out);
}

}  // namespace
