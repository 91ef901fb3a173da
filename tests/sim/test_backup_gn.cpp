// The back-up G&N's geometry and cut-off timing (sim/backup_gn/backup_gn.hpp), and the truth's
// injection form (sim.lem.initial: injection, sim/truth/initial_state.hpp), each against its
// definition computed here: angles from dot products, the injection from R-446 9.2.2's H_co, V_co,
// alpha_co. The whole burn flown on the bench is tests/acceptance/test_emergency_launch_table9_1.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/backup_gn/backup_gn.hpp"
#include "sim/truth/initial_state.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Vector3d body_x(const std::array<double, 4>& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]) * Eigen::Vector3d::UnitX();
}

TEST(BackupGn, BurnAttitudePointsTheThrustAxisAlpha1AboveTheLocalHorizontal) {
  // An oblique orbit, climbing: the local horizontal is not the velocity.
  const double r[3] = {1.2e6, -0.9e6, 0.7e6}, v[3] = {800.0, 1100.0, 300.0};
  const Eigen::Vector3d rv(r[0], r[1], r[2]), vv(v[0], v[1], v[2]);
  const Eigen::Vector3d up = rv.normalized(), n = rv.cross(vv).normalized(), fwd = n.cross(up);
  for (double alpha_1 : {-5.0, 0.0, 5.0, 30.0}) {
    const Eigen::Vector3d x = body_x(sim::backup_gn::burn_attitude(r, v, alpha_1 * kDeg, 0.0));
    EXPECT_NEAR(std::atan2(x.dot(up), x.dot(fwd)) / kDeg, alpha_1, 1e-10);
    EXPECT_NEAR(x.dot(n), 0.0, 1e-12);
  }
  const Eigen::Vector3d x = body_x(sim::backup_gn::burn_attitude(r, v, 0.0, 2.0 * kDeg));
  EXPECT_NEAR(std::asin(x.dot(n)) / kDeg, 2.0, 1e-10);  // yaw out of the plane toward r x v
  EXPECT_NEAR(x.dot(up), 0.0, 1e-12);
}

TEST(BackupGn, CutoffFallsInsideTheFrameOnlyWhenTheRemainderIsReached) {
  using sim::backup_gn::cutoff_in_frame_s;
  EXPECT_NEAR(cutoff_in_frame_s(0.03, 6.0, 0.01), 0.005, 1e-15);
  EXPECT_LT(cutoff_in_frame_s(0.07, 6.0, 0.01), 0.0);   // beyond this frame
  EXPECT_EQ(cutoff_in_frame_s(-0.01, 6.0, 0.01), 0.0);  // already reached: now
  EXPECT_LT(cutoff_in_frame_s(0.01, 0.0, 0.01), 0.0);   // no thrust sensed (a dry tank): never
}

TEST(InjectionState, AltitudeSpeedAndFlightPathAngle) {
  const sim::MoonProfile moon = sim::moon_profile(sim::LunarProfile::r446);
  sim::InjectionInit in;
  in.altitude_ft = 50000.0;
  in.speed_fps = 5600.0;
  in.flight_path_deg = 6.0;
  in.inclination_deg = 20.0;
  in.node_deg = 40.0;
  in.phase_deg = 75.0;
  const sim::CartesianState s = sim::injection_state(in, moon);
  EXPECT_NEAR((s.r_mci_m.norm() - moon.radius_m) / 0.3048, 50000.0, 1e-6);
  EXPECT_NEAR(s.v_mci_mps.norm() / 0.3048, 5600.0, 1e-9);
  EXPECT_NEAR(std::asin(s.r_mci_m.normalized().dot(s.v_mci_mps.normalized())) / kDeg, 6.0, 1e-10);
  const Eigen::Vector3d h = s.r_mci_m.cross(s.v_mci_mps).normalized();
  EXPECT_NEAR(std::acos(h.z()) / kDeg, 20.0, 1e-10);  // prograde, inclined 20 deg
  // The same plane and argument of latitude as the circular orbit of those elements.
  sim::OrbitInit o;
  o.inclination_deg = 20.0;
  o.node_deg = 40.0;
  o.phase_deg = 75.0;
  const sim::CartesianState c = sim::circular_orbit(o, moon);
  EXPECT_NEAR(c.r_mci_m.normalized().dot(s.r_mci_m.normalized()), 1.0, 1e-15);
  EXPECT_NEAR(c.r_mci_m.cross(c.v_mci_mps).normalized().dot(h), 1.0, 1e-15);
}

}  // namespace
