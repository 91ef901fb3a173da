#include "sim/truth/truth_component.hpp"

namespace sim {

TruthComponent::TruthComponent(bus::Bus& b, const SimConfig& cfg, std::uint64_t seed, time_ns frame_ns,
                               std::int64_t frames, const std::vector<std::string>& commanded)
    : bus_(b), sim_(cfg, seed), frame_ns_(frame_ns), frames_(frames) {
  for (const auto& ch : commanded) {
    const Vehicle v = ch.rfind("CSM", 0) == 0 ? Vehicle::csm : Vehicle::lem;
    commanders_.push_back({v, std::make_unique<Latest<lgcb::effector_cmd_t>>(b, ch)});
  }
  clock_.frame_ns = static_cast<std::int32_t>(frame_ns);
}

bool TruthComponent::ready(std::int64_t frame) const {
  if (frame == 0) return true;
  for (const auto& c : commanders_)
    if (!c.latest->has(frame - 1)) return false;
  return true;
}

void TruthComponent::step(std::int64_t frame) {
  const time_ns t = frame * frame_ns_;
  if (frame > 0 && !impact_) {
    for (const auto& c : commanders_) sim_.command(c.vehicle, c.latest->msg());
    const AdvanceResult r = sim_.advance_to(t);
    impact_ = r.ended;
  }
  clock_.t_ns = t;
  clock_.frame = frame;
  clock_.last = frame + 1 == frames_;
  bus_.publish("FRAME_CLOCK", clock_);
  for (const auto& [v, ch] : {std::pair{Vehicle::lem, "LEM_TRUTH"}, std::pair{Vehicle::csm, "CSM_TRUTH"}}) {
    if (!sim_.has(v)) continue;
    sim_.fill_truth(v, truth_);
    truth_.t_ns = t;
    truth_.frame = frame;
    bus_.publish(ch, truth_);
  }
}

}  // namespace sim
