#include "lgc/lgc_component.hpp"

#include "lgc/programs/pinball.hpp"

#include <algorithm>
#include <stdexcept>

namespace lgc {

LgcComponent::LgcComponent(bus::Bus& b, const LgcConfig& cfg)
    : bus_(b), cfg_(cfg), computer_(cfg.computer), adapter_(b, computer_, cfg.bus), clock_(b, "FRAME_CLOCK"),
      ch_downlink_(cfg.bus.vehicle + "_DOWNLINK"),
      downlink_period_ns_(static_cast<sim::time_ns>(cfg.downlink.period_cs) * 10'000'000) {
  // MODREG: the major mode the DSKY shows (P00 until a program claims it).
  modreg_ = &computer_.registry().allocate("MODREG", 1, 14, "");
  const std::string bad = programs::check_program_list(cfg_.programs);
  if (!bad.empty()) throw std::invalid_argument("programs: " + bad);
  const auto by_v37 = [&](std::string_view name) {
    return std::find(cfg_.dsky.v37.begin(), cfg_.dsky.v37.end(), name) != cfg_.dsky.v37.end();
  };
  for (const auto& name : cfg_.programs) {
    const programs::ProgramEntry& entry = *programs::find_program(name);
    if (by_v37(name)) {
      // Started when the crew keys V37 E nn E (lgc.dsky.v37): PINBALL, listed before, takes the
      // keys and starts it at the release of the job that took the ENTR.
      programs::Pinball* pinball = programs_.find<programs::Pinball>();
      if (pinball == nullptr) throw std::invalid_argument("dsky.v37: list pinball before " + name);
      pinball->add_v37(entry.major_mode, [this, &entry] {
        programs::StartContext ctx{computer_, cfg_, list_, programs_};
        programs_.add(entry.start(ctx));
      });
      continue;
    }
    programs::StartContext ctx{computer_, cfg_, list_, programs_};
    programs_.add(entry.start(ctx));
  }
  // The major mode the DSKY shows: of the programs started, the first in the table's order that
  // has one (P12 before P20: P20 waits for P12's engine off). None: P00; a program started by V37
  // sets it when keyed.
  for (const auto& entry : programs::program_table()) {
    if (entry.major_mode == 0 || by_v37(entry.name)) continue;
    if (std::find(cfg_.programs.begin(), cfg_.programs.end(), entry.name) == cfg_.programs.end()) continue;
    write_sp(computer_.erasable(), *modreg_, static_cast<double>(entry.major_mode));
    break;
  }
  list_.add(computer_.registry(), {"MODREG", "MODREG", 0, false, 1.0, "-"});
  size_downlink_message();
}

void LgcComponent::step(std::int64_t frame) {
  // A scheduled GOJAM takes effect at the start of the frame that contains its time.
  if (next_gojam_ < cfg_.gojam_at_s.size() &&
      clock_.msg().t_ns + clock_.msg().frame_ns > sim::from_seconds(cfg_.gojam_at_s[next_gojam_])) {
    computer_.hardware_restart();
    ++next_gojam_;
  }
  // The monitoring's test fault: the state made wrong at the start of the frame containing at_s.
  if (!state_fault_done_ && cfg_.state_fault.at_s >= 0 &&
      clock_.msg().t_ns + clock_.msg().frame_ns > sim::from_seconds(cfg_.state_fault.at_s)) {
    apply_state_fault();
    state_fault_done_ = true;
  }
  adapter_.step(frame);  // pulses in, run the frame, CDU drive and effectors out
  const lgcb::frame_clock_t& clock = clock_.msg();
  // The running average starts at the first frame, whose CDU steals bring the counters up to
  // the gimbal angles (thousands of increments): the maximum counts from one averaging time on.
  if (clock.t_ns >= sim::from_seconds(cfg_.computer.duty_average_s))
    duty_max_ = std::max(duty_max_, computer_.duty().average());
  if (!cfg_.downlink.enabled) return;
  if (clock.t_ns % downlink_period_ns_ == 0) publish_downlink(clock);
}

// RN, VN (SERVICER's navigated state, read by P20 at each mark) and RLEM, VLEM moved by the
// fault's dr, dv, on their own scales.
void LgcComponent::apply_state_fault() {
  Erasable& e = computer_.erasable();
  const ErasableRegistry& reg = computer_.registry();
  const auto add = [&](const char* name, const std::array<double, 3>& d, double per_unit) {
    const ErasableVar* v = reg.find(name);
    if (v == nullptr) return;
    for (int i = 0; i < 3; ++i) write_dp(e, *v, read_dp(e, *v, i) + d[static_cast<std::size_t>(i)] * per_unit, i);
  };
  add("RN", cfg_.state_fault.dr_m, 1.0);
  add("VN", cfg_.state_fault.dv_mps, 0.01);
  add("RLEM", cfg_.state_fault.dr_m, 1.0);
  add("VLEM", cfg_.state_fault.dv_mps, 0.01);
}

void LgcComponent::publish_downlink(const lgcb::frame_clock_t& clock) {
  const Telemetry t = computer_.telemetry();
  msg_.t_ns = clock.t_ns;
  msg_.frame = clock.frame;
  msg_.erasable_t_ns = clock.t_ns + clock.frame_ns;
  msg_.program = static_cast<std::int32_t>(read_sp(computer_.erasable(), *modreg_));
  msg_.alarm_count = t.alarm_count;
  msg_.last_alarm_code = t.last_alarm_code;
  msg_.last_alarm_t_ns = t.last_alarm_ns;
  const auto& alarms = computer_.alarms();
  const std::size_t n_new = alarms.size() - alarms_sent_;
  msg_.n_new_alarms = static_cast<std::int32_t>(n_new);
  msg_.new_alarm_codes.resize(n_new);
  msg_.new_alarm_t_ns.resize(n_new);
  for (std::size_t i = 0; i < n_new; ++i) {
    msg_.new_alarm_codes[i] = alarms[alarms_sent_ + i].code;
    msg_.new_alarm_t_ns[i] = alarms[alarms_sent_ + i].t_ns;
  }
  alarms_sent_ = alarms.size();
  msg_.restarts_software = t.restarts_software;
  msg_.restarts_hardware = t.restarts_hardware;
  msg_.duty_last = t.duty_last;
  msg_.duty_average = t.duty_average;
  msg_.duty_mean = t.duty_cumulative;
  msg_.duty_max = duty_max_;
  msg_.stolen_mean = t.stolen_cumulative;
  msg_.core_sets_in_use = t.core_sets_in_use;
  msg_.vac_areas_in_use = t.vac_areas_in_use;
  msg_.waitlist_tasks = t.waitlist_tasks;
  if (msg_.names.size() != list_.entries().size()) size_downlink_message();  // a program started by V37 added its words
  for (std::size_t i = 0; i < list_.entries().size(); ++i) msg_.values[i] = list_.value(computer_.erasable(), i);
  // Subscribers of the downlink's type on memq get a copy of it, not a decoding of its bytes,
  // when the two are the same (bus.hpp, publish_exact): the common case, which saves an encode
  // and a decode of its hundred strings a message.
  if (downlink_decodes_to_itself())
    bus_.publish_exact(ch_downlink_, msg_);
  else
    bus_.publish(ch_downlink_, msg_);
}

// What LCM needs to give the message back from its bytes: each variable-length array as long as
// its count, and strings without a NUL (LCM writes a string up to its first).
bool LgcComponent::downlink_decodes_to_itself() const {
  const auto n_alarms = static_cast<std::size_t>(msg_.n_new_alarms);
  const auto n_values = static_cast<std::size_t>(msg_.n_values);
  return names_hold_no_nul_ && msg_.n_new_alarms >= 0 && msg_.n_values >= 0 &&
         msg_.new_alarm_codes.size() == n_alarms && msg_.new_alarm_t_ns.size() == n_alarms &&
         msg_.names.size() == n_values && msg_.values.size() == n_values && msg_.units.size() == n_values;
}

// The downlink message's name and unit columns from the list (once at power-up, again when a
// program started later by V37 adds its words).
void LgcComponent::size_downlink_message() {
  msg_.n_values = static_cast<std::int32_t>(list_.entries().size());
  msg_.names.resize(list_.entries().size());
  msg_.values.resize(list_.entries().size());
  msg_.units.resize(list_.entries().size());
  for (std::size_t i = 0; i < list_.entries().size(); ++i) {
    msg_.names[i] = list_.entries()[i].name;
    msg_.units[i] = list_.entries()[i].unit;
  }
  const auto no_nul = [](const std::string& s) { return s.find('\0') == std::string::npos; };
  names_hold_no_nul_ = std::all_of(msg_.names.begin(), msg_.names.end(), no_nul) &&
                       std::all_of(msg_.units.begin(), msg_.units.end(), no_nul);
}

}  // namespace lgc
