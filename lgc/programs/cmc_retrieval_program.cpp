#include "lgc/programs/cmc_retrieval_program.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/programs/cmc_monitor_program.hpp"
#include "lgc/programs/cmc_retrieval_aim.hpp"
#include "lgc/programs/midcourse_burn.hpp"
#include "lgc/programs/midcourse_svc.hpp"
#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/servicer.hpp"
#include "lgc/programs/terminal_thrusting.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"

namespace lgc::programs {
namespace {

using A = fx::FlightArith;  // the retrieval flies on the flight words only
namespace rv = lgc::rendezvous;
namespace wd = rv::word;
namespace lo = lgc::orbit;
namespace cb = lgc::fixed::cost_basis;
using W = rv::terminal::Words<A>;
using p20::flags;
using p20::set_flags;

constexpr int kStarted = 1, kHold = kRetrievalHolds, kLoaded = 4, kDeciding = 8, kOrienting = 16, kSpsOn = 32,
              kTail = 64, kMidOver = 128, kTermStarted = 256, kAimSearch = 512, kAimBurn = 1024, kAimDone = 2048,
              kFinalArmed = 4096, kAimFailed = 8192;
// The aim-point room's restart group (the CMC has no P20 midcourse to share it with; the monitoring
// has group 5, the terminal room group 3) and its phases: the search, Delta V1 pending (oriented or
// not), the SPS on, the retarget.
constexpr int kGroupAim = p20::kGroupMidcourse, kPhaseSearch = 1, kPhaseAimBurn = 2, kPhaseAimSps = 3, kPhaseRetarget = 4;
// TIME3 holds at most 163.83 s (Waitlist::kMaxDelayCs): a longer wait is a chain of tasks.
constexpr sim::time_ns kHopNs = 150'000'000'000;
namespace lt = lgc::targeting;
using R = fx::RefArith;
constexpr int kSettleCheckCs = 50, kMaxRepoints = 3;
constexpr mct_t kBookkeepingMct = 80 * cb::kTwo;

std::int64_t cs_of(const Erasable& e, const ErasableVar& v) { return std::llround(read_dp(e, v)); }
void put_cs(Erasable& e, const ErasableVar& v, std::int64_t cs) { put<A>(e, v, rv::terminal::time_word<A>(cs)); }

class Retrieval {
 public:
  Retrieval(Computer& c, Servicer& s, CmcMonitorProgram& mon, const LgcConfig& cfg)
      : c_(c), servicer_(s), mon_(mon), cfg_(cfg.rendezvous), rcfg_(cfg.retrieval), acfg_(cfg.retrieval.aim_point),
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
    Erasable& e = c.erasable();
    for (const ErasableVar* v : {flag_, skip_, deccnt_, mccnt_, held_, kind_}) write_sp(e, *v, 0.0);
    for (const ErasableVar* v : {tdec_, tign_, tcut_}) write_dp(e, *v, -1.0);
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
    put<A>(e, *mass_, A::template q<16, fx::dim::Kg>(cfg_.terminal.mass_lb * sim::units::kLbToKg));
    // The terminal phase's passive vehicle is the LEM: the monitoring's estimate after its last
    // marks (CMRLEM, CMVLEM at CMTMARK) carried to PIPTIME by Kepler on the words.
    term_.set_target([this](const Erasable& m, const W::Time& t, W::OrbitPos& r, W::Vel& v) { return lem_at(m, t, r, v); });
  }

  void start() {
    servicer_.set_guidance([this](Context& ctx, int step) { return guidance(ctx, step); });
    mon_.set_mark_listener([this](Context& ctx, const FlightNavigator& nav, std::int32_t t) { after_marks(ctx, nav, t); });
    c_.restart_table().define_job(p20::kGroupTerminal, p20::kPhaseTerminal,
                                  JobSpec{"RTTRMRS", p20::kRestartPriority, false, [this](Context& ctx) { return term_.restart(ctx); }, 0});
    set_flags(c_.erasable(), *flag_, kStarted);
    if (acfg_.enabled) {
      start_aim_point();
      return;
    }
    // The target load once the monitoring's navigator has started (at TLEM): a job below
    // SERVICER, for the C* rows' seeding by the direct integration (7M MCT).
    const double t_load_s = read_dp(c_.erasable(), *p_.sv.tlem) / 100.0 + 0.1;
    c_.schedule_task_at(sim::from_seconds(t_load_s), "RTLOAD", [this](Context& ctx) {
      mct::charge(10 * cb::kTwo);
      ctx.novac("RTLOAD", cfg_.midcourse.decision_priority, [this](Context& c2) { return load(c2); });
    });
  }

 private:
  Erasable& e() const { return c_.erasable(); }
  std::int32_t reseed_cs() const { return static_cast<std::int32_t>(std::lround(cfg_.midcourse.cstar_reseed_s * 100.0)); }

  // The CSM handed back to the monitoring: each side takes the IMU error counters from the CDUs
  // the next time it drives them (their records of the angles driven to are the other's).
  void hand_back(Erasable& m) const {
    p_.release_imu_counters(m);
    if (const ErasableVar* cmflag = c_.registry().find("CMFLAG")) set_flags(m, *cmflag, flags(m, *cmflag) & ~kMonitorImuOurs);
  }

  // The LEM's estimate at t (B27 m, B7 m/cs): the monitoring's last mark-time state by Kepler.
  bool lem_at(const Erasable& m, const W::Time& t, W::OrbitPos& r, W::Vel& v) const {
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
  std::pair<wd::Pos<A>, wd::Vel<A>> lem_words(const Erasable& m, std::int32_t t_cs) const {
    W::OrbitPos r;
    W::Vel v;
    if (!lem_at(m, rv::terminal::time_word<A>(t_cs), r, v)) throw std::runtime_error("cmc_retrieval: no LEM estimate (cmc_monitor has not marked)");
    return {fx::rescale<24>(r), v};
  }
  const ErasableVar* cmtmark() const { return c_.registry().find("CMTMARK"); }
  const ErasableVar* cmrlem() const { return c_.registry().find("CMRLEM"); }
  const ErasableVar* cmvlem() const { return c_.registry().find("CMVLEM"); }

  // RTLOAD: the target load (R-446 Figs. 7.12/7.13: the LEM's original reference trajectory for
  // C*, T_A, the aim point R_CSM(T_A) from the CSM's own state) and X_0 from the monitoring
  // navigator's W_0.
  Step load(Context& ctx) {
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
  void after_marks(Context& ctx, const FlightNavigator& nav, std::int32_t t_mark) {
    Erasable& m = ctx.erasable();
    const int f = flags(m, *flag_);
    if (!(f & kLoaded) || (f & (kDeciding | kOrienting | kSpsOn | kTail | kMidOver))) return;
    set_flags(m, *flag_, f | kDeciding);
    const p20::MarkedEstimate<A> est{nav.root_scaled(), nav.scales(), nav.r(), nav.v(), t_mark};
    ctx.novac("RTSVC", cfg_.midcourse.decision_priority, [this, est](Context& c2) { return decision(c2, est); });
  }

  // RTSVC: the LEM's correction to intercept the CSM at T_A (R-446 9.3.2), by P20's logic.
  Step decision(Context& ctx, const p20::MarkedEstimate<A>& est) {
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

  void note_decision(Erasable& m, std::int32_t t_cs, const p20::SvcOutcome<A>& d) {
    write_sp(m, *deccnt_, read_sp(m, *deccnt_) + 1);
    put_cs(m, *tdec_, t_cs);
    if (d.apply) put<A>(m, *lastdv_, fx::abval(d.dv));
  }

  // The SPS's minimum (9.3.2): a correction is made only above it; the CSM's is the LEM's
  // reversed. The burn is oriented from now; the final correction's ignition waits for its time.
  void consider(Context& ctx, const p20::SvcOutcome<A>& d, std::int32_t t_not_before_cs) {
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
    set_flags(m, *flag_, flags(m, *flag_) | kOrienting | kHold);
    ctx.novac("RTBURN", rcfg_.burn_priority, [this](Context& c2) { return burn_job(c2); });
  }

  Step burn_job(Context& ctx) {
    switch (ctx.step()) {
      case 0: return orient(ctx);
      case 1: return settle(ctx);
      default: return ignite(ctx);
    }
  }

  // Step 0: body +X (the SPS) along the CSM's Delta-V, +Y along minus the CSM's orbit normal.
  Step orient(Context& ctx) {
    Erasable& m = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto n = fx::unit(fx::cross(getv<A, 24, fx::dim::M>(m, *p_.sv.rn), getv<A, 7, fx::dim::MPerCs>(m, *p_.sv.vn)));
    p_.point_body(ctx, fx::unit(burn_dv_), n, drive_);
    settle_waited_cs_ = 0;
    return Step::delay(1, kSettleCheckCs);
  }

  // Step 1: every CDU within settle_mr of the angle driven to (P20's test), or the timeout.
  Step settle(Context& ctx) {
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
    return Step::done();
  }

  // Step 2: the LEM's Delta-V-hat again from its estimate now (Lambert to the aim point in
  // T_A - now), reversed; re-orient if it turned by more than repoint_mr; else the SPS on in a
  // Waitlist task (at its tick) and the cutoff timed from the CMC's acceleration F / m.
  Step ignite(Context& ctx) {
    Erasable& m = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
    lo::Vel<A> dv_lem;
    // Delta V1 (the aim-point burn): the CSM's own Lambert to D, given as the LEM's sense (minus).
    const auto resolved = [&] {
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

  void sps_on(Context& ctx) {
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
    }
    // a = F / m: the SPS's rated thrust (the pad load) over the CMC's mass estimate.
    W::Mass m_burn = get<A, 16, fx::dim::Kg>(m, *mass_);
    if (flags(m, *flag_) & kAimBurn) {
      // Delta V1 (100-250 fps) spends 1-3 % of the mass: its cutoff is timed at the burn's mean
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
    });
  }

  // SERVICER's guidance step, every cycle: a burn's sensed Delta-V (DELVNAV through REFSMMAT^T)
  // and its end; the terminal phase.
  Step guidance(Context& ctx, int) {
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
  void finish(Context& ctx) {
    Erasable& m = ctx.erasable();
    const W::Speed meas = fx::abval(getv<A, 7, fx::dim::MPerCs>(m, *dvmeas_));
    const W::Mass m0 = get<A, 16, fx::dim::Kg>(m, *mass_);
    put<A>(m, *mass_, m0 - rv::terminal::propellant_for<A>(m0, meas, sps_.v_e));
    if (flags(m, *flag_) & kAimBurn) {
      finish_aim_burn(ctx);
      return;
    }
    put<A>(m, *dvsum_, get<A, 7, fx::dim::MPerCs>(m, *dvsum_) + meas);
    write_sp(m, *mccnt_, read_sp(m, *mccnt_) + 1);
    set_flags(m, *flag_, flags(m, *flag_) & ~(kTail | kHold));
    hand_back(m);
    const std::int32_t t_ign = static_cast<std::int32_t>(cs_of(m, *tign_));
    ctx.novac("RTXUPD", cfg_.midcourse.decision_priority, [this, t_ign](Context& c2) {
      mct::charge(kBookkeepingMct);
      const FlightNavigator* nav = mon_.flight_navigator();
      if (nav == nullptr) return Step::done();
      FlightNavigator at_ign = *nav;
      if (t_ign > mon_.navigator_time_cs()) at_ign.extrapolate(t_ign - mon_.navigator_time_cs());
      svc_.correct(c2, t_ign, at_ign, wd::Vel<A>{}, reseed_cs());  // the LEM's own trajectory is unchanged
      return Step::done();
    });
  }

  // ---- the CSM's own aim point (R-446 9.3.2 Fig. 9.9, 8.2; cmc_retrieval_aim.hpp) ------------

  std::int32_t aim_t1_cs() const { return static_cast<std::int32_t>(std::llround(acfg_.t_ignition_s * 100.0)); }

  // A Waitlist wait to t in hops of at most kHopNs, then `then` in the last task.
  template <class F>
  void hop(Context& ctx, sim::time_ns t, const char* name, F then) {
    mct::charge(10 * cb::kTwo);
    if (ctx.time() + sim::from_seconds(0.005) < t) {
      ctx.waitlist_at(std::min(t, ctx.time() + kHopNs), name, [this, t, name, then](Context& c2) { hop(c2, t, name, then); });
      return;
    }
    then(ctx);
  }

  // At start: the restart points, and the search lead_s before Delta V1's time.
  void start_aim_point() {
    RestartTable& rt = c_.restart_table();
    rt.define_job(kGroupAim, kPhaseSearch, JobSpec{"RTAIM", acfg_.priority, false, [this](Context& ctx) { return aim_job(ctx); }, 0});
    rt.define_job(kGroupAim, kPhaseAimBurn, JobSpec{"RTAIMRB", p20::kRestartPriority, false, [this](Context& ctx) { return restart_aim_burn(ctx); }, 0});
    rt.define_job(kGroupAim, kPhaseAimSps, JobSpec{"RTAIMRS", p20::kRestartPriority, false, [this](Context& ctx) { return restart_aim_sps(ctx); }, 0});
    rt.define_job(kGroupAim, kPhaseRetarget, JobSpec{"RTRETGT", cfg_.midcourse.decision_priority, false, [this](Context& ctx) { return retarget(ctx); }, 0});
    // Phase 1 from the start: a restart before the search's time waits for it again (aim_job).
    c_.phase_change(kGroupAim, kPhaseSearch);
    c_.schedule_task_at(std::min(t_search(), kHopNs), "RTAIMW", [this](Context& ctx) { wait_for_search(ctx); });
  }
  sim::time_ns t_search() const { return sim::from_seconds(acfg_.t_ignition_s - acfg_.lead_s); }
  void wait_for_search(Context& ctx) {
    hop(ctx, t_search(), "RTAIMW", [this](Context& c2) {
      set_flags(c2.erasable(), *flag_, flags(c2.erasable(), *flag_) | kAimSearch);
      c2.novac("RTAIM", acfg_.priority, [this](Context& c3) { return aim_job(c3); });
    });
  }

  // RTAIM: step 0 the problem at t1 from the words and the first of Fig. 5.7's walks; step 1 the
  // mirror walk, the lower Delta V_T kept and stored (cmc_backup_targeting's sequence). On the
  // flight words the trials charge the CMC's cycles; the reference runs the same search in double.
  Step aim_job(Context& ctx) {
    mct::charge(kBookkeepingMct);
    if (ctx.step() == 0 && ctx.time() + sim::from_seconds(0.005) < t_search()) {  // restarted before its time
      ctx.waitlist_at(std::min(t_search(), ctx.time() + kHopNs), "RTAIMW", [this](Context& c2) { wait_for_search(c2); });
      return Step::done();
    }
    if (acfg_.arithmetic == Arithmetic::reference) return aim_step<R>(ctx, prob_ref_, best_ref_);
    return aim_step<A>(ctx, prob_flt_, best_flt_);
  }

  template <class T>
  Step aim_step(Context& ctx, std::optional<lt::AbortAimProblem<T>>& prob, lt::AbortAimOutcome<T>& best) {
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

  Step aim_failed(Context& ctx, int code) {
    Erasable& m = ctx.erasable();
    set_flags(m, *flag_, (flags(m, *flag_) & ~kAimSearch) | kAimFailed);
    ctx.alarm(code);
    ctx.phase_change(kGroupAim, 0);
    return Step::done();
  }

  // Delta V1 as the burn's Delta-V (the burn room's sign: minus the LEM's, so the LEM's sense is
  // -Delta V1), its ignition not before t1, the attitude taken orient_lead_s before it.
  void schedule_aim_burn(Context& ctx) {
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
  Step restart_aim_burn(Context& ctx) {
    Erasable& m = ctx.erasable();
    mct::charge(kBookkeepingMct);
    set_flags(m, *flag_, flags(m, *flag_) & ~(kOrienting | kHold | kAimBurn));
    hand_back(m);
    schedule_aim_burn(ctx);
    return Step::done();
  }

  // Restart with the SPS on: the cutoff task is lost, so the SPS is cut off now and the burn
  // finished as measured (a short Delta V1 is the midcourse logic's to correct).
  Step restart_aim_sps(Context& ctx) {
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
  bool resolve_aim(const Erasable& m, std::int32_t t_cs, lo::Vel<A>& dv_lem_sense) const {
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
  void finish_aim_burn(Context& ctx) {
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
  Step retarget(Context& ctx) {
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
    ctx.at_completion([this](sim::time_ns) { set_flags(e(), *flag_, (flags(e(), *flag_) & ~kFinalArmed) | kLoaded); });
    return Step::done();
  }

  // The terminal phase (R-446 9.3.2, Fig. 9.8): P20's room on the CMC's words after the midcourse
  // phase, the braking attitude held from the phase's start to its first thrust period's end and
  // from terminal_lead_s before each later thrust point.
  void terminal(Context& ctx) {
    if (!term_.enabled()) return;
    Erasable& m = ctx.erasable();
    int f = flags(m, *flag_);
    const bool mid_over = (f & kMidOver) && !(f & (kOrienting | kSpsOn | kTail | kDeciding));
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
  bool next_point_near(const Erasable& m) const {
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

  Computer& c_;
  Servicer& servicer_;
  CmcMonitorProgram& mon_;
  RendezvousConfig cfg_;
  RetrievalConfig rcfg_;
  RetrievalAimPointConfig acfg_;
  double mu_m3ps2_;
  p20::P20Common<A> p_;
  p20::MidcourseSvc<A> svc_;
  p20::TerminalThrusting<A> term_;
  rv::terminal::ThrusterOn<A> sps_;
  W::Speed min_dv_;
  W::Cosine cos_repoint_;
  std::int32_t settle_counts_;
  typename A::template Q<17, fx::dim::Cs> lead_;
  const ErasableVar *flag_, *skip_, *deccnt_, *mccnt_, *held_, *tdec_, *kind_, *tign_, *tcut_, *dvcmd_, *dvmeas_, *dvsum_,
      *mass_, *lastdv_;
  retrieval_aim::Words aw_{};
  const ErasableVar *aign_ = nullptr, *advc_ = nullptr, *advm_ = nullptr, *adone_ = nullptr;
  std::optional<lt::AbortAimProblem<A>> prob_flt_;
  lt::AbortAimOutcome<A> best_flt_;
  std::optional<lt::AbortAimProblem<R>> prob_ref_;
  lt::AbortAimOutcome<R> best_ref_;
  int trials_ = 0;
  lo::Vel<A> burn_dv_{};
  int repoints_ = 0;
  std::int64_t settle_waited_cs_ = 0, t_not_before_cs_ = 0;
  std::int32_t drive_[3] = {0, 0, 0};
};

}  // namespace

std::unique_ptr<Started> start_cmc_retrieval(StartContext& ctx) {
  const LgcConfig& cfg = ctx.cfg;
  Servicer* servicer = ctx.started.find<Servicer>();
  if (servicer == nullptr) throw std::invalid_argument("cmc_retrieval flies the CSM on its own IMU: list servicer (with servicer.vehicle csm) before it");
  CmcMonitorProgram* mon = ctx.started.find<CmcMonitorProgram>();
  if (mon == nullptr) throw std::invalid_argument("cmc_retrieval runs in cmc_monitor: list cmc_monitor before cmc_retrieval");
  auto p = std::make_unique<Retrieval>(ctx.computer, *servicer, *mon, cfg);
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
  if (cfg.rendezvous.terminal.enabled) {
    for (const char* n : {"TRMFLAG", "TRMCNT", "TRMKIND"}) list.add(reg, {n, n, 0, false, 1.0, "-"});
    for (const char* n : {"TRMTSTRT", "TRMTCALL", "TRMTIG", "TRMTCUT"}) list.add(reg, {n, n, 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"TRMDV", "TRMDV", 0, true, downlink::kFpsPerMPerCs, "fps"});
    list.add(reg, {"TRMMASS", "TRMMASS", 0, true, 1.0 / sim::units::kLbToKg, "lb"});
  }
  return hold(std::move(p));
}

}  // namespace lgc::programs
