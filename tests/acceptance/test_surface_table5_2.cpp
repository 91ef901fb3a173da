// R-446 Table 5.2 (5.3.2): the LEM on the lunar surface determines the CSM orbit from RR marks.
// Main check: the covariance recursion of the true CSM error (the site error a consider
// parameter) against the table's RSS at the end of the first tracking sector and overhead at
// launch. Second method: a seeded noise-draw Monte Carlo of the same navigation against a truth
// flown by the test's own two-body RK4. Third: the fixed-point W (ScaledNavigator<FlightArith>)
// against the double filter. Readings, tolerances and results: docs/lgc-rendezvous.md, "Surface
// tracking (5.3.2, Table 5.2)".
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

#include "tests/acceptance/r446_registry.hpp"
#include "test_surface_support.hpp"

using namespace surf_test;

namespace {

// 25% of the table value. R-446 does not give the mark order within a pass, which of the angles an
// "angle" sighting is, the pass's offset from the zenith or its Moon; over the orders we could not
// decide between (alternating either way, angles first or last) the normal case's RSS moved by
// 2% in position and 20% in velocity (docs), so a difference under 25% is not a finding.
constexpr double kTableTol = 0.25;

const TableCase& table_case(int n) {
  static const std::vector<TableCase> t = table_5_2();
  return t.at(n - 1);
}

// With the site exact the recursion's covariance is the filter's own E (same gain, same Phi, the
// test's own finite-difference b against the library's b-vectors); with the site error it is
// larger. And the flown W form gives the E form's covariance.
TEST(SurfaceTable52, RecursionIsTheFiltersOwnCovarianceWithTheSiteExact) {
  for (int n = 1; n <= 6; ++n) {
    Reading exact;
    exact.with_site = false;
    const CovResult r = covariance_run(table_case(n), exact);
    const CovResult w = covariance_run(table_case(n), exact, rv::CovForm::W);
    for (const auto& [c, e, ew] : {std::tuple{r.c1, r.e1, w.e1}, std::tuple{r.c2, r.e2, w.e2}}) {
      const double scale = e.diagonal().cwiseAbs().maxCoeff();
      EXPECT_LT((c - e).cwiseAbs().maxCoeff(), 1e-6 * scale) << "case " << n;
      EXPECT_LT((ew - e).cwiseAbs().maxCoeff(), 1e-8 * scale) << "case " << n;
    }
    const CovResult s = covariance_run(table_case(n), Reading{});
    const double c1 = s.c1.topLeftCorner<3, 3>().trace(), e1 = s.e1.topLeftCorner<3, 3>().trace();
    const double c2 = s.c2.topLeftCorner<3, 3>().trace(), e2 = s.e2.topLeftCorner<3, 3>().trace();
    EXPECT_GT(c1, e1) << "case " << n;
    EXPECT_GT(c2, e2) << "case " << n;
  }
}

// Table 5.2 itself: case x {position, velocity} x {end of first sector, overhead at launch}.
class Table52 : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(Table52, RssAgainstR446) {
  const auto [n, q] = GetParam();
  const TableCase& c = table_case(n);
  const CovResult r = covariance_run(c, Reading{});
  const Geometry g;
  const auto l1 = local_sigmas(r.c1, g, schedule(g, c).t_end1);
  std::printf("case %d: end of sector %7.0f ft %5.2f fps (R-446 %6.0f %4.1f), overhead %7.0f ft %5.2f fps (R-446 %6.0f %4.1f);"
              " sector-end sigmas X/Y/Z %5.0f %5.0f %5.0f ft %4.2f %5.2f %4.2f fps\n",
              n, r.rss1.pos_ft, r.rss1.vel_fps, c.pos1_ft, c.vel1_fps, r.rss2.pos_ft, r.rss2.vel_fps, c.pos2_ft, c.vel2_fps,
              l1[0], l1[1], l1[2], l1[3], l1[4], l1[5]);
  const double ours[4] = {r.rss1.pos_ft, r.rss1.vel_fps, r.rss2.pos_ft, r.rss2.vel_fps};
  const double r446[4] = {c.pos1_ft, c.vel1_fps, c.pos2_ft, c.vel2_fps};
  static const char* const kQ[] = {"pos1", "vel1", "pos_overhead", "vel_overhead"};
  r446::check("table5_2.case" + std::to_string(n) + "." + kQ[q], ours[q], r446[q], kTableTol * r446[q]);
}

std::string table52_name(const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
  static const char* const kQ[] = {"Pos1", "Vel1", "PosOverhead", "VelOverhead"};
  return "Case" + std::to_string(std::get<0>(info.param)) + kQ[std::get<1>(info.param)];
}
INSTANTIATE_TEST_SUITE_P(Cases, Table52, ::testing::Combine(::testing::Range(1, 7), ::testing::Range(0, 4)), table52_name);

// The readings the text leaves open, beside the primary one (printed for the docs; the property
// asserted is only that the site error never makes the CSM better known).
TEST(SurfaceTable52, AlternativeReadings) {
  struct Alt {
    const char* name;
    Reading rd;
  };
  Reading pair, cross, corr, exact, cross_corr;
  pair.angle_pair = true;
  cross.site_x_cross = true;
  corr.rho_x_ydot = -0.99;
  exact.with_site = false;
  cross_corr.site_x_cross = true;
  cross_corr.rho_x_ydot = -0.99;
  const Alt alts[] = {{"primary", Reading{}},
                      {"angle = both RR angles", pair},
                      {"site dX crossrange", cross},
                      {"corr(X, Ydot) = -0.99", corr},
                      {"site dX crossrange, corr -0.99", cross_corr},
                      {"site exact", exact}};
  for (const Alt& a : alts) {
    std::printf("%-32s", a.name);
    for (int n = 1; n <= 6; ++n) {
      const CovResult r = covariance_run(table_case(n), a.rd);
      std::printf(" | %5.0f %4.1f %5.0f %4.1f", r.rss1.pos_ft, r.rss1.vel_fps, r.rss2.pos_ft, r.rss2.vel_fps);
      if (a.rd.with_site) {
        Reading e = a.rd;
        e.with_site = false;
        EXPECT_GE(r.rss1.pos_ft, covariance_run(table_case(n), e).rss1.pos_ft) << a.name << " case " << n;
      }
    }
    std::printf("\n");
  }
}

// Second method: 200 seeded draws per case. The RSS of the ensemble error against the
// recursion's, within 4 standard deviations of the RSS's sampling error (from the recursion's
// eigenvalues: sd(sum of squares) = sqrt(2 sum lambda^2 / N), halved for the square root).
constexpr int kDraws = 200;
struct McCheck {
  double ratio, rel_sd;
};
McCheck mc_check(const M6d& cov, const M6d& mc, int blk) {
  const Eigen::Matrix3d c = cov.block<3, 3>(3 * blk, 3 * blk);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  const double tr = c.trace();
  return {std::sqrt(mc.block<3, 3>(3 * blk, 3 * blk).trace() / tr),
          0.5 * std::sqrt(2 * es.eigenvalues().squaredNorm() / kDraws) / tr};
}

// In the linear range (the table's initial CSM and site sigmas x 0.3) the ensemble matches the
// recursion in every block: the recursion and the navigation are the same linear estimator.
TEST(SurfaceTable52, MonteCarloConfirmsTheCovarianceInTheLinearRange) {
  Reading rd;
  rd.error_scale = 0.3;
  for (int n = 1; n <= 6; ++n) {
    const CovResult r = covariance_run(table_case(n), rd);
    const McResult m = monte_carlo(table_case(n), rd, kDraws, 5020);
    for (int k = 0; k < 4; ++k) {
      const McCheck c = mc_check(k < 2 ? r.c1 : r.c2, k < 2 ? m.s1 : m.s2, k % 2);
      std::printf("x0.3 case %d %-13s %s: ensemble/recursion %.3f (sampling sd %.3f)\n", n,
                  k < 2 ? "end of sector" : "overhead", k % 2 ? "vel" : "pos", c.ratio, c.rel_sd);
      EXPECT_NEAR(c.ratio, 1.0, 4 * c.rel_sd) << "case " << n << " check " << k;
    }
    std::printf("x0.3 case %d mean NEES at the end of the first sector %.2f (6 states)\n", n, m.nees1);
  }
}

// At the table's own errors (a 9.7 km downrange sigma at 150 km range) the position blocks still
// match and so does the velocity of the range/range-rate cases; with angle marks (cases 1, 2) the
// ensemble velocity RSS sits above the linear covariance (the first angle marks are linearized
// about an estimate 10 km off; docs give the figures). Printed, not asserted, for those two.
TEST(SurfaceTable52, MonteCarloAtTheTableErrors) {
  for (int n = 1; n <= 6; ++n) {
    const CovResult r = covariance_run(table_case(n), Reading{});
    const McResult m = monte_carlo(table_case(n), Reading{}, kDraws, 5020);
    for (int k = 0; k < 4; ++k) {
      const McCheck c = mc_check(k < 2 ? r.c1 : r.c2, k < 2 ? m.s1 : m.s2, k % 2);
      std::printf("x1 case %d %-13s %s: ensemble/recursion %.3f (sampling sd %.3f)\n", n,
                  k < 2 ? "end of sector" : "overhead", k % 2 ? "vel" : "pos", c.ratio, c.rel_sd);
      if (k % 2 == 0 || n >= 3) {
        EXPECT_NEAR(c.ratio, 1.0, 4 * c.rel_sd) << "case " << n << " check " << k;
      }
    }
    std::printf("x1 case %d mean NEES at the end of the first sector %.2f (6 states)\n", n, m.nees1);
  }
}

// The fixed-point W (ScaledNavigator<FlightArith>, W in the LGC's DP) on the surface geometry.
// The rendezvous scales do not hold it: the initial 9.7 km downrange sigma exceeds the 2^13 m
// position scale, and the range-rate b-vector, V_perp / R = 0.011 /s at 80 nm, exceeds the
// 7.8e-3 /s that 2^13 m / 2^6 m/s allows. Surface scales: position 2^16 m (the along-track
// sigma reaches ~60 km after an orbit of coasting with 2% data), velocity 2^8 m/s (the scaled
// velocity gain of a range or range-rate mark stays under B4's 16), range 2^17 m, range rate
// 2^10 m/s, angles 2^-3 rev (|b_s| < 1 for each). Marks as in the recursion, the site exact; the
// filter's own RSS against the double navigator's.
TEST(SurfaceTable52, FixedPointWMatchesTheDoubleFilterWithSurfaceScales) {
  rv::ScaledNavScales sc;
  sc.pos_m = 65536.0;
  sc.vel_mps = 256.0;
  sc.range_m = 131072.0;
  sc.range_rate_mps = 1024.0;
  sc.angle_rev = 1.0 / 8;
  Reading exact;
  exact.with_site = false;
  const Geometry g;
  EXPECT_GT(31780 * kFtToM, rv::ScaledNavScales{}.pos_m);                   // the rendezvous scale overflows
  EXPECT_GT(g.n * g.r_csm / (g.r_csm - g.r_site), 64.0 / 8192.0);        // and so does its range-rate b
  for (int n = 1; n <= 6; ++n) {
    const CovResult r = covariance_run(table_case(n), exact);
    const auto f = scaled_run<lgc::fixed::FlightArith>(table_case(n), exact, sc);
    const Rss d1 = rss(r.e1), d2 = rss(r.e2), f1 = rss(f.first), f2 = rss(f.second);
    std::printf("case %d fixed/double: %.5f %.5f | %.5f %.5f\n", n, f1.pos_ft / d1.pos_ft, f1.vel_fps / d1.vel_fps,
                f2.pos_ft / d2.pos_ft, f2.vel_fps / d2.vel_fps);
    EXPECT_NEAR(f1.pos_ft / d1.pos_ft, 1.0, 0.01) << "case " << n;
    EXPECT_NEAR(f1.vel_fps / d1.vel_fps, 1.0, 0.01) << "case " << n;
    EXPECT_NEAR(f2.pos_ft / d2.pos_ft, 1.0, 0.01) << "case " << n;
    EXPECT_NEAR(f2.vel_fps / d2.vel_fps, 1.0, 0.01) << "case " << n;
  }
}

}  // namespace
