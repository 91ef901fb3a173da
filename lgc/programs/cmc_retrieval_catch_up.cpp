// The CSM's catch-up (phasing) orbit of program `cmc_retrieval` (R-446 Vol. II 9.3.3.1, Fig. 9.12;
// retrieval.catch_up, cmc_retrieval_catch_up_config.hpp; docs/csm-computer.md, "Fig. 9.12: the
// catch-up orbit (9.3.3.1)"). R-446: "The procedure used in Fig. 9.12 was to inject the CSM on a
// Hohmann descent orbit at Point B'. When the CSM reaches the perilune of this catch-up orbit, the
// LEM is at the apolune of its orbit and the vehicle phasing has reversed from the initial
// conditions at Points B. At Point C, the CSM initiated its direct retrieval orbit".
//
// At t_ignition_s (B') the burn room (cmc_retrieval_program.cpp) burns on the SPS the horizontal
// Delta-V that makes the CSM's navigated position the apolune of a conic of perilune radius
// moon_radius_m + perilune_ft: vis-viva on the CMC's flight words from SERVICER's state (RCSM,
// VCSM), solved when the attitude is taken (orient_lead_s before) and again at ignition, the
// cutoff timed at the burn's mean mass as Delta V1's. The aim point's search (cmc_retrieval_aim_room
// .cpp) is then made lead_s before C, aim_point.t_ignition_s, from the CSM's state after the
// injection. Restarts: the aim-point room's group 6, phase 5 the injection pending (the attitude
// given back, the burn scheduled again), 6 the SPS on (cut off, the tail measured by SERVICER's
// guidance step as any burn's, then the rest burned: the Hohmann from the state then, which holds
// the whole part burned); the search's wait is scheduled again by both.
#include "lgc/fixed/sqrt.hpp"
#include "lgc/programs/cmc_retrieval_room.hpp"

namespace lgc::programs::retrieval_room {

// At start: the restart points, the planned time on the downlink, and the attitude's time.
void Retrieval::start_catch_up() {
  RestartTable& rt = c_.restart_table();
  rt.define_job(kGroupAim, kPhaseCuBurn, JobSpec{"RTCURB", p20::kRestartPriority, false, [this](Context& ctx) { return restart_cu_burn(ctx); }, 0});
  rt.define_job(kGroupAim, kPhaseCuSps, JobSpec{"RTCURS", p20::kRestartPriority, false, [this](Context& ctx) { return restart_cu_sps(ctx); }, 0});
  put_cs(e(), *cutig_, cu_t1_cs());
  c_.phase_change(kGroupAim, kPhaseCuBurn);
  const sim::time_ns t_orient = t_cu_orient();
  c_.schedule_task_at(std::min(t_orient, kHopNs), "RTCUO",
                      [this, t_orient](Context& ctx) { hop(ctx, t_orient, "RTCUO", [this](Context& c2) { go_catch_up(c2); }); });
}

// From a restart: the attitude's time again (or now, when it has passed).
void Retrieval::schedule_catch_up(Context& ctx) {
  const sim::time_ns t_orient = t_cu_orient();
  if (ctx.time() + sim::from_seconds(0.005) >= t_orient) {
    ctx.waitlist(1, "RTCUO", [this](Context& c2) { go_catch_up(c2); });
    return;
  }
  ctx.waitlist_at(std::min(t_orient, ctx.time() + kHopNs), "RTCUO",
                  [this, t_orient](Context& c2) { hop(c2, t_orient, "RTCUO", [this](Context& c3) { go_catch_up(c3); }); });
}

// The injection's Delta-V at t1 (or now, after a restart) from the state predicted there, and the
// burn job: oriented now, its ignition not before t1.
void Retrieval::go_catch_up(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(20 * cb::kTwo);
  const auto t_cs = std::max<std::int32_t>(cu_t1_cs(), static_cast<std::int32_t>(ctx.time3_tick()));
  lo::Vel<A> dv_lem;
  if (!resolve_catch_up(m, t_cs, dv_lem)) {
    ctx.alarm(retrieval_aim_alarm::kNoEstimate);  // no conic below the CSM: nothing burned
    return;
  }
  burn_dv_ = -dv_lem;
  putv<A>(m, *dvcmd_, burn_dv_);
  repoints_ = 0;
  t_not_before_cs_ = t_cs;
  set_flags(m, *flag2_, flags(m, *flag2_) | kCuBurn);
  set_flags(m, *flag_, flags(m, *flag_) | kOrienting | kHold);
  ctx.novac("RTBURN", rcfg_.burn_priority, [this](Context& c2) { return burn_job(c2); });
}

// The Hohmann descent's injection (R-446 9.3.3.1: "inject the CSM on a Hohmann descent orbit at
// Point B'"): the CSM at t_cs, (r, v) from SERVICER's words, becomes the apolune r_a = |r| of a
// conic of perilune r_p; vis-viva at the apolune, v_a^2 = 2 mu r_p / (r_a (r_a + r_p)), along the
// horizontal of the CSM's own orbit plane (n x r). In the burn room's sign (minus the CSM's).
// Words: r_p / (r_a + r_p) B0 (< 1/2), mu / r_a B10 m^2/cs^2 (the circular speed squared, ~260),
// v_a B5 m/cs (~16).
bool Retrieval::resolve_catch_up(const Erasable& m, std::int32_t t_cs, lo::Vel<A>& dv_lem_sense) const {
  const auto [r, v] = p_.csm_words(m, t_cs);
  const auto ra = fx::abval(r);
  const auto rp = A::template q<24, fx::dim::M>(acfg_.moon_radius_m + ucfg_.perilune_ft * sim::units::kFtToM);
  if (!(rp < ra)) return false;
  const auto ratio = lo::detail::div<0>(rp, ra + rp);
  const auto vc2 = lo::detail::div<10>(p_.mu_word(), ra);
  const auto half = vc2 * ratio;
  const auto va = fx::sqrt(half + half);
  const auto n = fx::unit(fx::cross(r, v));
  const auto h = fx::unit(fx::cross(n, r));
  const W::Vel v_apo = fx::rescale<7>(h * va);
  dv_lem_sense = v - v_apo;
  return true;
}

// The injection complete (in SERVICER's guidance step, the mass estimate updated by finish): its
// sensed Delta-V kept; the search's wait (scheduled at the start) goes on. After a restart cut it
// short (kCuRest), the rest is scheduled instead, from the state that now holds the part burned.
void Retrieval::finish_catch_up(Context& ctx) {
  Erasable& m = ctx.erasable();
  putv<A>(m, *cudvm_, getv<A, 7, fx::dim::MPerCs>(m, *cudvm_) + getv<A, 7, fx::dim::MPerCs>(m, *dvmeas_));
  set_flags(m, *flag_, flags(m, *flag_) & ~(kTail | kHold));
  hand_back(m);
  if (flags(m, *flag2_) & kCuRest) {
    set_flags(m, *flag2_, flags(m, *flag2_) & ~(kCuBurn | kCuRest));
    ctx.phase_change(kGroupAim, kPhaseCuBurn);
    schedule_catch_up(ctx);
    return;
  }
  set_flags(m, *flag2_, (flags(m, *flag2_) & ~kCuBurn) | kCuDone);
  ctx.phase_change(kGroupAim, kPhaseSearch);
}

// A restart loses the search's waiting task too: it is scheduled again (aim_job's own wait).
void Retrieval::rewait_search(Context& ctx) {
  ctx.waitlist_at(std::min(t_search(), ctx.time() + kHopNs), "RTAIMW", [this](Context& c2) { wait_for_search(c2); });
}

// Phase 5: the injection pending (oriented or not): the attitude given back, the burn scheduled
// again (its Delta-V solved again from the state then).
Step Retrieval::restart_cu_burn(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag_, flags(m, *flag_) & ~(kOrienting | kHold));
  set_flags(m, *flag2_, flags(m, *flag2_) & ~kCuBurn);
  hand_back(m);
  schedule_catch_up(ctx);
  rewait_search(ctx);
  return Step::done();
}

// Phase 6: the SPS on, its cutoff task lost: the SPS cut off now and the burn finished as
// measured (SERVICER's guidance step takes the tail, finish_catch_up then schedules the rest). Not
// solved at once: SERVICER's state of the restart's moment lacks what was burned since its last
// reading (a GOJAM 2.3 s into the 5.3 s injection: 14.5 of 42.6 fps sensed; the rest solved from
// it came out 82.9 fps for about 55).
Step Retrieval::restart_cu_sps(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  ctx.set_channel(io::chan::kEngineOn, false);
  ctx.set_channel(io::chan::kEngineOff, true);
  put_cs(m, *tcut_, ctx.time3_tick());
  set_flags(m, *flag_, (flags(m, *flag_) & ~(kSpsOn | kOrienting)) | kTail | kHold);
  set_flags(m, *flag2_, flags(m, *flag2_) | kCuBurn | kCuRest);
  rewait_search(ctx);
  return Step::done();
}

}  // namespace lgc::programs::retrieval_room
