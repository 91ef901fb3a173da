#include "tools/lgc-bench/crew.hpp"

#include <algorithm>
#include <cmath>

#include "sim/core/units.hpp"

namespace bench {

Crew::Crew(bus::Bus& b, const std::vector<CrewAction>& actions, const sim::MoonProfile& moon, double site_radius_m,
           double landing_tig_s, bool external_keys)
    : bus_(b), clock_(b, "FRAME_CLOCK"), lem_(b, "LEM_TRUTH"), moon_(moon), site_radius_m_(site_radius_m),
      landing_tig_s_(landing_tig_s), dsky_(b, "LEM_DSKY_DISPLAY"), external_keys_(external_keys) {
  for (const CrewAction& a : actions) pending_.push_back({a});
  if (external_keys_) bus_.accept_external("LEM_DSKY_KEYS");
}

bool Crew::cue_seen(const CrewAction& a, const lgcb::truth_state_t& s, double t_s) const {
  switch (a.cue) {
    case CrewCue::time: return t_s >= a.at_s;
    case CrewCue::landing_ignition: return t_s >= landing_tig_s_;
    case CrewCue::weight_below: return s.mass_kg <= a.weight_lb * sim::units::kLbToKg;
    case CrewCue::descent_engine_out: return descent_out_;
    case CrewCue::display: {
      if (!dsky_.has(0)) return false;
      const lgcb::dsky_display_t& d = dsky_.msg();
      const auto two = [](int n) { return std::string{static_cast<char>('0' + n / 10), static_cast<char>('0' + n % 10)}; };
      return d.verb == two(a.verb) && d.noun == two(a.noun) && (!a.flashing || d.flash);
    }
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
      switch (p.action.button) {
        case CrewButton::abort: panel_.abort = true; break;
        case CrewButton::abort_stage: panel_.abort_stage = true; break;
        case CrewButton::keys: {
          std::vector<std::int8_t> codes;
          dsky_key_codes(p.action.keys, codes);  // checked when the scenario was loaded
          keys_out_.insert(keys_out_.end(), codes.begin(), codes.end());
          break;
        }
        case CrewButton::pro: pro_until_s_ = t_s + p.action.pro_hold_s; break;
      }
    }
  }
  // The panel only when the scenario has crew actions: a run keyed only from outside has no one at
  // the abort buttons, and publishes the keys alone (as before the crew took the outside keys).
  if (!pending_.empty()) {
    panel_.t_ns = clock_.msg().t_ns;
    panel_.frame = frame;
    bus_.publish("LEM_PANEL", panel_);
  }
  const bool pro = t_s < pro_until_s_ - 1e-9;
  while (!keys_out_.empty() || pro != pro_sent_) {
    // At most 16 strokes a message (dsky_keys_t); the keyboard takes them one a frame anyway.
    const std::size_t n = std::min<std::size_t>(keys_out_.size(), 16);
    const std::vector<std::int8_t> keys(keys_out_.begin(), keys_out_.begin() + static_cast<std::ptrdiff_t>(n));
    keys_out_.erase(keys_out_.begin(), keys_out_.begin() + static_cast<std::ptrdiff_t>(n));
    pro_sent_ = pro;
    publish_keys(frame, keys, pro || external_pro_);
  }
  if (external_keys_) take_external(frame, pro);
}

void Crew::publish_keys(std::int64_t frame, const std::vector<std::int8_t>& keys, bool pro) {
  lgcb::dsky_keys_t k{};
  k.t_ns = clock_.msg().t_ns;
  k.frame = frame;
  k.seq = ++seq_;
  k.key = keys;
  k.n_keys = static_cast<std::int16_t>(keys.size());
  k.pro = pro;
  bus_.publish("LEM_DSKY_KEYS", k);
}

void Crew::take_external(std::int64_t frame, bool crew_pro) {
  for (const auto& payload : bus_.take_external("LEM_DSKY_KEYS")) {
    // Checked here as any subscriber checks a message; the key codes are the computer's to judge
    // (its adapter refuses a code no key sends, and counts it). Each message stays one message:
    // PRO's edges from outside are messages with no keys.
    if (!bus::checked_decode(external_msg_, payload.data(), static_cast<int>(payload.size())) || external_msg_.n_keys < 0 ||
        external_msg_.n_keys > 16 || static_cast<std::size_t>(external_msg_.n_keys) > external_msg_.key.size()) {
      bus_.count_fault("LEM_DSKY_KEYS", bus::Fault::undecodable);
      continue;
    }
    external_pro_ = external_msg_.pro;
    const std::vector<std::int8_t> keys(external_msg_.key.begin(), external_msg_.key.begin() + external_msg_.n_keys);
    // PRO is held while either holds it: the crew's scripted PRO or the person's.
    publish_keys(frame, keys, external_pro_ || crew_pro);
    ++external_taken_;
  }
}

std::string dsky_key_codes(const std::string& keys, std::vector<std::int8_t>& codes) {
  codes.clear();
  for (const char ch : keys) {
    std::int8_t c = 0;
    switch (ch) {
      case 'V': c = 17; break;
      case 'N': c = 31; break;
      case 'E': c = 28; break;
      case 'R': c = 18; break;
      case 'K': c = 25; break;
      case 'C': c = 30; break;
      case '+': c = 26; break;
      case '-': c = 27; break;
      case '0': c = 16; break;
      default:
        if (ch >= '1' && ch <= '9') {
          c = static_cast<std::int8_t>(ch - '0');
          break;
        }
        {
          std::string why = "'";
          why.push_back(ch);
          return why.append("' is not a DSKY key (V N E R K C + - 0-9)");
        }
    }
    codes.push_back(c);
  }
  return "";
}

}  // namespace bench
