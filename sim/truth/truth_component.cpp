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
  bus_.publish(ch_clock_, clock_);
  // The landing before the truth of its frame: a monitor reading both sees the record first.
  if (sim_.has(Vehicle::lem) && sim_.touchdown_revision(Vehicle::lem) != touchdown_sent_) {
    const Touchdown& td = *sim_.touchdown(Vehicle::lem);
    lgcb::touchdown_t m{};
    m.t_ns = t;
    m.frame = frame;
    m.contact_t_ns = td.t_ns;
    for (std::size_t i = 0; i < 3; ++i) {
      m.r_mci_m[i] = td.r_mci_m[i];
      m.v_mci_mps[i] = td.v_mci_mps[i];
    }
    m.vertical_mps = td.vertical_mps;
    m.horizontal_mps = td.horizontal_mps;
    m.engine_stopped = td.engine_stopped;
    m.engine_stop_t_ns = td.engine_stop_t_ns;
    m.mass_kg = td.mass_kg;
    m.descent_propellant_kg = td.descent_propellant_kg;
    bus_.publish("LEM_TOUCHDOWN", m);
    touchdown_sent_ = sim_.touchdown_revision(Vehicle::lem);
  }
  for (const auto& [v, ch] : {std::pair{Vehicle::lem, &ch_lem_truth_}, std::pair{Vehicle::csm, &ch_csm_truth_}}) {
    if (!sim_.has(v)) continue;
    sim_.fill_truth(v, truth_);
    truth_.t_ns = t;
    truth_.frame = frame;
    bus_.publish(*ch, truth_);
  }
}

}  // namespace sim
