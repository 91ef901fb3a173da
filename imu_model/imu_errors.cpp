#include "imu_model/imu_errors.hpp"

#include <cmath>
#include "sim/core/units.hpp"

namespace imu {

namespace {
Eigen::Vector3d vec(const std::array<double, 3>& a, double scale) {
  return Eigen::Vector3d(a[0], a[1], a[2]) * scale;
}
}  // namespace

ImuErrors ImuErrors::realise(const ImuErrorConfig& c, sim::Rng& rng) {
  ImuErrors e;
  e.misalignment_rad = vec(c.misalignment_mrad.realise(rng), 1e-3);
  const auto n = c.accel_nonorthogonality_mrad.realise(rng);
  // Order (xy, xz, yx, yz, zx, zy).
  e.nonorthogonality << 0.0, n[0], n[1],  //
      n[2], 0.0, n[3],                    //
      n[4], n[5], 0.0;
  e.nonorthogonality *= 1e-3;
  e.accel_bias_mps2 = vec(c.accel_bias_cmps2.realise(rng), 1e-2);
  e.scale_factor = vec(c.accel_scale_factor_ppm.realise(rng), 1e-6);
  e.scale_factor_per_g = vec(c.accel_scale_factor_ppm_per_g.realise(rng), 1e-6);
  e.gyro_bias_radps = vec(c.gyro_bias_meru.realise(rng), kMeruRadps);
  e.gyro_accel_radps_per_g = vec(c.gyro_accel_meru_per_g.realise(rng), kMeruRadps);
  e.gyro_accel2_radps_per_g2 = vec(c.gyro_accel2_meru_per_g2.realise(rng), kMeruRadps);
  return e;
}

Eigen::Vector3d apply_accel_errors(const ImuErrors& e, const Eigen::Vector3d& dv_sm, double dt_s) {
  // 1. nonorthogonality
  Eigen::Vector3d dv = dv_sm + e.nonorthogonality * dv_sm;
  // 2. scale factor, with its acceleration-sensitive part on the frame's mean acceleration
  if (dt_s > 0.0) {
    const Eigen::Vector3d abs_g = (dv / (dt_s * kG0Mps2)).cwiseAbs();
    dv = dv.cwiseProduct(Eigen::Vector3d::Ones() + e.scale_factor + e.scale_factor_per_g.cwiseProduct(abs_g));
  } else {
    dv = dv.cwiseProduct(Eigen::Vector3d::Ones() + e.scale_factor);
  }
  // 3. bias
  return dv + e.accel_bias_mps2 * dt_s;
}

Eigen::Vector3d gyro_drift_radps(const ImuErrors& e, const Eigen::Vector3d& a_sm_mps2) {
  const Eigen::Vector3d ag = a_sm_mps2 / kG0Mps2;
  return e.gyro_bias_radps + e.gyro_accel_radps_per_g.cwiseProduct(ag) +
         e.gyro_accel2_radps_per_g2.cwiseProduct(ag.cwiseProduct(ag));
}

}  // namespace imu
