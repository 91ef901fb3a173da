// The CSM's own aim point of program `cmc_retrieval` (R-446 9.3.2 Fig. 9.9: "the CSM primary G&N
// system determined a new aim point (D) by the technique described in Sections 5.4 and 8.2";
// 9.3.3.1 Fig. 9.11; cmc_retrieval_program.hpp, "The CSM's own aim point", and its restart group
// 6): the RTAIM search lead_s before t1 (cmc_retrieval_aim.hpp's 8.2 search with the roles
// swapped), Delta V1 scheduled on the burn room (cmc_retrieval_program.cpp), its restarts, and
// RTRETGT, the midcourse target re-begun on the search's D and T_A.
#include "lgc/programs/cmc_retrieval_room.hpp"

namespace lgc::programs::retrieval_room {

// At start: the restart points, and the search lead_s before Delta V1's time.
void Retrieval::start_aim_point() {
  RestartTable& rt = c_.restart_table();
  rt.define_job(kGroupAim, kPhaseSearch, JobSpec{"RTAIM", acfg_.priority, false, [this](Context& ctx) { return aim_job(ctx); }, 0});
  rt.define_job(kGroupAim, kPhaseAimBurn, JobSpec{"RTAIMRB", p20::kRestartPriority, false, [this](Context& ctx) { return restart_aim_burn(ctx); }, 0});
  rt.define_job(kGroupAim, kPhaseAimSps, JobSpec{"RTAIMRS", p20::kRestartPriority, false, [this](Context& ctx) { return restart_aim_sps(ctx); }, 0});
  rt.define_job(kGroupAim, kPhaseRetarget, JobSpec{"RTRETGT", cfg_.midcourse.decision_priority, false, [this](Context& ctx) { return retarget(ctx); }, 0});
  // Phase 1 from the start: a restart before the search's time waits for it again (aim_job).
  c_.phase_change(kGroupAim, kPhaseSearch);
  c_.schedule_task_at(std::min(t_search(), kHopNs), "RTAIMW", [this](Context& ctx) { wait_for_search(ctx); });
}

void Retrieval::wait_for_search(Context& ctx) {
  hop(ctx, t_search(), "RTAIMW", [this](Context& c2) {
    set_flags(c2.erasable(), *flag_, flags(c2.erasable(), *flag_) | kAimSearch);
    c2.novac("RTAIM", acfg_.priority, [this](Context& c3) { return aim_job(c3); });
  });
}

// RTAIM: step 0 the problem at t1 from the words and the first of Fig. 5.7's walks; step 1 the
// mirror walk, the lower Delta V_T kept and stored (cmc_backup_targeting's sequence). On the
// flight words the trials charge the CMC's cycles; the reference runs the same search in double.
Step Retrieval::aim_job(Context& ctx) {
  mct::charge(kBookkeepingMct);
  if (ctx.step() == 0 && ctx.time() + sim::from_seconds(0.005) < t_search()) {  // restarted before its time
    ctx.waitlist_at(std::min(t_search(), ctx.time() + kHopNs), "RTAIMW", [this](Context& c2) { wait_for_search(c2); });
    return Step::done();
  }
  if (acfg_.arithmetic == Arithmetic::reference) return aim_step<R>(ctx, prob_ref_, best_ref_);
  return aim_step<A>(ctx, prob_flt_, best_flt_);
}

template <class T>
Step Retrieval::aim_step(Context& ctx, std::optional<lt::AbortAimProblem<T>>& prob, lt::AbortAimOutcome<T>& best) {
  Erasable& m = ctx.erasable();
  if (ctx.step() == 0) {
    prob = retrieval_aim::problem<T>(m, aw_, acfg_, mu_m3ps2_, aim_t1_cs());
    if (!prob) return aim_failed(ctx, retrieval_aim_alarm::kNoEstimate);
    best = retrieval_aim::walk<T>(*prob, acfg_, 0);
    trials_ = best.trials;
    return Step::next(1);
  }
  if (acfg_.mirror_family) {
    const lt::AbortAimOutcome<T> o = retrieval_aim::walk<T>(*prob, acfg_, 1);
    trials_ += o.trials;
    if (retrieval_aim::found<T>(o) && (!retrieval_aim::found<T>(best) || o.aim.dvt < best.aim.dvt)) best = o;
  }
  if (!retrieval_aim::found<T>(best)) return aim_failed(ctx, retrieval_aim_alarm::kNoAimPoint);
  retrieval_aim::store<T>(m, aw_, best, aim_t1_cs(), trials_);
  // The search's end as the CMC's cycles have it (the step's completion, after its occupancy).
  ctx.at_completion([this](sim::time_ns t) { write_dp(e(), *adone_, static_cast<double>(t / 10'000'000)); });
  ctx.phase_change(kGroupAim, kPhaseAimBurn);
  schedule_aim_burn(ctx);
  return Step::done();
}

Step Retrieval::aim_failed(Context& ctx, int code) {
  Erasable& m = ctx.erasable();
  set_flags(m, *flag_, (flags(m, *flag_) & ~kAimSearch) | kAimFailed);
  ctx.alarm(code);
  ctx.phase_change(kGroupAim, 0);
  return Step::done();
}

// Delta V1 as the burn's Delta-V (the burn room's sign: minus the LEM's, so the LEM's sense is
// -Delta V1), its ignition not before t1, the attitude taken orient_lead_s before it.
void Retrieval::schedule_aim_burn(Context& ctx) {
  const sim::time_ns t_orient = sim::from_seconds(acfg_.t_ignition_s - acfg_.orient_lead_s);
  const auto go = [this](Context& c2) {
    Erasable& m = c2.erasable();
    mct::charge(20 * cb::kTwo);
    burn_dv_ = getv<A, 7, fx::dim::MPerCs>(m, *aw_.dv1);
    putv<A>(m, *dvcmd_, burn_dv_);
    repoints_ = 0;
    t_not_before_cs_ = aim_t1_cs();
    set_flags(m, *flag_, (flags(m, *flag_) & ~(kAimSearch | kDeciding)) | kAimBurn | kOrienting | kHold);
    c2.novac("RTBURN", rcfg_.burn_priority, [this](Context& c3) { return burn_job(c3); });
  };
  if (ctx.time() + sim::from_seconds(0.005) >= t_orient) {
    ctx.waitlist(1, "RTAIMO", go);  // the search ended late: orient now
    return;
  }
  ctx.waitlist_at(std::min(t_orient, ctx.time() + kHopNs), "RTAIMO", [this, t_orient, go](Context& c2) { hop(c2, t_orient, "RTAIMO", go); });
}

// Restart with Delta V1 pending (oriented or not): the burn job and its waits are lost; the
// attitude is given back and the burn scheduled again from its words (RTADV1, t1).
Step Retrieval::restart_aim_burn(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag_, flags(m, *flag_) & ~(kOrienting | kHold | kAimBurn));
  hand_back(m);
  schedule_aim_burn(ctx);
  return Step::done();
}

// Restart with the SPS on: the cutoff task is lost, so the SPS is cut off now and the burn
// finished as measured (a short Delta V1 is the midcourse logic's to correct).
Step Retrieval::restart_aim_sps(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  ctx.set_channel(io::chan::kEngineOn, false);
  ctx.set_channel(io::chan::kEngineOff, true);
  // What was burned is kept (RTADVM, the mass estimate); the rest is burned again: the burn
  // scheduled as Delta V1 pending, its Lambert to D from the state then giving what remains.
  const lo::Vel<A> part = getv<A, 7, fx::dim::MPerCs>(m, *dvmeas_);
  putv<A>(m, *advm_, getv<A, 7, fx::dim::MPerCs>(m, *advm_) + part);
  const W::Mass m0 = get<A, 16, fx::dim::Kg>(m, *mass_);
  put<A>(m, *mass_, m0 - rv::terminal::propellant_for<A>(m0, fx::abval(part), sps_.v_e));
  putv<A>(m, *dvmeas_, W::Vel{});
  set_flags(m, *flag_, flags(m, *flag_) & ~(kSpsOn | kTail | kOrienting | kHold | kAimBurn));
  hand_back(m);
  ctx.phase_change(kGroupAim, kPhaseAimBurn);
  schedule_aim_burn(ctx);
  return Step::done();
}

// Delta V1 again at the ignition from the CSM's state now: Lambert to D in T_A - now, about the
// CSM's own orbit normal (the search's sense of phi); in the burn room's sign (the LEM's).
bool Retrieval::resolve_aim(const Erasable& m, std::int32_t t_cs, lo::Vel<A>& dv_lem_sense) const {
  const std::int32_t t_go = static_cast<std::int32_t>(cs_of(m, *aw_.tarr)) - t_cs;
  if (t_go <= 100) return false;
  const auto [r, v] = p_.csm_words(m, t_cs);
  lo::LambertOptions<A> o;
  o.transfer = lo::Transfer::by_normal;
  o.normal = fx::unit(fx::cross(r, v));
  const auto l = lo::lambert<A>(fx::rescale<27>(r), getv<A, 27, fx::dim::M>(m, *aw_.aim), wd::count_word<A, 28, fx::dim::Cs>(t_go),
                                p_.mu_word(), o);
  if (l.status != lo::Status::ok) return false;
  dv_lem_sense = v - l.v1;
  return true;
}

// Delta V1 complete (in SERVICER's guidance step): its sensed Delta-V and ignition kept; then the
// retarget in a job below SERVICER.
void Retrieval::finish_aim_burn(Context& ctx) {
  Erasable& m = ctx.erasable();
  putv<A>(m, *advm_, getv<A, 7, fx::dim::MPerCs>(m, *advm_) + getv<A, 7, fx::dim::MPerCs>(m, *dvmeas_));
  set_flags(m, *flag_, (flags(m, *flag_) & ~(kTail | kHold | kAimBurn)) | kAimDone);
  hand_back(m);
  ctx.phase_change(kGroupAim, kPhaseRetarget);
  ctx.novac("RTRETGT", cfg_.midcourse.decision_priority, [this](Context& c2) { return retarget(c2); });
}

// RTRETGT: the midcourse target after Delta V1 (9.3.2's midcourse logic on the new geometry):
// the LEM's reference trajectory is its estimated orbit at the ignition (for C*), T_A the search's
// new time of arrival, the aim point D; X_0 from the navigator's W now. Each decision then aims
// the LEM's correction at the CSM's own arrival point R_CSM(T_A) (which Delta V1 put at D) and
// the CSM applies it reversed, as after the ascent. The final correction is armed once the
// range has been seen above the final range (the vehicles separate from C first).
Step Retrieval::retarget(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  const FlightNavigator* nav = mon_.flight_navigator();
  if (nav == nullptr) throw std::runtime_error("cmc_retrieval: the monitoring navigator has not started");
  const auto t_ign = static_cast<std::int32_t>(cs_of(m, *aign_));
  const auto [rl, vl] = lem_words(m, t_ign);
  const auto tarr_cs = static_cast<std::int32_t>(cs_of(m, *aw_.tarr));
  svc_.begin(ctx, fx::rescale<27>(rl), vl, t_ign, getv<A, 27, fx::dim::M>(m, *aw_.aim), tarr_cs, *nav, mon_.navigator_time_cs(),
             cfg_.midcourse.logic.svc());
  ctx.phase_change(kGroupAim, 0);
  ctx.phase_change(kGroupMid, kPhaseMidWait);  // the midcourse room's restarts from here
  ctx.at_completion([this](sim::time_ns) { set_flags(e(), *flag_, (flags(e(), *flag_) & ~kFinalArmed) | kLoaded); });
  return Step::done();
}

}  // namespace lgc::programs::retrieval_room
