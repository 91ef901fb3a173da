#pragma once
// The IMU's realised errors for one run, in SI, and the error stages that apply them.
//
// Accelerometer stages, applied in this order to the true velocity increment in SM axes over a
// frame (Basilisk-style ordered, named stages):
//   1. "nonorthogonality"  dv_i += sum_j N_ij dv_j         (input axis i tilted toward axis j)
//   2. "scale_factor"      dv_i *= 1 + k0_i + k1_i |a_i|/g  (a_i = dv_i/dt, the frame's mean)
//   3. "bias"              dv_i += b_i dt
//   then the PIPA quantizer (pipa.hpp) turns the sum into 1 cm/s pulses with the remainder kept.
// Gyro stage: drift rate about SM axis i
//   w_i = d0_i + d1_i (a_i/g) + d2_i (a_i/g)^2
// with a_i the specific force along gyro i's input axis (taken as SM axis i): bias, mass
// unbalance (acceleration-sensitive) and anisoelastic (acceleration-squared-sensitive) drift,
// the three gyro terms of R-446 Vol. II Fig. 6.17 item 6.
#include <array>
#include <string_view>

#include <Eigen/Core>

#include "imu_model/imu_config.hpp"
#include "sim/core/random.hpp"

namespace imu {

inline constexpr std::array<std::string_view, 3> kAccelStages{"nonorthogonality", "scale_factor", "bias"};
inline constexpr std::array<std::string_view, 1> kGyroStages{"drift"};

struct ImuErrors {
  Eigen::Vector3d misalignment_rad = Eigen::Vector3d::Zero();
  Eigen::Matrix3d nonorthogonality = Eigen::Matrix3d::Zero();  // N_ij [rad], zero diagonal
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();        // k0 [-]
  Eigen::Vector3d scale_factor_per_g = Eigen::Vector3d::Zero();  // k1 [1/g]
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_accel_radps_per_g = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_accel2_radps_per_g2 = Eigen::Vector3d::Zero();

  // Draws (or copies the fixed values of) every term, in the order of ImuErrorConfig::visit.
  // A fixed term consumes no deviates.
  static ImuErrors realise(const ImuErrorConfig& cfg, sim::Rng& rng);
};

// Accelerometer stages 1-3 on one frame's true SM velocity increment `dv_sm` over `dt_s`.
Eigen::Vector3d apply_accel_errors(const ImuErrors& e, const Eigen::Vector3d& dv_sm, double dt_s);

// Gyro drift rate [rad/s] about SM axes under specific force `a_sm_mps2`.
Eigen::Vector3d gyro_drift_radps(const ImuErrors& e, const Eigen::Vector3d& a_sm_mps2);

}  // namespace imu
