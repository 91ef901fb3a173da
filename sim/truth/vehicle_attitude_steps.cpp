// VehicleTruth's small attitude steps while thrusting (vehicle_truth.hpp), carried in closed form
// between integrator restarts.
#include <cmath>

#include "sim/truth/vehicle_detail.hpp"
#include "sim/truth/vehicle_truth.hpp"

namespace sim {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using namespace vehicle_detail;

// ---- small attitude steps while thrusting ------------------------------------------------
//
// Under the IMU errors of R-446 Fig. 6.17 the LGC re-commands the attitude by ~1e-8 rad on
// almost every frame (gyro drift seen through the platform). Each is a step of the thrust
// direction (a slew under 1 us is a step, sim/truth/attitude.cpp), and restarting the integrator for
// each costs more than the rest of the bench. A step by the small rotation dtheta (MCI) at t_k
// changes the thrust acceleration by dtheta x f / m(t) (first order), which integrates in closed
// form with m(t) linear: dv(t) = c [ln m_k - ln m(t)], dr(t) = c [(t - t_k) ln m_k - Lambda(t) +
// Lambda(t_k)], c = dtheta x f / mdot, Lambda = integral of ln m dt = -(m ln m - m) / mdot.
// So the integrator goes on with the old direction, the state adds these terms, and the next
// restart folds them in. What this leaves out: dtheta^2 (1e-14 relative) and the gravity
// gradient acting on dr (~ 2 mu/r^3 * dv * T^2 / 6, with T <= kDeferMax_s: ~1e-13 m/s);
// tests/sim/test_attitude.cpp holds it against the exact restart.

bool VehicleTruth::defer_small_step(const Quaterniond& q_now, const Quaterniond& q_cmd) {
  // Not during a throttle transient: the closed form below needs a constant thrust and flow.
  if (!defer_small_steps_ || burn_method_ == BurnMethod::adams || phase_ != Phase::flight || !thrusting_ ||
      slew_.turning(now_s_) || !attitude_cmd_valid_ || lag_.active())
    return false;
  // Only what would be a step anyway (Slew::toward), and only for kDeferMax_s.
  Quaterniond dq = q_cmd.normalized() * q_now.conjugate();  // MCI-frame rotation
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const Vector3d dtheta = 2.0 * dq.vec();
  if (dtheta.norm() >= rate_limit_radps_ * Slew::kStep_s) return false;
  if (defer_active_ && now_s_ - t_defer0_s_ > kDeferMax_s) return false;
  const StateVector y = integrator_state();
  const double m = y[6];
  if (!(mdot_kgps_ > 0.0) || !(m > 0.0)) return false;
  if (!defer_active_) {
    defer_active_ = true;
    t_defer0_s_ = now_s_;
    defer_s1_.setZero();
    defer_s2_.setZero();
    defer_s3_.setZero();
    defer_s4_.setZero();
  }
  const Vector3d f_mci = slew_.at(now_s_) * force_body_n_;  // the integrator's direction
  const Vector3d c = dtheta.cross(f_mci) / mdot_kgps_;
  const double ln_m = std::log(m);
  const double lambda = -(m * ln_m - m) / mdot_kgps_;
  defer_s1_ += c;
  defer_s2_ += c * ln_m;
  defer_s3_ += c * ((now_s_ - t_defer0_s_) * ln_m);
  defer_s4_ += c * lambda;
  q_deferred_ = (Quaterniond(dq.w(), dq.x(), dq.y(), dq.z()) * q_deferred_).normalized();
  return true;
}

StateVector VehicleTruth::integrator_state() const {
  return on_erk_ ? burn_integrator_.state() : integrator_.state();
}

StateVector VehicleTruth::with_deferred(StateVector y) const {
  if (!defer_active_) return y;
  const double m = y[6];
  const double ln_m = std::log(m);
  const double lambda = -(m * ln_m - m) / mdot_kgps_;
  const Vector3d dv = defer_s2_ - defer_s1_ * ln_m;
  const Vector3d dr = (now_s_ - t_defer0_s_) * defer_s2_ - defer_s3_ - defer_s1_ * lambda + defer_s4_;
  set_vec(y, 0, vec(y, 0) + dr);
  set_vec(y, 3, vec(y, 3) + dv);
  set_vec(y, 7, vec(y, 7) + dv);
  return y;
}


}  // namespace sim
