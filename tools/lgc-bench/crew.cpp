#include "tools/lgc-bench/crew.hpp"

#include <cmath>

#include "sim/core/units.hpp"

namespace bench {

Crew::Crew(bus::Bus& b, const std::vector<CrewAction>& actions, const sim::MoonProfile& moon, double site_radius_m,
           double landing_tig_s)
    : bus_(b), clock_(b, "FRAME_CLOCK"), lem_(b, "LEM_TRUTH"), moon_(moon), site_radius_m_(site_radius_m),
      landing_tig_s_(landing_tig_s) {
  for (const CrewAction& a : actions) pending_.push_back({a});
}

bool Crew::cue_seen(const CrewAction& a, const lgcb::truth_state_t& s, double t_s) const {
  switch (a.cue) {
    case CrewCue::time: return t_s >= a.at_s;
    case CrewCue::landing_ignition: return t_s >= landing_tig_s_;
    case CrewCue::weight_below: return s.mass_kg <= a.weight_lb * sim::units::kLbToKg;
    case CrewCue::descent_engine_out: return descent_out_;
    case CrewCue::hover: {
      const double* r = s.r_mci_m;
      const double* v = s.v_mci_mps;
      const double w = moon_.rotation_rate_radps;
      // Velocity relative to the surface: v - w z x r.
      const double vr[3] = {v[0] + w * r[1], v[1] - w * r[0], v[2]};
      const double speed_fps = std::sqrt(vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]) / sim::units::kFtToM;
      const double height_ft = (std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - site_radius_m_) / sim::units::kFtToM;
      return s.phase == 1 && height_ft < a.hover_below_ft && speed_fps < a.hover_speed_fps;
    }
  }
  return false;
}

void Crew::step(std::int64_t frame) {
  const lgcb::truth_state_t& s = lem_.msg();
  const double t_s = sim::to_seconds(clock_.msg().t_ns);
  // The engine out: it was firing and stopped, the LEM still in flight and carrying its stage.
  if (s.descent_engine_on) descent_was_on_ = true;
  if (descent_was_on_ && !s.descent_engine_on && !s.staged && s.phase == 1) descent_out_ = true;
  for (Pending& p : pending_) {
    if (p.pressed) continue;
    if (p.press_at_s < 0.0 && cue_seen(p.action, s, t_s)) p.press_at_s = t_s + p.action.delay_s;
    if (p.press_at_s >= 0.0 && t_s >= p.press_at_s - 1e-9) {
      p.pressed = true;
      (p.action.button == CrewButton::abort ? panel_.abort : panel_.abort_stage) = true;
    }
  }
  panel_.t_ns = clock_.msg().t_ns;
  panel_.frame = frame;
  bus_.publish("LEM_PANEL", panel_);
}

}  // namespace bench
