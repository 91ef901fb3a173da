#include "sim/backup_gn/backup_gn.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

std::string refuse_pad(const lgcb::voice_pad_t& pad, double now_s, const VoicePadBurn& cfg, int last_seq,
                       bool burn_started) {
  const double dv = std::sqrt(pad.dv_mci_fps[0] * pad.dv_mci_fps[0] + pad.dv_mci_fps[1] * pad.dv_mci_fps[1] +
                              pad.dv_mci_fps[2] * pad.dv_mci_fps[2]);
  char buf[200];
  if (!std::isfinite(dv) || !std::isfinite(pad.t_ig_s) || !std::isfinite(pad.t_arrival_s) || !std::isfinite(pad.dvt_fps))
    return "a value is not a number";
  if (pad.seq <= last_seq) {
    std::snprintf(buf, sizeof buf, "pad %d is not after pad %d, the last accepted", pad.seq, last_seq);
    return buf;
  }
  if (burn_started) return "the burn of an earlier pad has started";
  if (!(dv > 0.0)) return "Delta V1 is zero";
  if (dv > cfg.budget_fps) {
    std::snprintf(buf, sizeof buf, "|Delta V1| %.1f fps is over the budget of %.1f fps", dv, cfg.budget_fps);
    return buf;
  }
  const double t_ig = pad.t_ig_s - 0.5 * pad_burn_time_s(dv, cfg);
  if (t_ig - now_s < cfg.min_lead_s) {
    std::snprintf(buf, sizeof buf, "ignition at %.2f s is less than %.0f s after the pad (read at %.2f s)", t_ig,
                  cfg.min_lead_s, now_s);
    return buf;
  }
  if (!(pad.t_arrival_s > pad.t_ig_s)) return "the arrival is not after Delta V1";
  return "";
}

double pad_burn_time_s(double dv_fps, const VoicePadBurn& cfg) {
  const double ve_fps = cfg.isp_s * units::kG0Mps2 / units::kFtToM;
  return cfg.stage_mass_lb * cfg.isp_s / cfg.thrust_lbf * (1.0 - std::exp(-dv_fps / ve_fps));
}

std::array<double, 4> thrust_attitude(const std::array<double, 3>& u, const double r_mci_m[3]) {
  const Vector3d x = Vector3d(u[0], u[1], u[2]).normalized(), r(r_mci_m[0], r_mci_m[1], r_mci_m[2]);
  Vector3d y = r.cross(x);
  if (y.norm() < 1e-6 * r.norm()) y = x.unitOrthogonal();
  y.normalize();
  Eigen::Matrix3d c;
  c.col(0) = x;
  c.col(1) = y;
  c.col(2) = x.cross(y);
  const Eigen::Quaterniond q(c);
  return {q.w(), q.x(), q.y(), q.z()};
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
  goal_mps_ = units::ft_to_m(cfg.dv1_fps);
  if (cfg.guidance == Guidance::voice_pad) {
    // No burn until a pad is accepted.
    t_ignition_ns_ = t_attitude_ns_ = std::numeric_limits<time_ns>::max();
    b.subscribe<lgcb::voice_pad_t>("LEM_VOICE_PAD", [this](const lgcb::voice_pad_t& m) { pads_in_.push_back(m); });
  }
}

// R-446 9.2.3: the LEM crew keys the CSM's Delta V1 into the back-up G&N; a bad pad is refused
// with its reason (and the crew waits for the next), never flown.
void BackupGnComponent::take_pad(const lgcb::voice_pad_t& pad) {
  const double now_s = to_seconds(t_now_ns_);
  const std::string why = refuse_pad(pad, now_s, cfg_.pad, last_seq_, phase_ != Phase::coast);
  if (!why.empty()) {
    ++pads_refused_;
    std::fprintf(stderr, "lem.backup_gn: voice pad %d refused at %.2f s: %s\n", pad.seq, now_s, why.c_str());
    return;
  }
  last_seq_ = pad.seq;
  const std::array<double, 3> dv{units::ft_to_m(pad.dv_mci_fps[0]), units::ft_to_m(pad.dv_mci_fps[1]),
                                 units::ft_to_m(pad.dv_mci_fps[2])};
  goal_mps_ = std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
  const double t_ig_s = pad.t_ig_s - 0.5 * pad_burn_time_s(units::m_to_ft(goal_mps_), cfg_.pad);
  t_ignition_ns_ = from_seconds(t_ig_s);
  t_attitude_ns_ = from_seconds(t_ig_s - cfg_.attitude_lead_s);
  pad_q_ = thrust_attitude({dv[0] / goal_mps_, dv[1] / goal_mps_, dv[2] / goal_mps_}, truth_.msg().r_mci_m);
}

void BackupGnComponent::step(std::int64_t frame) {
  const lgcb::truth_state_t& s = truth_.msg();
  const time_ns t = s.t_ns, t_next = t + frame_ns_;
  cmd_.t_ns = t;
  cmd_.frame = frame;
  t_now_ns_ = t;
  for (const lgcb::voice_pad_t& pad : pads_in_) take_pad(pad);
  pads_in_.clear();

  if (phase_ == Phase::burn) {
    // The accelerometers' Delta V since ignition, and this frame's sensed acceleration.
    const double d[3] = {s.dv_sensed_mci_mps[0] - dv_at_ignition_[0], s.dv_sensed_mci_mps[1] - dv_at_ignition_[1],
                         s.dv_sensed_mci_mps[2] - dv_at_ignition_[2]};
    const double sensed = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double dt_s = to_seconds(t - t_last_ns_);
    const double accel = dt_s > 0.0 ? (sensed - sensed_last_mps_) / dt_s : 0.0;
    sensed_last_mps_ = sensed;
    t_last_ns_ = std::max(t, t_ignition_ns_);
    const double remaining = goal_mps_ - sensed;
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
    // The voice pad's vector is inertial: one attitude, held through the burn.
    const auto q = pad_q_ ? *pad_q_
                          : burn_attitude(s.r_mci_m, s.v_mci_mps, units::deg_to_rad(cfg_.alpha_1_deg) + pitch_error_rad_,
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
