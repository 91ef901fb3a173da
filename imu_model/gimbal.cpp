#include "imu_model/gimbal.hpp"

#include <cmath>

namespace imu {

Eigen::Matrix3d body_to_sm_from_gimbals(const GimbalAngles& g) {
  return q_body_to_sm_from_gimbals(g).toRotationMatrix();
}

Eigen::Quaterniond q_body_to_sm_from_gimbals(const GimbalAngles& g) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return Eigen::Quaterniond(AngleAxisd(g.inner_rad, Vector3d::UnitY()) *
                            AngleAxisd(g.middle_rad, Vector3d::UnitZ()) *
                            AngleAxisd(g.outer_rad, Vector3d::UnitX()));
}

// Elements of Ry(i) Rz(m) Rx(o):
//   C10 = sin m,  C11 = cos m cos o,  C12 = -cos m sin o,
//   C00 = cos i cos m,  C20 = -sin i cos m.
GimbalAngles gimbals_from_body_to_sm(const Eigen::Matrix3d& c) {
  GimbalAngles g;
  const double s = std::fmax(-1.0, std::fmin(1.0, c(1, 0)));
  g.middle_rad = std::asin(s);
  g.outer_rad = std::atan2(-c(1, 2), c(1, 1));
  g.inner_rad = std::atan2(-c(2, 0), c(0, 0));
  return g;
}

namespace {
// fmax(-1, fmin(1, x)) without the two libm calls: the same value for every x arithmetic can
// give, NaN included (1). (Only a signalling NaN, which no arithmetic yields, would differ.)
double clamp_unit(double x) {
  if (!(x <= 1.0)) return 1.0;
  return x < -1.0 ? -1.0 : x;
}
}  // namespace

GimbalAngles gimbals_from_q_body_to_sm(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double c00 = 1.0 - 2.0 * (y * y + z * z);
  const double c10 = 2.0 * (x * y + w * z);
  const double c11 = 1.0 - 2.0 * (x * x + z * z);
  const double c12 = 2.0 * (y * z - w * x);
  const double c20 = 2.0 * (x * z - w * y);
  GimbalAngles g;
  g.middle_rad = std::asin(clamp_unit(c10));
  g.outer_rad = std::atan2(-c12, c11);
  g.inner_rad = std::atan2(-c20, c00);
  return g;
}

}  // namespace imu
