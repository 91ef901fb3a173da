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
#include <cmath>
#include <cstdint>
#include <optional>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/terminal_phase.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs::p20 {

// What the midcourse corrections measured, for the phase's mass estimate.
struct RcsAcceleration {
  bool measured = false;
  double accel_mps2 = 0;
  int jets = 0;  // the translation jets that produced it
};

template <class A>
class TerminalThrusting {
 public:
  TerminalThrusting(P20Common<A>& p, const RendezvousConfig& cfg) : p_(p), cfg_(cfg) {
    if (cfg_.terminal.enabled) term_.emplace(cfg_.terminal, p.mu(), p.computer().registry());
  }

  bool enabled() const { return term_.has_value(); }
  bool started() const { return term_ && term_->started(); }
  // Orienting or thrusting (TRMFLAG): the phase owns the attitude, the mark cycle waits.
  bool holds_attitude(const Erasable& e) const { return term_ && term_->holds_attitude(e); }

  // In SERVICER's guidance step, every cycle: the start of the phase when the midcourse phase is
  // over and the estimated range is inside the start range; then the terminal program's cycle on
  // the LGC's words, and its commands to the IMU CDUs, the jets and the ascent engine.
  void cycle(Context& ctx, bool midcourse_over, const RcsAcceleration& rcs) {
    if (!term_) return;
    Erasable& e = ctx.erasable();
    const ServicerWords& sv = p_.sv;
    mct::charge(10 * fx::cost_basis::kTwo);
    const double t_cs = read_dp(e, *sv.piptime);
    const V3 rl = read_v(e, *sv.rn), vl = read_v(e, *sv.vn, 100.0);
    const auto [rc, vc] = p_.csm_at(e, t_cs);
    if (!term_->started()) {
      const V3 los = rc - rl;
      const double closing_mps = std::max(-los.dot(vc - vl) / los.norm(), 0.0);
      if (!midcourse_over ||
          los.norm() - cfg_.terminal.lead_s * closing_mps > cfg_.terminal.program.nav.start_range_nm * rv::terminal::kNmToM)
        return;
      p_.take_imu_counters(ctx);
      term_->begin(e, t_cs, mass_kg(rcs));
      ctx.phase_change(kGroupTerminal, kPhaseTerminal);
    }
    mct::charge(cfg_.terminal.double_parts_mct);
    const Eigen::Matrix3d refsmmat = read_refsmmat(e, *sv.refsmmat);
    TerminalCycleIn in;
    in.t_cs = t_cs;
    in.r_lem_m = rl;
    in.v_lem_mps = vl;
    in.r_cm_m = rc;
    in.v_cm_mps = vc;
    in.dv_mps = refsmmat.transpose() * delvnav_sm(e, *sv.delvnav) * 100.0;
    in.body_to_ref = p_.body_to_ref(e, refsmmat);
    const TerminalCycleOut out = term_->cycle(e, in);
    if (out.point) p_.point_body(ctx, out.body_x_ref, out.normal_ref, drive_);
    if (out.ignite) {
      set_jet_mask(ctx, out.jets);
      // The channel writes take effect when this step completes (its cycles run first): that is
      // the ignition.
      ctx.at_completion([this](sim::time_ns t) {
        term_->note_ignition(p_.computer().erasable(), std::floor(sim::to_seconds(t) * 100.0));
      });
      ascent_on_ = out.ascent_engine;
      if (out.ascent_engine) ascent_engine_on(ctx);
    }
    if (out.cutoff) schedule_cutoff(ctx, out.t_cutoff_cs);
  }

  // Restart group 3, phase 2: a thrust period's engine and cutoff.
  Step restart(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    if (!started()) return Step::done();
    if (cut_pending_) {
      if (ascent_on_) ascent_engine_on(ctx);
      schedule_cutoff(ctx, cut_t_cs_);
    } else if (ascent_on_) {
      ascent_engine_on(ctx);
    }
    return Step::done();
  }

  const TerminalPhase* phase() const { return term_ ? &*term_ : nullptr; }

 private:
  // The LEM at 5 nm when nothing better is known (R-446 7.6.2: 4480 lb).
  static constexpr double kDefaultMassLb = 4480.0;

  // The LEM mass at 5 nm: configured, or from the midcourse burns' measured acceleration with the
  // jets' rated thrust (m = n F / a), or R-446's 4480 lb.
  double mass_kg(const RcsAcceleration& rcs) const {
    const TerminalExecConfig& tc = cfg_.terminal;
    if (tc.mass_lb > 0) return tc.mass_lb * rv::terminal::kLbToKg;
    if (rcs.measured && rcs.accel_mps2 > 0) {
      int n = 0;
      for (int m = rcs.jets; m != 0; m &= m - 1) ++n;
      return n * tc.program.engines.rcs_jet_thrust_lbf * rv::terminal::kLbfToN / rcs.accel_mps2;
    }
    return kDefaultMassLb * rv::terminal::kLbToKg;
  }

  static void ascent_engine_on(Context& ctx) {
    ctx.set_channel(io::chan::kEngineOff, false);
    ctx.set_channel(io::chan::kEngineOn, true);
  }

  void schedule_cutoff(Context& ctx, double t_cs) {
    const int seq = ++cut_seq_;
    cut_t_cs_ = t_cs;
    cut_pending_ = true;
    ctx.waitlist_at(not_before_next_tick(ctx, t_cs), "P20TCUT", [this, seq](Context& c2) {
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
  std::optional<TerminalPhase> term_;
  std::int32_t drive_[3] = {0, 0, 0};
  int cut_seq_ = 0;
  // What the restart re-establishes: a thrust period's cutoff and engine.
  double cut_t_cs_ = 0;
  bool cut_pending_ = false, ascent_on_ = false;
};

}  // namespace lgc::programs::p20
