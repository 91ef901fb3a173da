#include "tools/lgc-bench/sequencer.hpp"

#include <algorithm>

namespace bench {

Sequencer::Sequencer(bus::Bus& b, const std::vector<SequenceStep>& steps, sim::time_ns frame_ns)
    : bus_(b), clock_(b, "FRAME_CLOCK"), steps_(steps), frame_ns_(frame_ns) {
  std::stable_sort(steps_.begin(), steps_.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  for (auto* c : {&lem_, &csm_}) {
    c->cmd.descent_throttle = 1.0;
    c->cmd.q_cmd_body_to_mci[0] = 1.0;
  }
  for (const auto& s : steps_) (s.vehicle == SequenceVehicle::csm ? csm_ : lem_).used = true;
}

void Sequencer::step(std::int64_t frame) {
  const sim::time_ns t_frame = frame * frame_ns_;
  lem_.cmd.stage = false;
  csm_.cmd.stage = false;
  // Steps are applied on the frame that contains their time (the AGC's TIME3 resolution).
  while (next_step_ < steps_.size() && sim::from_seconds(steps_[next_step_].t_s) < t_frame + frame_ns_) {
    const SequenceStep& s = steps_[next_step_++];
    lgcb::effector_cmd_t& c = (s.vehicle == SequenceVehicle::csm ? csm_ : lem_).cmd;
    using A = SequenceAction;
    switch (s.action) {
      case A::none: break;
      case A::ascent_engine_on: c.ascent_engine_on = true; break;
      case A::ascent_engine_off: c.ascent_engine_on = false; break;
      case A::descent_engine_on: c.descent_engine_on = true; c.descent_throttle = s.throttle; break;
      case A::descent_engine_off: c.descent_engine_on = false; break;
      case A::sps_on: c.sps_on = true; break;
      case A::sps_off: c.sps_on = false; break;
      case A::rcs: c.rcs_jets = s.rcs_jets; break;
      case A::rcs_off: c.rcs_jets = 0; break;
      case A::stage: c.stage = true; break;
      case A::attitude:
        c.attitude_cmd_valid = true;
        std::copy(s.q_body_to_mci.begin(), s.q_body_to_mci.end(), c.q_cmd_body_to_mci);
        break;
    }
  }
  for (auto* c : {&lem_, &csm_}) {
    if (!c->used) continue;
    c->cmd.t_ns = t_frame;
    c->cmd.frame = frame;
    bus_.publish(c->channel, c->cmd);
  }
}

}  // namespace bench
