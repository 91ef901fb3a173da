#include "sim/backup_gn/backup_gn.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "sim/core/random.hpp"
#include "sim/core/units.hpp"

namespace sim::backup_gn {

using Eigen::Vector3d;

std::array<double, 4> burn_attitude(const double r_mci_m[3], const double v_mci_mps[3], double pitch_rad,
                                    double yaw_rad) {
  const Vector3d r(r_mci_m[0], r_mci_m[1], r_mci_m[2]), v(v_mci_mps[0], v_mci_mps[1], v_mci_mps[2]);
  const Vector3d up = r.normalized(), normal = r.cross(v).normalized();
  const Vector3d forward = normal.cross(up);  // the local horizontal, prograde
  const Vector3d in_plane = std::cos(pitch_rad) * forward + std::sin(pitch_rad) * up;
  const Vector3d x = std::cos(yaw_rad) * in_plane + std::sin(yaw_rad) * normal;
  const Vector3d y = (normal.cross(x)).normalized() * -1.0;  // in the plane of x and up, normal to x
  Eigen::Matrix3d c;
  c.col(0) = x;
  c.col(1) = y;
  c.col(2) = x.cross(y);
  const Eigen::Quaterniond q(c);
  return {q.w(), q.x(), q.y(), q.z()};
}

double cutoff_in_frame_s(double remaining_mps, double accel_mps2, double frame_s) {
  if (remaining_mps <= 0.0) return 0.0;
  if (!(accel_mps2 > 0.0)) return -1.0;
  const double dt = remaining_mps / accel_mps2;
  return dt < frame_s ? dt : -1.0;
}

BackupGnComponent::BackupGnComponent(bus::Bus& b, const BackupGnConfig& cfg, std::uint64_t scenario_seed,
                                     time_ns frame_ns)
    : bus_(b),
      cfg_(cfg),
      frame_ns_(frame_ns),
      t_ignition_ns_(from_seconds(cfg.t_dv1_s - cfg.ignition_lead_s)),
      t_attitude_ns_(from_seconds(cfg.t_dv1_s - cfg.ignition_lead_s - cfg.attitude_lead_s)),
      truth_(b, "LEM_TRUTH") {
  // One draw per run, on a stream of its own (no other model's draws shift).
  Rng rng(scenario_seed, "lem.backup_gn.pointing");
  const double sigma_rad = units::deg_to_rad(cfg.pointing_sigma_deg);
  if (sigma_rad > 0.0) {
    pitch_error_rad_ = sigma_rad * rng.normal();
    yaw_error_rad_ = sigma_rad * rng.normal();
  }
  cmd_.descent_throttle = 1.0;
  cmd_.q_cmd_body_to_mci[0] = 1.0;
}

void BackupGnComponent::step(std::int64_t frame) {
  const lgcb::truth_state_t& s = truth_.msg();
  const time_ns t = s.t_ns, t_next = t + frame_ns_;
  cmd_.t_ns = t;
  cmd_.frame = frame;

  if (phase_ == Phase::burn) {
    // The accelerometers' Delta V since ignition, and this frame's sensed acceleration.
    const double d[3] = {s.dv_sensed_mci_mps[0] - dv_at_ignition_[0], s.dv_sensed_mci_mps[1] - dv_at_ignition_[1],
                         s.dv_sensed_mci_mps[2] - dv_at_ignition_[2]};
    const double sensed = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double dt_s = to_seconds(t - t_last_ns_);
    const double accel = dt_s > 0.0 ? (sensed - sensed_last_mps_) / dt_s : 0.0;
    sensed_last_mps_ = sensed;
    t_last_ns_ = std::max(t, t_ignition_ns_);
    const double remaining = units::ft_to_m(cfg_.dv1_fps) - sensed;
    const double dt_cut = cutoff_in_frame_s(remaining, accel, to_seconds(frame_ns_));
    if (dt_cut >= 0.0) {
      cmd_.ascent_engine_on = false;
      cmd_.t_ns = t + from_seconds(dt_cut);
      phase_ = Phase::done;
    }
  }

  // The burn attitude from attitude_lead_s before ignition to the cut-off; then the truth holds.
  cmd_.attitude_cmd_valid = phase_ != Phase::done && t_next > t_attitude_ns_;
  if (cmd_.attitude_cmd_valid) {
    const auto q = burn_attitude(s.r_mci_m, s.v_mci_mps, units::deg_to_rad(cfg_.alpha_1_deg) + pitch_error_rad_,
                                 yaw_error_rad_);
    for (int i = 0; i < 4; ++i) cmd_.q_cmd_body_to_mci[i] = q[static_cast<std::size_t>(i)];
  }

  if (phase_ == Phase::coast && t_next > t_ignition_ns_) {
    // Ignition inside this frame, at its exact time (the truth holds a later-stamped command).
    cmd_.ascent_engine_on = true;
    cmd_.t_ns = std::max(t, t_ignition_ns_);
    for (int i = 0; i < 3; ++i) dv_at_ignition_[static_cast<std::size_t>(i)] = s.dv_sensed_mci_mps[i];
    sensed_last_mps_ = 0.0;
    t_last_ns_ = cmd_.t_ns;
    phase_ = Phase::burn;
  }
  bus_.publish("LEM_EFFECTORS", cmd_);
}

}  // namespace sim::backup_gn
