#pragma once
// P20's midcourse corrections (lem.lgc.rendezvous.midcourse, R-446 Vol. II 7.2.4.1, Fig. 7.12),
// decided on the LGC's words (midcourse_svc.hpp): after each mark cycle the mark job starts the
// decision, a job of its own below SERVICER's priority (P20SVC: X and the C* rows carried to the
// mark's time, the SVC test on the flight navigator's W, the band and Lambert; about 0.5M MCT,
// counted by the operations). P20's start seeds the C* rows by the direct integration in another
// such job (P20CSTAR, 5.0M MCT at 3000 s to go); until it has, decisions are held. Otherwise the
// 25 nm crossing before the next cycle (Kepler, a bisection) gets a Waitlist task (P20FINAL). A
// correction (job P20MC) points body +X along Delta-V-hat by CALCGA, waits for the CDUs to
// settle, re-solves Delta-V-hat by Lambert on the words, fires the +X jets (channels 5/6) and is
// cut off by a Waitlist task timed in SERVICER's guidance step from the PIPA-measured
// acceleration; the measured change goes into X with C* at the ignition (Fig. 7.11) in a job
// below SERVICER (P20XUPD).
//
// Erasable block:
//   name       words  scale        what
//   MCFLAG     SP     B14          kBits: 1 orienting, 2 burning, 4 cut off, 8 final (25 nm)
//                                  correction scheduled, 16 midcourse phase over, 32 X update due,
//                                  64 a decision's job started (one at a time; MCDLATE counts the
//                                  cycles not decided because the last one had not run yet),
//                                  128 MCACCEL measured by a burn
//   MCCNT      SP     B14          corrections completed
//   MCSKIP     SP     B14          mark cycles skipped while a correction held the attitude
//   MCKIND     SP     B14          the last one's kind (lgc::rendezvous::CorrectionKind: 1 svc, 3 final)
//   MCTIME     DP     B28 cs       its ignition; TIGNMC, TCUTMC the one in progress
//   MCTDEC     DP     B28 cs       its decision time; TDECMC the one in progress
//   DVCMD      DP x3  B7 m/cs      Delta-V-hat (re-solved at ignition), reference axes
//   DVMEAS     DP x3  B7 m/cs      the PIPA-measured change (DELVNAV through REFSMMAT^T)
//   MCRATIO    DP     B7           the last sqrt(DELU / DELV) (word_svc.hpp's, saturated at 127)
//   MCACCEL    DP     B-9 m/cs^2   the +X jets' acceleration: the pad load's guess until a burn has
//                                  measured it (MCFLAG 128), over a whole SERVICER period of
//                                  thrust or, at the cutoff, over the whole burn
// then the decision's block (midcourse_svc.hpp: the target load, RATIO2, MCDELU, MCDELV).
// (allocated always; used with lem.lgc.rendezvous.midcourse.enabled)
// Restart group 6 (from P20's start): restart() orients again, re-sets a burn's cutoff task
// (channels 5/6 are not reset: the jets burn on), the final correction's task, the C* rows'
// seeding if it had not completed and X's update if it was due. A decision lost in a restart is
// made again at the next mark cycle (X and the rows are as the last completed step left them).
#include <algorithm>
#include <cmath>
#include <optional>

#include "lgc/programs/midcourse_burn.hpp"
#include "lgc/programs/midcourse_svc.hpp"
#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/rendezvous_navigation.hpp"
#include "lgc/rendezvous/midcourse.hpp"
#include "lgc/rendezvous/terminal_scales.hpp"
#include "lgc/rendezvous/terminal_word_ops.hpp"

namespace lgc::programs::p20 {

template <class A>
class MidcourseCorrection {
 public:
  static constexpr int kOrient = 1, kBurn = 2, kCut = 4, kFinalDue = 8, kDone = 16, kXUpdate = 32, kDeciding = 64,
                       kAccelMeasured = 128;
  static constexpr int kBusy = kOrient | kBurn | kCut;
  static constexpr int kBits = kBusy | kFinalDue | kDone | kXUpdate | kDeciding | kAccelMeasured;
  using Wt = rv::terminal::Words<A>;

  MidcourseCorrection(P20Common<A>& p, const RendezvousNavigation<A>& nav, const RendezvousConfig& cfg)
      : p_(p), nav_(nav), cfg_(cfg), mcfg_(cfg.midcourse), flag_(alloc("MCFLAG", 1, 14, "")), cnt_(alloc("MCCNT", 1, 14, "")),
        skip_(alloc("MCSKIP", 1, 14, "")), kind_(alloc("MCKIND", 1, 14, "")), time_(alloc("MCTIME", 2, 28, "cs")),
        tdec_last_(alloc("MCTDEC", 2, 28, "cs")), tdec_(alloc("TDECMC", 2, 28, "cs")), tign_(alloc("TIGNMC", 2, 28, "cs")),
        tcut_(alloc("TCUTMC", 2, 28, "cs")), dvcmd_(alloc("DVCMD", 6, 7, "m/cs")), dvmeas_(alloc("DVMEAS", 6, 7, "m/cs")),
        ratio_(alloc("MCRATIO", 2, 7, "")), dcnt_(alloc("MCDCNT", 1, 14, "")), dlate_(alloc("MCDLATE", 1, 14, "")), dtime_(alloc("MCDTIME", 2, 28, "cs")),
        twratio_(alloc("TWRATIO", 2, 7, "")), twapply_(alloc("TWAPPLY", 1, 14, "")), twcsrel_(alloc("TWCSREL", 2, 0, "")),
        accel_(alloc("MCACCEL", 2, -9, "m/cs^2")), twxrel_(alloc("TWXREL", 2, 0, "")), twdvmc_(alloc("TWDVMC", 2, 0, "m/cs")), svc_(p, cfg.midcourse.logic),
        // The pad load's constants on their scales.
        period_cs_(std::llround(p.period_cs())), period_(burn_dt<A>(period_cs_)),
        accel_guess_(A::template q<-9, fx::dim::MPerCs2>(cfg.midcourse.accel_guess_fps2 * kFtToM * 1e-4)),
        cos_repoint_(A::template q<2>(std::cos(cfg.midcourse.repoint_mr * 1e-3))),
        settle_counts_(static_cast<std::int32_t>(cfg.midcourse.settle_mr * 1e-3 / kTwoPi * kCountsPerRev)),
        settle_counts_still_(static_cast<std::int32_t>(5 * cfg.midcourse.settle_mr * 1e-3 / kTwoPi * kCountsPerRev)),
        settle_timeout_cs_(std::llround(cfg.midcourse.settle_timeout_s * 100.0)) {}

  void init(Erasable& e) const {
    set_flags(e, flag_, 0);
    write_sp(e, cnt_, 0.0);
    write_sp(e, skip_, 0.0);
    write_sp(e, kind_, 0.0);
    put_cs(e, time_, -1);
    write_dp(e, ratio_, 0.0);
    write_sp(e, dcnt_, 0.0);
    write_sp(e, dlate_, 0.0);
    write_sp(e, twapply_, 0.0);
    write_dp(e, twdvmc_, -1.0);
    put<A>(e, accel_, accel_guess_);
  }

  bool enabled() const { return mcfg_.enabled; }
  bool busy(const Erasable& e) const { return (flags(e, flag_) & kBusy) != 0; }
  bool burning(const Erasable& e) const { return (flags(e, flag_) & (kBurn | kCut)) != 0; }
  // The terminal phase may start (terminal_thrusting.hpp).
  bool over(const Erasable& e) const {
    const int f = flags(e, flag_);
    return !mcfg_.enabled || ((f & kDone) && !(f & kBusy));
  }
  void note_mark_skipped(Erasable& e) const { write_sp(e, skip_, read_sp(e, skip_) + 1); }
  // The RCS acceleration the burns measured (the terminal phase's mass estimate).
  bool accel_measured(const Erasable& e) const { return (flags(e, flag_) & kAccelMeasured) != 0; }
  typename Wt::Accel accel(const Erasable& e) const { return get<A, -9, fx::dim::MPerCs2>(e, accel_); }

  // P20's start: the target load (the original reference trajectory for C*, T_A, the aim
  // point), X_0 from the navigator's W_0, and the C* rows' seeding job.
  void begin(Context& ctx) {
    Erasable& e = ctx.erasable();
    MidcourseTargetConfig& tc = mcfg_.target;
    if (tc.reference == ReferenceSource::at_start) tc.t_injection_s = read_dp(e, *p_.sv.piptime) / 100.0;
    if (tc.arrival == ArrivalSource::abort) {
      const ErasableVar* tarr = p_.computer().registry().find("TARRABT");
      if (tarr == nullptr) throw std::runtime_error("P20 midcourse: target.arrival abort needs the abort program listed before p20");
      tc.t_arrival_s = read_dp(e, *tarr) / 100.0;
    }
    if (!(tc.t_arrival_s > tc.t_injection_s)) throw std::runtime_error("P20 midcourse: target.t_arrival_s must follow t_injection_s");
    spawn_load(ctx);
    ctx.phase_change(kGroupMidcourse, 1);
  }

  // After the navigation's marks (P20Links::after_marks, in the mark job): the decision
  // (R-446 Fig. 7.12) in a job of its own below SERVICER, on W and the estimate after the marks.
  // One decision at a time: a cycle whose marks come while the last decision's job still waits
  // for the CPU (an overload) is not decided (MCDLATE), so the jobs cannot pile up in the core sets.
  void after_marks(Context& ctx, const MarkedEstimate<A>& m) {
    Erasable& e = ctx.erasable();
    const int f = flags(e, flag_);
    if (f & (kBusy | kFinalDue | kDone)) return;
    if (f & kDeciding) {
      write_sp(e, dlate_, read_sp(e, dlate_) + 1);
      return;
    }
    set_flags(e, flag_, f | kDeciding);
    ctx.novac("P20SVC", mcfg_.decision_priority, [this, m](Context& c2) { return decision_job(c2, m); });
  }

  // In SERVICER's guidance step, while a correction burns: DELVNAV (the counts this navigation
  // used, SM axes) into DVMEAS (reference axes); the cutoff re-timed from the measured
  // acceleration; after the cutoff's reading, the correction is complete. All on the words: the
  // times are whole centiseconds (B28 cs), the burn's rest |DVCMD| - |DVMEAS| over MCACCEL a
  // B17 cs time to go.
  void burn_cycle(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kApplyMct);
    const typename Wt::Vel dv = p_.delvnav_ref(e, read_refsmmat_a<A>(e, *p_.sv.refsmmat));
    const typename Wt::Vel meas = getv<A, 7, fx::dim::MPerCs>(e, dvmeas_) + dv;
    putv<A>(e, dvmeas_, meas);
    const int f = flags(e, flag_);
    const std::int64_t piptime = cs_of(e, *p_.sv.piptime);
    const std::int64_t t_ign = cs_of(e, tign_);
    if (f & kBurn) {
      // The acceleration from a whole period of thrust: one that began at or after the jets'
      // ignition (the first, partial, period reads the jets' start late by the frame and PIPA
      // lags: 0.2-0.3 s here); until then the estimate of the last burn, or the pad load's.
      // The period is judged by PIPTIME against TIGNMC, not by counting guidance steps: a
      // guidance step held behind a higher-priority job (the correction's own ignite step, a
      // mark job) ran after the jets came on, took the period before them for the partial one
      // and measured the partial one as whole (the chain's final correction read 0.660 m/s^2
      // for 0.692, and the terminal phase's mass came out 5 % heavy).
      if (piptime - period_cs_ >= t_ign) {
        put<A>(e, accel_, burn_accel<A>(fx::abval(dv), period_));
        set_flags(e, flag_, f | kAccelMeasured);
      }
      // The rest of Delta-V accrues from PIPTIME, or from the ignition when the jets came on
      // after PIPTIME (this reading holds none of the burn: timed from PIPTIME, a 2.1 fps burn lit
      // 25 cs after it was cut off 25 cs early, 0.3 fps short).
      const std::int64_t t_cut = std::max(piptime, t_ign) + burn_cs(e, fx::abval(mc_.dv) - fx::abval(meas));
      // Re-timed only inside the last period before the cutoff (the next reading would be late).
      if (t_cut <= ctx.time3_tick() + 1)
        cut_off(ctx);
      else if (t_cut < piptime + period_cs_ + 50 && std::abs(t_cut - mc_.t_cut_sched_cs) >= 1)
        schedule_cutoff(ctx, t_cut);
      return;
    }
    // Cut off: the reading after the cutoff (plus a frame for the jets and the PIPAs) holds the tail.
    if (piptime < cs_of(e, tcut_) + 5) return;
    finish_correction(ctx);
  }

  // Restart group 6: a correction in progress, the final correction's task, the C* rows'
  // seeding and X's update.
  Step restart(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    Erasable& e = ctx.erasable();
    const int mf = flags(e, flag_) & ~kDeciding;  // a decision in progress is lost: the next cycle decides
    set_flags(e, flag_, mf);
    if ((!svc_.loaded() || (mcfg_.logic.svc() && !svc_.rows_ready())) && !(mf & kDone)) spawn_load(ctx);
    if (mf & kXUpdate) ctx.novac("P20XUPD", mcfg_.decision_priority, [this](Context& c2) { return x_update_job(c2); });
    if (mf & kOrient) {
      ctx.novac("P20MC", cfg_.priority, [this](Context& c2) { return correction_job(c2); });  // orient again
    } else if (mf & kBurn) {
      // Channels 5/6 are not reset: the jets burn on; only the cutoff task is lost.
      const std::int64_t t_cut = mc_.t_cut_sched_cs;
      mc_.t_cut_sched_cs = -1;
      ++mc_.cut_seq;
      if (t_cut > 0) schedule_cutoff(ctx, t_cut);
    }
    if ((mf & kFinalDue) && final_pending_)
      ctx.waitlist_at(std::max(ctx.time() + sim::from_seconds(0.01), final_t_ns_), "P20FINAL", [this](Context& c2) { final_task(c2); });
    return Step::done();
  }

 private:
  static constexpr int kSettleCheckCs = 50;
  static constexpr int kMaxRepoints = 3;

  struct State {
    lo::Vel<A> dv{};       // Delta-V-hat of the correction in progress (reference axes), B7 m/cs
    rv::CorrectionKind kind = rv::CorrectionKind::none;
    int repoints = 0;
    std::int64_t settle_waited_cs = 0;
    std::int32_t last_worst = -100;
    int cut_seq = 0;
    std::int64_t t_cut_sched_cs = -1;
  };

  // A time word (B28 cs) as its whole centiseconds, and back.
  static std::int64_t cs_of(const Erasable& e, const ErasableVar& v) {
    return rv::terminal::centiseconds(get<A, 28, fx::dim::Cs>(e, v));
  }
  static void put_cs(Erasable& e, const ErasableVar& v, std::int64_t cs) { put<A>(e, v, rv::terminal::time_word<A>(cs)); }
  // The time to burn `rest` (B7 m/cs) at MCACCEL, whole centiseconds (0 when nothing is left).
  std::int64_t burn_cs(const Erasable& e, typename Wt::Speed rest) const { return p20::burn_cs<A>(rest, accel(e)); }

  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit) {
    return p_.computer().registry().allocate(n, words, scale, unit);
  }

  // P20MCLOAD, below SERVICER (P20's start runs in a Waitlist task, which must stay short): the
  // target load, X_0 and, for SVC, the C* rows' seeding (5.0M MCT). Decisions before it
  // completes are held. Restart group 6 starts it again until it has completed.
  void spawn_load(Context& ctx) {
    ctx.novac("P20MCLOAD", mcfg_.decision_priority, [this](Context& c2) {
      mct::charge(kBookkeepingMct);
      if (!svc_.loaded()) {
        load(c2);
      } else if (mcfg_.logic.svc() && !svc_.rows_ready()) {
        const auto t_cs = static_cast<std::int32_t>(c2.time3_tick());
        svc_.seed(c2, t_cs);
        if (twin_) {
          SvcCore<Ref> c = twin_->core;
          if (seed_rows<Ref>(c, twin_->tg, t_cs)) c2.at_completion([this, c](sim::time_ns) { twin_->core = c; });
        }
      }
      return Step::done();
    });
  }

  // The target load (the original reference trajectory for C*, T_A, the aim point) and X_0 from
  // the navigator's W_0.
  void load(Context& ctx) {
    using fx::dim::M;
    using fx::dim::MPerCs;
    Erasable& e = ctx.erasable();
    const MidcourseTargetConfig& tc = mcfg_.target;
    lo::Pos<A> rref0;
    lo::Vel<A> vref0;
    std::int32_t tinj_cs = static_cast<std::int32_t>(std::lround(tc.t_injection_s * 100.0));
    if (tc.reference == ReferenceSource::at_start) {
      // The original reference trajectory for C* (R-446 Fig. 7.13) is the injection the LGC
      // navigated: SERVICER's state (the first cycle after P12's cutoff, or the next).
      tinj_cs = static_cast<std::int32_t>(cs_of(e, *p_.sv.piptime));
      rref0 = fx::rescale<27>(getv<A, 24, M>(e, *p_.sv.rn));
      vref0 = getv<A, 7, MPerCs>(e, *p_.sv.vn);
    } else {
      rref0 = lo::pos_m<A>(tc.r_ref0_mci_m[0], tc.r_ref0_mci_m[1], tc.r_ref0_mci_m[2]);
      vref0 = lo::vel_mps<A>(tc.v_ref0_mci_mps[0], tc.v_ref0_mci_mps[1], tc.v_ref0_mci_mps[2]);
    }
    const auto tarr_cs = static_cast<std::int32_t>(std::lround(tc.t_arrival_s * 100.0));
    const lo::Pos<A> r_aim = tc.aim_point == AimPointSource::given
                                 ? lo::pos_m<A>(tc.r_aim_mci_m[0], tc.r_aim_mci_m[1], tc.r_aim_mci_m[2])
                                 : fx::rescale<27>(p_.csm_words(e, tarr_cs).first);
    const wd::WordNavigator<A>& n = *nav_.navigator();
    svc_.begin(ctx, rref0, vref0, tinj_cs, r_aim, tarr_cs, n, nav_.t_nav_cs(), mcfg_.logic.svc());
    if (cfg_.twin && mcfg_.logic.svc()) {
      // The decision's double twin (bench instrument): the same target load and W_0 as doubles.
      DecisionTwin t;
      t.tg = SvcTarget<Ref>{to_ref(rref0), to_ref(vref0), tinj_cs, tarr_cs, mcfg_.logic.ratio * mcfg_.logic.ratio, p_.mu() * 1e-4};
      t.core.x = wd::x_from_w<Ref>(to_ref(n.root_scaled()), n.scales());
      t.core.t_x_cs = nav_.t_nav_cs();
      t.core.r_x = to_ref(n.r());
      t.core.v_x = to_ref(n.v());
      t.core.loaded = true;
      seed_rows<Ref>(t.core, t.tg, static_cast<std::int32_t>(ctx.time3_tick()));
      ctx.at_completion([this, t](sim::time_ns) { twin_ = t; });
    }
  }

  // The twin's decision on the same words (bench instrument, not charged: RefArith): TWRATIO, the
  // relative difference of the two C*s (TWCSREL) and TWAPPLY (1 the flight applied, 2 the twin
  // would have, 4 the twin was fed), beside MCDCNT / MCDTIME, the flight's tested decisions.
  void twin_decision(Context& ctx, const MarkedEstimate<A>& m) {
    Erasable& e = ctx.erasable();
    const SvcStep<A>& f = svc_.last_step();
    if (!f.tested) return;
    write_sp(e, dcnt_, read_sp(e, dcnt_) + 1);
    write_dp(e, dtime_, static_cast<double>(m.t_cs));
    int bits = f.svc.apply ? 1 : 0;
    if (twin_) {
      // X as both carried it into this step (the last completed step's, at the same time).
      write_dp(e, twxrel_, std::min(x_relative_diff(svc_.core().x, twin_->core.x), 0.99));
      SvcCore<Ref> c = twin_->core;
      const MarkedEstimate<Ref> mr{to_ref(m.w), m.sc, to_ref(m.r), to_ref(m.v), m.t_cs};
      const SvcStep<Ref> t = svc_step<Ref>(c, twin_->tg, mr, reseed_cs());
      ctx.at_completion([this, c](sim::time_ns) { twin_->core = c; });
      if (t.tested) {
        bits |= 4 | (t.svc.apply ? 2 : 0);
        write_dp(e, twratio_, std::min(t.svc.ratio, 127.0));
        double num = 0, den = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            const double cf = A::value(f.cs.m(i, j)) * std::ldexp(1.0, f.cs.exp), ct = t.cs.m(i, j) * std::ldexp(1.0, t.cs.exp);
            num += (cf - ct) * (cf - ct);
            den += ct * ct;
          }
        write_dp(e, twcsrel_, den > 0 ? std::min(std::sqrt(num / den), 0.99) : 0.99);
      }
    }
    write_sp(e, twapply_, bits);
  }

  // The decision job (P20SVC): X and the C* rows to the mark's time, the SVC test (or the
  // schedule), the band and Lambert; else the final range's crossing before the next cycle.
  Step decision_job(Context& ctx, const MarkedEstimate<A>& m) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    set_flags(e, flag_, flags(e, flag_) & ~kDeciding);
    if (flags(e, flag_) & (kBusy | kFinalDue | kDone)) return Step::done();
    if (!svc_.loaded()) return Step::done();  // the target not yet loaded (P20MCLOAD)
    const auto d = svc_.decide(ctx, m, reseed_cs());
    if (mcfg_.logic.svc() && svc_.last_step().tested) put<A>(e, ratio_, d.svc.ratio);
    if (mcfg_.logic.svc()) twin_decision(ctx, m);
    if (d.apply)
      start_correction(ctx, d.kind, d.dv);
    else
      check_final_range(ctx, m.t_cs, m.r, m.v);
    return Step::done();
  }

  std::int32_t reseed_cs() const { return static_cast<std::int32_t>(std::lround(mcfg_.cstar_reseed_s * 100.0)); }

  // The last midcourse correction when the estimated range reaches the final range (25 nm)
  // before the next mark cycle: a Waitlist task at the crossing (Fig. 7.22: at the crossing, not
  // at a mark time).
  void check_final_range(Context& ctx, std::int32_t t_cs, const wd::Pos<A>& r, const wd::Vel<A>& v) {
    Erasable& e = ctx.erasable();
    const auto interval_cs = static_cast<std::int32_t>(std::lround(cfg_.mark_interval_s * 100.0));
    const std::int32_t dtc = svc_.final_range_crossing_cs(e, t_cs, r, v, interval_cs);
    if (dtc <= 0) return;
    set_flags(e, flag_, flags(e, flag_) | kFinalDue);
    const auto t_ns = not_before_next_tick(ctx, static_cast<std::int64_t>(t_cs + dtc));
    final_t_ns_ = t_ns;
    final_pending_ = true;
    ctx.waitlist_at(t_ns, "P20FINAL", [this](Context& c2) { final_task(c2); });
  }

  void final_task(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    ctx.novac("P20FINAL", cfg_.priority, [this](Context& c3) { return final_job(c3); });
  }

  // At the crossing: Lambert from SERVICER's state carried to now.
  Step final_job(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
    const auto [rl, vl] = p_.lem_words(e, t_cs);
    const auto d = svc_.final_correction(e, t_cs, rl, vl);
    final_pending_ = false;
    set_flags(e, flag_, (flags(e, flag_) & ~kFinalDue) | kDone);
    if (d.apply) start_correction(ctx, d.kind, d.dv);
    return Step::done();
  }

  void start_correction(Context& ctx, rv::CorrectionKind kind, const lo::Vel<A>& dv) {
    Erasable& e = ctx.erasable();
    set_flags(e, flag_, flags(e, flag_) | kOrient);
    mc_.kind = kind;
    mc_.dv = dv;
    mc_.repoints = 0;
    putv<A>(e, dvcmd_, dv);
    put_cs(e, tdec_, ctx.time3_tick());
    ctx.novac("P20MC", cfg_.priority, [this](Context& c2) { return correction_job(c2); });
  }

  Step correction_job(Context& ctx) {
    switch (ctx.step()) {
      case 0: return orient(ctx);
      case 1: return settle(ctx);
      default: return ignite(ctx);
    }
  }

  // Step 0: body +X along Delta-V-hat, +Y along minus the LEM's orbit normal, through CALCGA and
  // the IMU CDU error counters (as P12 steers). The thrust's own pointing error is the truth's
  // (sim.lem.rcs.thrust_misalignment_mr).
  Step orient(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto n = fx::unit(fx::cross(getv<A, 24, fx::dim::M>(e, *p_.sv.rn), getv<A, 7, fx::dim::MPerCs>(e, *p_.sv.vn)));
    p_.point_body(ctx, fx::unit(mc_.dv), n, drive_);
    mc_.settle_waited_cs = 0;
    mc_.last_worst = -100;
    return Step::delay(1, kSettleCheckCs);
  }

  // Step 1: settled when every CDU reads within settle_mr of the angle it was driven to.
  Step settle(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(10 * fx::cost_basis::kTwo);
    std::int32_t worst = 0;
    for (int i = 0; i < 3; ++i) {
      const std::int32_t d = wrap_counts(io::cdu_count(e.read(cdu_reg(i))) - get_cdu(e, at(*p_.cduc, i)));
      worst = std::max(worst, std::abs(d));
    }
    const bool still = std::abs(worst - mc_.last_worst) <= 1;
    mc_.last_worst = worst;
    if (worst <= settle_counts_ || (still && worst <= settle_counts_still_)) return Step::next(2);
    mc_.settle_waited_cs += kSettleCheckCs;
    if (mc_.settle_waited_cs < settle_timeout_cs_) return Step::delay(1, kSettleCheckCs);
    set_flags(e, flag_, flags(e, flag_) & ~kOrient);  // not settled: given up
    return Step::done();
  }

  // Step 2: Delta-V-hat again from the state now (Lambert to R_CM(T_A) in T_A - now, Fig. 7.12),
  // re-orient if it turned, else fire the +X jets; the cutoff is a Waitlist task.
  Step ignite(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
    const auto [rl, vl] = p_.lem_words(e, t_cs);
    lo::Vel<A> dv;
    if (svc_.resolve(e, t_cs, rl, vl, dv)) {
      // The turn against the decision's Delta-V-hat: cos(turn) below cos(repoint_mr) re-orients.
      const auto cos_turn = fx::dot(fx::unit(dv), fx::unit(mc_.dv));  // B2
      mc_.dv = dv;
      putv<A>(e, dvcmd_, dv);
      if (twin_) {  // the same Lambert in double on the same words (bench instrument, not charged)
        fx::Vec3<double> dv_twin{};
        const bool ok = svc_.resolve_twin(e, t_cs, to_ref(rl), to_ref(vl), dv_twin);
        const fx::Vec3<double> d = to_ref(dv) - dv_twin;
        write_dp(e, twdvmc_, ok ? std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) : -1.0);
      }
      if (cos_turn < cos_repoint_ && mc_.repoints < kMaxRepoints) {
        ++mc_.repoints;
        return Step::next(0);
      }
    }
    // The jets go on in a Waitlist task: a task runs at its tick, where this step's own length
    // (its Lambert) would put the real start after the time a short burn is timed from.
    ctx.waitlist(1, "P20JETON", [this](Context& c2) { jets_on(c2); });
    return Step::done();
  }

  void jets_on(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(20 * fx::cost_basis::kTwo);
    const std::int64_t t_cs = ctx.time3_tick();
    set_flags(e, flag_, (flags(e, flag_) & ~kOrient) | kBurn);
    put_cs(e, tign_, t_cs);
    putv<A>(e, dvmeas_, typename Wt::Vel{});
    set_jet_mask(ctx, mcfg_.rcs_jets);
    // A burn shorter than a SERVICER period is cut off on MCACCEL as it stands (the last burn's,
    // or the pad load's); longer ones when SERVICER has measured it (one Waitlist task at a time:
    // stale ones pile up otherwise).
    mc_.t_cut_sched_cs = -1;
    const std::int64_t t_guess = t_cs + burn_cs(e, fx::abval(mc_.dv));
    if (t_guess < t_cs + period_cs_) schedule_cutoff(ctx, t_guess);
  }

  void schedule_cutoff(Context& ctx, std::int64_t t_cut_cs) {
    const int seq = ++mc_.cut_seq;
    mc_.t_cut_sched_cs = t_cut_cs;
    ctx.waitlist_at(not_before_next_tick(ctx, t_cut_cs), "P20JETOFF", [this, seq](Context& c2) {
      mct::charge(10 * fx::cost_basis::kTwo);
      if (seq == mc_.cut_seq) cut_off(c2);
    });
  }

  void cut_off(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int f = flags(e, flag_);
    if (!(f & kBurn)) return;
    set_jet_mask(ctx, 0);
    ++mc_.cut_seq;  // any later cutoff task is stale
    put_cs(e, tcut_, ctx.time3_tick());
    set_flags(e, flag_, (f & ~kBurn) | kCut);
  }

  // The correction complete: the burn's measured acceleration, the bookkeeping, and X's update
  // (Fig. 7.11) with the final range's check in a job below SERVICER (P20XUPD).
  void finish_correction(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const std::int64_t t_ign = cs_of(e, tign_);
    // The burn's mean acceleration, its whole measured change over its jets-on time (TIGNMC to
    // TCUTMC, ticks; the jets start and stop a frame after their channel writes, so the two ends
    // cancel): what the terminal phase takes the mass from. A burn shorter than two SERVICER
    // periods has no whole period of thrust to measure in flight, and without this the terminal
    // phase fell back on R-446's 4480 lb (a restart that moved SERVICER's phase made the chain's
    // second correction such a burn).
    const std::int64_t burn = cs_of(e, tcut_) - t_ign;
    if (burn >= 50) {
      put<A>(e, accel_, burn_accel<A>(fx::abval(getv<A, 7, fx::dim::MPerCs>(e, dvmeas_)), burn_dt<A>(burn)));
      set_flags(e, flag_, flags(e, flag_) | kAccelMeasured);
    }
    write_sp(e, cnt_, read_sp(e, cnt_) + 1);
    write_sp(e, kind_, static_cast<double>(static_cast<int>(mc_.kind)));
    put_cs(e, time_, t_ign);
    put_cs(e, tdec_last_, cs_of(e, tdec_));
    int f = flags(e, flag_) & ~kBusy;
    if (!(f & kDone)) {
      f |= kXUpdate;
      ctx.novac("P20XUPD", mcfg_.decision_priority, [this](Context& c2) { return x_update_job(c2); });
    }
    set_flags(e, flag_, f);
  }

  // X after the correction (Fig. 7.11): W (E') and X carried to TIGNMC, C* there; then, unless
  // the final correction is scheduled or made, the final range's crossing from SERVICER's state.
  Step x_update_job(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto t_ign = static_cast<std::int32_t>(cs_of(e, tign_));
    if (const auto* n = nav_.navigator()) {
      wd::WordNavigator<A> at_ign = *n;
      if (t_ign > nav_.t_nav_cs()) at_ign.extrapolate(t_ign - nav_.t_nav_cs());
      const auto dv_meas = getv<A, 7, fx::dim::MPerCs>(e, dvmeas_);
      svc_.correct(ctx, t_ign, at_ign, dv_meas, reseed_cs());
      if (twin_) {
        SvcCore<Ref> c = twin_->core;
        correct_x<Ref>(c, twin_->tg, t_ign, to_ref(at_ign.root_scaled()), at_ign.scales(), to_ref(at_ign.r()),
                       to_ref(at_ign.v()) + to_ref(dv_meas), reseed_cs());
        ctx.at_completion([this, c](sim::time_ns) { twin_->core = c; });
      }
    }
    const int f = flags(e, flag_) & ~kXUpdate;
    set_flags(e, flag_, f);
    if (!(f & (kDone | kFinalDue))) {
      const auto piptime = static_cast<std::int32_t>(cs_of(e, *p_.sv.piptime));
      const auto [rl, vl] = p_.lem_words(e, piptime);
      check_final_range(ctx, piptime, rl, vl);
    }
    return Step::done();
  }

  P20Common<A>& p_;
  const RendezvousNavigation<A>& nav_;
  const RendezvousConfig& cfg_;
  MidcourseExecConfig mcfg_;  // a copy: begin() fills the target's at_start reference
  const ErasableVar &flag_, &cnt_, &skip_, &kind_, &time_, &tdec_last_, &tdec_, &tign_, &tcut_, &dvcmd_, &dvmeas_, &ratio_;
  const ErasableVar &dcnt_, &dlate_, &dtime_, &twratio_, &twapply_, &twcsrel_, &accel_;
  const ErasableVar& twxrel_;  // instrument: X flight - twin entering the last decision (x_relative_diff)
  const ErasableVar& twdvmc_;  // instrument: |Delta-V-hat flight - twin| of the last ignition's Lambert, -1 none
  MidcourseSvc<A> svc_;
  std::int64_t period_cs_;            // SERVICER's period, whole centiseconds
  typename Wt::Dt period_;            // ... as a B17 cs word
  typename Wt::Accel accel_guess_;    // midcourse.accel_guess_fps2
  typename A::template Q<2> cos_repoint_;  // cos(midcourse.repoint_mr)
  std::int32_t settle_counts_;        // midcourse.settle_mr in CDU counts
  std::int32_t settle_counts_still_;  // five times it, for CDUs that have stopped moving
  std::int64_t settle_timeout_cs_;    // midcourse.settle_timeout_s
  State mc_;
  // The decision's double twin (lem.lgc.rendezvous.twin).
  struct DecisionTwin {
    SvcCore<Ref> core;
    SvcTarget<Ref> tg;
  };
  std::optional<DecisionTwin> twin_;
  // The flight X against the twin's, each element over the geometric mean of its two diagonal
  // elements (the twin's): a covariance's relative difference, scale free.
  static double x_relative_diff(const wd::XMat<A>& f, const wd::XMat<Ref>& t) {
    const auto xf = [&](int a, int b) { return A::value(f.x(a, b)) * std::ldexp(1.0, f.e(a) + f.e(b)); };
    const auto xt = [&](int a, int b) { return t.x(a, b) * std::ldexp(1.0, t.e(a) + t.e(b)); };
    double worst = 0;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        const double norm = std::sqrt(std::fabs(xt(a, a) * xt(b, b)));
        if (norm > 0) worst = std::max(worst, std::fabs(xf(a, b) - xt(a, b)) / norm);
      }
    return worst;
  }
  template <class T>
  static fx::Vec3<double> to_ref(const fx::Vec3<T>& v) {
    return {{A::value(v[0]), A::value(v[1]), A::value(v[2])}};
  }
  static rv::WsMat<Ref> to_ref(const rv::WsMat<A>& w) {
    rv::WsMat<Ref> r;
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j) r(i, j) = A::value(w(i, j));
    return r;
  }
  std::int32_t drive_[3] = {0, 0, 0};
  // What the restart re-establishes: the final correction's task.
  sim::time_ns final_t_ns_ = 0;
  bool final_pending_ = false;
};

}  // namespace lgc::programs::p20
