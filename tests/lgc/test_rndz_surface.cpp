// Surface tracking adapter (lgc/rendezvous/surface_navigator.hpp, R-446 5.3.2): with the CSM the
// estimated vehicle and the LEM on the surface known, q-hat must be the radar measurement of the
// CSM seen from the LEM (written from its definition in test_rndz_truth.hpp) and b its central-
// difference gradient with respect to the CSM state; and a mark must move the CSM estimate
// towards the truth.
#include <gtest/gtest.h>

#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/surface_navigator.hpp"
#include "test_rndz_truth.hpp"

namespace rv = lgc::rendezvous;
using R = lgc::fixed::RefArith;
using rndz_truth::S6;

namespace {

double truth_q(rv::Meas t, const S6& lem, const S6& csm, const rndz_truth::Axes& ax) {
  return rndz_truth::value_of(rndz_truth::radar(lem, csm, ax), t);
}

rv::Vec<R> v3(const double* p) { return {{p[0], p[1], p[2]}}; }

// A LEM on the surface (1741.6 km, moving with the Moon) and a CSM 80 nm up, 25 deg from the
// site's vertical and slightly out of the plane; measurement axes: i the site vertical, j, k
// horizontal, turned 20 deg about i so no component is special.
struct Scene {
  S6 lem{1741.6e3, 0.0, 0.0, 0.0, 4.63, 0.0};
  S6 csm{1.7416e6 + 1.3e5, 6.9e4, 4.0e3, -830.0, 1.45e3, 6.0};
  const double c20 = std::cos(20.0 * std::numbers::pi / 180), s20 = std::sin(20.0 * std::numbers::pi / 180);
  rndz_truth::Axes ax{{{1, 0, 0}, {0, c20, s20}, {0, -s20, c20}}};
  rv::MeasFrame<R> frame() const { return {v3(ax[0].data()), v3(ax[1].data()), v3(ax[2].data())}; }
};

class SurfaceBVector : public ::testing::TestWithParam<rv::Meas> {};

TEST_P(SurfaceBVector, IsTheGradientWithRespectToTheCsmState) {
  const rv::Meas t = GetParam();
  const Scene s;
  const rv::CsmState<R> csm{v3(&s.csm[0]), v3(&s.csm[3])};
  const rv::SiteState<R> site{v3(&s.lem[0]), v3(&s.lem[3])};
  const auto g = rv::surface_geometry<R>(t, csm, site, s.frame(), 2);
  const double q = truth_q(t, s.lem, s.csm, s.ax);
  EXPECT_NEAR(g.q_hat, q, 1e-12 * (1 + std::abs(q)));
  for (int c = 0; c < 6; ++c) {
    const double h = c < 3 ? 1.0 : 1e-3;  // m, m/s
    S6 p = s.csm, m = s.csm;
    p[c] += h;
    m[c] -= h;
    const double fd = (truth_q(t, s.lem, p, s.ax) - truth_q(t, s.lem, m, s.ax)) / (2 * h);
    EXPECT_NEAR(g.b(c, 0), fd, 1e-5 * std::abs(g.b(c, 0)) + 1e-14) << "component " << c;
  }
  EXPECT_EQ(g.b(6, 0), 0.0);
  EXPECT_EQ(g.b(7, 0), 0.0);
  EXPECT_EQ(g.b(8, 0), 1.0);
}

INSTANTIATE_TEST_SUITE_P(AllSix, SurfaceBVector,
                         ::testing::Values(rv::Meas::Range, rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta,
                                           rv::Meas::BetaRate, rv::Meas::ThetaRate));

// One noise-free mark of each kind from a CSM estimate 2 km off the truth along each axis: the
// residual is the truth's minus q-hat, and the update moves the estimate towards the truth along
// the direction the measurement sees (the sign of the exchanged relative vector).
TEST(SurfaceNavigator, AMarkMovesTheCsmEstimateTowardsTheTruth) {
  const Scene s;
  for (rv::Meas t : {rv::Meas::Range, rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta}) {
    S6 est = s.csm;
    est[0] += 2000.0;
    est[1] -= 2000.0;
    est[2] += 2000.0;
    rv::M6<R> e0;
    for (int a = 0; a < 3; ++a) {
      e0(a, a) = 3000.0 * 3000.0;
      e0(3 + a, 3 + a) = 1.0;
    }
    using SN = rv::SurfaceNavigator<rv::Navigator<R>, R>;
    SN nav(rv::Navigator<R>::Config{rndz_truth::kMu, rv::CovForm::W, 10.0},
           SN::initial_state({v3(&est[0]), v3(&est[3])}), e0, rv::M3<R>{});
    const rv::SiteState<R> site{v3(&s.lem[0]), v3(&s.lem[3])};
    const double q = truth_q(t, s.lem, s.csm, s.ax);
    const auto before = rv::surface_geometry<R>(t, nav.csm(), site, s.frame(), -1);
    const auto m = nav.mark(t, q, 1e-12, site, s.frame(), -1);
    EXPECT_NEAR(m.residual, q - before.q_hat, 1e-9 * (1 + std::abs(q)));
    const auto after = rv::surface_geometry<R>(t, nav.csm(), site, s.frame(), -1);
    // The residual of the same measurement nearly vanishes after a near-exact mark.
    EXPECT_LT(std::abs(q - after.q_hat), 0.05 * std::abs(q - before.q_hat)) << static_cast<int>(t);
    double e_before = 0, e_after = 0;
    for (int a = 0; a < 3; ++a) {
      e_before += (est[a] - s.csm[a]) * (est[a] - s.csm[a]);
      e_after += (nav.csm().r_cm_m[a] - s.csm[a]) * (nav.csm().r_cm_m[a] - s.csm[a]);
    }
    EXPECT_LT(e_after, e_before) << static_cast<int>(t);
  }
}

}  // namespace
