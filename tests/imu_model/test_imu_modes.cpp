// IMU modes: coarse align slews the gimbals to the commanded angles at the configured rate,
// caging drives them to zero, gyro torquing pulses rotate the platform by 2^-21 rev each at the
// torquing rate, and in operate the gimbal angles follow the vehicle.
#include <gtest/gtest.h>

#include <cmath>

#include "imu_model/fill.hpp"
#include "imu_model/imu.hpp"
#include "sim/core/bad_value.hpp"
#include "truth.hpp"

using namespace imu_test;

namespace {
constexpr double kCount = 2.0 * kPi / 32768.0;      // one CDU count [rad]
constexpr double kGyroPulse = 2.0 * kPi / 2097152.0;  // 2^-21 rev [rad], 0.618 arcsec

void run_to(imu::Imu& u, sim::time_ns& t, sim::time_ns until, const Eigen::Quaterniond& q) {
  while (t < until) {
    t += sim::kDefaultFrameNs;
    u.update(truth(t, q, Eigen::Vector3d::Zero()), t);
  }
}
}  // namespace

TEST(ImuModes, GyroPulseIs0618Arcsec) { EXPECT_NEAR(kGyroPulse * 180.0 / kPi * 3600.0, 0.618, 0.0005); }

TEST(ImuModes, CoarseAlignSlewsToCommandedAnglesAtRate) {
  imu::Imu u(imu::ImuConfig::perfect(), 1);  // 10 deg/s
  const Eigen::Quaterniond q_body = Eigen::Quaterniond::Identity();
  sim::time_ns t = 0;
  u.update(truth(t, q_body, Eigen::Vector3d::Zero()), t);
  imu::ImuCommand c;
  c.mode = imu::Mode::coarse_align;
  c.coarse_align_counts = {4096, -2048, 1024};  // outer 45, inner -22.5, middle 11.25 deg
  u.command(c);
  run_to(u, t, 2 * sim::kNsPerSecond, q_body);
  EXPECT_NEAR(u.output().gimbals.outer_rad, 20.0 * kDeg, 1e-9);
  EXPECT_NEAR(u.output().gimbals.inner_rad, -20.0 * kDeg, 1e-9);
  EXPECT_NEAR(u.output().gimbals.middle_rad, 11.25 * kDeg, 1e-9);
  run_to(u, t, 5 * sim::kNsPerSecond, q_body);
  EXPECT_NEAR(u.output().gimbals.outer_rad, 4096 * kCount, 1e-12);
  EXPECT_NEAR(u.output().gimbals.inner_rad, -2048 * kCount, 1e-12);
  EXPECT_NEAR(u.output().gimbals.middle_rad, 1024 * kCount, 1e-12);
  // The platform is where those gimbal angles put it relative to the body.
  const Eigen::Matrix3d c_sm_to_mci = u.output().q_sm_to_mci.toRotationMatrix();
  EXPECT_LT((c_sm_to_mci.transpose() - body_to_sm(4096 * kCount, -2048 * kCount, 1024 * kCount)).norm(), 1e-12);

  // Operate: the platform holds; turning the vehicle moves the gimbal angles.
  c.mode = imu::Mode::operate;
  u.command(c);
  const Eigen::Quaterniond q_sm = u.output().q_sm_to_mci;
  const Eigen::Quaterniond q_new(q_sm.toRotationMatrix() * body_to_sm(0.3, -1.2, 0.4));
  run_to(u, t, 6 * sim::kNsPerSecond, q_new);
  EXPECT_NEAR(u.output().gimbals.outer_rad, 0.3, 1e-12);
  EXPECT_NEAR(u.output().gimbals.inner_rad, -1.2, 1e-12);
  EXPECT_NEAR(u.output().gimbals.middle_rad, 0.4, 1e-12);
}

TEST(ImuModes, CoarseAlignTakesTheShortWayRound) {
  imu::Imu u(imu::ImuConfig::perfect(), 1);
  // Body such that the outer gimbal reads 170 deg; command -170 deg: 20 deg through 180.
  const Eigen::Quaterniond q_body(body_to_sm(170.0 * kDeg, 0.0, 0.0));
  sim::time_ns t = 0;
  u.update(truth(t, q_body, Eigen::Vector3d::Zero()), t);
  imu::ImuCommand c;
  c.mode = imu::Mode::coarse_align;
  c.coarse_align_counts = {static_cast<std::int32_t>(std::lround(-170.0 / 360.0 * 32768.0)), 0, 0};
  u.command(c);
  run_to(u, t, sim::kNsPerSecond, q_body);
  EXPECT_NEAR(std::fabs(u.output().gimbals.outer_rad), 180.0 * kDeg, 1e-9);  // 170 + 10 = 180
  run_to(u, t, 3 * sim::kNsPerSecond, q_body);
  EXPECT_NEAR(u.output().gimbals.outer_rad, c.coarse_align_counts[0] * kCount, 1e-12);
}

TEST(ImuModes, CagedDrivesGimbalsToZero) {
  imu::Imu u(imu::ImuConfig::perfect(), 1);
  const Eigen::Quaterniond q_body(body_to_sm(0.5, -0.5, 0.25));
  sim::time_ns t = 0;
  u.update(truth(t, q_body, Eigen::Vector3d::Zero()), t);
  imu::ImuCommand c;
  c.mode = imu::Mode::caged;
  u.command(c);
  run_to(u, t, 4 * sim::kNsPerSecond, q_body);  // 0.5 rad = 28.6 deg at 10 deg/s < 4 s
  EXPECT_NEAR(u.output().gimbals.outer_rad, 0.0, 1e-12);
  EXPECT_NEAR(u.output().gimbals.inner_rad, 0.0, 1e-12);
  EXPECT_NEAR(u.output().gimbals.middle_rad, 0.0, 1e-12);
  EXPECT_EQ(u.output().mode, imu::Mode::caged);
}

TEST(ImuModes, GyroTorquingRotatesPlatformAtTorquingRate) {
  imu::Imu u(imu::ImuConfig::perfect(), 1);  // 3200 pulses/s
  const Eigen::Quaterniond q_body = Eigen::Quaterniond::Identity();
  sim::time_ns t = 0;
  u.update(truth(t, q_body, Eigen::Vector3d::Zero()), t);
  imu::ImuCommand c;
  c.mode = imu::Mode::fine_align;
  c.gyro_torque_pulses = {0, 6400, 0};
  u.command(c);
  run_to(u, t, sim::kNsPerSecond / 2, q_body);  // 1600 pulses so far
  EXPECT_EQ(u.pending_torque_pulses()[1], 4800);
  EXPECT_NEAR(u.output().gimbals.inner_rad, -1600 * kGyroPulse, 1e-12);
  run_to(u, t, 3 * sim::kNsPerSecond, q_body);
  EXPECT_EQ(u.pending_torque_pulses()[1], 0);
  c.gyro_torque_pulses = {0, 0, -1600};
  u.command(c);
  run_to(u, t, 4 * sim::kNsPerSecond, q_body);
  EXPECT_EQ(u.pending_torque_pulses()[2], 0);
  // SM rotated +6400 pulses about its Y, then -1600 about its (new) Z.
  const Eigen::Matrix3d want = (Eigen::AngleAxisd(6400 * kGyroPulse, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(-1600 * kGyroPulse, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  EXPECT_LT((u.output().q_sm_to_mci.toRotationMatrix() - want).norm(), 1e-12);
  EXPECT_NEAR(6400 * kGyroPulse * 180.0 / kPi * 3600.0, 3955.1, 0.1);  // arcsec
}

// A command of a mode the IMU does not have is refused as a bad value (the bus drops and counts
// it, tests/sim/test_bus_faults.cpp), not an error that ends the run; modes 0..3 convert.
TEST(ImuModes, CommandOfAnUnknownModeIsABadValue) {
  lgcb::imu_cmd_t m{};
  for (int mode : {0, 3}) {
    m.mode = static_cast<std::int8_t>(mode);
    EXPECT_EQ(static_cast<int>(imu::from_msg(m).mode), mode);
  }
  for (int mode : {-1, 4, 44}) {
    m.mode = static_cast<std::int8_t>(mode);
    EXPECT_THROW(imu::from_msg(m), bus::BadValue) << mode;
  }
}
