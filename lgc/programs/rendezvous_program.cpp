#include "lgc/programs/rendezvous_program.hpp"
#include "lgc/programs/abort_program.hpp"

#include "lgc/programs/mark_cycle.hpp"
#include "lgc/programs/midcourse_correction.hpp"
#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_navigation.hpp"
#include "lgc/programs/terminal_thrusting.hpp"

namespace lgc::programs {
namespace {

using namespace p20;

// RRFLAG's bits are P20's, the mark cycle's and the navigation's: each declares its own.
template <class A>
constexpr bool rrflag_bits_disjoint() {
  constexpr int a = P20Bits::kAll, b = MarkCycle<A>::kBits, c = RendezvousNavigation<A>::kBits;
  return (a & b) == 0 && (a & c) == 0 && (b & c) == 0;
}
static_assert(rrflag_bits_disjoint<fx::FlightArith>());

// P20 (rendezvous_program.hpp): starts, orchestrates its rooms and answers what they ask of each
// other (P20Links). The mark cycle hands each reading to the navigation; the navigation's marks
// go to the midcourse decision; SERVICER's guidance step runs a correction's burn cycle, the
// navigation's state change and the terminal phase's cycle, in that order.
template <class A>
class P20 final : public RendezvousProgram, private P20Links {
 public:
  P20(Computer& c, Servicer& s, const LgcConfig& cfg)
      : servicer_(s), cfg_(cfg.rendezvous), start_s_(cfg.servicer.start_s), common_(c, cfg.moon.mu_m3ps2, cfg.servicer.period_cs),
        mark_(common_, *this, nav_, cfg_), nav_(common_, *this, cfg_), mc_(common_, nav_, cfg_), term_(common_, cfg_) {
    Erasable& e = c.erasable();
    mark_.init(e);
    set_flags(e, *common_.rrflag, 0);
    nav_.init(e);
    mc_.init(e);
  }

  void start() override {
    Computer& c = common_.computer();
    mark_.install_radarupt();
    c.restart_table().define_job(kGroupMarkCycle, 1,
                                 JobSpec{"P20RSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
    c.phase_change(kGroupMarkCycle, 1);
    if (mc_.enabled())
      c.restart_table().define_job(kGroupMidcourse, 1,
                                   JobSpec{"P20MCRST", kRestartPriority, false, [this](Context& ctx) { return mc_.restart(ctx); }, 0});
    if (term_.enabled())
      c.restart_table().define_job(kGroupTerminal, kPhaseTerminal,
                                   JobSpec{"P20TRRST", kRestartPriority, false, [this](Context& ctx) { return term_.restart(ctx); }, 0});
    if (common_.sv.ascflag != nullptr || common_.sv.abtflag != nullptr) {
      // After P12 (or the abort): the first SERVICER cycle that finds the engine off starts P20.
      c.schedule_task_at(sim::from_seconds(start_s_ + 2.0), "P20WAIT", [this](Context& ctx) { wait_engine_off(ctx); });
    } else {
      c.schedule_task_at(sim::from_seconds(start_s_), "P20START", [this](Context& ctx) { begin(ctx); });
    }
  }

  RendezvousReadout readout() const override {
    const Erasable& e = common_.computer().erasable();
    RendezvousReadout r;
    r.marks = nav_.marks(e);
    r.misses = mark_.misses(e);
    r.rr_searches = mark_.acquisition().searches(e);
    r.rr_losses = mark_.acquisition().losses(e);
    r.rr_reacquisitions = mark_.acquisition().reacquisitions(e);
    r.t_mark_s = nav_.t_mark_s(e);
    r.sigma_pos_m = nav_.sigma_pos_m(e);
    r.sigma_vel_mps = nav_.sigma_vel_mps(e);
    if (const auto* n = nav_.navigator()) {
      const auto s = rv::word::state_si(*n);
      r.bias_rdot_mps = s.bias[0];
      r.bias_beta_rev = s.bias[1];
      r.bias_theta_rev = s.bias[2];
    }
    for (int i = 0; i < 3; ++i) r.last_residual[i] = nav_.last_residual()[i];
    return r;
  }

 private:
  static constexpr int kAscEngineOff = 8;  // P12's ASCFLAG bit

  // ---- P20Links -------------------------------------------------------------------------------
  bool correction_holds_attitude(const Erasable& e) const override { return mc_.busy(e); }
  bool terminal_holds_attitude(const Erasable& e) const override { return term_.holds_attitude(e); }
  bool terminal_started() const override { return term_.started(); }
  void note_mark_skipped(Erasable& e) override { mc_.note_mark_skipped(e); }
  void after_marks(Context& ctx) override { mc_.after_marks(ctx, nav_.template marked<p20::MarkedEstimate<A>>()); }

  void wait_engine_off(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    // With the abort listed, its cutoff (a DOI before it sets P12's ASCFLAG too).
    const bool off = common_.sv.abtflag != nullptr
                         ? (flags(ctx.erasable(), *common_.sv.abtflag) & abort_flag::kEngineOff) != 0
                         : (flags(ctx.erasable(), *common_.sv.ascflag) & kAscEngineOff) != 0;
    if (off) {
      begin(ctx);
      return;
    }
    ctx.waitlist(200, "P20WAIT", [this](Context& c2) { wait_engine_off(c2); });
  }

  // P20's start (R-446 7.2.2): the navigation on SERVICER's state now with (E_LEM)_0, the
  // midcourse decision on the same, the state update path in SERVICER, and the mark cycle on
  // the Waitlist.
  void begin(Context& ctx) {
    mct::charge(20 * fx::cost_basis::kTwo);
    Erasable& e = ctx.erasable();
    set_flags(e, *common_.rrflag, P20Bits::kStarted);
    nav_.begin(e, term_.enabled());
    if (mc_.enabled()) mc_.begin(ctx);
    servicer_.set_guidance([this](Context& c2, int) { return guidance(c2); });
    mark_.begin(ctx);
  }

  // Restart group 5: P20's start if it had not started; else the attitude counters P20 drives
  // (channels 12-14 were reset: the error counters are off and the drives stopped, so their
  // commands are dropped and the next look takes the counters again from the CDUs' readings)
  // and the mark cycle. A state change waiting for SERVICER is whole in erasable and stays.
  Step restart(Context& ctx) {
    mct::charge(kBookkeepingMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *common_.rrflag);
    if (!(f & P20Bits::kStarted)) {
      if (common_.sv.ascflag != nullptr || common_.sv.abtflag != nullptr)
        ctx.waitlist(200, "P20WAIT", [this](Context& c2) { wait_engine_off(c2); });
      else
        ctx.waitlist(1, "P20START", [this](Context& c2) { begin(c2); });
      return Step::done();
    }
    f &= ~P20Bits::kImuOurs;
    for (int i = 0; i < 3; ++i) e.write(static_cast<addr::address_t>(addr::kCduXCmd + i), kPlusZero);
    f = mark_.restart(ctx, f);
    set_flags(e, *common_.rrflag, f);
    return Step::done();
  }

  // SERVICER's guidance step: a correction's burn cycle, the mark cycle's state change, the
  // terminal phase's cycle.
  Step guidance(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(10 * fx::cost_basis::kTwo);
    if (mc_.burning(e)) mc_.burn_cycle(ctx);
    nav_.apply_mark_update(ctx);
    if (term_.enabled()) term_.cycle(ctx, mc_.over(e), RcsAccelerationOn<A>{mc_.accel_measured(e), mc_.accel(e)});
    return Step::done();
  }

  Servicer& servicer_;
  RendezvousConfig cfg_;
  double start_s_;
  // The rooms, in the order their erasable blocks are allocated.
  P20Common<A> common_;
  MarkCycle<A> mark_;
  RendezvousNavigation<A> nav_;
  MidcourseCorrection<A> mc_;
  TerminalThrusting<A> term_;
};

}  // namespace

std::unique_ptr<RendezvousProgram> make_rendezvous_program(Computer& c, Servicer& servicer, const LgcConfig& cfg) {
  if (cfg.rendezvous.arithmetic == Arithmetic::reference) return std::make_unique<P20<fx::RefArith>>(c, servicer, cfg);
  return std::make_unique<P20<fx::FlightArith>>(c, servicer, cfg);
}

}  // namespace lgc::programs
