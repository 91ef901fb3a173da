#pragma once
// P20's terminal thrusting (lem.lgc.rendezvous.terminal, R-446 Vol. II 7.2.4.2, 7.6): after the
// midcourse phase, inside 5 nm (lead_s earlier, at the estimated closing rate), SERVICER's
// guidance step runs the terminal program every cycle (terminal_phase.hpp: TerminalPhase on the
// LGC's words) and this room flies its commands: the attitude through CALCGA and the IMU error
// counters, the jets (channels 5/6), the ascent engine (channel 11) and the cutoffs (a Waitlist
// task, P20TCUT). The phase's navigation changes are the navigation's (rendezvous_navigation.hpp).
//
// Erasable block and flag bits: TerminalPhase's (TRMFLAG and the TRM* words, terminal_phase.hpp;
// allocated with lem.lgc.rendezvous.terminal.enabled). The thrust period's cutoff and engine are
// held in this object.
// Restart group 3 at phase 2 (from the phase's start; P12 has phase 1 and frees the group at its
// cutoff): restart() turns the ascent engine on again (GOJAM reset channel 11) and re-sets the
// cutoff task; the attitude is driven again by the next guidance cycle.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/terminal_phase.hpp"
#include "lgc/programs/terminal_twin.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs::p20 {

// What the midcourse corrections measured (MCACCEL), for the phase's mass estimate.
template <class A>
struct RcsAccelerationOn {
  bool measured = false;
  typename rv::terminal::Words<A>::Accel accel{};  // B-9 m/cs^2, of the jets midcourse.rcs_jets
};

template <class A>
class TerminalThrusting {
 public:
  TerminalThrusting(P20Common<A>& p, const RendezvousConfig& cfg)
      : p_(p), cfg_(cfg), mu_(lo::mu_m3ps2<A>(p.mu())),
        lead_(A::template q<17, fx::dim::Cs>(cfg.terminal.lead_s * 100.0)),
        start_range_(A::template q<24, fx::dim::M>(cfg.terminal.program.nav.start_range_nm * rv::terminal::kNmToM)),
        rcs_thrust_(A::template q<2, rv::terminal::ThrustDim>(jet_count(cfg.midcourse.rcs_jets) *
                                                               cfg.terminal.program.engines.rcs_jet_thrust_lbf *
                                                               rv::terminal::kLbfToN * 1e-4)) {
    if (cfg_.terminal.enabled) {
      TerminalExecConfig tc = cfg_.terminal;
      tc.program.mu_m3ps2 = p.mu();
      term_.emplace(tc, p.computer().registry());
      if (cfg.twin) twin_.emplace(tc, p.computer().registry());
    }
  }

  bool enabled() const { return term_.has_value(); }
  bool started() const { return term_ && term_->started(); }
  // Orienting or thrusting (TRMFLAG): the phase owns the attitude, the mark cycle waits.
  bool holds_attitude(const Erasable& e) const { return term_ && term_->holds_attitude(e); }

  // In SERVICER's guidance step, every cycle: the start of the phase when the midcourse phase is
  // over and the estimated range is inside the start range; then the terminal program's cycle on
  // the LGC's words, and its commands to the IMU CDUs, the jets and the ascent engine.
  void cycle(Context& ctx, bool midcourse_over, const RcsAccelerationOn<A>& rcs) {
    if (!term_) return;
    // The instrument TRMMCT: what this cycle counts, from here to its end.
    const mct_t mct_before = mct::current != nullptr ? mct::current->used() : 0;
    struct NoteMct {
      TerminalThrusting& self;
      Erasable& e;
      mct_t before;
      ~NoteMct() {
        if (self.term_->started() && mct::current != nullptr) self.term_->note_cycle_mct(e, mct::current->used() - before);
      }
    } note{*this, ctx.erasable(), mct_before};
    namespace dim = fx::dim;
    using W = rv::terminal::Words<A>;
    Erasable& e = ctx.erasable();
    const ServicerWords& sv = p_.sv;
    mct::charge(10 * fx::cost_basis::kTwo);
    const typename W::Time t = get<A, 28, dim::Cs>(e, *sv.piptime);
    const typename W::Pos rl = getv<A, 24, dim::M>(e, *sv.rn);
    const typename W::Vel vl = getv<A, 7, dim::MPerCs>(e, *sv.vn);
    // The passive vehicle at PIPTIME: in the LGC the CSM ephemeris, RCSM, VCSM at TCSM by the
    // LGC's Kepler; in the CMC's retrieval (set_target) the LEM's estimate, the roles swapped.
    lo::KeplerResult<A> kep;  // status bad_input until set
    if (target_) {
      kep.status = target_(e, t, kep.r, kep.v) ? lo::Status::ok : lo::Status::bad_input;
    } else {
      kep = lo::kepler<A>(getv<A, 27, dim::M>(e, *sv.rcsm), fx::rescale<7>(getv<A, 5, dim::MPerCs>(e, *sv.vcsm)),
                          t - get<A, 28, dim::Cs>(e, *sv.tcsm), mu_);
    }
    if (kep.status != lo::Status::ok) return;  // no ephemeris this cycle: the phase waits
    if (!term_->started()) {
      // Start lead_s before the estimated range reaches the start range at the estimated closing
      // rate (B24 m here: the relative scale B16 holds only the phase's own ranges).
      if (!midcourse_over) return;
      const typename W::Pos los = fx::rescale<24>(kep.r) - rl;
      const auto range = fx::abval(los);                                    // B24 m
      auto closing = -fx::dot(fx::unit(los), kep.v - vl);                   // B8 m/cs
      if (closing < decltype(closing){}) closing = decltype(closing){};
      const auto lead = fx::rescale<24>(lead_ * closing);                   // B25 -> B24 m
      if (range - lead > start_range_) return;
      p_.take_imu_counters(ctx);
      const typename W::Mass m0 = mass(e, rcs);
      term_->begin(e, t, m0);
      if (twin_) twin_->begin(e, A::value(m0));
      ctx.phase_change(kGroupTerminal, kPhaseTerminal);
    }
    TerminalCycleIn<A> in;
    in.t = t;
    in.r_lem = rl;
    in.v_lem = vl;
    in.r_cm = kep.r;
    in.v_cm = kep.v;
    in.refsmmat = read_refsmmat_a<A>(e, *sv.refsmmat);
    in.dv = p_.delvnav_ref(e, in.refsmmat);
    for (int i = 0; i < 3; ++i) in.cdu[i] = cdu_angle_word<A>(e, i);
    const TerminalCycleOut<A> out = term_->cycle(e, in);
    if (twin_ && out.ran)
      twin_->cycle(e, out.program_in, out.program_out, A::value(out.mass_before),
                   [&](rv::terminal::ThrusterKind k) { return term_->thrust_axis_ref(k, in); });
    // Between thrust points the program holds the braking attitude; with set_coast_attitude(false)
    // (the CMC's retrieval, whose radar cannot see along the braking axis) the coast leaves the
    // attitude to the tracking.
    if (out.point && (coast_attitude_ || out.program_out.mode != rv::terminal::Mode::coast))
      p_.point_body(ctx, out.body_x_ref, out.normal_ref, drive_);
    if (out.ignite && out.ignite_ahead) {
      schedule_ignition(ctx, rv::terminal::centiseconds(out.t_ignition), out.jets, out.ascent_engine);
    } else if (out.ignite) {
      set_jet_mask(ctx, out.jets);
      // The channel writes take effect when this step completes (its cycles run first): that is
      // the ignition.
      ctx.at_completion([this](sim::time_ns tn) { term_->note_ignition(p_.computer().erasable(), tn / 10'000'000); });
      ascent_on_ = out.ascent_engine;
      if (out.ascent_engine) ascent_engine_on(ctx);
    }
    if (out.cutoff) schedule_cutoff(ctx, rv::terminal::centiseconds(out.t_cutoff));
  }

  // Restart group 3, phase 2: a thrust period's engine and cutoff.
  Step restart(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    if (!started()) return Step::done();
    if (ign_pending_) {
      schedule_ignition(ctx, ign_t_cs_, ign_jets_, ign_ascent_);
    } else if (cut_pending_) {
      if (ascent_on_) ascent_engine_on(ctx);
      schedule_cutoff(ctx, cut_t_cs_);
    } else if (ascent_on_) {
      ascent_engine_on(ctx);
    }
    return Step::done();
  }

  const TerminalPhase<A>* phase() const { return term_ ? &*term_ : nullptr; }

  // The passive vehicle's state at PIPTIME t (B27 m, B7 m/cs; false: none this cycle), replacing
  // the CSM ephemeris: the CMC's retrieval (R-446 9.3.2) flies the phase with the CSM active (RN,
  // VN its own, SERVICER's) and the LEM passive, its estimate from the monitoring navigation.
  using TargetFn = std::function<bool(const Erasable&, const typename rv::terminal::Words<A>::Time&,
                                      typename rv::terminal::Words<A>::OrbitPos&, typename rv::terminal::Words<A>::Vel&)>;
  void set_target(TargetFn fn) { target_ = std::move(fn); }
  // Whether the coast between thrust points holds the braking attitude (default, P20) or not.
  void set_coast_attitude(bool on) { coast_attitude_ = on; }
  // The active vehicle's mass at the phase's start read from the computer's own estimate, in
  // place of the configured or measured one: the CMC's retrieval reads RTMASS, which the rocket
  // equation has carried through the burns before the phase (cmc_retrieval_program.cpp).
  using MassFn = std::function<typename rv::terminal::Words<A>::Mass(const Erasable&)>;
  void set_mass_source(MassFn fn) { mass_source_ = std::move(fn); }

 private:
  // The LEM at 5 nm when nothing better is known (R-446 7.6.2: 4480 lb).
  static constexpr auto kDefaultMassLb = 4480.0;

  // The mass at 5 nm: the computer's own estimate where one is kept (set_mass_source), else
  // configured, or from the midcourse burns' measured acceleration with the jets' rated thrust
  // (m = n F / a), or R-446's 4480 lb.
  typename rv::terminal::Words<A>::Mass mass(const Erasable& e, const RcsAccelerationOn<A>& rcs) const {
    if (mass_source_) return mass_source_(e);
    const TerminalExecConfig& tc = cfg_.terminal;
    if (tc.mass_lb > 0) return A::template q<16, fx::dim::Kg>(tc.mass_lb * rv::terminal::kLbToKg);
    if (rcs.measured && rcs.accel > typename rv::terminal::Words<A>::Accel{}) return lo::detail::div<16>(rcs_thrust_, rcs.accel);
    return A::template q<16, fx::dim::Kg>(kDefaultMassLb * rv::terminal::kLbToKg);
  }

  static void ascent_engine_on(Context& ctx) {
    ctx.set_channel(io::chan::kEngineOff, false);
    ctx.set_channel(io::chan::kEngineOn, true);
  }

  // A thrust point found a cycle ahead (BurnConfig::thrust_point_ahead): the thruster lit at its
  // PIPTIME by a Waitlist task (P20TIG), or at once if a restart has let that time pass.
  void schedule_ignition(Context& ctx, std::int64_t t_cs, int jets, bool ascent) {
    const int seq = ++ign_seq_;
    ign_t_cs_ = t_cs;
    ign_jets_ = jets;
    ign_ascent_ = ascent;
    ign_pending_ = true;
    const sim::time_ns at_ns = std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(t_cs) * 10'000'000);
    ctx.waitlist_at(at_ns, "P20TIG", [this, seq](Context& c2) {
      mct::charge(10 * fx::cost_basis::kTwo);
      if (seq != ign_seq_ || !ign_pending_) return;
      ign_pending_ = false;
      set_jet_mask(c2, ign_jets_);
      ascent_on_ = ign_ascent_;
      if (ign_ascent_) ascent_engine_on(c2);
      term_->note_ignition(p_.computer().erasable(), c2.time() / 10'000'000);
    });
  }

  void schedule_cutoff(Context& ctx, std::int64_t t_cs) {
    const int seq = ++cut_seq_;
    cut_t_cs_ = t_cs;
    cut_pending_ = true;
    const sim::time_ns at_ns = std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(t_cs) * 10'000'000);
    ctx.waitlist_at(at_ns, "P20TCUT", [this, seq](Context& c2) {
      mct::charge(10 * fx::cost_basis::kTwo);
      if (seq == cut_seq_) all_thrust_off(c2);
    });
  }

  void all_thrust_off(Context& ctx) {
    cut_pending_ = false;
    ascent_on_ = false;
    set_jet_mask(ctx, 0);
    if (ctx.channels().test(io::chan::kEngineOn)) {
      ctx.set_channel(io::chan::kEngineOn, false);
      ctx.set_channel(io::chan::kEngineOff, true);
    }
  }

  P20Common<A>& p_;
  const RendezvousConfig& cfg_;
  std::optional<TerminalPhase<A>> term_;
  std::optional<TerminalTwin<A>> twin_;  // lem.lgc.rendezvous.twin: the bench's double twin
  TargetFn target_;                      // set_target: the passive vehicle other than the CSM ephemeris
  bool coast_attitude_ = true;           // set_coast_attitude
  MassFn mass_source_;                   // set_mass_source: the computer's own mass estimate
  lo::Mu<A> mu_;
  typename A::template Q<17, fx::dim::Cs> lead_;
  typename A::template Q<24, fx::dim::M> start_range_;
  // The rated thrust of the midcourse corrections' jets (the pad load), kg m/cs^2: with their
  // measured acceleration, the mass at 5 nm (m = n F / a).
  typename rv::terminal::Words<A>::Thrust rcs_thrust_;
  static int jet_count(int mask) {
    int n = 0;
    for (int m = mask; m != 0; m &= m - 1) ++n;
    return n;
  }
  std::int32_t drive_[3] = {0, 0, 0};
  int cut_seq_ = 0;
  // What the restart re-establishes: a thrust period's cutoff and engine.
  std::int64_t cut_t_cs_ = 0;
  bool cut_pending_ = false, ascent_on_ = false;
  // ... and an ignition set ahead, not yet lit.
  int ign_seq_ = 0, ign_jets_ = 0;
  std::int64_t ign_t_cs_ = 0;
  bool ign_pending_ = false, ign_ascent_ = false;
};

}  // namespace lgc::programs::p20
