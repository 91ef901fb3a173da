#pragma once
// Test helpers: a truth_state_t from an attitude, a sensed-velocity integral and a time, and the
// gimbal composition written out from elementary rotation matrices (independent of the model's
// own implementation): C_body_to_sm = Ry(inner) Rz(middle) Rx(outer).
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lgcb/truth_state_t.hpp"
#include "sim/core/time.hpp"

namespace imu_test {

inline lgcb::truth_state_t truth(sim::time_ns t, const Eigen::Quaterniond& q_body_to_mci,
                                 const Eigen::Vector3d& dv_sensed_mci) {
  lgcb::truth_state_t s{};
  s.t_ns = t;
  s.frame = t / sim::kDefaultFrameNs;
  s.q_body_to_mci[0] = q_body_to_mci.w();
  s.q_body_to_mci[1] = q_body_to_mci.x();
  s.q_body_to_mci[2] = q_body_to_mci.y();
  s.q_body_to_mci[3] = q_body_to_mci.z();
  for (int i = 0; i < 3; ++i) s.dv_sensed_mci_mps[i] = dv_sensed_mci[i];
  return s;
}

inline Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
inline Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
inline Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
inline Eigen::Matrix3d body_to_sm(double outer, double inner, double middle) {
  return ry(inner) * rz(middle) * rx(outer);
}

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

}  // namespace imu_test
