#include "imu_model/imu.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace imu {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

double counts_to_rad(std::int32_t c) { return static_cast<double>(c) * (kTwoPi / kCountsPerRev); }

// Rotation by the small rotation vector `theta` (SM axes) as a quaternion.
Eigen::Quaterniond rotation(const Eigen::Vector3d& theta) {
  const double a = theta.norm();
  if (a < 1e-4) {  // series: error below a^4/384
    const double w = 1.0 - a * a / 8.0;
    const Eigen::Vector3d v = theta * (0.5 - a * a / 48.0);
    return Eigen::Quaterniond(w, v.x(), v.y(), v.z());
  }
  const Eigen::Vector3d v = theta * (std::sin(0.5 * a) / a);
  return Eigen::Quaterniond(std::cos(0.5 * a), v.x(), v.y(), v.z());
}

// Moves `x` toward `target` by at most `step`; `wrap`: the shorter way round the circle.
double slew(double x, double target, double step, bool wrap) {
  double d = target - x;
  if (wrap) d = wrap_pi(d);
  if (std::fabs(d) <= step) return wrap ? wrap_pi(x + d) : target;
  const double y = x + std::copysign(step, d);
  return wrap ? wrap_pi(y) : y;
}
}  // namespace

Imu::Imu(const ImuConfig& cfg, std::uint64_t scenario_seed, std::string_view name)
    : cfg_(cfg), rng_(scenario_seed, name), noise_rng_(scenario_seed, std::string(name) + ".noise") {
  errors_ = ImuErrors::realise(cfg_.errors, rng_);
  mode_ = cfg_.initial_mode;
  const auto& q = cfg_.initial_q_sm_to_mci;
  // True SM = intended SM rotated by the misalignment (a rotation about SM axes).
  q_sm_to_mci_ = (Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized() * rotation(errors_.misalignment_rad))
                     .normalized();
  for (auto& p : pipa_) p = PulseQuantizer(cfg_.pipa_pulse_mps);
  lock_warning_rad_ = cfg_.gimbal_lock_warning_deg * kDegToRad;
  lock_rad_ = cfg_.gimbal_lock_deg * kDegToRad;
  out_.mode = mode_;
  out_.q_sm_to_mci = q_sm_to_mci_;
}

void Imu::command(const ImuCommand& cmd) {
  const bool was_slaved = mode_ == Mode::caged || mode_ == Mode::coarse_align;
  const bool slaved = cmd.mode == Mode::caged || cmd.mode == Mode::coarse_align;
  if (slaved && !was_slaved) slaved_ = out_.gimbals;  // servos take over from where the gimbals are
  mode_ = cmd.mode;
  target_commanded_ = true;
  if (cmd.mode == Mode::caged) {
    target_ = GimbalAngles{};
  } else if (cmd.mode == Mode::coarse_align) {
    target_.outer_rad = wrap_pi(counts_to_rad(cmd.coarse_align_counts[0]));
    target_.inner_rad = wrap_pi(counts_to_rad(cmd.coarse_align_counts[1]));
    target_.middle_rad = std::clamp(wrap_pi(counts_to_rad(cmd.coarse_align_counts[2])), -0.5 * 3.14159265358979323846,
                                    0.5 * 3.14159265358979323846);
  }
  for (int i = 0; i < 3; ++i) pending_torque_[i] += cmd.gyro_torque_pulses[i];
  out_.mode = mode_;
}

void Imu::slave_gimbals(const Eigen::Quaterniond& q_body_to_mci, double dt_s) {
  const double step = cfg_.coarse_align_rate_dps * kDegToRad * dt_s;
  slaved_.outer_rad = slew(slaved_.outer_rad, target_.outer_rad, step, true);
  slaved_.inner_rad = slew(slaved_.inner_rad, target_.inner_rad, step, true);
  slaved_.middle_rad = slew(slaved_.middle_rad, target_.middle_rad, step, false);
  q_sm_to_mci_ = (q_body_to_mci * q_body_to_sm_from_gimbals(slaved_).conjugate()).normalized();
  // A caged platform takes no torquing; commands queued meanwhile are dropped.
  pending_torque_ = {};
  torque_quota_ = {};
}

void Imu::stabilise(const Eigen::Vector3d& a_sm_mps2, double dt_s) {
  Eigen::Vector3d theta = gyro_drift_radps(errors_, a_sm_mps2) * dt_s;
  for (int i = 0; i < 3; ++i) {
    if (pending_torque_[i] == 0) {
      torque_quota_[i] = 0.0;
      continue;
    }
    torque_quota_[i] += cfg_.gyro_torque_rate_pps * dt_s;
    // +1e-9: rate * dt such as 3200 * 0.01 may round to 31.999...; a pulse is never split.
    const auto allowed = static_cast<std::int64_t>(std::floor(torque_quota_[i] + 1e-9));
    const std::int64_t n = std::min<std::int64_t>(allowed, std::llabs(pending_torque_[i]));
    const std::int64_t signed_n = pending_torque_[i] > 0 ? n : -n;
    torque_quota_[i] -= static_cast<double>(n);
    pending_torque_[i] -= signed_n;
    theta[i] += static_cast<double>(signed_n) * (kTwoPi / kGyroPulsesPerRev);
  }
  q_sm_to_mci_ = (q_sm_to_mci_ * rotation(theta)).normalized();
}

const ImuOutput& Imu::update(const lgcb::truth_state_t& truth, sim::time_ns t) {
  const Eigen::Vector3d dv_mci(truth.dv_sensed_mci_mps[0], truth.dv_sensed_mci_mps[1], truth.dv_sensed_mci_mps[2]);
  const Eigen::Quaterniond q_body_to_mci(truth.q_body_to_mci[0], truth.q_body_to_mci[1], truth.q_body_to_mci[2],
                                         truth.q_body_to_mci[3]);
  double dt_s = 0.0;
  Eigen::Vector3d ddv_mci = Eigen::Vector3d::Zero();
  if (started_) {
    dt_s = sim::to_seconds(t - t_prev_);
    ddv_mci = dv_mci - dv_prev_mci_;
  } else {
    started_ = true;
    if (mode_ == Mode::caged || mode_ == Mode::coarse_align) {
      // Start with the gimbals where the intended SM puts them; the servos slew from there.
      slaved_ = gimbals_from_q_body_to_sm(q_sm_to_mci_.conjugate() * q_body_to_mci);
      if (!target_commanded_) target_ = (mode_ == Mode::caged) ? GimbalAngles{} : slaved_;
    }
  }
  t_prev_ = t;
  dv_prev_mci_ = dv_mci;

  // Platform first when it is slaved to the vehicle: the SM then turns with the vehicle during
  // the frame, and the increment is resolved at the mid-frame SM orientation (exact to
  // (w dt)^2 / 24 for a steady turn). A stabilised SM turns only by drift and torquing (below
  // 1e-8 rad per frame in operate), so its start-of-frame orientation is used.
  const bool slaved = mode_ == Mode::caged || mode_ == Mode::coarse_align;
  Eigen::Vector3d dv_sm;
  if (slaved) {
    const Eigen::Quaterniond q_start = q_sm_to_mci_;
    slave_gimbals(q_body_to_mci, dt_s);
    out_.gimbals = slaved_;
    dv_sm = q_start.slerp(0.5, q_sm_to_mci_).conjugate() * ddv_mci;
  } else {
    dv_sm = q_sm_to_mci_.conjugate() * ddv_mci;
  }

  // PIPAs: error stages, then the quantizer.
  Eigen::Vector3d dv_meas = apply_accel_errors(errors_, dv_sm, dt_s);
  if (cfg_.faults.pipa_noise_cmps > 0.0 && dt_s > 0.0)
    for (int i = 0; i < 3; ++i) dv_meas[i] += 0.01 * cfg_.faults.pipa_noise_cmps * noise_rng_.normal();
  for (int i = 0; i < 3; ++i) {
    const auto n = static_cast<std::int32_t>(pipa_[i].add(dv_meas[i]));
    out_.pipa_pulses[i] = cfg_.faults.pipa_stuck[static_cast<std::size_t>(i)] ? 0 : n;
  }

  if (!slaved) {
    const Eigen::Vector3d a_sm = dt_s > 0.0 ? Eigen::Vector3d(dv_sm / dt_s) : Eigen::Vector3d::Zero();
    stabilise(a_sm, dt_s);
    out_.gimbals = gimbals_from_q_body_to_sm(q_sm_to_mci_.conjugate() * q_body_to_mci);
  }

  const double m = std::fabs(out_.gimbals.middle_rad);
  out_.gimbal_lock_warning = m >= lock_warning_rad_;
  out_.gimbal_lock = m >= lock_rad_;
  out_.mode = mode_;
  out_.q_sm_to_mci = q_sm_to_mci_;
  out_.t_ns = t;
  return out_;
}

const char* mode_name(Mode m) { return cfg::name_of(m).data(); }

}  // namespace imu
