// VehicleTruth's effector commands (vehicle_truth.hpp): a command stamped for later waits in a
// short queue; one that takes effect changes engines, throttle, jets and the attitude target, and
// starts a new segment when the forces change.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/truth/vehicle_detail.hpp"
#include "sim/truth/vehicle_truth.hpp"

namespace sim {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using namespace vehicle_detail;

// ---- commands ----------------------------------------------------------------------------

void VehicleTruth::command(const lgcb::effector_cmd_t& cmd, AdvanceResult& events) {
  const time_ns t = std::max(now_ns_, static_cast<time_ns>(cmd.t_ns));
  if (t == now_ns_) {
    apply(cmd, events);
    return;
  }
  int i = 0;
  while (i < n_pending_ && pending_[static_cast<std::size_t>(i)].t_ns < t) ++i;
  if (i < n_pending_ && pending_[static_cast<std::size_t>(i)].t_ns == t) {
    pending_[static_cast<std::size_t>(i)].cmd = cmd;  // a later command for the same time wins
    return;
  }
  if (n_pending_ == kMaxPending)
    throw std::length_error("sim: more than 8 future-stamped effector commands pending");
  for (int k = n_pending_; k > i; --k)
    pending_[static_cast<std::size_t>(k)] = pending_[static_cast<std::size_t>(k - 1)];
  pending_[static_cast<std::size_t>(i)] = Pending{t, cmd};
  ++n_pending_;
}

bool VehicleTruth::same_as_commanded(const lgcb::effector_cmd_t& cmd) const {
  // The bus repeats the same command every frame: recognise it before computing any state.
  const bool lem = which_ == Vehicle::lem;
  if ((lem && cmd.stage && !staged_) ||
      (lem && cmd.ascent_engine_on) != engine_cmd_[static_cast<int>(Engine::ascent)] ||
      (lem && cmd.descent_engine_on) != engine_cmd_[static_cast<int>(Engine::descent)] ||
      (!lem && cmd.sps_on) != engine_cmd_[static_cast<int>(Engine::sps)])
    return false;
  if (lem && std::isfinite(cmd.descent_throttle) && cmd.descent_throttle != throttle_cmd_)
    return false;
  if ((has_rcs_ ? (static_cast<std::uint32_t>(cmd.rcs_jets) & 0xFFFFu) : 0u) != rcs_cmd_)
    return false;
  const Quaterniond q_cmd = from_wxyz(cmd.q_cmd_body_to_mci);
  const bool valid = cmd.attitude_cmd_valid && q_cmd.norm() > 0.5;
  if (valid != attitude_cmd_valid_) return false;
  return !valid || q_cmd.coeffs() == q_cmd_.coeffs();
}

void VehicleTruth::apply(const lgcb::effector_cmd_t& cmd, AdvanceResult& events) {
  if (phase_ == Phase::impacted || same_as_commanded(cmd)) return;
  settle_tanks(now_s_);
  StateVector y = state_now();
  const bool lem = which_ == Vehicle::lem;
  bool changed = false;

  if (lem && cmd.stage && !staged_) {
    // The ascent stage separates: the truth continues with the ascent stage's mass.
    staged_ = true;
    const double jettison = descent_dry_kg_ + tank_kg_[kDescentTank];
    tank_kg_[kDescentTank] = 0.0;
    y[6] -= jettison;
    if (engine_on_[static_cast<int>(Engine::descent)])
      events.add(event(EventKind::engine_off, Engine::descent, 0.0));
    events.add(event(EventKind::staged, Engine::descent, jettison));
    changed = true;
  }

  const std::array<bool, kMainEngines> want{lem && cmd.ascent_engine_on,
                                            lem && cmd.descent_engine_on, !lem && cmd.sps_on};
  const Quaterniond q_now = attitude(now_s_);
  for (int e = 0; e < kMainEngines; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    if (want[ue] == engine_cmd_[ue]) continue;
    engine_cmd_[ue] = want[ue];
    changed = true;
    const EngineModel& m = engines_[ue];
    if (want[ue]) {
      if (m.present && tank_kg_[m.tank] > 0.0 &&
          !(e == static_cast<int>(Engine::descent) && (staged_ || descent_stopped_)))
        events.add(event(EventKind::engine_on, static_cast<Engine>(e)));
    } else if (engine_on_[ue]) {
      // R-446 Fig. 6.17 item 8: thrust-termination uncertainty, an impulse along the thrust
      // axis at cutoff, drawn from this vehicle's own seeded stream.
      double dv = 0.0;
      if (phase_ == Phase::flight && cutoff_sigma_mps_ > 0.0) {
        dv = cutoff_sigma_mps_ * rng_.normal();
        const Vector3d x = q_now * Vector3d::UnitX();
        set_vec(y, 3, vec(y, 3) + dv * x);
        set_vec(y, 7, vec(y, 7) + dv * x);
      }
      events.add(event(EventKind::engine_off, static_cast<Engine>(e), dv));
    }
  }

  if (lem && std::isfinite(cmd.descent_throttle) && cmd.descent_throttle != throttle_cmd_) {
    throttle_cmd_ = cmd.descent_throttle;
    if (engine_on_[static_cast<int>(Engine::descent)]) changed = true;
  }

  const std::uint32_t jets = has_rcs_ ? (static_cast<std::uint32_t>(cmd.rcs_jets) & 0xFFFFu) : 0u;
  if (jets != rcs_cmd_) {
    // A new firing episode (from all jets off): its thrust misalignment (RcsConfig).
    if (rcs_cmd_ == 0 && rcs_misalign_sigma_rad_ > 0.0 && phase_ == Phase::flight) {
      const bool ended = rcs_misalign_end_s_ >= 0.0 && now_s_ > rcs_misalign_end_s_;
      rcs_misalign_rad_[0] = ended ? 0.0 : rcs_misalign_sigma_rad_ * rcs_misalign_rng_.normal();
      rcs_misalign_rad_[1] = ended ? 0.0 : rcs_misalign_sigma_rad_ * rcs_misalign_rng_.normal();
    }
    rcs_cmd_ = jets;
    changed = true;
  }

  Quaterniond q_cmd = from_wxyz(cmd.q_cmd_body_to_mci);
  const bool valid = cmd.attitude_cmd_valid && q_cmd.norm() > 0.5;
  const bool new_target =
      valid && (!attitude_cmd_valid_ || q_cmd.coeffs() != q_cmd_.coeffs());
  if (new_target && !changed && defer_small_step(q_now, q_cmd)) {
    q_cmd_ = q_cmd;  // the truth is there (attitude()); the integrator catches up later
  } else if (new_target || (!valid && attitude_cmd_valid_)) {
    attitude_cmd_valid_ = valid;
    if (valid) q_cmd_ = q_cmd;
    target_interval_s_ = now_s_ - t_last_target_s_;
    t_last_target_s_ = now_s_;
    q_deferred_ = Quaterniond::Identity();  // q_now includes it; the new slew starts there
    if (phase_ == Phase::flight)
      slew_ = valid ? Slew::toward(q_now, q_cmd_, rate_limit_radps_, now_s_)
                    : Slew::hold(q_now, now_s_);
    // The thrust direction now follows a new law: restart unless nothing pushes.
    if (thrusting_) changed = true;
  }

  if (changed) {
    begin_segment(y);
    if (phase_ == Phase::surface && liftoff_time_s() <= now_s_ + kTimeSlack_s) lift_off(events);
  }
}


}  // namespace sim
