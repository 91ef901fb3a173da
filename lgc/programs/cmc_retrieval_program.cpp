#include "lgc/programs/cmc_retrieval_program.hpp"

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/programs/cmc_retrieval_room.hpp"

namespace lgc::programs {
namespace retrieval_room {

Retrieval::Retrieval(Computer& c, Servicer& s, CmcMonitorProgram& mon, const LgcConfig& cfg)
    : c_(c), servicer_(s), mon_(mon), cfg_(cfg.rendezvous), rcfg_(cfg.retrieval), acfg_(cfg.retrieval.aim_point), ucfg_(cfg.retrieval.catch_up),
      mu_m3ps2_(cfg.moon.mu_m3ps2),
      p_(c, cfg.moon.mu_m3ps2, cfg.servicer.period_cs), svc_(p_, cfg_.midcourse.logic), term_(p_, cfg_),
      sps_(rv::terminal::thruster_on<A>(rv::terminal::ThrusterKind::ascent, cfg_.terminal.program.engines)),
      min_dv_(A::template q<7, fx::dim::MPerCs>(cfg.retrieval.min_correction_fps * sim::units::kFtToM / 100.0)),
      cos_repoint_(fx::rescale<2>(fx::cos(A::template q<0, fx::dim::Rev>(cfg_.midcourse.repoint_mr * 1e-3 / p20::kTwoPi)))),
      settle_counts_(static_cast<std::int32_t>(cfg_.midcourse.settle_mr * 1e-3 / p20::kTwoPi * p20::kCountsPerRev)),
      lead_(A::template q<17, fx::dim::Cs>(cfg.retrieval.terminal_lead_s * 100.0)) {
  ErasableRegistry& reg = c.registry();
  const auto alloc = [&](const char* n, int w, int sc, const char* u) { return &reg.allocate(n, w, sc, u); };
  flag_ = alloc("RTFLAG", 1, 14, "");
  skip_ = alloc("RTSKIP", 1, 14, "");
  deccnt_ = alloc("RTDECCNT", 1, 14, "");
  mccnt_ = alloc("RTMCCNT", 1, 14, "");
  held_ = alloc("RTHELD", 1, 14, "");
  tdec_ = alloc("RTTDEC", 2, 28, "cs");
  kind_ = alloc("RTKIND", 1, 14, "");
  tign_ = alloc("RTTIGN", 2, 28, "cs");
  tcut_ = alloc("RTTCUT", 2, 28, "cs");
  dvcmd_ = alloc("RTDVCMD", 6, 7, "m/cs");
  dvmeas_ = alloc("RTDVMEAS", 6, 7, "m/cs");
  dvsum_ = alloc("RTDVSUM", 2, 7, "m/cs");
  mass_ = alloc("RTMASS", 2, 16, "kg");
  lastdv_ = alloc("RTLASTDV", 2, 7, "m/cs");
  flag2_ = alloc("RTFLAG2", 1, 14, "");
  tnb_ = alloc("RTTNB", 2, 28, "cs");
  Erasable& e = c.erasable();
  for (const ErasableVar* v : {flag_, skip_, deccnt_, mccnt_, held_, kind_, flag2_}) write_sp(e, *v, 0.0);
  for (const ErasableVar* v : {tdec_, tign_, tcut_, tnb_}) write_dp(e, *v, -1.0);
  if (acfg_.enabled) {
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("cmc_retrieval's aim point needs ") + n);
      return v;
    };
    aw_ = retrieval_aim::Words{need("RCSM"), need("VCSM"), need("TCSM"), need("CMRLEM"), need("CMVLEM"), need("CMTMARK"),
                               alloc("RTATIG", 2, 28, "cs"), alloc("RTATNAV", 2, 28, "cs"), alloc("RTATARR", 2, 28, "cs"),
                               alloc("RTAPHI", 2, 0, "rev"), alloc("RTAIMD", 6, 27, "m"), alloc("RTADV1", 6, 7, "m/cs"),
                               alloc("RTADVT", 2, 7, "m/cs"), alloc("RTADV2", 2, 7, "m/cs"), alloc("RTAPER", 2, 22, "m"),
                               alloc("RTATRL", 1, 14, "")};
    aign_ = alloc("RTAIGN", 2, 28, "cs");
    advc_ = alloc("RTADVC", 6, 7, "m/cs");
    advm_ = alloc("RTADVM", 6, 7, "m/cs");
    adone_ = alloc("RTATDON", 2, 28, "cs");
    for (const ErasableVar* v : {aw_.tig, aw_.tnav, aw_.tarr, aign_, adone_}) write_dp(e, *v, -1.0);
    for (int i = 0; i < 3; ++i) write_dp(e, *advm_, 0.0, i);
    write_sp(e, *aw_.trials, 0.0);
  }
  if (ucfg_.enabled) {
    cutig_ = alloc("RTCUTIG", 2, 28, "cs");
    cuign_ = alloc("RTCUIGN", 2, 28, "cs");
    cudvc_ = alloc("RTCUDVC", 6, 7, "m/cs");
    cudvm_ = alloc("RTCUDVM", 6, 7, "m/cs");
    for (const ErasableVar* v : {cutig_, cuign_}) write_dp(e, *v, -1.0);
    for (int i = 0; i < 3; ++i) write_dp(e, *cudvm_, 0.0, i);
  }
  put<A>(e, *mass_, A::template q<16, fx::dim::Kg>(cfg_.terminal.mass_lb * sim::units::kLbToKg));
  // The terminal phase's passive vehicle is the LEM: the monitoring's estimate after its last
  // marks (CMRLEM, CMVLEM at CMTMARK) carried to PIPTIME by Kepler on the words.
  term_.set_target([this](const Erasable& m, const W::Time& t, W::OrbitPos& r, W::Vel& v) { return lem_at(m, t, r, v); });
  // Its F / m from the CSM's mass as the CMC estimates it after the burns before it (RTMASS),
  // not the configured mass at the retrieval's start: at 36,000 lb against 35,305 after Fig.
  // 9.12's two 100 fps burns, the phase's second thrust period burned 1.3 fps too much.
  term_.set_mass_source([this](const Erasable& m) { return get<A, 16, fx::dim::Kg>(m, *mass_); });
}

void Retrieval::start() {
  servicer_.set_guidance([this](Context& ctx, int step) { return guidance(ctx, step); });
  mon_.set_mark_listener([this](Context& ctx, const FlightNavigator& nav, std::int32_t t) { after_marks(ctx, nav, t); });
  c_.restart_table().define_job(p20::kGroupTerminal, p20::kPhaseTerminal,
                                JobSpec{"RTTRMRS", p20::kRestartPriority, false, [this](Context& ctx) { return term_.restart(ctx); }, 0});
  // The midcourse room's restart group (kGroupMid, cmc_retrieval_program.hpp): between
  // corrections, a correction pending, the SPS on.
  RestartTable& rt = c_.restart_table();
  rt.define_job(kGroupMid, kPhaseMidWait, JobSpec{"RTMCRS1", p20::kRestartPriority, false, [this](Context& ctx) { return restart_mid_wait(ctx); }, 0});
  rt.define_job(kGroupMid, kPhaseMidBurn, JobSpec{"RTMCRS2", p20::kRestartPriority, false, [this](Context& ctx) { return restart_mid_burn(ctx); }, 0});
  rt.define_job(kGroupMid, kPhaseMidSps, JobSpec{"RTMCRS3", p20::kRestartPriority, false, [this](Context& ctx) { return restart_mid_sps(ctx); }, 0});
  set_flags(c_.erasable(), *flag_, kStarted);
  if (acfg_.enabled) {
    start_aim_point();  // the midcourse room's group from the retarget (RTRETGT)
    if (ucfg_.enabled) start_catch_up();  // Fig. 9.12: the catch-up injection before the search
    return;
  }
  // The target load once the monitoring's navigator has started (at TLEM): a job below
  // SERVICER, for the C* rows' seeding by the direct integration (7M MCT). Phase 1 from the start:
  // a restart before the load schedules it again.
  c_.phase_change(kGroupMid, kPhaseMidWait);
  c_.schedule_task_at(t_load(), "RTLOAD", [this](Context& ctx) { load_task(ctx); });
}

sim::time_ns Retrieval::t_load() const { return sim::from_seconds(read_dp(c_.erasable(), *p_.sv.tlem) / 100.0 + 0.1); }
void Retrieval::load_task(Context& ctx) {
  mct::charge(10 * cb::kTwo);
  ctx.novac("RTLOAD", cfg_.midcourse.decision_priority, [this](Context& c2) { return load(c2); });
}

// The CSM handed back to the monitoring: each side takes the IMU error counters from the CDUs
// the next time it drives them (their records of the angles driven to are the other's).
void Retrieval::hand_back(Erasable& m) const {
  p_.release_imu_counters(m);
  if (const ErasableVar* cmflag = c_.registry().find("CMFLAG")) set_flags(m, *cmflag, flags(m, *cmflag) & ~kMonitorImuOurs);
}

// The LEM's estimate at t (B27 m, B7 m/cs): the monitoring's last mark-time state by Kepler.
bool Retrieval::lem_at(const Erasable& m, const W::Time& t, W::OrbitPos& r, W::Vel& v) const {
  const double t_mark = read_dp(m, *cmtmark());
  if (t_mark < 0) return false;
  const auto r0 = fx::rescale<27>(getv<A, 24, fx::dim::M>(m, *cmrlem()));
  const auto v0 = getv<A, 7, fx::dim::MPerCs>(m, *cmvlem());
  const auto k = lo::kepler<A>(r0, v0, t - get<A, 28, fx::dim::Cs>(m, *cmtmark()), p_.mu_word());
  if (k.status != lo::Status::ok) return false;
  r = k.r;
  v = k.v;
  return true;
}

// The same at a whole centisecond, for the midcourse room (B24 m, B7 m/cs).
std::pair<wd::Pos<A>, wd::Vel<A>> Retrieval::lem_words(const Erasable& m, std::int32_t t_cs) const {
  W::OrbitPos r;
  W::Vel v;
  if (!lem_at(m, rv::terminal::time_word<A>(t_cs), r, v)) throw std::runtime_error("cmc_retrieval: no LEM estimate (cmc_monitor has not marked)");
  return {fx::rescale<24>(r), v};
}

// RTLOAD: the target load (R-446 Figs. 7.12/7.13: the LEM's original reference trajectory for
// C*, T_A, the aim point R_CSM(T_A) from the CSM's own state) and X_0 from the monitoring
// navigator's W_0.
Step Retrieval::load(Context& ctx) {
  mct::charge(kBookkeepingMct);
  const FlightNavigator* nav = mon_.flight_navigator();
  if (nav == nullptr) throw std::runtime_error("cmc_retrieval: the monitoring navigator has not started");
  const MidcourseTargetConfig& tc = cfg_.midcourse.target;
  const auto tinj_cs = static_cast<std::int32_t>(std::lround(tc.t_injection_s * 100.0));
  const auto tarr_cs = static_cast<std::int32_t>(std::lround(tc.t_arrival_s * 100.0));
  const lo::Pos<A> rref0 = lo::pos_m<A>(tc.r_ref0_mci_m[0], tc.r_ref0_mci_m[1], tc.r_ref0_mci_m[2]);
  const lo::Vel<A> vref0 = lo::vel_mps<A>(tc.v_ref0_mci_mps[0], tc.v_ref0_mci_mps[1], tc.v_ref0_mci_mps[2]);
  const lo::Pos<A> r_aim = fx::rescale<27>(p_.csm_words(ctx.erasable(), tarr_cs).first);
  svc_.begin(ctx, rref0, vref0, tinj_cs, r_aim, tarr_cs, *nav, mon_.navigator_time_cs(), cfg_.midcourse.logic.svc());
  // The final correction's test is armed at the first decision that sees the range above the
  // final range (decision()): at once after the ascent's injection (Fig. 7.28, far above it);
  // on the equal-period descent (Fig. 9.6 case 1a) the vehicles start together and separate.
  ctx.at_completion([this](sim::time_ns) { set_flags(e(), *flag_, flags(e(), *flag_) | kLoaded); });
  return Step::done();
}

// In the monitoring's mark step, after its marks: the decision in a job of its own below
// SERVICER (one at a time; none while a correction is under way or after the final one).
void Retrieval::after_marks(Context& ctx, const FlightNavigator& nav, std::int32_t t_mark) {
  Erasable& m = ctx.erasable();
  const int f = flags(m, *flag_);
  if (!(f & kLoaded) || (f & (kDeciding | kOrienting | kSpsOn | kTail | kMidOver)) || (flags(m, *flag2_) & kMcRest)) return;
  set_flags(m, *flag_, f | kDeciding);
  const p20::MarkedEstimate<A> est{nav.root_scaled(), nav.scales(), nav.r(), nav.v(), t_mark};
  ctx.novac("RTSVC", cfg_.midcourse.decision_priority, [this, est](Context& c2) { return decision(c2, est); });
}

// RTSVC: the LEM's correction to intercept the CSM at T_A (R-446 9.3.2), by P20's logic.
Step Retrieval::decision(Context& ctx, const p20::MarkedEstimate<A>& est) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag_, flags(m, *flag_) & ~kDeciding);
  // The aim point: the CSM's own position at T_A from its state now (RCSM, VCSM at TCSM,
  // SERVICER's): point A until the first correction, then the CSM's moved arrival point.
  const std::int32_t tarr_cs = svc_.t_arrival_cs(m);
  putv<A>(m, *c_.registry().find("RAIMMC"), fx::rescale<27>(p_.csm_words(m, tarr_cs).first));
  // The final correction first: the estimated range reaching 25 nm before the next cycle
  // (both on conics: the CSM coasts between its corrections).
  const auto interval_cs = static_cast<std::int32_t>(std::lround(cfg_.mark_interval_s * 100.0));
  // 7.2.4.1's final correction is made on the approach through the final range (25 nm). After
  // the CSM's own Delta V1 (Fig. 9.9's C, 24 nm) the vehicles are inside it and separating: the
  // test is armed once the estimated range has been seen above it.
  if (!(flags(m, *flag_) & kFinalArmed)) {
    const auto range = fx::abval(est.r - p_.csm_words(m, est.t_cs).first);
    if (range > A::template q<24, fx::dim::M>(cfg_.midcourse.logic.final_range_nm * sim::units::kNmToM))
      set_flags(m, *flag_, flags(m, *flag_) | kFinalArmed);
  }
  const std::int32_t dtc =
      (flags(m, *flag_) & kFinalArmed) ? svc_.final_range_crossing_cs(m, est.t_cs, est.r, est.v, interval_cs) : -1;
  if (dtc > 0) {
    const std::int32_t t_cs = est.t_cs + dtc;
    const auto [rl, vl] = lem_words(m, t_cs);
    const p20::SvcOutcome<A> d = svc_.final_correction(m, t_cs, rl, vl);
    set_flags(m, *flag_, flags(m, *flag_) | kMidOver);
    note_decision(m, est.t_cs, d);
    if (d.apply) consider(ctx, d, t_cs);
    return Step::done();
  }
  const p20::SvcOutcome<A> d = svc_.decide(ctx, est, reseed_cs());
  if (svc_.last_step().tested || d.apply) note_decision(m, est.t_cs, d);
  if (d.apply) consider(ctx, d, static_cast<std::int32_t>(ctx.time3_tick()));
  return Step::done();
}

void Retrieval::note_decision(Erasable& m, std::int32_t t_cs, const p20::SvcOutcome<A>& d) {
  write_sp(m, *deccnt_, read_sp(m, *deccnt_) + 1);
  put_cs(m, *tdec_, t_cs);
  if (d.apply) put<A>(m, *lastdv_, fx::abval(d.dv));
}

// The SPS's minimum (9.3.2): a correction is made only above it; the CSM's is the LEM's
// reversed. The burn is oriented from now; the final correction's ignition waits for its time.
void Retrieval::consider(Context& ctx, const p20::SvcOutcome<A>& d, std::int32_t t_not_before_cs) {
  Erasable& m = ctx.erasable();
  if (fx::abval(d.dv) < min_dv_) {
    write_sp(m, *held_, read_sp(m, *held_) + 1);
    return;
  }
  write_sp(m, *kind_, static_cast<int>(d.kind));
  burn_dv_ = -d.dv;
  putv<A>(m, *dvcmd_, burn_dv_);
  repoints_ = 0;
  t_not_before_cs_ = t_not_before_cs;
  put_cs(m, *tnb_, t_not_before_cs);
  set_flags(m, *flag_, flags(m, *flag_) | kOrienting | kHold);
  ctx.phase_change(kGroupMid, kPhaseMidBurn);
  ctx.novac("RTBURN", rcfg_.burn_priority, [this](Context& c2) { return burn_job(c2); });
}

Step Retrieval::burn_job(Context& ctx) {
  switch (ctx.step()) {
    case 0: return orient(ctx);
    case 1: return settle(ctx);
    default: return ignite(ctx);
  }
}

// Step 0: body +X (the SPS) along the CSM's Delta-V, +Y along minus the CSM's orbit normal.
Step Retrieval::orient(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  const auto n = fx::unit(fx::cross(getv<A, 24, fx::dim::M>(m, *p_.sv.rn), getv<A, 7, fx::dim::MPerCs>(m, *p_.sv.vn)));
  p_.point_body(ctx, fx::unit(burn_dv_), n, drive_);
  settle_waited_cs_ = 0;
  return Step::delay(1, kSettleCheckCs);
}

// Step 1: every CDU within settle_mr of the angle driven to (P20's test), or the timeout.
Step Retrieval::settle(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(10 * cb::kTwo);
  std::int32_t worst = 0;
  for (int i = 0; i < 3; ++i)
    worst = std::max(worst, std::abs(wrap_counts(io::cdu_count(m.read(p20::cdu_reg(i))) - get_cdu(m, p20::at(*p_.cduc, i)))));
  const bool waited = ctx.time3_tick() >= t_not_before_cs_;
  if (worst <= settle_counts_ && waited) return Step::next(2);
  settle_waited_cs_ += kSettleCheckCs;
  if (settle_waited_cs_ < std::llround(cfg_.midcourse.settle_timeout_s * 100.0) || !waited) return Step::delay(1, kSettleCheckCs);
  set_flags(m, *flag_, flags(m, *flag_) & ~(kOrienting | kHold));  // not settled: given up
  hand_back(m);
  if (!(flags(m, *flag_) & kAimBurn) && !catch_up_burn(m)) ctx.phase_change(kGroupMid, kPhaseMidWait);
  return Step::done();
}

// Step 2: the LEM's Delta-V-hat again from its estimate now (Lambert to the aim point in
// T_A - now), reversed; re-orient if it turned by more than repoint_mr; else the SPS on in a
// Waitlist task (at its tick) and the cutoff timed from the CMC's acceleration F / m.
Step Retrieval::ignite(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
  lo::Vel<A> dv_lem;
  // Delta V1 (the aim-point burn): the CSM's own Lambert to D, given as the LEM's sense (minus).
  // The catch-up injection (Fig. 9.12): the Hohmann descent's apolune velocity from the state now.
  const auto resolved = [&] {
    if (catch_up_burn(m)) return resolve_catch_up(m, t_cs, dv_lem);
    if (flags(m, *flag_) & kAimBurn) return resolve_aim(m, t_cs, dv_lem);
    const auto [rl, vl] = lem_words(m, t_cs);
    return svc_.resolve(m, t_cs, rl, vl, dv_lem);
  };
  if (resolved()) {
    const lo::Vel<A> dv = -dv_lem;
    const auto cos_turn = fx::dot(fx::unit(dv), fx::unit(burn_dv_));
    burn_dv_ = dv;
    putv<A>(m, *dvcmd_, burn_dv_);
    if (cos_turn < cos_repoint_ && repoints_ < kMaxRepoints) {
      ++repoints_;
      return Step::next(0);
    }
  }
  ctx.waitlist(1, "RTSPSON", [this](Context& c2) { sps_on(c2); });
  return Step::done();
}

void Retrieval::sps_on(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(20 * cb::kTwo);
  const std::int64_t t_cs = ctx.time3_tick();
  set_flags(m, *flag_, (flags(m, *flag_) & ~kOrienting) | kSpsOn);
  put_cs(m, *tign_, t_cs);
  putv<A>(m, *dvmeas_, W::Vel{});
  ctx.set_channel(io::chan::kEngineOff, false);
  ctx.set_channel(io::chan::kEngineOn, true);
  if (flags(m, *flag_) & kAimBurn) {
    putv<A>(m, *advc_, burn_dv_);
    if (read_dp(m, *aign_) < 0) put_cs(m, *aign_, t_cs);  // the first ignition (a restart may burn the rest later)
    ctx.phase_change(kGroupAim, kPhaseAimSps);
  } else if (catch_up_burn(m)) {
    putv<A>(m, *cudvc_, burn_dv_);
    if (read_dp(m, *cuign_) < 0) put_cs(m, *cuign_, t_cs);  // the first ignition (a restart may burn the rest later)
    ctx.phase_change(kGroupAim, kPhaseCuSps);
  } else {
    ctx.phase_change(kGroupMid, kPhaseMidSps);
  }
  // a = F / m: the SPS's rated thrust (the pad load) over the CMC's mass estimate.
  W::Mass m_burn = get<A, 16, fx::dim::Kg>(m, *mass_);
  if ((flags(m, *flag_) & kAimBurn) || catch_up_burn(m)) {
    // Delta V1 and the catch-up injection (100-250 fps) spends 1-3 % of the mass: its cutoff is timed at the burn's mean
    // mass (the rocket equation's propellant, halved); at F / m0 it overburned by half that
    // fraction (1.7 fps of 163 on Fig. 9.9, a 3.8 nm miss at D). The midcourse corrections
    // (10-30 fps, 0.3 % of the mass) keep F / m0.
    const W::Mass prop = rv::terminal::propellant_for<A>(m_burn, fx::abval(burn_dv_), sps_.v_e);
    m_burn = m_burn - fx::rescale<16>(prop * A::template q<1>(0.5));
  }
  W::Accel a = lo::detail::div<-9>(sps_.thrust, m_burn);
  for (int i = 0; i < sps_.shift; ++i) a = a + a;  // the thrust word is F / 2^shift (terminal_engine.hpp)
  const std::int64_t t_cut = t_cs + std::max<std::int64_t>(1, p20::burn_cs<A>(fx::abval(burn_dv_), a));
  put_cs(m, *tcut_, t_cut);
  ctx.waitlist_at(p20::not_before_next_tick(ctx, t_cut), "RTSPSOFF", [this](Context& c2) {
    mct::charge(10 * cb::kTwo);
    c2.set_channel(io::chan::kEngineOn, false);
    c2.set_channel(io::chan::kEngineOff, true);
    set_flags(c2.erasable(), *flag_, (flags(c2.erasable(), *flag_) & ~kSpsOn) | kTail);
    // A midcourse correction cut off: its tail is SERVICER's to measure (its own restarts).
    if (!(flags(c2.erasable(), *flag_) & kAimBurn) && !catch_up_burn(c2.erasable())) c2.phase_change(kGroupMid, kPhaseMidWait);
  });
}

// SERVICER's guidance step, every cycle: a burn's sensed Delta-V (DELVNAV through REFSMMAT^T)
// and its end; the terminal phase.
Step Retrieval::guidance(Context& ctx, int) {
  Erasable& m = ctx.erasable();
  mct::charge(10 * cb::kTwo);
  const int f = flags(m, *flag_);
  if (f & (kSpsOn | kTail)) {
    const W::Vel dv = p_.delvnav_ref(m, p20::read_refsmmat_a<A>(m, *p_.sv.refsmmat));
    putv<A>(m, *dvmeas_, getv<A, 7, fx::dim::MPerCs>(m, *dvmeas_) + dv);
    // The reading after the cutoff (a frame for the engine and the PIPAs) holds the tail.
    if ((f & kTail) && cs_of(m, *p_.sv.piptime) >= cs_of(m, *tcut_) + 5) finish(ctx);
  }
  terminal(ctx);
  return Step::done();
}

// The burn complete: its sensed Delta-V summed, the mass estimate (rocket equation), X updated
// (Fig. 7.11) as if the LEM had made the correction, in a job below SERVICER.
void Retrieval::finish(Context& ctx) {
  Erasable& m = ctx.erasable();
  const W::Speed meas = fx::abval(getv<A, 7, fx::dim::MPerCs>(m, *dvmeas_));
  const W::Mass m0 = get<A, 16, fx::dim::Kg>(m, *mass_);
  put<A>(m, *mass_, m0 - rv::terminal::propellant_for<A>(m0, meas, sps_.v_e));
  if (catch_up_burn(m)) {
    finish_catch_up(ctx);
    return;
  }
  if (flags(m, *flag_) & kAimBurn) {
    finish_aim_burn(ctx);
    return;
  }
  put<A>(m, *dvsum_, get<A, 7, fx::dim::MPerCs>(m, *dvsum_) + meas);
  write_sp(m, *mccnt_, read_sp(m, *mccnt_) + 1);
  set_flags(m, *flag_, flags(m, *flag_) & ~(kTail | kHold));
  hand_back(m);
  const int rf = flags(m, *flag2_);
  set_flags(m, *flag2_, rf | kMcXUpdate);
  ctx.novac("RTXUPD", cfg_.midcourse.decision_priority, [this](Context& c2) { return x_update(c2); });
  // A correction cut short by a restart (restart_mid_sps): the rest after X's update.
  if (rf & kMcRest) ctx.novac("RTREST", cfg_.midcourse.decision_priority, [this](Context& c2) { return rest(c2); });
}

// RTXUPD: X after the correction (Fig. 7.11), W carried to the ignition (RTTIGN).
Step Retrieval::x_update(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag2_, flags(m, *flag2_) & ~kMcXUpdate);
  const FlightNavigator* nav = mon_.flight_navigator();
  if (nav == nullptr) return Step::done();
  const auto t_ign = static_cast<std::int32_t>(cs_of(m, *tign_));
  FlightNavigator at_ign = *nav;
  if (t_ign > mon_.navigator_time_cs()) at_ign.extrapolate(t_ign - mon_.navigator_time_cs());
  svc_.correct(ctx, t_ign, at_ign, wd::Vel<A>{}, reseed_cs());  // the LEM's own trajectory is unchanged
  return Step::done();
}

// RTREST: the rest of a correction a restart cut short. The CSM's arrival point R_CSM(T_A) again
// from its state now (the part burned moved it), the LEM's Delta-V-hat to it from its estimate
// now (Lambert, as at an ignition), and the SPS's minimum as for any correction (consider): what
// is left under 10 fps is the next decisions' to correct (9.3.2).
Step Retrieval::rest(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag2_, flags(m, *flag2_) & ~kMcRest);
  const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
  putv<A>(m, *c_.registry().find("RAIMMC"), fx::rescale<27>(p_.csm_words(m, svc_.t_arrival_cs(m)).first));
  const auto [rl, vl] = lem_words(m, t_cs);
  p20::SvcOutcome<A> d;
  if (!svc_.resolve(m, t_cs, rl, vl, d.dv)) return Step::done();
  d.apply = true;
  d.kind = static_cast<rv::CorrectionKind>(static_cast<int>(read_sp(m, *kind_)));
  consider(ctx, d, t_cs);
  return Step::done();
}

// ---- the midcourse room's restarts (group kGroupMid) --------------------------------------

// Phase 1, between corrections: a decision in progress is lost (the next mark cycle decides, as
// P20's midcourse); the load scheduled again if it had not been made; X's update or the rest of a
// cut-short correction made again if they were pending.
Step Retrieval::restart_mid_wait(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag_, flags(m, *flag_) & ~kDeciding);
  if (!(flags(m, *flag_) & kLoaded) && !acfg_.enabled) {
    const sim::time_ns t = std::max(t_load(), ctx.time() + sim::from_seconds(0.01));
    ctx.waitlist_at(t, "RTLOAD", [this](Context& c2) { load_task(c2); });
  }
  const int rf = flags(m, *flag2_);
  if (rf & kMcXUpdate) ctx.novac("RTXUPD", cfg_.midcourse.decision_priority, [this](Context& c2) { return x_update(c2); });
  if (rf & kMcRest) ctx.novac("RTREST", cfg_.midcourse.decision_priority, [this](Context& c2) { return rest(c2); });
  return Step::done();
}

// Phase 2, a correction pending (orienting, settling, or waiting for the final correction's
// time): the burn job and its waits are lost; the burn job is started again from its words
// (RTDVCMD, RTTNB), orienting first. The attitude is taken again a second after the restart, the
// counters taken from the CDUs then: a GOJAM in the orientation's drive leaves counts in flight
// that land after it (9 counts of the Y CDU on retrieval_standard_ascent, above the settle test's
// 5: taken from the CDUs at once, the burn never settled and was given up).
Step Retrieval::restart_mid_burn(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  set_flags(m, *flag_, (flags(m, *flag_) & ~kDeciding) | kOrienting | kHold);
  ctx.waitlist(100, "RTMCRO", [this](Context& c2) {
    Erasable& m2 = c2.erasable();
    mct::charge(20 * cb::kTwo);
    hand_back(m2);
    burn_dv_ = getv<A, 7, fx::dim::MPerCs>(m2, *dvcmd_);
    repoints_ = 0;
    t_not_before_cs_ = cs_of(m2, *tnb_);
    c2.novac("RTBURN", rcfg_.burn_priority, [this](Context& c3) { return burn_job(c3); });
  });
  return Step::done();
}

// Phase 3, the SPS on: the cutoff task is lost (and a GOJAM has reset channel 11). The SPS is cut
// off now and the burn finished as measured (SERVICER's guidance step measures the tail: the
// part burned is a correction made, counted and summed, X updated); then the rest (RTREST).
Step Retrieval::restart_mid_sps(Context& ctx) {
  Erasable& m = ctx.erasable();
  mct::charge(kBookkeepingMct);
  ctx.set_channel(io::chan::kEngineOn, false);
  ctx.set_channel(io::chan::kEngineOff, true);
  put_cs(m, *tcut_, ctx.time3_tick());
  set_flags(m, *flag_, (flags(m, *flag_) & ~(kSpsOn | kDeciding)) | kTail);
  set_flags(m, *flag2_, flags(m, *flag2_) | kMcRest);
  ctx.phase_change(kGroupMid, kPhaseMidWait);
  return Step::done();
}

// The terminal phase (R-446 9.3.2, Fig. 9.8): P20's room on the CMC's words after the midcourse
// phase, the braking attitude held from the phase's start to its first thrust period's end and
// from terminal_lead_s before each later thrust point.
void Retrieval::terminal(Context& ctx) {
  if (!term_.enabled()) return;
  Erasable& m = ctx.erasable();
  int f = flags(m, *flag_);
  const bool mid_over = (f & kMidOver) && !(f & (kOrienting | kSpsOn | kTail | kDeciding)) && !(flags(m, *flag2_) & kMcRest);
  bool lead = !term_.started() || term_.phase()->program()->thrust_periods() == 0 || next_point_near(m);
  term_.set_coast_attitude(lead);
  term_.cycle(ctx, mid_over, p20::RcsAccelerationOn<A>{});
  if (!term_.started()) return;
  f = flags(m, *flag_) | kTermStarted;
  const bool hold = term_.holds_attitude(m) || lead;
  if (hold) {
    f |= kHold;
  } else if (f & kHold) {
    f &= ~kHold;
    hand_back(m);
  }
  set_flags(m, *flag_, f);
}

// The next thrust point of the schedule within terminal_lead_s, at the closing rate (on B24 m
// words, as the phase's start test).
bool Retrieval::next_point_near(const Erasable& m) const {
  const auto& crit = cfg_.terminal.program.criteria;
  const int k = term_.phase()->program()->thrust_periods();
  if (k >= static_cast<int>(crit.schedule_range_nm.size()) || term_.phase()->program()->ended()) return false;
  const W::Time t = get<A, 28, fx::dim::Cs>(m, *p_.sv.piptime);
  W::OrbitPos rl;
  W::Vel vl;
  if (!lem_at(m, t, rl, vl)) return false;
  const W::Pos los = fx::rescale<24>(rl) - getv<A, 24, fx::dim::M>(m, *p_.sv.rn);
  const auto range = fx::abval(los);
  auto closing = -fx::dot(fx::unit(los), vl - getv<A, 7, fx::dim::MPerCs>(m, *p_.sv.vn));
  if (closing < decltype(closing){}) closing = decltype(closing){};
  const auto point = A::template q<24, fx::dim::M>(crit.schedule_range_nm[static_cast<std::size_t>(k)] * rv::terminal::kNmToM);
  return range - fx::rescale<24>(lead_ * closing) <= point;
}

}  // namespace retrieval_room


std::unique_ptr<Started> start_cmc_retrieval(StartContext& ctx) {
  const LgcConfig& cfg = ctx.cfg;
  Servicer* servicer = ctx.started.find<Servicer>();
  if (servicer == nullptr) throw std::invalid_argument("cmc_retrieval flies the CSM on its own IMU: list servicer (with servicer.vehicle csm) before it");
  CmcMonitorProgram* mon = ctx.started.find<CmcMonitorProgram>();
  if (mon == nullptr) throw std::invalid_argument("cmc_retrieval runs in cmc_monitor: list cmc_monitor before cmc_retrieval");
  auto p = std::make_unique<retrieval_room::Retrieval>(ctx.computer, *servicer, *mon, cfg);
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  for (const char* n : {"RTFLAG", "RTSKIP", "RTDECCNT", "RTMCCNT", "RTHELD", "RTKIND"}) list.add(reg, {n, n, 0, false, 1.0, "-"});
  for (const char* n : {"RTTDEC", "RTTIGN", "RTTCUT"}) list.add(reg, {n, n, 0, true, downlink::kSPerCs, "s"});
  list.add_vector(reg, "RTDVCMD", downlink::kFpsPerMPerCs, "fps");
  list.add_vector(reg, "RTDVMEAS", downlink::kFpsPerMPerCs, "fps");
  list.add(reg, {"RTDVSUM", "RTDVSUM", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"RTLASTDV", "RTLASTDV", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"RTMASS", "RTMASS", 0, true, 1.0 / sim::units::kLbToKg, "lb"});
  if (cfg.retrieval.aim_point.enabled) {
    for (const char* n : {"RTATIG", "RTATNAV", "RTATARR", "RTAIGN", "RTATDON"}) list.add(reg, {n, n, 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"RTAPHI", "RTAPHI", 0, true, 360.0, "deg"});
    list.add_vector(reg, "RTAIMD", downlink::kFtPerM, "ft");
    for (const char* n : {"RTADV1", "RTADVC", "RTADVM"}) list.add_vector(reg, n, downlink::kFpsPerMPerCs, "fps");
    for (const char* n : {"RTADVT", "RTADV2"}) list.add(reg, {n, n, 0, true, downlink::kFpsPerMPerCs, "fps"});
    list.add(reg, {"RTAPER", "RTAPER", 0, true, downlink::kFtPerM, "ft"});
    list.add(reg, {"RTATRL", "RTATRL", 0, false, 1.0, "-"});
  }
  if (cfg.retrieval.catch_up.enabled) {
    for (const char* n : {"RTCUTIG", "RTCUIGN"}) list.add(reg, {n, n, 0, true, downlink::kSPerCs, "s"});
    for (const char* n : {"RTCUDVC", "RTCUDVM"}) list.add_vector(reg, n, downlink::kFpsPerMPerCs, "fps");
  }
  if (cfg.rendezvous.terminal.enabled) {
    for (const char* n : {"TRMFLAG", "TRMCNT", "TRMKIND"}) list.add(reg, {n, n, 0, false, 1.0, "-"});
    for (const char* n : {"TRMTSTRT", "TRMTCALL", "TRMTIG", "TRMTCUT"}) list.add(reg, {n, n, 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"TRMDV", "TRMDV", 0, true, downlink::kFpsPerMPerCs, "fps"});
    list.add(reg, {"TRMMASS", "TRMMASS", 0, true, 1.0 / sim::units::kLbToKg, "lb"});
  }
  return hold(std::move(p));
}

}  // namespace lgc::programs
