// R-446 Figs. 8.7-8.10 (Sec. 8.3.3): the error volumes at injection of the aborts from the Hohmann
// landing, as a Monte Carlo of the aborts flown by the LGC on the bench (P63, then P70/P71 staged at
// the abort: scenarios/r446/abort_hohmann_{150,300,459,519}.yaml), with the IMU errors of R-446
// Fig. 6.17 drawn per seed (`lem.imu.preset=r446_fig6_17`: 1 mr alignment, 0.1 mr non-orthogonality,
// 0.2 cm/s^2 bias, 100 ppm and 10 ppm/g scale factor, 10 MERU, 10 MERU/g, 1 MERU/g^2; at t = 0 of
// the run, 40 s before the landing's TIG). The error is the LGC's navigated state minus the truth at
// the first SERVICER reading after the abort's cutoff (summary.json
// lem_abort.nav_error_at_injection, tools/lgc-bench/abort_report.cpp).
//
// Axes: R-446's x, y, z are range (along the motion, horizontal), altitude (up) and track (the orbit
// normal). Evidence: Fig. 6.19's velocity sigmas 3.64, 6.55, 6.64 fps are Fig. 6.16/6.18's range,
// altitude and track (3.5, 6.5, 6.6 fps, plus the < 1 fps / < 0.1 fps initial velocity terms);
// the bench's Fig. 6.18/6.19 reproduction (test_lgc_ascent_montecarlo.cpp, tools/lgc_report.py's
// Fig. 6.19 ellipses) uses the same order.
//
// What is not modelled: R-446's volumes propagate "the covariance matrix from the perilune or
// landing maneuver ignition point (Fig. 3.28)" (the descent orbit navigation's uncertainty) through
// the landing and the abort, and add the IMU's. Fig. 3.28 and Ch. 3-4 are not in our copy, and the
// text we have (Chs. 5-9) quotes no perilune uncertainty of the LEM, so the LGC's load here is the
// truth (no `sim.lem.state.dispersion`): IMU errors only, with the landing radar incorporated by
// R12 through the landing (the abort scenarios' P63 with R12 and the LR added by --set; the abort
// ends R12). So the statistic is the IMU's (and the LR's) share of R-446's volume.
//
// The check (as Fig. 7.22's on the bench, test_lgc_rendezvous_montecarlo.cpp): R-446's sigma must
// lie inside our 95 % chi-square confidence interval of the standard deviation (n - 1 degrees of
// freedom; about +/-14 % at n = 100): r446::check_inside. Fig. 6.18's ascent test holds the IMU-only
// sigmas to a factor 1.5, because R-446's Fig. 6.18 is IMU-only too; here R-446's numbers include
// the perilune navigation we do not have, so the disagreements are recorded with that cause (the
// registry, tests/acceptance/disagreements.yaml) and the test prints how much of R-446's variance the
// IMU explains, (ours / R-446)^2, and what the rest would be, sqrt(R-446^2 - ours^2).
// Figs. 8.9 and 8.10 have no numbers in our copy: the test prints ours.
//
// 100 seeds per abort time (the scenarios' seed 1 through montecarlo_seed): about 180 s of CPU for
// the four campaigns (0.3-0.6 s a run); label slow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/montecarlo.hpp"

namespace {

constexpr int kRuns = 100;
constexpr const char* kKeys[6] = {"range_ft", "altitude_ft", "track_ft", "range_rate_fps", "altitude_rate_fps",
                                  "track_rate_fps"};
constexpr const char* kAxes[6] = {"sigma_x", "sigma_y", "sigma_z", "sigma_xdot", "sigma_ydot", "sigma_zdot"};

struct Case {
  const char* name;  // the gtest parameter's name
  int t_abort_s;
  const char* figure;     // R-446's figure
  const char* id;         // registry id prefix
  bool has_r446;          // the figure's numbers are in our copy
  double r446[6];         // R-446's 68 % sigmas: x, y, z ft; xdot, ydot, zdot fps
};

const Case kCases[] = {
    {"abort_150s", 150, "Fig. 8.7", "fig8_7", true, {3280, 2280, 1830, 4.0, 5.9, 4.1}},
    {"abort_300s", 300, "Fig. 8.8", "fig8_8", true, {3520, 3780, 2830, 5.1, 7.8, 5.3}},
    {"abort_459s_hover", 459, "Fig. 8.9", "fig8_9", false, {0, 0, 0, 0, 0, 0}},
    {"abort_519s_hover60", 519, "Fig. 8.10", "fig8_10", false, {0, 0, 0, 0, 0, 0}},
};

// The regularized lower incomplete gamma P(a, x), by its series (x is near a here, a ~ 50).
double gamma_p(double a, double x) {
  if (x <= 0) return 0.0;
  double term = 1.0 / a, sum = term;
  for (int k = 1; k < 1000; ++k) {
    term *= x / (a + k);
    sum += term;
    if (term < 1e-16 * sum) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}
// The chi-square quantile with k degrees of freedom, by bisection on its CDF P(k/2, x/2).
double chi2_quantile(double p, double k) {
  double lo = 0.0, hi = 10.0 * k + 100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gamma_p(0.5 * k, 0.5 * mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// gtest prints the parameter in the test's listing: its name, not its bytes (which hold pointers).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class LgcAbortErrorVolumes : public ::testing::TestWithParam<Case> {};

TEST_P(LgcAbortErrorVolumes, InjectionSigmasFromTheImuErrors) {
  const Case& c = GetParam();
  // A directory of this process's own: two builds' suites may run this test at once.
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("lgcb_errvol_" + std::string(c.name) + "_" + std::to_string(getpid())))
                              .string();
  std::filesystem::remove_all(out);
  bench::MonteCarloOptions opt;
  opt.scenario_path =
      std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/abort_hohmann_" + std::to_string(c.t_abort_s) + ".yaml";
  // The landing with R12 incorporating the landing radar (the landing as flown; without it the
  // Fig. 6.17 errors put the LGC's altitude 2,000 ft off by the hover, and 45 of 100 LEMs hit the
  // surface before the 459 s abort).
  // The LR's terrain (its flat mesh) is placed at the landing site of the scenarios (the load
  // checks that the mesh covers sim.lem.site: tools/lgc-bench/scenario.cpp).
  opt.sets = {"lem.imu.preset=r446_fig6_17", "log.enabled=false", "lem.lr.enabled=true",
              "lem.lr.site.latitude_deg=0.0", "lem.lr.site.longitude_deg=13.821599834",
              "lem.lgc.programs=[servicer, p63, r12, abort]", "lem.lgc.bus.publish_lr_cmd=true"};
  opt.runs = kRuns;
  opt.jobs = 2;
  opt.out_dir = out;
  ASSERT_EQ(bench::run_montecarlo(opt), 0);
  std::ifstream in(out + "/montecarlo.json");
  const auto mc = nlohmann::json::parse(in);
  const auto& stats = mc["statistics"];

  // Nearly every run aborted (P71) and injected; a run that did not is left out of the statistics
  // (its nav_error_at_injection is absent) and listed with its end. Two ways seen: (1) the landing
  // itself hits the surface before a hover abort's time (the Fig. 6.17 errors are the ascent's,
  // larger than a landing IMU's: docs/lgc-landing.md; 1 of 100 at 519 s); (2) no cutoff: the
  // abort's 1/a_T filter moves VEEST near the end of the burn, T_go jumps and crosses zero between
  // two guidance cycles without the cutoff being put on the Waitlist, and the ascent engine burns
  // to depletion (2 of 100 at 150 s without the LR; lgc/programs, not this test's to fix;
  // docs/lgc-abort.md).
  const auto& mm = stats["lem_abort.major_mode"];
  ASSERT_EQ(mm["n"].get<int>(), kRuns);
  const int n = stats[std::string("lem_abort.nav_error_at_injection.") + kKeys[0]]["n"].get<int>();
  std::printf("%s (abort at %d s, staged): %d of %d runs injected with a navigation error;", c.figure, c.t_abort_s, n,
              kRuns);
  for (int k = 0; k < kRuns; ++k) {
    std::ifstream s(bench::montecarlo_run_dir(out, k) + "/summary.json");
    const auto j = nlohmann::json::parse(s);
    if (!j["lem_abort"].contains("nav_error_at_injection"))
      std::printf(" run %d (seed %llu) %s, end %s;", k, static_cast<unsigned long long>(j["seed"].get<std::uint64_t>()),
                  j["lem_abort"].value("aborted", false) ? "aborted, no cutoff" : "not aborted",
                  j["end_reason"].get<std::string>().c_str());
  }
  std::printf("\n");
  EXPECT_GE(n, kRuns * 95 / 100) << "more than 5 % of the runs did not abort and inject";
  const auto& inj = stats["lem_abort.injection_s"];
  std::printf("  injection t_T %.1f s (min %.1f, max %.1f)\n", inj["p50"].get<double>(), inj["min"].get<double>(),
              inj["max"].get<double>());

  // 95 % chi-square interval of a standard deviation from n samples: s sqrt((n-1)/chi2_{0.975}) ..
  // s sqrt((n-1)/chi2_{0.025}).
  const double dof = n - 1;
  const double f_lo = std::sqrt(dof / chi2_quantile(0.975, dof)), f_hi = std::sqrt(dof / chi2_quantile(0.025, dof));
  for (int i = 0; i < 6; ++i) {
    const auto& s = stats[std::string("lem_abort.nav_error_at_injection.") + kKeys[i]];
    ASSERT_EQ(s["n"].get<int>(), n) << kKeys[i];
    const double sd = s["std"], mean = s["mean"], lo = sd * f_lo, hi = sd * f_hi;
    if (c.has_r446) {
      const double r = c.r446[i];
      std::printf("  %-10s %-18s ours %8.2f (95 %% %8.2f .. %8.2f), mean %+8.2f | R-446 %7.1f | ratio %.3f, IMU "
                  "share of R-446's variance %5.1f %%, the rest %7.1f\n",
                  kAxes[i], kKeys[i], sd, lo, hi, mean, r, sd / r, 100 * sd * sd / (r * r),
                  sd < r ? std::sqrt(r * r - sd * sd) : 0.0);
    } else {
      std::printf("  %-10s %-18s ours %8.2f (95 %% %8.2f .. %8.2f), mean %+8.2f | R-446: no numbers in our copy\n",
                  kAxes[i], kKeys[i], sd, lo, hi, mean);
    }
  }
  for (int i = 0; i < 6 && c.has_r446; ++i) {
    const auto& s = stats[std::string("lem_abort.nav_error_at_injection.") + kKeys[i]];
    const double sd = s["std"];
    r446::check_inside(std::string(c.id) + "." + kAxes[i] + ".imu_only.lgc", sd, c.r446[i], sd * f_lo, sd * f_hi);
  }
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Figs8_7to8_10, LgcAbortErrorVolumes, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
