// lgc::Computer's frame (computer.hpp): MCT by MCT through one frame (stolen cycles, interrupts,
// job steps, idling), and how a body's charged MCTs and outputs are released at their emulated
// time. Construction, the bench and program sides and restarts are computer.cpp.
#include <algorithm>
#include <stdexcept>

#include "lgc/exec/computer.hpp"
#include "lgc/exec/computer_detail.hpp"

namespace lgc {

using namespace computer_detail;

// ------------------------------------------------------------------------------------------
// The frame

void Computer::run_frame(sim::time_ns t_start, sim::time_ns frame_ns) {
  const mct_t begin = slot_ceil(t_start);
  const mct_t end = slot_ceil(t_start + frame_ns);
  if (now_ < begin) now_ = begin;  // a gap between frames: nothing ran
  frame_ = FrameAccount{};
  frame_.budget = end - begin;
  if (frame_ns != alpha_frame_ns_) {
    alpha_frame_ns_ = frame_ns;
    duty_.set_alpha(std::min(1.0, sim::to_seconds(frame_ns) / cfg_.duty_average_s));
  }
  start_frame_inputs(t_start, t_start + frame_ns);

  while (now_ < end) {
    while (next_tick_slot_ <= now_) do_tick();
    mct_t limit = std::min(end, next_tick_slot_);

    // Counter increments come first: the hardware takes them between any two instructions.
    if (steal_debt_ > 0) {
      const mct_t n = std::min(steal_debt_, limit - now_);
      steal_debt_ -= n;
      consume(n, Category::kStolen);
      continue;
    }
    // GOJAM does not wait for anything; a software restart (BAILOUT) comes at the end of the
    // job step or interrupt that raised it, so it too finds nothing in progress.
    if (restart_pending_ && (restart_kind_ == RestartKind::kHardware || !active_.on)) {
      perform_restart();
      continue;
    }
    // An interrupt (or a restart) runs to its end; interrupts do not nest.
    if (active_.on) {
      const mct_t n = std::min(active_.remaining_mct, limit - now_);
      active_.remaining_mct -= n;
      consume(n, Category::kInterrupt);
      if (active_.remaining_mct == 0) complete_interrupt();
      continue;
    }
    bool started = false;
    for (int i = 0; i < kInterruptCount; ++i) {
      if (irq_due_[i] <= now_) {
        start_interrupt(static_cast<Interrupt>(i));
        started = true;
        break;
      }
    }
    if (started) continue;

    // Job level, until the next thing that can pre-empt it.
    limit = std::min(limit, next_due_after_now());
    Job* j = exec_.pick();
    if (j == nullptr) {
      frame_.idle += limit - now_;
      now_ = limit;
      continue;
    }
    if (j->seq != last_job_seq_) {
      j->remaining_mct += cfg_.costs.dispatch_mct;
      last_job_seq_ = j->seq;
    }
    if (!j->body_run) j->remaining_mct += run_body_job(*j);
    const mct_t n = std::min(j->remaining_mct, limit - now_);
    j->remaining_mct -= n;
    consume(n, Category::kJob);
    if (j->remaining_mct == 0) complete_job_step(*j);
  }
  duty_.add(frame_);
}

void Computer::start_frame_inputs(sim::time_ns t0, sim::time_ns t1) {
  channels_.clear_events();
  steal_debt_ += pending_steal_;
  pending_steal_ = 0;
  if (radar_pending_) {
    radar_pending_ = false;
    erasable_.write(addr::kRnrad, radar_word_);
    steal_debt_ += cfg_.costs.radar_shift_steal_mct;
    irq_due_[idx(Interrupt::kRadarRupt)] = now_;
  }
  if (key_pending_) {
    key_pending_ = false;
    irq_due_[idx(Interrupt::kKeyRupt1)] = now_;
  }
  if (uplink_pending_) {
    uplink_pending_ = false;
    erasable_.write(addr::kInlink, uplink_word_);
    steal_debt_ += kUplinkShiftSteals;
    irq_due_[idx(Interrupt::kUpRupt)] = now_;
  }
  if ((channels_.read(io::chan::kChan14) & kDriveMask) != 0) drive_counters(t0, t1);  // rare
  if (channels_.test(io::chan::kEnableT6Rupt)) count_time6(t0, t1);
}

// Drive counters: DINC at the drive rate while the channel-14 bit is set; each DINC steals an MCT
// and sends one pulse out. The pulse count per frame is the difference of the rate's integral at
// the frame's ends, so no fraction of a pulse is lost between frames.
void Computer::drive_counters(sim::time_ns t0, sim::time_ns t1) {
  const std::int64_t rate = cfg_.costs.drive_pulses_per_s;
  const std::int64_t budget = floor_div(t1 * rate, sim::kNsPerSecond) - floor_div(t0 * rate, sim::kNsPerSecond);
  for (const auto& d : kDrives) {
    if (!channels_.test(d.enable)) continue;
    const addr::address_t a = io::counter_address(d.counter);
    for (std::int64_t k = 0; k < budget; ++k) {
      const int p = io::dinc(erasable_, a);
      if (p == 0) break;
      drive_out_[static_cast<int>(d.counter)] += p;
      ++steal_debt_;
    }
  }
}

// TIME6 (RCS jet timing): DINC at 1600/s while enabled; reaching zero raises T6RUPT at that
// instant and the hardware drops the enable bit. A program's enable takes effect from the next
// frame (the frame's DINCs are laid out at its start).
void Computer::count_time6(sim::time_ns t0, sim::time_ns t1) {
  for (std::int64_t i = ceil_div(t0, kTime6TickNs); i < ceil_div(t1, kTime6TickNs); ++i) {
    const int p = io::dinc(erasable_, addr::kTime6);
    ++steal_debt_;
    const word_t w = erasable_.read(addr::kTime6);
    if (p != 0 && (w == kPlusZero || w == kMinusZero)) {
      irq_due_[idx(Interrupt::kT6Rupt)] = std::max(now_, slot_ceil(i * kTime6TickNs));
      channels_.set(io::chan::kEnableT6Rupt, false, i * kTime6TickNs);
      return;
    }
  }
}

void Computer::do_tick() {
  ++tick_;
  next_tick_slot_ = slot_ceil((tick_ + 1) * kTickNs);
  mct_t steals = 4;  // TIME1, TIME3, TIME4, TIME5
  if (io::pinc(erasable_, addr::kTime1)) {
    io::pinc(erasable_, addr::kTime2);
    ++steals;
  }
  if (io::pinc(erasable_, addr::kTime3)) irq_due_[idx(Interrupt::kT3Rupt)] = std::min(irq_due_[idx(Interrupt::kT3Rupt)], now_);
  if (io::pinc(erasable_, addr::kTime4) && handlers_[idx(Interrupt::kT4Rupt)]) irq_due_[idx(Interrupt::kT4Rupt)] = now_;
  if (io::pinc(erasable_, addr::kTime5) && handlers_[idx(Interrupt::kT5Rupt)]) irq_due_[idx(Interrupt::kT5Rupt)] = now_;
  if (cfg_.costs.timer_increments_steal) steal_debt_ += steals;
}

void Computer::consume(mct_t n, Category c) {
  now_ += n;
  switch (c) {
    case Category::kStolen: frame_.stolen += n; break;
    case Category::kInterrupt: frame_.interrupt += n; break;
    case Category::kJob: frame_.job += n; break;
  }
}

mct_t Computer::next_due_after_now() const {
  mct_t m = kNever;
  for (mct_t d : irq_due_)
    if (d > now_ && d < m) m = d;
  return m;
}

// ------------------------------------------------------------------------------------------
// Bodies and their release

mct_t Computer::run_body_job(Job& j) {
  j.batch.clear();
  Context ctx(erasable_, channels_, cfg_.costs, j.batch, slot_time(now_), tick_, j.step, j.priority,
              j.vac >= 0 ? vac_base_[j.vac] : -1);
  CycleMeter meter;
  Step s = Step::done();
  {
    JournalGuard guard(erasable_, j.batch.journal);
    mct::Scope scope(meter);
    s = j.fn(ctx);
  }
  j.body_run = true;
  j.ends = s.is_done();
  j.next_step = s.next_step();
  j.delay_cs = j.ends ? 0 : std::min(s.delay_cs(), Waitlist::kMaxDelayCs);
  // Every step costs at least one instruction, which also keeps a job from looping in zero time.
  mct_t cost = std::max<mct_t>(1, meter.used());
  if (j.ends) cost += cfg_.costs.endofjob_mct;
  if (j.delay_cs > 0) cost += cfg_.costs.waitlist_mct;  // DELAYJOB calls WAITLIST
  return cost;
}

mct_t Computer::run_body_task(const TaskFn& fn) {
  if (!fn) return 0;
  Context ctx(erasable_, channels_, cfg_.costs, active_.batch, slot_time(now_), tick_, 0, 0, -1);
  CycleMeter meter;
  {
    JournalGuard guard(erasable_, active_.batch.journal);
    mct::Scope scope(meter);
    fn(ctx);
  }
  return meter.used();
}

bool Computer::apply(EffectBatch& b, Job* owner) {
  const sim::time_ns t = slot_time(now_);
  std::size_t mark = 0;
  for (auto& e : b.effects) {
    erasable_.commit(b.journal, mark, e.journal_mark);
    mark = e.journal_mark;
    switch (e.kind) {
      case Effect::Kind::kChannel: channels_.write_masked(e.channel, e.mask, e.value, t); break;
      case Effect::Kind::kSpawn:
        if (!spawn(std::move(e.job))) return false;
        break;
      case Effect::Kind::kWaitlist:
        // A delay counts from the tick the step completes in (that is when WAITLIST takes effect).
        if (!add_task(e.due_tick >= 0 ? e.due_tick : tick_ + e.number, std::move(e.name), std::move(e.task))) {
          return false;
        }
        break;
      case Effect::Kind::kAlarm: raise_alarm(e.number, false); break;
      case Effect::Kind::kBailout: raise_alarm(e.number, true); return false;
      case Effect::Kind::kCall:
        if (e.call) e.call(t);
        break;
      case Effect::Kind::kPriority:
        if (owner != nullptr) owner->priority = e.number;
        break;
    }
  }
  erasable_.commit(b.journal, mark, b.journal.writes.size());
  return true;
}

void Computer::complete_job_step(Job& j) {
  ++steps_completed_;
  if (!apply(j.batch, &j)) return;  // BAILOUT: the restart drops this job with the rest
  if (j.ends) {
    exec_.end(j);
    return;
  }
  j.step = j.next_step;
  j.body_run = false;
  j.batch.clear();
  if (j.delay_cs > 0) {
    // DELAYJOB: sleep holding the core set; a Waitlist task wakes the job when its time is up.
    // The CPU leaves it, so running it again costs a job switch.
    j.sleeping = true;
    last_job_seq_ = UINT64_MAX;
    const std::uint64_t seq = j.seq;
    add_task(tick_ + j.delay_cs, "DELAYJOB", [this, seq](Context& ctx) {
      ctx.at_completion([this, seq](sim::time_ns) { exec_.wake(seq); });
    });
  }
}

void Computer::start_interrupt(Interrupt irq) {
  irq_due_[idx(irq)] = kNever;
  active_.on = true;
  active_.is_restart = false;
  active_.irq = irq;
  active_.batch.clear();
  const ExecCosts& c = cfg_.costs;
  mct_t cost = c.interrupt_entry_mct;
  switch (irq) {
    case Interrupt::kT3Rupt: {
      cost += c.t3rupt_mct;
      if (waitlist_.due(tick_)) {
        Task t = waitlist_.pop();
        reload_time3();
        cost += run_body_task(t.fn);
      } else {
        reload_time3();
      }
      break;
    }
    case Interrupt::kT4Rupt:
    case Interrupt::kT5Rupt:
      reload_timer(irq);
      cost += c.timer_rupt_mct + run_body_task(handlers_[idx(irq)]);
      break;
    case Interrupt::kRadarRupt: cost += c.radarupt_mct + run_body_task(handlers_[idx(irq)]); break;
    case Interrupt::kKeyRupt1: cost += c.keyrupt_mct + run_body_task(handlers_[idx(irq)]); break;
    default: cost += c.timer_rupt_mct + run_body_task(handlers_[idx(irq)]); break;
  }
  active_.remaining_mct = cost;
}

void Computer::complete_interrupt() {
  if (active_.is_restart) {
    active_.on = false;
    return;
  }
  if (!apply(active_.batch, nullptr)) {
    active_.on = false;
    return;
  }
  // Further tasks due on the same tick run inside the same T3RUPT.
  if (active_.irq == Interrupt::kT3Rupt && waitlist_.due(tick_)) {
    Task t = waitlist_.pop();
    reload_time3();
    active_.batch.clear();
    active_.remaining_mct = cfg_.costs.next_task_mct + run_body_task(t.fn);
    return;
  }
  active_.on = false;
}

}  // namespace lgc
