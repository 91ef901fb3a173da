#include "sim/truth/attitude.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
// A slew shorter than this is taken at once (a step to the target at its start). Its end would
// be a stop time, and so an integrator restart, a few ns after its start: under the IMU errors
// of R-446 Fig. 6.17 the LGC re-commands the attitude by ~1e-8 rad on almost every frame (gyro
// drift), two restarts per frame. A slew that short ends before anyone could see it; the
// thrust direction differs from the exact slew's by at most the angle theta for theta/omega
// seconds, so the sensed velocity differs by at most a theta^2 / (2 omega) <= a omega tau^2 / 2:
// 5e-13 m/s per slew at the LEM's 6 m/s^2 and 10 deg/s with tau = 1 us (tests/sim/
// test_attitude.cpp measures a drift-like stream against exact slews). It also ends the
// reported CVODE failure on a 1e-12 rad slew, whose end lay below 2 ulp of t (flag -27).
constexpr double kSnapSlew_s = Slew::kStep_s;
}  // namespace

Slew Slew::hold(const Eigen::Quaterniond& q, double t0_s) {
  Slew s;
  s.q0_ = q.normalized();
  s.target_ = s.q0_;
  s.t0_s_ = t0_s;
  return s;
}

Slew Slew::toward(const Eigen::Quaterniond& q_now, const Eigen::Quaterniond& q_cmd,
                  double rate_radps, double t0_s) {
  Slew s = hold(q_now, t0_s);
  s.target_ = q_cmd.normalized();
  // Error rotation in body axes: q_cmd = q_now * dq. Take the short way round (w >= 0).
  Eigen::Quaterniond dq = s.q0_.conjugate() * s.target_;
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const double sin_half = dq.vec().norm();
  if (sin_half < 1e-15) return s;  // already there
  const double angle_rad = 2.0 * std::atan2(sin_half, dq.w());
  if (angle_rad < rate_radps * kSnapSlew_s) return hold(s.target_, t0_s);
  s.axis_body_ = dq.vec() / sin_half;
  s.angle_rad_ = angle_rad;
  s.rate_radps_ = rate_radps;
  return s;
}

Eigen::Quaterniond Slew::at(double t_s) const {
  if (angle_rad_ <= 0.0) return q0_;
  if (t_s >= end_s()) return target_;
  const double theta = std::max(0.0, rate_radps_ * (t_s - t0_s_));
  return q0_ * Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis_body_));
}

Eigen::Vector3d Slew::omega_body_radps(double t_s) const {
  return turning(t_s) && t_s >= t0_s_ ? Eigen::Vector3d(axis_body_ * rate_radps_)
                                      : Eigen::Vector3d::Zero();
}

}  // namespace sim
