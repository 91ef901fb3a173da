// b-vectors (R-446 Fig. 7.8) against central differences of the measurements written from their
// definitions (test_rndz_truth.hpp): dq = b . dX with dX the LEM position, velocity and bias
// deviation.
#include <gtest/gtest.h>

#include "lgc/rendezvous/measurement.hpp"
#include "test_rndz_truth.hpp"

namespace rv = lgc::rendezvous;
using R = lgc::fixed::RefArith;
using rndz_truth::S6;

namespace {

double truth_q(rv::Meas t, const S6& lem, const S6& csm) { return rndz_truth::value_of(rndz_truth::radar(lem, csm), t); }

rv::NavState<R> nav(const S6& s) {
  rv::NavState<R> n;
  n.r_lem_m = {{s[0], s[1], s[2]}};
  n.v_lem_mps = {{s[3], s[4], s[5]}};
  return n;
}

class BVector : public ::testing::TestWithParam<rv::Meas> {};

TEST_P(BVector, MatchesCentralDifferencesOfTheMeasurement) {
  const rv::Meas t = GetParam();
  // A LEM 300 km behind and 20 km below a CSM, a few degrees out of the i-k plane, closing.
  const S6 lem{1.70e6, 2.0e5, -3.0e5, 300.0, 1500.0, 80.0};
  const S6 csm{1.95e6, 2.6e5, -2.4e5, -120.0, 1580.0, 10.0};
  rv::CsmState<R> cm{{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
  const rv::MeasFrame<R> frame;
  const auto g = rv::geometry<R>(t, nav(lem), cm, frame, 1);
  EXPECT_NEAR(g.q_hat, truth_q(t, lem, csm), 1e-12 * (1 + std::abs(truth_q(t, lem, csm))));
  for (int c = 0; c < 6; ++c) {
    const double h = c < 3 ? 1.0 : 1e-3;  // m, m/s
    S6 p = lem, m = lem;
    p[c] += h;
    m[c] -= h;
    const double fd = (truth_q(t, p, csm) - truth_q(t, m, csm)) / (2 * h);
    const double scale = std::abs(g.b(c, 0)) + 1e-6 * (std::abs(fd) + 1e-30);
    EXPECT_NEAR(g.b(c, 0), fd, 1e-5 * scale + 1e-14) << "component " << c;
  }
  // The bias part is the unit vector of its slot (Fig. 7.8's b_6).
  EXPECT_EQ(g.b(6, 0), 0.0);
  EXPECT_EQ(g.b(7, 0), 1.0);
  EXPECT_EQ(g.b(8, 0), 0.0);
}

INSTANTIATE_TEST_SUITE_P(AllSix, BVector,
                         ::testing::Values(rv::Meas::Range, rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta,
                                           rv::Meas::BetaRate, rv::Meas::ThetaRate));

TEST(BVectorFrame, AnglesFollowARotatedMeasurementFrame) {
  // The same geometry in a frame rotated 30 deg about j: theta shifts by 30 deg, beta does not.
  const S6 lem{1.70e6, 2.0e5, -3.0e5, 300.0, 1500.0, 80.0};
  const S6 csm{1.95e6, 2.6e5, -2.4e5, -120.0, 1580.0, 10.0};
  rv::CsmState<R> cm{{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
  const double a = 30.0 * std::numbers::pi / 180;
  rv::MeasFrame<R> f;
  f.i = {{std::cos(a), 0, -std::sin(a)}};  // i rotated towards -k by a: theta falls by a
  f.k = {{std::sin(a), 0, std::cos(a)}};
  const auto b0 = rv::geometry<R>(rv::Meas::Beta, nav(lem), cm, rv::MeasFrame<R>{}, -1);
  const auto b1 = rv::geometry<R>(rv::Meas::Beta, nav(lem), cm, f, -1);
  const auto t0 = rv::geometry<R>(rv::Meas::Theta, nav(lem), cm, rv::MeasFrame<R>{}, -1);
  const auto t1 = rv::geometry<R>(rv::Meas::Theta, nav(lem), cm, f, -1);
  EXPECT_NEAR(b1.q_hat, b0.q_hat, 1e-14);
  EXPECT_NEAR((t0.q_hat - t1.q_hat) * 360.0, 30.0, 1e-9);
}

}  // namespace
