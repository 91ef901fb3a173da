// R-446 Fig. 7.43 (7.6.2): "The terminal miss or closest approach of the terminal maneuver in
// Fig. 7.43 was 41 feet, if the vehicles were allowed to close at 5 fps after the third and last
// thrust period."
//
// A miss is what the navigation errors leave, so it is one draw from a distribution. Here the
// navigation is the LGC's (lgc::rendezvous::Navigator, W form) on simulated radar marks with
// R-446 Fig. 7.27's standard conditions: marks every 60 s from 20 min before 5 nm (Rdot 0.33% +
// 1 fps, angles 1 mr random and 5 mr fixed bias; estimated with 10 mr prior), (E_LEM)_0 and an
// initial estimate drawn from it; at 5 nm the biases are frozen, E_LEM inflated (x100/x9/x30) and
// range marks (0.33%) replace range rate (7.2.4.2); thrust periods carry Fig. 7.27's 10 mr
// velocity-correction angle uncertainty, unknown to the LGC. The test holds R-446's 41 ft to the
// 10 % - 90 % range of 40 runs: a single R-446 run should fall inside it four times in five.
#include <gtest/gtest.h>

#include "test_rndz_term_support.hpp"

namespace {
using namespace term_test;

constexpr int kRuns = 40;

struct Ensemble {
  std::vector<double> miss_ft, rdot500_fps, duration_s;
  int three_corrections = 0;
  double pct(double p) const {
    std::vector<double> m = miss_ft;
    std::sort(m.begin(), m.end());
    const double x = p * (m.size() - 1);
    const std::size_t i = static_cast<std::size_t>(x);
    return i + 1 < m.size() ? m[i] + (x - i) * (m[i + 1] - m[i]) : m.back();
  }
};

Ensemble ensemble(const char* steering, double inflate_nm, double exec_mr) {
  Ensemble e;
  for (int seed = 1; seed <= kRuns; ++seed) {
    RunSetup su;
    su.kase = kFig743;
    cfg::parse_enum(steering, su.cfg.burn.steering);
    su.cfg.nav.inflate_range_nm = inflate_nm;
    su.perfect_nav = false;
    su.exec_error_mr = exec_mr;
    su.seed = static_cast<std::uint64_t>(seed);
    const RunResult r = run(su);
    e.miss_ft.push_back(r.miss_ft);
    e.rdot500_fps.push_back(r.rdot_500ft_fps);
    e.duration_s.push_back(r.duration_s());
    if (r.corrections == 3) ++e.three_corrections;
  }
  int ok = 0;
  for (double v : e.rdot500_fps) ok += std::abs(v + 5.0) <= 1.0;
  std::printf("%s, inflate at %.0f nm, exec %.0f mr: miss P10 %.1f median %.1f P90 %.1f ft; Rdot(500 ft) within "
              "-5 +/- 1 fps in %d of %d; 3 corrections in %d\n",
              steering, inflate_nm, exec_mr, e.pct(0.1), e.pct(0.5), e.pct(0.9), ok, kRuns, e.three_corrections);
  return e;
}

TEST(RndzTermFig743Miss, DeltaVWithinEnsemble) {
  const Ensemble e = ensemble("delta_v", 5.0, 10.0);
  EXPECT_LE(e.pct(0.1), 41.0);
  EXPECT_GE(e.pct(0.9), 41.0);
  EXPECT_EQ(e.three_corrections, kRuns);
}

TEST(RndzTermFig743Miss, ExplicitWithinEnsemble) {
  const Ensemble e = ensemble("explicit", 5.0, 10.0);
  EXPECT_LE(e.pct(0.1), 41.0);
  EXPECT_GE(e.pct(0.9), 41.0);
  EXPECT_EQ(e.three_corrections, kRuns);
}

// 7.2.4.2's alternative, E_LEM inflated at 25 nm: the same statement about the miss.
TEST(RndzTermFig743Miss, InflationAt25nm) {
  const Ensemble e = ensemble("delta_v", 25.0, 10.0);
  EXPECT_LE(e.pct(0.1), 41.0);
  EXPECT_GE(e.pct(0.9), 41.0);
}

}  // namespace
