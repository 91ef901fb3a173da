#pragma once
// Kinematic attitude: the vehicle turns toward the commanded attitude about the eigen-axis at a
// constant rate limit (R-446 Sec. 6.3: the LEM "pitched at its maximum attitude rate (10
// degrees/second)"; R-446 assumed no attitude dynamics beyond that limit, and so do we).
// The attitude is a closed-form function of time, so the thrust direction inside an integrator
// step is exact, and the end of a slew (a kink in the thrust direction) is a known time.
#include <Eigen/Geometry>

namespace sim {

class Slew {
 public:
  // A turn shorter than this is a step to the target at its start (sim/truth/attitude.cpp).
  static constexpr double kStep_s = 1e-6;
  // Holds q (inertially fixed) from t0_s on.
  static Slew hold(const Eigen::Quaterniond& q, double t0_s);
  // Turns from q_now at t0_s toward q_cmd along the shortest eigen-axis rotation at rate_radps.
  // A turn that would take less than 1 us is a step to q_cmd at t0_s (sim/truth/attitude.cpp).
  static Slew toward(const Eigen::Quaterniond& q_now, const Eigen::Quaterniond& q_cmd,
                     double rate_radps, double t0_s);

  Eigen::Quaterniond at(double t_s) const;         // body -> MCI
  Eigen::Vector3d omega_body_radps(double t_s) const;
  bool turning(double t_s) const { return angle_rad_ > 0.0 && t_s < end_s(); }
  bool has_end() const { return angle_rad_ > 0.0; }
  double end_s() const { return t0_s_ + angle_rad_ / rate_radps_; }
  const Eigen::Quaterniond& target() const { return target_; }

 private:
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond target_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d axis_body_ = Eigen::Vector3d::UnitX();
  double rate_radps_ = 1.0;
  double t0_s_ = 0.0;
  double angle_rad_ = 0.0;
};

}  // namespace sim
