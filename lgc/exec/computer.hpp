#pragma once
// lgc::Computer: the LGC's CPU time, frame by frame. It owns erasable, the counters and channels,
// the Executive and the Waitlist, and decides, MCT by MCT, what the CPU is doing: a stolen cycle,
// an interrupt (a Waitlist task is one), a job step, a restart, or idling.
//
// The rule that makes outputs honest (docs/lgc-executive.md): a job step's body runs in wall time
// when the Executive dispatches it; what it charged through lgc::mct becomes how many MCTs it
// occupies the emulated CPU, at its priority, behind interrupts and stolen cycles; its outputs
// (erasable writes, channel writes, new jobs and tasks, alarms) are released at the emulated time
// the last of those MCTs ends. The same holds for tasks and interrupt handlers at interrupt level.
//
// Threading: one Computer per thread at a time (lgc::mct::current is thread-local).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lgc/erasable/erasable.hpp"
#include "lgc/erasable/registry.hpp"
#include "lgc/exec/alarms.hpp"
#include "lgc/exec/context.hpp"
#include "lgc/exec/costs.hpp"
#include "lgc/exec/duty.hpp"
#include "lgc/exec/executive.hpp"
#include "lgc/exec/restart.hpp"
#include "lgc/exec/slot_clock.hpp"
#include "lgc/exec/waitlist.hpp"
#include "lgc/io/channels.hpp"
#include "lgc/io/counters.hpp"
#include "sim/core/time.hpp"

namespace lgc {

// In the AGC's priority order (T6RUPT is served first when several are pending).
enum class Interrupt : std::uint8_t {
  kT6Rupt, kT5Rupt, kT3Rupt, kT4Rupt, kKeyRupt1, kKeyRupt2, kUpRupt, kDownRupt, kRadarRupt, kHandRupt,
};
inline constexpr int kInterruptCount = 10;

struct ComputerConfig {
  ExecCosts costs;
  double duty_average_s = 1.0;  // time constant of the running duty-cycle average [s]

  template <class A>
  void visit(A& a) {
    a.child("costs", costs);
    a.field("duty_average_s", duty_average_s, "time constant of the averaged duty cycle [s]");
    a.check(duty_average_s > 0, "must be positive");
  }
};

// One look at the computer's health, for the downlink and the run summary.
struct Telemetry {
  double duty_last = 0;        // last frame's fraction of MCTs used
  double duty_average = 0;     // exponential average (ComputerConfig::duty_average_s)
  double duty_cumulative = 0;  // whole run
  double stolen_cumulative = 0;  // whole run, counter increments only
  int alarm_count = 0;
  int last_alarm_code = 0;     // as the DSKY shows it (1202), 0 if none
  sim::time_ns last_alarm_ns = -1;
  int restarts_software = 0;
  int restarts_hardware = 0;
  int core_sets_in_use = 0;
  int vac_areas_in_use = 0;
  int waitlist_tasks = 0;
};

class Computer {
 public:
  explicit Computer(const ComputerConfig& cfg = {});
  Computer(const Computer&) = delete;
  Computer& operator=(const Computer&) = delete;

  // Advances the CPU through [t_start, t_start + frame_ns). Frames should follow each other;
  // a gap is idle time. Inputs delivered since the previous frame (pulses, radar word, keys)
  // arrive at the frame's start.
  void run_frame(sim::time_ns t_start, sim::time_ns frame_ns = sim::kDefaultFrameNs);

  // ---- bench side: what the real computer's interfaces delivered
  // n counter increments (sign = direction) to a counter: PINC/MINC, or PCDU/MCDU for the CDU
  // counters. Values change now; each increment steals one MCT in the next frame.
  void pulse(io::Counter c, int n);
  void radar_word(std::uint16_t word);  // RNRAD shift-in (steals), then RADARUPT
  void key_code(std::uint16_t code);    // channel 15, then KEYRUPT1
  // INLINK shift-in of one uplink word (its 16 bits, the leading 1 and 15 data bits, one
  // SHINC/SHANC steal each), then UPRUPT. A second word before the frame ran overwrites the first
  // (the uplink's too-fast case): the bench adapter delivers at most one a frame.
  void uplink_word(std::uint16_t word);
  io::Channels& channels() { return channels_; }
  // Pulses the drive counters (CDUXCMD..OPTXCMD, GYROCMD) sent out since the last call.
  std::int32_t take_drive_pulses(io::Counter cmd);
  // GOJAM (a restart commanded from outside: power transient, parity, a test). Happens at the
  // start of the next frame.
  void hardware_restart();

  // ---- program side: setup, or the bench starting a program (as from the DSKY)
  Erasable& erasable() { return erasable_; }
  const Erasable& erasable() const { return erasable_; }
  ErasableRegistry& registry() { return registry_; }
  RestartTable& restart_table() { return restart_table_; }
  void start_job(JobSpec spec);  // alarm and restart as from inside if it cannot get a core set
  void schedule_task(int delay_cs, std::string name, TaskFn fn);
  // Fires on the 10 ms TIME3 tick containing t (at the earliest the next tick).
  void schedule_task_at(sim::time_ns t, std::string name, TaskFn fn);
  void phase_change(int group, int phase);
  // Handler for an interrupt other than T3RUPT (which is the Waitlist). For T4RUPT and T5RUPT,
  // period_cs reloads TIME4/TIME5 at each interrupt (the flown programs did the reload); without a
  // handler those overflows are masked.
  void set_interrupt_handler(Interrupt irq, TaskFn handler, int period_cs = 0);

  // ---- telemetry
  Telemetry telemetry() const;
  const std::vector<AlarmRecord>& alarms() const { return alarms_; }
  const std::vector<RestartRecord>& restart_log() const { return restart_log_; }
  RestartCounts restarts() const { return restart_counts_; }
  const DutyCycle& duty() const { return duty_; }
  const Executive& executive() const { return exec_; }
  const Waitlist& waitlist() const { return waitlist_; }
  const ExecCosts& costs() const { return cfg_.costs; }
  mct_t now_mct() const { return now_; }
  sim::time_ns now() const { return slot_time(now_); }
  std::int64_t time3_tick() const { return tick_; }
  mct_t jobs_completed_steps() const { return steps_completed_; }

 private:
  enum class Category { kStolen, kInterrupt, kJob };
  struct Active {  // the interrupt (or restart) being served; the AGC does not nest them
    bool on = false;
    bool is_restart = false;
    Interrupt irq = Interrupt::kT3Rupt;
    mct_t remaining_mct = 0;
    EffectBatch batch;
  };

  void do_tick();
  void start_frame_inputs(sim::time_ns t0, sim::time_ns t1);
  void drive_counters(sim::time_ns t0, sim::time_ns t1);
  void count_time6(sim::time_ns t0, sim::time_ns t1);
  void consume(mct_t n, Category c);
  mct_t run_body_job(Job& j);
  mct_t run_body_task(const TaskFn& fn);
  bool apply(EffectBatch& b, Job* owner);  // false: BAILOUT (restart pending)
  void start_interrupt(Interrupt irq);
  void complete_interrupt();
  void complete_job_step(Job& j);
  void perform_restart();
  void raise_alarm(int code, bool bailout);
  void reload_time3();
  void reload_timer(Interrupt irq);
  bool add_task(std::int64_t due_tick, std::string name, TaskFn fn);
  bool spawn(JobSpec&& spec);
  mct_t next_due_after_now() const;

  ComputerConfig cfg_;
  Erasable erasable_;
  ErasableRegistry registry_;
  io::Channels channels_;
  Executive exec_;
  Waitlist waitlist_;
  RestartTable restart_table_;
  DutyCycle duty_;

  mct_t now_ = 0;              // the CPU's position: the next slot to be used
  std::int64_t tick_ = -1;     // last TIME3 tick processed (tick k at k * 10 ms)
  mct_t next_tick_slot_ = 0;   // slot of tick_ + 1
  mct_t steal_debt_ = 0;       // stolen cycles not yet taken
  mct_t pending_steal_ = 0;    // increments delivered since the last frame
  std::array<mct_t, kInterruptCount> irq_due_;  // slot at which each interrupt is pending
  std::array<TaskFn, kInterruptCount> handlers_;
  std::array<int, kInterruptCount> periods_cs_{};
  Active active_;
  std::uint64_t last_job_seq_ = UINT64_MAX;  // for the job-switch cost
  FrameAccount frame_;
  sim::time_ns alpha_frame_ns_ = -1;  // frame length the duty average's weight was set for

  bool radar_pending_ = false;
  std::uint16_t radar_word_ = 0;
  bool key_pending_ = false;
  bool uplink_pending_ = false;
  std::uint16_t uplink_word_ = 0;
  std::int32_t drive_out_[io::kCounterCount] = {};
  int vac_base_[Executive::kVacAreas] = {};

  bool restart_pending_ = false;
  RestartKind restart_kind_ = RestartKind::kSoftware;
  int restart_cause_ = 0;

  std::vector<AlarmRecord> alarms_;
  std::vector<RestartRecord> restart_log_;
  RestartCounts restart_counts_;
  mct_t steps_completed_ = 0;
};

}  // namespace lgc
