// Gimbal geometry and the gimbal-lock flag.
#include <gtest/gtest.h>

#include <cmath>

#include "imu_model/gimbal.hpp"
#include "imu_model/imu.hpp"
#include "truth.hpp"

using namespace imu_test;

TEST(Gimbal, CompositionMatchesElementaryRotations) {
  for (double o : {-170.0, -30.0, 0.0, 45.0, 179.0})
    for (double i : {-120.0, 0.0, 10.0, 175.0})
      for (double m : {-80.0, -5.0, 0.0, 60.0, 89.0}) {
        const imu::GimbalAngles g{o * kDeg, i * kDeg, m * kDeg};
        EXPECT_LT((imu::body_to_sm_from_gimbals(g) - body_to_sm(g.outer_rad, g.inner_rad, g.middle_rad)).norm(), 1e-14);
        const imu::GimbalAngles back = imu::gimbals_from_body_to_sm(body_to_sm(g.outer_rad, g.inner_rad, g.middle_rad));
        EXPECT_NEAR(back.outer_rad, g.outer_rad, 1e-12);
        EXPECT_NEAR(back.inner_rad, g.inner_rad, 1e-12);
        EXPECT_NEAR(back.middle_rad, g.middle_rad, 1e-12);
        const imu::GimbalAngles bq =
            imu::gimbals_from_q_body_to_sm(Eigen::Quaterniond(body_to_sm(g.outer_rad, g.inner_rad, g.middle_rad)));
        EXPECT_NEAR(bq.outer_rad, g.outer_rad, 1e-12);
        EXPECT_NEAR(bq.inner_rad, g.inner_rad, 1e-12);
        EXPECT_NEAR(bq.middle_rad, g.middle_rad, 1e-7);  // asin near 89 deg: 1e-15 in sin -> 1e-8 rad
      }
}

// At middle = 90 deg the outer axis (body X) lies along the inner axis (SM Y): gimbal lock.
TEST(Gimbal, LockGeometryAtMiddle90) {
  const Eigen::Matrix3d c = body_to_sm(0.3, -0.7, 90.0 * kDeg);
  const Eigen::Vector3d body_x_in_sm = c.col(0);
  EXPECT_NEAR(body_x_in_sm.dot(Eigen::Vector3d::UnitY()), 1.0, 1e-15);
}

TEST(Gimbal, LockFlaggedAtConfiguredAngles) {
  imu::Imu unit(imu::ImuConfig::perfect(), 1);
  struct Case {
    double middle_deg;
    bool warning, lock;
  };
  for (const Case k : {Case{0.0, false, false}, Case{69.9, false, false}, Case{70.1, true, false},
                       Case{84.9, true, false}, Case{85.1, true, true}, Case{-85.1, true, true},
                       Case{-70.1, true, false}, Case{89.99, true, true}}) {
    const Eigen::Quaterniond q(body_to_sm(0.2, 0.4, k.middle_deg * kDeg));  // SM = MCI
    const auto& out = unit.update(truth(0, q, Eigen::Vector3d::Zero()), 0);
    EXPECT_NEAR(out.gimbals.middle_rad, k.middle_deg * kDeg, 1e-9) << k.middle_deg;
    EXPECT_EQ(out.gimbal_lock_warning, k.warning) << k.middle_deg;
    EXPECT_EQ(out.gimbal_lock, k.lock) << k.middle_deg;
  }
}

