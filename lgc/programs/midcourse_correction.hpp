#pragma once
// P20's midcourse corrections (lem.lgc.rendezvous.midcourse, R-446 Vol. II 7.2.4.1, Fig. 7.12):
// after each mark cycle's marks a shadow Navigator<RefArith> (E and X in double) takes the same
// marks from the same state (MarkSet) and is given the flight navigator's estimate, so that
// Lambert starts from the LGC's own R-hat, V-hat; lgc/rendezvous MidcourseLogic decides (SVC, the
// 180 deg band). Otherwise the 25 nm crossing before the next cycle gets a Waitlist task
// (P20FINAL). A correction (job P20MC) points body +X along Delta-V-hat by CALCGA, waits for the
// CDUs to settle, re-solves Delta-V-hat by Lambert, fires the +X jets (channels 5/6) and is cut
// off by a Waitlist task timed in SERVICER's guidance step from the PIPA-measured acceleration;
// the measured change goes into X with C* (Fig. 7.11, apply_velocity_correction). The shadow's
// E_LEM differs from the flight W only by the fixed-point error. The shadow and the logic are
// held in this object, not restart-protected.
//
// Erasable block:
//   name       words  scale        what
//   MCFLAG     SP     B14          kBits: 1 orienting, 2 burning, 4 cut off, 8 final (25 nm)
//                                  correction scheduled, 16 midcourse phase over
//   MCCNT      SP     B14          corrections completed
//   MCSKIP     SP     B14          mark cycles skipped while a correction held the attitude
//   MCKIND     SP     B14          the last one's kind (lgc::rendezvous::CorrectionKind: 1 svc, 3 final)
//   MCTIME     DP     B28 cs       its ignition; TIGNMC, TCUTMC the one in progress
//   MCTDEC     DP     B28 cs       its decision time; TDECMC the one in progress
//   DVCMD      DP x3  B7 m/cs      Delta-V-hat (re-solved at ignition), reference axes
//   DVMEAS     DP x3  B7 m/cs      the PIPA-measured change (DELVNAV through REFSMMAT^T)
//   MCRATIO    DP     B7           the last sqrt(DELU / DELV)
// (allocated always; used with lem.lgc.rendezvous.midcourse.enabled)
// Restart group 6 (from P20's start): restart() orients again, re-sets a burn's cutoff task
// (channels 5/6 are not reset: the jets burn on) and the final correction's task.
#include <algorithm>
#include <cmath>
#include <optional>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/rendezvous/midcourse.hpp"

namespace lgc::programs::p20 {

template <class A>
class MidcourseCorrection {
 public:
  static constexpr int kOrient = 1, kBurn = 2, kCut = 4, kFinalDue = 8, kDone = 16;
  static constexpr int kBusy = kOrient | kBurn | kCut;
  static constexpr int kBits = kBusy | kFinalDue | kDone;

  MidcourseCorrection(P20Common<A>& p, const RendezvousConfig& cfg)
      : p_(p), cfg_(cfg), mcfg_(cfg.midcourse), flag_(alloc("MCFLAG", 1, 14, "")), cnt_(alloc("MCCNT", 1, 14, "")),
        skip_(alloc("MCSKIP", 1, 14, "")), kind_(alloc("MCKIND", 1, 14, "")), time_(alloc("MCTIME", 2, 28, "cs")),
        tdec_last_(alloc("MCTDEC", 2, 28, "cs")), tdec_(alloc("TDECMC", 2, 28, "cs")), tign_(alloc("TIGNMC", 2, 28, "cs")),
        tcut_(alloc("TCUTMC", 2, 28, "cs")), dvcmd_(alloc("DVCMD", 6, 7, "m/cs")), dvmeas_(alloc("DVMEAS", 6, 7, "m/cs")),
        ratio_(alloc("MCRATIO", 2, 7, "")) {}

  void init(Erasable& e) const {
    set_flags(e, flag_, 0);
    write_sp(e, cnt_, 0.0);
    write_sp(e, skip_, 0.0);
    write_sp(e, kind_, 0.0);
    write_dp(e, time_, -1.0);
    write_dp(e, ratio_, 0.0);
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
  bool accel_measured() const { return mc_.accel_measured; }
  double accel_mps2() const { return mc_.accel_mps2; }

  // P20's start: the reference trajectory for C*, the aim point, the logic and the shadow
  // navigator on SERVICER's state (r, v) with the navigation's (E_LEM)_0 and (E_BIAS)_0 (e9).
  void begin(Context& ctx, const V3& r, const V3& v, const rv::M9<Ref>& e9) {
    Erasable& e = ctx.erasable();
    MidcourseTargetConfig& tc = mcfg_.target;
    if (tc.reference == ReferenceSource::at_start) {
      // The original reference trajectory for C* (R-446 Fig. 7.13) is the injection the LGC
      // navigated: SERVICER's state at P20's start (the first cycle after P12's cutoff).
      tc.t_injection_s = read_dp(e, *p_.sv.piptime) / 100.0;
      tc.r_ref0_mci_m = {r[0], r[1], r[2]};
      tc.v_ref0_mci_mps = {v[0], v[1], v[2]};
    }
    if (tc.arrival == ArrivalSource::abort) {
      const ErasableVar* tarr = p_.computer().registry().find("TARRABT");
      if (tarr == nullptr) throw std::runtime_error("P20 midcourse: target.arrival abort needs the abort program listed before p20");
      tc.t_arrival_s = read_dp(e, *tarr) / 100.0;
    }
    if (!(tc.t_arrival_s > tc.t_injection_s)) throw std::runtime_error("P20 midcourse: target.t_arrival_s must follow t_injection_s");
    mc_.r_aim = tc.aim_point == AimPointSource::given ? V3(tc.r_aim_mci_m[0], tc.r_aim_mci_m[1], tc.r_aim_mci_m[2])
                                        : p_.csm_at(e, tc.t_arrival_s * 100.0).first;
    const rv::MidcourseTarget<Ref> tg{to_vec(V3(tc.r_ref0_mci_m[0], tc.r_ref0_mci_m[1], tc.r_ref0_mci_m[2])),
                                      to_vec(V3(tc.v_ref0_mci_mps[0], tc.v_ref0_mci_mps[1], tc.v_ref0_mci_mps[2])),
                                      tc.t_arrival_s - tc.t_injection_s, to_vec(mc_.r_aim), p_.mu()};
    mc_.ref.emplace(tg);
    mc_.logic.emplace(mcfg_.logic, *mc_.ref);
    rv::M6<Ref> e6;
    rv::M3<Ref> eb;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) e6(a, b) = e9(a, b);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) eb(a, b) = e9(6 + a, 6 + b);
    mc_.nav.emplace(typename rv::Navigator<Ref>::Config{p_.mu(), rv::CovForm::W, 10.0},
                    rv::NavState<Ref>{to_vec(r), to_vec(v), {0, 0, 0}}, e6, eb);
    mc_.t_nav_cs = read_dp(e, *p_.sv.piptime);
    ctx.phase_change(kGroupMidcourse, 1);
  }

  // After the navigation's marks (P20Links::after_marks): the decision (R-446 Fig. 7.12) on E_LEM
  // and X from the shadow navigator, fed the same marks from the same state, then given the
  // flight navigator's estimate.
  void after_marks(Context& ctx, const MarkSet& m, const rv::NavState<Ref>& estimate) {
    Erasable& e = ctx.erasable();
    if (!mc_.logic || (flags(e, flag_) & (kBusy | kFinalDue | kDone))) return;
    mct::charge(mcfg_.double_parts_mct);
    rv::Navigator<Ref>& sh = *mc_.nav;
    if (m.t_mark_cs > mc_.t_nav_cs) sh.extrapolate((m.t_mark_cs - mc_.t_nav_cs) / 100.0);
    mc_.t_nav_cs = m.t_mark_cs;
    sh.set_state(m.s_before);
    sh.mark(rv::Meas::RangeRate, m.rdot_mps, m.var_rdot, m.cm, m.frame, 0);  // the midcourse phase: no range marks
    sh.mark(rv::Meas::Beta, m.beta_rev, m.var_ang, m.cm, m.frame, 1);
    sh.mark(rv::Meas::Theta, m.theta_rev, m.var_ang, m.cm, m.frame, 2);
    sh.set_state(estimate);
    const auto d = mc_.logic->after_marks(m.t_mark_cs / 100.0 - mcfg_.target.t_injection_s, sh);
    write_dp(e, ratio_, std::min(d.svc.ratio, 100.0));
    if (d.apply) {
      start_correction(ctx, d.kind, from_vec(d.dv_mps));
    } else {
      check_final_range(ctx, m.t_mark_cs, estimate, m.cm);
    }
  }

  // In SERVICER's guidance step, while a correction burns: DELVNAV (the counts this navigation
  // used, SM axes) into DVMEAS (reference axes); the cutoff re-timed from the measured
  // acceleration; after the cutoff's reading, the correction is complete.
  void burn_cycle(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kApplyMct);
    const Eigen::Matrix3d refsmmat = read_refsmmat(e, *p_.sv.refsmmat);
    const V3 dv_sm = delvnav_sm(e, *p_.sv.delvnav);
    const V3 meas = read_v(e, dvmeas_) + refsmmat.transpose() * dv_sm;  // m/cs
    write_v(e, dvmeas_, meas);
    const int f = flags(e, flag_);
    const double piptime = read_dp(e, *p_.sv.piptime);
    if (f & kBurn) {
      // The acceleration from a whole period of thrust: one that began at or after the jets'
      // ignition (the first, partial, period reads the jets' start late by the frame and PIPA
      // lags: 0.2-0.3 s here); until then the estimate of the last burn, or the configured one.
      // The period is judged by PIPTIME against TIGNMC, not by counting guidance steps: a
      // guidance step held behind a higher-priority job (the correction's own ignite step, a
      // mark job) ran after the jets came on, took the period before them for the partial one
      // and measured the partial one as whole (the chain's final correction read 0.660 m/s^2
      // for 0.692, and the terminal phase's mass came out 5 % heavy).
      const double period_cs = p_.period_cs();
      if (piptime - period_cs >= read_dp(e, tign_)) {
        mc_.accel_mps2 = dv_sm.norm() * 100.0 / (period_cs / 100.0);
        mc_.accel_measured = true;
      }
      const double accel = mc_.accel_mps2 * 1e-4;  // m/cs per cs
      const double t_cut = piptime + (mc_.dv_mps.norm() / 100.0 - meas.norm()) / accel;
      // Re-timed only inside the last period before the cutoff (the next reading would be late).
      if (t_cut <= static_cast<double>(ctx.time3_tick()) + 1.0)
        cut_off(ctx);
      else if (t_cut < piptime + period_cs + 50.0 && std::fabs(t_cut - mc_.t_cut_sched_cs) >= 1.0)
        schedule_cutoff(ctx, t_cut);
      return;
    }
    // Cut off: the reading after the cutoff (plus a frame for the jets and the PIPAs) holds the tail.
    if (piptime < read_dp(e, tcut_) + 5.0) return;
    finish_correction(ctx, meas * 100.0, piptime);
  }

  // Restart group 6: a correction in progress and the final correction's task.
  Step restart(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    Erasable& e = ctx.erasable();
    const int mf = flags(e, flag_);
    if (mf & kOrient) {
      ctx.novac("P20MC", cfg_.priority, [this](Context& c2) { return correction_job(c2); });  // orient again
    } else if (mf & kBurn) {
      // Channels 5/6 are not reset: the jets burn on; only the cutoff task is lost.
      const double t_cut = mc_.t_cut_sched_cs;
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
    std::optional<rv::Navigator<Ref>> nav;
    double t_nav_cs = 0;
    std::optional<rv::ReferenceTrajectory<Ref>> ref;
    std::optional<rv::MidcourseLogic<Ref>> logic;
    V3 r_aim{0, 0, 0};
    V3 dv_mps{0, 0, 0};    // Delta-V-hat of the correction in progress (reference axes)
    rv::CorrectionKind kind = rv::CorrectionKind::none;
    int repoints = 0;
    double settle_waited_s = 0;
    std::int32_t last_worst = -100;
    double accel_mps2 = 0;         // the RCS acceleration as last measured
    bool accel_measured = false;   // ... from a whole SERVICER period of thrust
    int cut_seq = 0;
    double t_cut_sched_cs = -1;
  };

  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit) {
    return p_.computer().registry().allocate(n, words, scale, unit);
  }

  // The last midcourse correction when the estimated range reaches the final range (25 nm)
  // before the next mark cycle: a Waitlist task at the crossing (Fig. 7.22: at the crossing, not
  // at a mark time).
  void check_final_range(Context& ctx, double t_cs, const rv::NavState<Ref>& s, const rv::CsmState<Ref>& cm) {
    const double dtc = mc_.logic->final_range_crossing_s(cfg_.mark_interval_s, s, cm);
    if (!(dtc > 0)) return;
    Erasable& e = ctx.erasable();
    set_flags(e, flag_, flags(e, flag_) | kFinalDue);
    const auto t_ns = not_before_next_tick(ctx, t_cs + dtc * 100.0);
    final_t_ns_ = t_ns;
    final_pending_ = true;
    ctx.waitlist_at(t_ns, "P20FINAL", [this](Context& c2) { final_task(c2); });
  }

  void final_task(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    ctx.novac("P20FINAL", cfg_.priority, [this](Context& c3) { return final_job(c3); });
  }

  Step final_job(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct + mcfg_.double_parts_mct);
    const double t_cs = static_cast<double>(ctx.time3_tick());
    const auto [rl, vl] = p_.lem_at(e, t_cs);
    rv::Navigator<Ref>& sh = *mc_.nav;
    if (t_cs > mc_.t_nav_cs) sh.extrapolate((t_cs - mc_.t_nav_cs) / 100.0);
    mc_.t_nav_cs = t_cs;
    rv::NavState<Ref> s = sh.state();
    s.r_lem_m = to_vec(rl);
    s.v_lem_mps = to_vec(vl);
    sh.set_state(s);
    const auto d = mc_.logic->final_correction(t_cs / 100.0 - mcfg_.target.t_injection_s, sh);
    final_pending_ = false;
    set_flags(e, flag_, (flags(e, flag_) & ~kFinalDue) | kDone);
    if (d.apply) start_correction(ctx, d.kind, from_vec(d.dv_mps));
    return Step::done();
  }

  void start_correction(Context& ctx, rv::CorrectionKind kind, const V3& dv_mps) {
    Erasable& e = ctx.erasable();
    set_flags(e, flag_, flags(e, flag_) | kOrient);
    mc_.kind = kind;
    mc_.dv_mps = dv_mps;
    mc_.repoints = 0;
    write_v(e, dvcmd_, dv_mps, 0.01);
    write_dp(e, tdec_, static_cast<double>(ctx.time3_tick()));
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
  // (sim.lem.rcs.thrust_misalignment_mr). (Delta-V-hat's unit vector is normalised once more, as
  // it was when the error was added here: the same bits into CALCGA.)
  Step orient(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const V3 rl = read_v(e, *p_.sv.rn), vl = read_v(e, *p_.sv.vn, 100.0);
    const V3 n = rl.cross(vl).normalized();
    const V3 u = mc_.dv_mps.normalized();
    p_.point_body(ctx, u.normalized(), n, drive_);
    mc_.settle_waited_s = 0;
    mc_.last_worst = -100;
    return Step::delay(1, kSettleCheckCs);
  }

  // Step 1: settled when every CDU reads within settle_mr of the angle it was driven to.
  Step settle(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(10 * fx::cost_basis::kTwo);
    const double thr_counts = mcfg_.settle_mr * 1e-3 / kTwoPi * kCountsPerRev;
    std::int32_t worst = 0;
    for (int i = 0; i < 3; ++i) {
      const std::int32_t d = wrap_counts(io::cdu_count(e.read(cdu_reg(i))) - get_cdu(e, at(*p_.cduc, i)));
      worst = std::max(worst, std::abs(d));
    }
    const bool still = std::abs(worst - mc_.last_worst) <= 1;
    mc_.last_worst = worst;
    if (worst <= thr_counts || (still && worst <= 5 * thr_counts)) return Step::next(2);
    mc_.settle_waited_s += kSettleCheckCs / 100.0;
    if (mc_.settle_waited_s < mcfg_.settle_timeout_s) return Step::delay(1, kSettleCheckCs);
    set_flags(e, flag_, flags(e, flag_) & ~kOrient);  // not settled: given up
    return Step::done();
  }

  // Step 2: Delta-V-hat again from the state now (Lambert to R_CM(T_A) in T_A - now, Fig. 7.12),
  // re-orient if it turned, else fire the +X jets; the cutoff is a Waitlist task.
  Step ignite(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct + mcfg_.double_parts_mct / 4);
    const double t_cs = static_cast<double>(ctx.time3_tick());
    const auto [rl, vl] = p_.lem_at(e, t_cs);
    const double t_go = mcfg_.target.t_arrival_s - t_cs / 100.0;
    if (t_go > 1.0) {
      const auto& tg = mc_.ref->target();
      const V3 h = from_vec(tg.r_ref0_m).cross(from_vec(tg.v_ref0_mps)).normalized();
      const auto lc = rv::lambert_correction<Ref>(
          lo::pos_m<Ref>(rl[0], rl[1], rl[2]), lo::vel_mps<Ref>(vl[0], vl[1], vl[2]),
          lo::pos_m<Ref>(mc_.r_aim[0], mc_.r_aim[1], mc_.r_aim[2]), lo::time_s<Ref>(t_go), lo::mu_m3ps2<Ref>(p_.mu()),
          Ref::template v<1>(h[0], h[1], h[2]), mcfg_.logic.project_in_band(),
          Ref::template q<0, fx::dim::Rev>(mcfg_.logic.band_deg / 360.0));
      if (lc.status == lo::Status::ok) {
        const V3 dv(lc.dv[0] * 100.0, lc.dv[1] * 100.0, lc.dv[2] * 100.0);
        const double turn = std::acos(std::clamp(dv.normalized().dot(mc_.dv_mps.normalized()), -1.0, 1.0));
        mc_.dv_mps = dv;
        write_v(e, dvcmd_, dv, 0.01);
        if (turn > mcfg_.repoint_mr * 1e-3 && mc_.repoints < kMaxRepoints) {
          ++mc_.repoints;
          return Step::next(0);
        }
      }
    }
    // The jets go on in a Waitlist task: a task runs at its tick, where this step's own length
    // (its double parts) would put the real start after the time a short burn is timed from.
    ctx.waitlist(1, "P20JETON", [this](Context& c2) { jets_on(c2); });
    return Step::done();
  }

  void jets_on(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(20 * fx::cost_basis::kTwo);
    const double t_cs = static_cast<double>(ctx.time3_tick());
    set_flags(e, flag_, (flags(e, flag_) & ~kOrient) | kBurn);
    write_dp(e, tign_, t_cs);
    write_v(e, dvmeas_, V3::Zero());
    set_jet_mask(ctx, mcfg_.rcs_jets);
    // A burn shorter than a SERVICER period is cut off on the nominal acceleration; longer ones
    // when SERVICER has measured it (one Waitlist task at a time: stale ones pile up otherwise).
    mc_.t_cut_sched_cs = -1;
    if (!(mc_.accel_mps2 > 0)) mc_.accel_mps2 = mcfg_.accel_guess_fps2 * kFtToM;
    const double t_guess = t_cs + mc_.dv_mps.norm() / mc_.accel_mps2 * 100.0;
    if (t_guess < t_cs + p_.period_cs()) schedule_cutoff(ctx, t_guess);
  }

  void schedule_cutoff(Context& ctx, double t_cut_cs) {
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
    write_dp(e, tcut_, static_cast<double>(ctx.time3_tick()));
    set_flags(e, flag_, (f & ~kBurn) | kCut);
  }

  // The correction the IMU measured into the decision's navigator (X, Fig. 7.11; the state is
  // SERVICER's, which integrated the same counts) with C* at the ignition time.
  void finish_correction(Context& ctx, const V3& dv_meas_mps, double piptime_cs) {
    Erasable& e = ctx.erasable();
    mct::charge(mcfg_.double_parts_mct);
    const double t_ign = read_dp(e, tign_);
    // The burn's mean acceleration, its whole measured change over its jets-on time (TIGNMC to
    // TCUTMC, ticks; the jets start and stop a frame after their channel writes, so the two ends
    // cancel): what the terminal phase takes the mass from. A burn shorter than two SERVICER
    // periods has no whole period of thrust to measure in flight, and without this the terminal
    // phase fell back on R-446's 4480 lb (a restart that moved SERVICER's phase made the chain's
    // second correction such a burn).
    const double burn_cs = read_dp(e, tcut_) - t_ign;
    if (burn_cs >= 50.0) {
      mc_.accel_mps2 = dv_meas_mps.norm() / (burn_cs / 100.0);
      mc_.accel_measured = true;
    }
    rv::Navigator<Ref>& sh = *mc_.nav;
    if (t_ign > mc_.t_nav_cs) sh.extrapolate((t_ign - mc_.t_nav_cs) / 100.0);
    mc_.t_nav_cs = t_ign;
    sh.apply_velocity_correction(to_vec(dv_meas_mps), mc_.ref->c_star_at(t_ign / 100.0 - mcfg_.target.t_injection_s));
    write_sp(e, cnt_, read_sp(e, cnt_) + 1);
    write_sp(e, kind_, static_cast<double>(static_cast<int>(mc_.kind)));
    write_dp(e, time_, t_ign);
    write_dp(e, tdec_last_, read_dp(e, tdec_));
    const int f = flags(e, flag_) & ~kBusy;
    set_flags(e, flag_, f);
    if (!(f & (kDone | kFinalDue))) {
      const auto [rl, vl] = p_.lem_at(e, piptime_cs);
      const auto [rc, vc] = p_.csm_at(e, piptime_cs);
      rv::NavState<Ref> s = sh.state();
      s.r_lem_m = to_vec(rl);
      s.v_lem_mps = to_vec(vl);
      check_final_range(ctx, piptime_cs, s, rv::CsmState<Ref>{to_vec(rc), to_vec(vc)});
    }
  }

  P20Common<A>& p_;
  const RendezvousConfig& cfg_;
  MidcourseExecConfig mcfg_;  // a copy: begin() fills the target's at_start reference
  const ErasableVar &flag_, &cnt_, &skip_, &kind_, &time_, &tdec_last_, &tdec_, &tign_, &tcut_, &dvcmd_, &dvmeas_, &ratio_;
  State mc_;
  std::int32_t drive_[3] = {0, 0, 0};
  // What the restart re-establishes: the final correction's task.
  sim::time_ns final_t_ns_ = 0;
  bool final_pending_ = false;
};

}  // namespace lgc::programs::p20
