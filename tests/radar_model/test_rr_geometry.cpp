// RR gimbal geometry, coverage and masking against hand-worked geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "radar_model/rr_geometry.hpp"
#include "rr_test_util.hpp"

using namespace radar;
using rrtest::kDeg;

TEST(RrGeometry, BoresightAtKnownAngles) {
  // S = T = 0 looks along nav-base +z (LM forward); S = 90 along +x; T = 90 along -y;
  // the mode-2 stow position (S = -90, T = 180) looks along +x (LM up).
  EXPECT_NEAR((boresight_navbase({0, 0}) - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((boresight_navbase({90 * kDeg, 0}) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((boresight_navbase({0, 90 * kDeg}) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((boresight_navbase({-90 * kDeg, 180 * kDeg}) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
}

TEST(RrGeometry, AnglesForBothModesPointAtTheLineOfSight) {
  sim::Rng rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    for (int mode : {1, 2}) {
      const GimbalAngles g = angles_for(u, mode);
      EXPECT_LT((boresight_navbase(g) - u).norm(), 1e-12);
      if (mode == 1) {
        EXPECT_LE(std::abs(g.trunnion_rad), 90 * kDeg + 1e-12);
      } else {
        EXPECT_GE(std::abs(g.trunnion_rad), 90 * kDeg - 1e-12);
      }
    }
  }
  // Straight up in mode 2 is the stow position.
  const GimbalAngles up = angles_for({1, 0, 0}, 2);
  EXPECT_NEAR(up.shaft_rad, -90 * kDeg, 1e-12);
  EXPECT_NEAR(std::abs(up.trunnion_rad), 180 * kDeg, 1e-12);
}

TEST(RrGeometry, CoverageEdgesMode1AndMode2) {
  const RrConfig c;
  // Mode 1 (Luminary RRLIMCHK): |T| < 70, -70 < S < 60.
  EXPECT_TRUE(in_coverage({0, 69.99 * kDeg}, c.mode1));
  EXPECT_FALSE(in_coverage({0, 70.01 * kDeg}, c.mode1));
  EXPECT_TRUE(in_coverage({0, -69.99 * kDeg}, c.mode1));
  EXPECT_FALSE(in_coverage({0, -70.01 * kDeg}, c.mode1));
  EXPECT_TRUE(in_coverage({-69.99 * kDeg, 0}, c.mode1));
  EXPECT_FALSE(in_coverage({-70.01 * kDeg, 0}, c.mode1));
  EXPECT_TRUE(in_coverage({59.99 * kDeg, 0}, c.mode1));
  EXPECT_FALSE(in_coverage({60.01 * kDeg, 0}, c.mode1));
  // Mode 2: |T| > 110, -140 < S < -25.
  EXPECT_TRUE(in_coverage({-90 * kDeg, 110.01 * kDeg}, c.mode2));
  EXPECT_FALSE(in_coverage({-90 * kDeg, 109.99 * kDeg}, c.mode2));
  EXPECT_TRUE(in_coverage({-90 * kDeg, -110.01 * kDeg}, c.mode2));
  EXPECT_TRUE(in_coverage({-25.01 * kDeg, 180 * kDeg}, c.mode2));
  EXPECT_FALSE(in_coverage({-24.99 * kDeg, 180 * kDeg}, c.mode2));
  EXPECT_TRUE(in_coverage({-139.99 * kDeg, 180 * kDeg}, c.mode2));
  EXPECT_FALSE(in_coverage({-140.01 * kDeg, 180 * kDeg}, c.mode2));
}

TEST(RrMasking, SurfaceVehicleSeesExactlyItsHorizon) {
  // LEM on the sphere at (R, 0, 0); CSM 100 nm away at elevation e above the local horizon.
  const double R = rrtest::kMoonR;
  const Eigen::Vector3d lem(R, 0, 0);
  for (double e_deg : {-1.0, -0.01, 0.01, 1.0, 45.0}) {
    const double e = e_deg * kDeg;
    const Eigen::Vector3d csm = lem + 100 * rrtest::kNmToM * Eigen::Vector3d(std::sin(e), std::cos(e), 0);
    EXPECT_EQ(moon_masks(lem, csm, R), e_deg < 0) << e_deg;
  }
}

TEST(RrMasking, TwoOrbitersAtTheTangentCentralAngle) {
  // Two vehicles at radius r see each other while their central angle is under
  // 2 acos(R / r): beyond it the chord dips below the surface.
  const double R = rrtest::kMoonR, r = R + 110e3;
  const double limit = 2.0 * std::acos(R / r);
  for (double d : {-1e-4, 1e-4}) {
    const double a = limit + d;
    const Eigen::Vector3d p0(r, 0, 0), p1(r * std::cos(a), r * std::sin(a), 0);
    EXPECT_EQ(moon_masks(p0, p1, R), d > 0) << d;
  }
}

// wrap_pi (sim/core/angles.hpp, the IMU's and the radar's) returns an angle already in
// (-pi, pi] untouched and is otherwise remainder's result: the same bits as remainder(a, 2 pi)
// (+ 2 pi at -pi) at 0, at +-pi and either side of them.
TEST(RrGeometry, WrapPiIsRemainderBitForBit) {
  auto ref = [](double a) {
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
  };
  for (double c : {0.0, -0.0, kPi, -kPi, 2.0 * kPi, -2.0 * kPi, 3.0 * kPi, -3.0 * kPi, 1e-300, 100.0, -100.0})
    for (double a : {c, std::nextafter(c, 1e9), std::nextafter(c, -1e9)}) {
      EXPECT_EQ(std::signbit(wrap_pi(a)), std::signbit(ref(a))) << a;
      EXPECT_EQ(wrap_pi(a), ref(a)) << a;
    }
}
