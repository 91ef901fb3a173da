#include "lgc/exec/computer.hpp"

#include <algorithm>
#include <stdexcept>

#include "lgc/exec/computer_detail.hpp"

// The frame loop and the bodies' release are computer_frame.cpp.
namespace lgc {

using namespace computer_detail;

Computer::Computer(const ComputerConfig& cfg) : cfg_(cfg) {
  irq_due_.fill(kNever);
  // PHASE1..PHASE6 first, so that phase_address() is where the registry put them.
  for (int g = 1; g <= kRestartGroups; ++g) {
    const auto& v = registry_.allocate("PHASE" + std::to_string(g), 1, 14, "phase");
    if (v.address != phase_address(g)) throw std::logic_error("PHASE words are not where phase_address() says");
  }
  for (int i = 0; i < Executive::kVacAreas; ++i) {
    vac_base_[i] = registry_.allocate("VAC" + std::to_string(i + 1), Executive::kVacWords, 0, "").address;
  }
  // The counters, by name. Timers: one count = 1 cs (TIME6: 1/1600 s). CDU counters: 2^15 counts
  // per revolution (two's complement; decode with io::cdu_count). PIPAs: 1 pulse = 1 cm/s.
  registry_.define_fixed("TIME2", addr::kTime2, 1, 14, "cs x 2^14");
  for (int c = 0; c < io::kCounterCount; ++c) {
    const auto counter = static_cast<io::Counter>(c);
    std::string unit = "count";
    int scale = 14;
    if (c <= static_cast<int>(io::Counter::kTime5)) unit = "cs";
    if (counter == io::Counter::kTime6) unit = "1/1600 s";
    if (io::is_cdu_counter(counter)) {
      unit = "rev";
      scale = -1;
    }
    if (counter == io::Counter::kPipaX || counter == io::Counter::kPipaY || counter == io::Counter::kPipaZ) {
      unit = "cm/s";
    }
    registry_.define_fixed(io::counter_name(counter), io::counter_address(counter), 1, scale, unit);
  }
  registry_.define_fixed("RNRAD", addr::kRnrad, 1, 14, "count");
}

// ------------------------------------------------------------------------------------------
// Bench side

void Computer::pulse(io::Counter c, int n) {
  if (n == 0) return;  // most CDU and PIPA inputs of a coasting frame
  const addr::address_t a = io::counter_address(c);
  if (io::is_cdu_counter(c)) {
    // PCDU/MCDU count modulo 2^15; n of them add n.
    erasable_.write(a, static_cast<word_t>((erasable_.read(a) + n) & kWordMask));
  } else {
    io::count_ones_complement(erasable_, a, n);
  }
  // Each pulse is still one unprogrammed sequence: one stolen MCT.
  pending_steal_ += n < 0 ? -n : n;
}

void Computer::radar_word(std::uint16_t word) {
  radar_pending_ = true;
  radar_word_ = static_cast<std::uint16_t>(word & kWordMask);
}

void Computer::uplink_word(std::uint16_t word) {
  uplink_pending_ = true;
  uplink_word_ = static_cast<std::uint16_t>(word & kWordMask);
}

void Computer::key_code(std::uint16_t code) {
  channels_.set_input(io::chan::kKeyboard, static_cast<std::uint16_t>(code & 037));
  key_pending_ = true;
}

std::int32_t Computer::take_drive_pulses(io::Counter cmd) {
  const std::int32_t r = drive_out_[static_cast<int>(cmd)];
  drive_out_[static_cast<int>(cmd)] = 0;
  return r;
}

void Computer::hardware_restart() {
  restart_pending_ = true;
  restart_kind_ = RestartKind::kHardware;
  restart_cause_ = 0;
}

// ------------------------------------------------------------------------------------------
// Program side

void Computer::start_job(JobSpec spec) {
  if (!spec.fn) throw std::invalid_argument("start_job: job '" + spec.name + "' has no body");
  if (spec.priority < 1) throw std::invalid_argument("start_job: job priority must be >= 1");
  spawn(std::move(spec));
}

void Computer::schedule_task(int delay_cs, std::string name, TaskFn fn) {
  if (delay_cs < 1 || delay_cs > Waitlist::kMaxDelayCs) {
    throw std::invalid_argument("schedule_task: delay must be 1..16250 cs (task '" + name + "')");
  }
  add_task(tick_ + delay_cs, std::move(name), std::move(fn));
}

void Computer::schedule_task_at(sim::time_ns t, std::string name, TaskFn fn) {
  add_task(t < 0 ? 0 : t / kTickNs, std::move(name), std::move(fn));
}

void Computer::phase_change(int group, int phase) {
  if (group < 1 || group > kRestartGroups) throw std::invalid_argument("phase_change: group must be 1..6");
  erasable_.set_sp(phase_address(group), sp_raw(phase));
}

void Computer::set_interrupt_handler(Interrupt irq, TaskFn handler, int period_cs) {
  if (irq == Interrupt::kT3Rupt) throw std::invalid_argument("T3RUPT belongs to the Waitlist");
  if (period_cs < 0 || period_cs >= kTimerOverflow) throw std::invalid_argument("timer period out of range");
  handlers_[idx(irq)] = std::move(handler);
  periods_cs_[idx(irq)] = period_cs;
  reload_timer(irq);
}

Telemetry Computer::telemetry() const {
  Telemetry t;
  t.duty_last = duty_.last();
  t.duty_average = duty_.average();
  t.duty_cumulative = duty_.cumulative();
  t.stolen_cumulative = duty_.cumulative_stolen();
  t.alarm_count = static_cast<int>(alarms_.size());
  if (!alarms_.empty()) {
    t.last_alarm_code = alarms_.back().code;
    t.last_alarm_ns = alarms_.back().t_ns;
  }
  t.restarts_software = restart_counts_.software;
  t.restarts_hardware = restart_counts_.hardware;
  t.core_sets_in_use = exec_.core_sets_in_use();
  t.vac_areas_in_use = exec_.vac_areas_in_use();
  t.waitlist_tasks = waitlist_.size();
  return t;
}

// ------------------------------------------------------------------------------------------
// Executive and Waitlist calls, alarms, restarts

bool Computer::spawn(JobSpec&& spec) {
  switch (exec_.create(std::move(spec))) {
    case Executive::Result::kOk: return true;
    case Executive::Result::kNoVacArea: raise_alarm(alarm_code::kNoVacAreas, true); return false;
    case Executive::Result::kNoCoreSet: raise_alarm(alarm_code::kNoCoreSets, true); return false;
  }
  return false;
}

bool Computer::add_task(std::int64_t due_tick, std::string name, TaskFn fn) {
  // Never in the past or on the current tick (TIME3 needs at least one increment to overflow),
  // never beyond the longest delay TIME3 can hold.
  due_tick = std::clamp<std::int64_t>(due_tick, tick_ + 1, tick_ + Waitlist::kMaxDelayCs);
  if (!waitlist_.add(due_tick, std::move(name), std::move(fn))) {
    raise_alarm(alarm_code::kWaitlistFull, true);
    return false;
  }
  reload_time3();
  return true;
}

void Computer::raise_alarm(int code, bool bailout) {
  alarms_.push_back({code, slot_time(now_), bailout});
  if (bailout && !restart_pending_) {
    restart_pending_ = true;
    restart_kind_ = RestartKind::kSoftware;
    restart_cause_ = code;
  }
}

void Computer::reload_time3() {
  if (waitlist_.empty()) return;  // TIME3 keeps counting; its overflow finds nothing to do
  const std::int64_t d = waitlist_.head().due_tick - tick_;
  if (d < 1) {
    // Overdue (T3RUPT was held off past the task's tick): serve it now, and move TIME3's own
    // overflow out of the way until the list is reloaded.
    irq_due_[idx(Interrupt::kT3Rupt)] = std::min(irq_due_[idx(Interrupt::kT3Rupt)], now_);
    erasable_.write(addr::kTime3, sp_raw(kTimerOverflow - Waitlist::kMaxDelayCs));
    return;
  }
  // TIME3 overflows on the d-th increment from here: 16384 - d, plus d.
  erasable_.write(addr::kTime3, sp_raw(static_cast<std::int32_t>(kTimerOverflow - d)));
}

void Computer::reload_timer(Interrupt irq) {
  const int p = periods_cs_[idx(irq)];
  if (p <= 0) return;
  if (irq == Interrupt::kT4Rupt) erasable_.write(addr::kTime4, sp_raw(kTimerOverflow - p));
  if (irq == Interrupt::kT5Rupt) erasable_.write(addr::kTime5, sp_raw(kTimerOverflow - p));
}

void Computer::perform_restart() {
  restart_pending_ = false;
  const sim::time_ns t = slot_time(now_);
  const int jobs = exec_.clear();
  const int tasks = waitlist_.clear();
  irq_due_.fill(kNever);
  active_.batch.clear();
  last_job_seq_ = UINT64_MAX;
  if (restart_kind_ == RestartKind::kHardware) {
    ++restart_counts_.hardware;
    // GOJAM resets the output channels; programs re-establish what they need from their
    // restart groups.
    for (int ch = 011; ch <= 014; ++ch) channels_.write(ch, 0, t);
  } else {
    ++restart_counts_.software;
  }
  restart_log_.push_back({t, restart_kind_, restart_cause_, jobs, tasks});
  reload_timer(Interrupt::kT4Rupt);
  reload_timer(Interrupt::kT5Rupt);

  // Re-enter every active restart group's phase. A failure here is logged but does not restart
  // again (that would loop).
  for (int g = 1; g <= kRestartGroups; ++g) {
    const std::int32_t phase = sp_value(erasable_.read(phase_address(g)));
    if (phase <= 0) continue;
    const RestartAction* a = restart_table_.find(g, phase);
    if (a == nullptr) continue;
    if (a->kind == RestartAction::Kind::kJob) {
      JobSpec spec = a->job;  // a fresh copy of the rope's job: nothing of the lost one survives
      const auto r = exec_.create(std::move(spec));
      if (r == Executive::Result::kNoVacArea) alarms_.push_back({alarm_code::kNoVacAreas, t, false});
      if (r == Executive::Result::kNoCoreSet) alarms_.push_back({alarm_code::kNoCoreSets, t, false});
    } else if (!waitlist_.add(tick_ + a->delay_cs, a->task_name, a->task)) {
      alarms_.push_back({alarm_code::kWaitlistFull, t, false});
    }
  }
  reload_time3();
  restart_kind_ = RestartKind::kSoftware;
  restart_cause_ = 0;
  active_.on = true;
  active_.is_restart = true;
  active_.remaining_mct = cfg_.costs.restart_mct;
}

}  // namespace lgc
