#include "lgc/programs/abort_program.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/guidance/ascent_intercept.hpp"
#include "lgc/guidance/ascent_targets.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/orbit/orbit.hpp"
#include "lgc/programs/ascent_program.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/e_guidance_nav.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/landing_program.hpp"
#include "lgc/programs/r12_program.hpp"
#include "lgc/targeting/abort_aimpoint.hpp"

namespace lgc::programs {
namespace {

namespace lg = lgc::guidance;
namespace lt = lgc::targeting;
namespace dim = fx::dim;
namespace fl = abort_flag;
using guidance::div;
using guidance::mul;

// Restart group 4, phase 3: P63's group, which the abort ends (Luminary's P70/P71 took over group
// 4 the same way: "SET UP 4.3SPOT FOR GOABORT"); P20 has 5 and 6, P12 (and P20's terminal phase) 3.
constexpr int kGroupAbort = 4, kPhaseAbort = 3;
constexpr int kRestartPriority = 30;  // re-establish the burn before anything else runs
constexpr int kAbortJobPriority = 32;
constexpr int kSampleCs = 50;         // channel 30 sampled every 0.5 s (ours; R10/R11's place)
constexpr double kClockLeadS = 1000.0;  // TGUIDABT = the abort + this (the header)
constexpr int kLandingDescentPhase = 7;  // LandingPhase::descent, P66 (WCHPHASE)
// ABTSRCH, the coast abort's search (R-446 8.2): running, found (the aim point is its), none found
// (a parking orbit).
constexpr int kSearchRunning = 1, kSearchFound = 2, kSearchNone = 4;
// The polynomial's scheme holds from a minute before the landing's TIG (abort_program.hpp).
constexpr double kPolynomialBeforeTigS = 60.0;
// THROTUP: the THRUST counter moved far enough up that the DECA sits at its stop (Luminary: BIT13).
constexpr int kThrottleUpPulses = 4096;
// Flag tests, the channel reads and the erasable moves around the equations: about 60 basic
// instructions for the abort job's setup, 15 for a sampling, 60 for a guidance cycle's own.
constexpr mct_t kSetupMct = 60 * fx::cost_basis::kTwo;
constexpr mct_t kSampleMct = 15 * fx::cost_basis::kTwo;
constexpr mct_t kBookkeepingMct = 60 * fx::cost_basis::kTwo;

struct AbortErasable {
  const ErasableVar *abtflag, *tabort, *tstage, *tguid, *tarrive, *raim, *unplane, *rcsm, *vcsm, *tcsm;
  const ErasableVar *abtsrch, *tigabt;  // the coast abort's search: its state and injection time t1
  const ErasableVar *dv1abt, *dv2abt;   // ... and its Delta V1, Delta V2 (R-446 Fig. 8.2's columns)
  const ErasableVar *tgo, *tcutoff, *veest, *rdotd, *vthetad, *unfc, *unitxold;
  // SERVICER's.
  const ErasableVar *piptime, *rn, *vn, *delvnav, *unitx, *refsmmat, *modreg;
  // P63's, when it is listed (else null): its TIG, phase and height above the site.
  const ErasableVar *land_tig = nullptr, *wchphase = nullptr, *rgu = nullptr;

  explicit AbortErasable(ErasableRegistry& reg) {
    abtflag = &reg.allocate("ABTFLAG", 1, 14, "");
    tabort = &reg.allocate("TABORT", 2, 28, "cs");
    tstage = &reg.allocate("TSTAGE", 2, 28, "cs");
    tguid = &reg.allocate("TGUIDABT", 2, 28, "cs");
    tarrive = &reg.allocate("TARRABT", 2, 28, "cs");
    raim = &reg.allocate("RAIMABT", 6, 24, "m");
    unplane = &reg.allocate("UNPLABT", 6, 1, "");
    abtsrch = &reg.allocate("ABTSRCH", 1, 14, "");
    tigabt = &reg.allocate("TIGABT", 2, 28, "cs");
    dv1abt = &reg.allocate("DV1ABT", 2, 7, "m/cs");
    dv2abt = &reg.allocate("DV2ABT", 2, 7, "m/cs");
    const auto shared = [&](const char* n, int words, int scale, const char* unit) {
      const ErasableVar* v = reg.find(n);
      return v ? v : &reg.allocate(n, words, scale, unit);
    };
    tgo = shared("TGO", 2, 17, "cs");
    tcutoff = shared("TCUTOFF", 2, 28, "cs");
    veest = shared("VEEST", 2, 6, "m/cs");
    rdotd = shared("RDOTD", 2, 7, "m/cs");
    vthetad = shared("VTHETAD", 2, 7, "m/cs");
    unfc = shared("UNFC", 6, 1, "");
    unitxold = shared("UNITXOLD", 6, 1, "");
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("the abort needs ") + n);
      return v;
    };
    piptime = need("PIPTIME");
    rn = need("RN");
    vn = need("VN");
    delvnav = need("DELVNAV");
    unitx = need("UNITX");
    refsmmat = need("REFSMMAT");
    modreg = need("MODREG");
    rcsm = need("RCSM");  // the CSM's state vector the load gave SERVICER: its ephemeris
    vcsm = need("VCSM");
    tcsm = need("TCSM");
    land_tig = reg.find("TIG");
    wchphase = reg.find("WCHPHASE");
    rgu = reg.find("RGU");
  }
};

int read_flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
sim::time_ns ns_of_cs(double cs) { return static_cast<sim::time_ns>(std::llround(cs * 1e7)); }

template <class A>
class Abort final : public AbortProgram {
 public:
  using G = lg::EGuidance<A>;
  template <int B, class D = dim::None>
  using Q = typename A::template Q<B, D>;
  template <int B, class D = dim::None>
  using V = typename A::template V<B, D>;
  using Clock = Q<28, dim::Cs>;

  Abort(Computer& c, Servicer& s, const LgcConfig& cfg, LandingProgram* landing, R12* r12)
      : c_(c), servicer_(s), landing_(landing), r12_(r12), cfg_(cfg.abort), mu_(cfg.moon.mu_m3ps2),
        period_cs_(cfg.servicer.period_cs),
        landed_stage_(cfg.bus.ascent_stage), x_(c.registry()), core_(make_core(false)), pending_(core_), steer_(c) {
    load(cfg);
  }

  void start() override {
    // The sampling rides on READACCS: at it and every 0.5 s after it within the cycle.
    servicer_.add_cycle_task([this](Context& ctx) { sample_in_cycle(ctx, 0); });
    c_.restart_table().define_job(kGroupAbort, kPhaseAbort,
                                  JobSpec{"ABTRSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
  }

  AbortReadout readout() const override {
    const Erasable& e = c_.erasable();
    AbortReadout r;
    r.flags = read_flags(e, *x_.abtflag);
    r.major_mode = (r.flags & fl::kP71) ? 71 : (r.flags & fl::kP70) ? 70 : 0;
    if (r.major_mode) r.t_abort_s = read_dp(e, *x_.tabort) / 100.0;
    if (r.flags & fl::kP70 && r.flags & fl::kP71) r.t_stage_s = read_dp(e, *x_.tstage) / 100.0;
    r.t_arrival_s = read_dp(e, *x_.tarrive) / 100.0;
    if (r.flags & fl::kCutoff) r.t_cutoff_s = read_dp(e, *x_.tcutoff) / 100.0;
    r.t_go_s = read_dp(e, *x_.tgo) / 100.0;
    for (int i = 0; i < 3; ++i) r.r_aim_mci_m[i] = read_dp(e, *x_.raim, i);
    r.cycles = core_.cycles;
    r.lambert_failures = core_.lambert_failures;
    r.search_state = sp_value(e.read(x_.abtsrch->address));
    if (r.search_state != 0) r.t_injection_s = read_dp(e, *x_.tigabt) / 100.0;
    r.search_trials = search_trials_;
    r.search_mct = search_mct_;
    r.search_done_s = search_done_s_;
    return r;
  }

 private:
  struct Core {
    G guid;
    lg::AscentIntercept<A> intercept;
    typename G::Targets tg;
    Clock last_piptime{};
    int cycles = 0;           // guidance cycles since the abort
    int filter_cycles = 0;    // cycles since the 1/a_T filter (re)started
    int lambert_failures = 0;
    V<1> u_ignition{};        // a coast abort's first thrust direction: along the Delta V required
    bool coast = false;       // the engine was off at the abort
    Clock t_lit{};            // a coast abort's ignition (PIPTIME of the cycle that lit it)
  };

  Core make_core(bool ascent_engine, bool coast = false) const {
    lg::EGuidanceParams p;
    // From the coast the burn gains speed mostly along the track and changes little angular
    // momentum per second of T_go: T_go from the speed to be gained, as the DOI's.
    p.t_go_from_speed = coast;
    p.mu_m3ps2 = mu_;
    p.ve_nominal_mps = ascent_engine ? cfg_.ve_ascent_mps : cfg_.ve_descent_mps;
    p.freeze_s = cfg_.freeze_s;
    p.cutoff_s = cfg_.cutoff_s;
    return Core{G(p), lg::AscentIntercept<A>({}, {}, lgc::orbit::mu_m3ps2<A>(mu_)), {}, {}, 0, 0, 0, {}, coast, {}};
  }

  // The pad load (the ground's work: no cycles charged). The CSM's state is SERVICER's (RCSM,
  // VCSM, TCSM, from the load's `csm`); none loaded (all zero) is alarm 1632 at an abort.
  void load(const LgcConfig& cfg) {
    Erasable& e = c_.erasable();
    write_sp(e, *x_.abtflag, 0.0);
    write_dp(e, *x_.tcutoff, -1.0);
    const StateVectorLoad& csm = cfg.load.csm;
    have_csm_ = csm.r_mci_m[0] != 0.0 || csm.r_mci_m[1] != 0.0 || csm.r_mci_m[2] != 0.0;
  }

  // ---- R10/R11's abort check: a task every 0.5 s -------------------------------------------------
  void sample_in_cycle(Context& ctx, int k) {
    if (ctx.time() >= sim::from_seconds(cfg_.arm_s)) sample(ctx);
    if ((k + 1) * kSampleCs < period_cs_)
      ctx.waitlist(kSampleCs, "R10R11", [this, k](Context& c2) { sample_in_cycle(c2, k + 1); });
  }

  void sample(Context& ctx) {
    mct::charge(kSampleMct);
    Erasable& e = ctx.erasable();
    int f = read_flags(e, *x_.abtflag);
    const int f0 = f;
    const bool stage = ctx.channels().test(io::chan::kAbortWithAscent);
    const bool abort = ctx.channels().test(io::chan::kAbortWithDescent);
    if (stage && !(f & (fl::kP71 | fl::kRefused71 | fl::kRequested71))) {
      f |= fl::kRequested71;
      ctx.novac("P71", kAbortJobPriority, [this](Context& c2) { return c2.step() == 0 ? abort_job(c2, 71) : abort_targeting(c2, 71); });
    } else if (abort && !(f & (fl::kP70 | fl::kP71 | fl::kRefused70 | fl::kRequested70 | fl::kRequested71))) {
      f |= fl::kRequested70;
      ctx.novac("P70", kAbortJobPriority, [this](Context& c2) { return c2.step() == 0 ? abort_job(c2, 70) : abort_targeting(c2, 70); });
    }
    commit_flags(ctx, f0, f);
  }

  // ABTFLAG is changed by jobs (the abort job, SERVICER's guidance) and tasks (the sampling, the
  // cutoff), and a step's writes are released when it completes: a task's bit set while a job's
  // step runs would be lost under that step's whole-word write. So each step hands over only the
  // bits it changed, merged into the word as it is at the release.
  void commit_flags(Context& ctx, int before, int after) {
    const int set = after & ~before, clear = before & ~after;
    if (set == 0 && clear == 0) return;
    ctx.at_completion([this, set, clear](sim::time_ns) {
      Erasable& m = c_.erasable();
      m.write(x_.abtflag->address, sp_raw((read_flags(m, *x_.abtflag) | set) & ~clear));
    });
  }

  // The LGC's own judgement that it has landed: P66 and its height above the site under the limit.
  bool landed(const Erasable& e) const {
    if (!x_.wchphase || !x_.rgu) return false;
    return sp_value(e.read(x_.wchphase->address)) == kLandingDescentPhase &&
           get<A, 24, dim::M>(e, *x_.rgu, 0) < A::template q<24, dim::M>(cfg_.landed_height_ft * sim::units::kFtToM);
  }

  // ---- the abort job ------------------------------------------------------------------------------
  Step abort_job(Context& ctx, int mode) {
    mct::charge(kSetupMct);
    Erasable& e = ctx.erasable();
    int f = read_flags(e, *x_.abtflag);
    const int f0 = f;
    f &= ~(mode == 70 ? fl::kRequested70 : fl::kRequested71);
    const int refused = mode == 70 ? fl::kRefused70 : fl::kRefused71;
    if (!(f & (fl::kP70 | fl::kP71)) && landed(e)) {
      ctx.alarm(abort_alarm::kLanded);
      commit_flags(ctx, f0, f | refused);
      return Step::done();
    }
    if (mode == 70 && landed_stage_) {
      ctx.alarm(abort_alarm::kNoDescentStage);
      commit_flags(ctx, f0, f | refused);
      return Step::done();
    }
    const Clock now = A::template q<28, dim::Cs>(std::round(sim::to_seconds(ctx.time()) * 100.0));
    write_sp(e, *x_.modreg, static_cast<double>(mode));
    if (mode == 71 && (f & fl::kP70)) {
      // Staging in P70: the same aim point, the filter started again on the ascent engine.
      put<A>(e, *x_.tstage, now);
      commit_flags(ctx, f0, f | fl::kP71 | fl::kRestartFilter);
      return Step::done();
    }
    f |= mode == 70 ? fl::kP70 : fl::kP71;
    put<A>(e, *x_.tabort, now);
    if (mode == 71) put<A>(e, *x_.tstage, now);
    put<A>(e, *x_.tguid, now + A::template q<28, dim::Cs>(kClockLeadS * 100.0));
    const bool burning = ctx.channels().test(io::chan::kEngineOn) && !ctx.channels().test(io::chan::kEngineOff);
    const bool before_tig = x_.land_tig != nullptr && now < get<A, 28, dim::Cs>(e, *x_.land_tig);
    if (!burning && before_tig && cfg_.free_fall_arrival_s > 0.0) {
      // R-446 8.2, the equal-period descent's natural abort: no burn; P20 (listed after abort)
      // starts now, on the time the LEM is back at the injection point with the CSM.
      if (landing_) landing_->end(ctx);
      if (r12_) r12_->set_bypass(ctx, true);
      put<A>(e, *x_.tarrive, A::template q<28, dim::Cs>(std::round(cfg_.free_fall_arrival_s * 100.0)));
      commit_flags(ctx, f0, f | fl::kFreeFall | fl::kTargeted | fl::kEngineOff);
      return Step::done();
    }
    if (landing_) landing_->end(ctx);
    ctx.phase_change(kGroupAbort, kPhaseAbort);
    if (r12_) r12_->set_bypass(ctx, true);
    if (burning) {
      light(ctx, mode == 70);
    } else {
      f |= fl::kIgnitionPending;
    }
    commit_flags(ctx, f0, f);
    // A step's writes are released when its computation completes: the ending of P63 and the
    // engine come first, in a short step, before the targeting's conics (~0.4 s of MCTs), so that
    // no task of P63's (its ignition at TIG) runs in between on the words as they were.
    return Step::next(1);
  }

  // Step 1 of the abort job: the targeting, then the guidance installed in SERVICER.
  Step abort_targeting(Context& ctx, int mode) {
    mct::charge(kSetupMct);
    Erasable& e = ctx.erasable();
    int f = read_flags(e, *x_.abtflag);
    const int f0 = f;
    const bool coast = (f & fl::kIgnitionPending) != 0;
    const Clock t_abort = get<A, 28, dim::Cs>(e, *x_.tabort);
    if (coast && searches(e, t_abort)) {
      // R-446 8.2: the aim point from the search, a background job that SERVICER pre-empts; the
      // guidance is installed when it completes. A restart before then comes back here (no
      // kTargeted yet) and starts the search again.
      write_sp(e, *x_.abtsrch, kSearchRunning);
      ctx.novac("ABTSRCH", cfg_.coast_search.priority, [this, mode](Context& c2) { return coast_search(c2, mode); });
      commit_flags(ctx, f0, f);
      return Step::done();
    }
    pending_ = make_core(mode == 71, coast);
    pending_.coast = coast;
    f = target(ctx, e, t_abort, f);
    f |= fl::kTargeted;
    commit_flags(ctx, f0, f);
    install_guidance(ctx);
    return Step::done();
  }

  void install_guidance(Context& ctx) {
    ctx.at_completion([this](sim::time_ns) {
      core_ = pending_;
      servicer_.set_guidance([this](Context& c2, int step) { return step == 0 ? targeting(c2) : guidance(c2); });
    });
  }

  // A coast abort outside the polynomial's scheme, with a CSM state to aim at, searches.
  bool searches(const Erasable& e, Clock t_abort) const {
    if (!cfg_.coast_search.enabled || !have_csm_) return false;
    if (x_.land_tig == nullptr) return true;
    return t_abort - get<A, 28, dim::Cs>(e, *x_.land_tig) < A::template q<28, dim::Cs>(-kPolynomialBeforeTigS * 100.0);
  }

  // The search job (R-446 8.2 with Figs. 8.1, 5.6 and 5.7; lgc/targeting/abort_aimpoint.hpp): the
  // LEM predicted by Kepler from SERVICER's state to the injection time t1 = the abort + lead_s,
  // the stored CSM state, the walk in t_A to the least Delta V_T within the perilune limit. Its
  // Delta V1 at t1 is the first thrust direction; the E guidance then flies to the aim point.
  Step coast_search(Context& ctx, int mode) {
    const mct_t mct_before = mct::current != nullptr ? mct::current->used() : 0;
    mct::charge(kSetupMct);
    Erasable& e = ctx.erasable();
    int f = read_flags(e, *x_.abtflag);
    const int f0 = f;
    pending_ = make_core(mode == 71, true);
    pending_.coast = true;
    Core& k = pending_;
    k.tg.mode = lg::AscentMode::radius_control;
    k.tg.r_d = A::template q<24, dim::M>(cfg_.r_burnout_m);
    const Clock piptime = get<A, 28, dim::Cs>(e, *x_.piptime);
    const auto r_now = getv<A, 24, dim::M>(e, *x_.rn);
    const auto v_now = getv<A, 7, dim::MPerCs>(e, *x_.vn);
    const Clock t1 = get<A, 28, dim::Cs>(e, *x_.tabort) + A::template q<28, dim::Cs>(cfg_.coast_search.lead_s * 100.0);
    const auto mu = lgc::orbit::mu_m3ps2<A>(mu_);
    const auto lem = lgc::orbit::kepler<A>(fx::rescale<27>(r_now), v_now, t1 - piptime, mu);
    bool found = false;
    int trials = 0;
    if (lem.status == lgc::orbit::Status::ok) {
      lt::AbortAimProblem<A> p = lt::scale_abort_limits<A>(cfg_.coast_search.aim, cfg_.coast_search.moon_radius_m, mu_);
      p.r1 = lem.r;
      p.v_before = lem.v;
      p.r_csm = getv<A, 27, dim::M>(e, *x_.rcsm);
      p.v_csm = fx::rescale<7>(getv<A, 5, dim::MPerCs>(e, *x_.vcsm));
      p.dt_csm = t1 - get<A, 28, dim::Cs>(e, *x_.tcsm);
      const lt::AbortAimOutcome<A> o = lt::find_abort_aimpoint<A>(p);
      trials = o.trials;
      found = o.status == lt::AbortAimStatus::ok || o.status == lt::AbortAimStatus::constrained;
      if (found) {
        // The guidance clock's origin halfway between t1 and the arrival: Fig. 8.2's coasts reach
        // 6,900 s (340 deg of CSM travel), beyond what TGUIDABT's abort + 1,000 s leaves the B19
        // clock (5,242 s either side of its origin) on either end.
        put<A>(e, *x_.tguid, t1 + mul<28>(o.aim.t_a, A::template q<0>(0.5)));
        put<A>(e, *x_.dv1abt, o.aim.dv1);
        put<A>(e, *x_.dv2abt, o.aim.dv2);
        const V<1> u_dv1 = fx::unit(o.dv1);
        found = aim_at(e, k, piptime, t1 + o.aim.t_a, r_now, v_now, &u_dv1);
        k.tg.r_d = fx::abval(fx::rescale<24>(lem.r));  // the first r_D: the radius at t1 (aim_at)
      }
    }
    put<A>(e, *x_.tigabt, t1);
    write_sp(e, *x_.abtsrch, found ? kSearchFound : kSearchNone);
    if (!found) f = park(e, k, r_now, v_now, f);
    f |= fl::kTargeted;
    commit_flags(ctx, f0, f);
    const mct_t used = (mct::current != nullptr ? mct::current->used() : 0) - mct_before;
    ctx.at_completion([this, trials, used](sim::time_ns t) {
      search_trials_ = trials;
      search_mct_ = used;
      search_done_s_ = sim::to_seconds(t);
    });
    install_guidance(ctx);
    return Step::done();
  }

  // The engine on; with the descent engine the THRUST counter to the DECA's stop (THROTUP).
  void light(Context& ctx, bool descent) {
    ctx.set_channel(io::chan::kEngineOff, false);
    ctx.set_channel(io::chan::kEngineOn, true);
    if (!descent) return;
    ctx.at_completion([this](sim::time_ns) {
      Erasable& m = c_.erasable();
      m.write(addr::kThrust, sp_raw(sp_value(m.read(addr::kThrust)) + kThrottleUpPulses));
    });
    ctx.set_channel(io::chan::kDriveThrust, true);
  }

  // R-446 8.3.2: t_A from the polynomial, the CSM advanced to it; else a parking orbit.
  int target(Context& ctx, Erasable& e, Clock now, int f) {
    Core& k = pending_;
    const auto r_now = getv<A, 24, dim::M>(e, *x_.rn);
    const auto v_now = getv<A, 7, dim::MPerCs>(e, *x_.vn);
    k.tg.mode = lg::AscentMode::radius_control;
    k.tg.r_d = A::template q<24, dim::M>(cfg_.r_burnout_m);
    bool aim = have_csm_ && cfg_.has_polynomial() && x_.land_tig != nullptr;
    if (!have_csm_) ctx.alarm(abort_alarm::kNoCsmState);
    Clock t_arrive{};
    if (aim) {
      Clock t_abort = now - get<A, 28, dim::Cs>(e, *x_.land_tig);
      const auto span = A::template q<28, dim::Cs>(cfg_.toa_span_s * 100.0);
      // An abort in the last minute before TIG takes the polynomial's value at TIG (the LEM is
      // all but at the ignition point); earlier ones are coast aborts, the search's (R-446 8.2).
      if (t_abort < Clock{} && A::template q<28, dim::Cs>(-kPolynomialBeforeTigS * 100.0) < t_abort) t_abort = Clock{};
      aim = !(t_abort < Clock{}) && !(span < t_abort);
      if (aim) {
        // Horner in x = t / span (B1), the coefficients in cs at B20.
        const Q<1> xq = div<1>(t_abort, span);
        const auto c = [&](int i) { return A::template q<20, dim::Cs>(cfg_.toa_poly_s[i] * 100.0); };
        Q<20, dim::Cs> p = c(3);
        for (int i = 2; i >= 0; --i) p = c(i) + mul<20>(xq, p);
        t_arrive = get<A, 28, dim::Cs>(e, *x_.land_tig) + fx::rescale<28>(p);
      }
    }
    if (aim && aim_at(e, k, now, t_arrive, r_now, v_now, nullptr)) return f;
    return park(e, k, r_now, v_now, f);
  }

  // The aim point R_CM(t_arrive), the stored CSM state advanced by Kepler, and the intercept on it
  // (R-446 8.3.2 for the polynomial's t_A, 8.2 for the search's). False if t_arrive is out of the
  // guidance clock's reach or Kepler fails. From the coast, the first thrust along `u_ignition`
  // (the search's Delta V1) or else along the impulsive Delta V required from here (Lambert).
  bool aim_at(Erasable& e, Core& k, Clock now, Clock t_arrive, const V<24, dim::M>& r_now,
              const V<7, dim::MPerCs>& v_now, const V<1>* u_ignition) {
    const Clock tguid = get<A, 28, dim::Cs>(e, *x_.tguid);
    const auto tof = t_arrive - tguid;
    if (!(A::template q<28, dim::Cs>(60.0 * 100.0) < tof && tof < A::template q<28, dim::Cs>(5200.0 * 100.0)))
      return false;
    const auto rc = getv<A, 27, dim::M>(e, *x_.rcsm);
    const auto vc = fx::rescale<7>(getv<A, 5, dim::MPerCs>(e, *x_.vcsm));
    const auto kep = lgc::orbit::kepler<A>(rc, vc, t_arrive - get<A, 28, dim::Cs>(e, *x_.tcsm), lgc::orbit::mu_m3ps2<A>(mu_));
    if (kep.status != lgc::orbit::Status::ok) return false;
    const V<24, dim::M> r_aim = fx::rescale<24>(kep.r);
    const V<1> n_csm = fx::unit(fx::cross(rc, vc));
    putv<A>(e, *x_.raim, r_aim);
    putv<A>(e, *x_.unplane, n_csm);
    put<A>(e, *x_.tarrive, t_arrive);
    k.tg.n_plane = n_csm;
    k.intercept = lg::AscentIntercept<A>(r_aim, fx::rescale<19>(t_arrive - tguid), lgc::orbit::mu_m3ps2<A>(mu_));
    // R-446 6.2.5: "the starting value is not critical": here, and 400 s on (30 s from the
    // coast: the turn and a short burn).
    k.intercept.predict(r_now, fx::rescale<19>(now - tguid) + A::template q<19, dim::Cs>((k.coast ? 30.0 : 400.0) * 100.0));
    if (!k.coast) return true;
    // From the coast the burn is short (R-446 Fig. 8.4 case 1: 11 s): free altitude (6.2.4)
    // rather than radius control, whose 1/T_go^2 steers up and down over so short a burn. Its
    // burnout radius is predicted (Eq. 6.69) once T_go is known; r_D is only the first cycle's,
    // which places the first burnout prediction and so the first Lambert targets: the present
    // radius, not the powered abort's 50,000 ft (a coast abort at 150,000 ft aimed its first
    // targets from 100,000 ft below, and a 12 s burn cut off on them: 27 fps wrong).
    k.tg.mode = lg::AscentMode::free_altitude;
    k.tg.r_d = fx::abval(r_now);
    if (u_ignition != nullptr) {
      k.u_ignition = *u_ignition;
      return true;
    }
    lgc::orbit::LambertOptions<A> opt;
    opt.transfer = lgc::orbit::Transfer::by_normal;
    opt.has_normal = true;
    opt.normal = n_csm;
    const auto l = lgc::orbit::lambert<A>(fx::rescale<27>(r_now), kep.r, t_arrive - now, lgc::orbit::mu_m3ps2<A>(mu_), opt);
    k.u_ignition = l.status == lgc::orbit::Status::ok ? fx::unit(l.v1 - v_now) : preselected(r_now, v_now);
    return true;
  }

  // The parking orbit at the burnout radius, in the LEM's own plane (R-446 6.2.1). From the coast
  // (no CSM state, or no acceptable aim point) there is no burn: the descent orbit is itself a
  // parking orbit above R-446's 30,000 ft minimum perilune (8.3.1), and the E guidance cannot fly
  // one from there (radius control down to the powered abort's 50,000 ft from a coast at
  // 150,000 ft burned 6,500 fps to the tank's end on an escape; a circular orbit at the present
  // radius needs a horizontal braking the ascent steering does not make). P63 is ended all the same.
  int park(Erasable& e, Core& k, const V<24, dim::M>& r_now, const V<7, dim::MPerCs>& v_now, int f) {
    const V<1> n_lem = fx::unit(fx::cross(r_now, v_now));
    putv<A>(e, *x_.unplane, n_lem);
    if (k.coast) return (f | fl::kParking | fl::kEngineOff) & ~fl::kIgnitionPending;
    k.tg = lg::parking_orbit_targets<A>(k.tg.r_d, A::template q<30, lg::gdim::M3PerCs2>(mu_ * 1e-4), n_lem);
    return f | fl::kParking;
  }

  // ---- the guidance in the SERVICER job -------------------------------------------------------
  bool flying(const Erasable& e) const {
    const int f = read_flags(e, *x_.abtflag);
    return (f & fl::kTargeted) && !(f & fl::kEngineOff);
  }

  Q<19, dim::Cs> guidance_clock(const Erasable& e) const {
    return fx::rescale<19>(get<A, 28, dim::Cs>(e, *x_.piptime) - get<A, 28, dim::Cs>(e, *x_.tguid));
  }

  // Step 0: Eqs. 6.70-6.71, the targets for this cycle from Lambert.
  Step targeting(Context& ctx) {
    Erasable& e = ctx.erasable();
    if (!flying(e)) return Step::done();
    pending_ = core_;
    if (!(read_flags(e, *x_.abtflag) & fl::kParking) &&
        pending_.intercept.update(guidance_clock(e), pending_.tg) != lgc::orbit::Status::ok)
      ++pending_.lambert_failures;
    put<A>(e, *x_.rdotd, pending_.tg.rdot_d);
    put<A>(e, *x_.vthetad, pending_.tg.vtheta_d);
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::next(1);
  }

  // Step 1: the E guidance cycle, the attitude and the cutoff.
  Step guidance(Context& ctx) {
    Erasable& e = ctx.erasable();
    pending_ = core_;
    Core& k = pending_;
    mct::charge(kBookkeepingMct);
    int f = read_flags(e, *x_.abtflag);
    const int f0 = f;
    if (f & fl::kRestartFilter) {
      // Staged: the ascent engine's thrust and Isp, measured afresh (the aim point kept).
      Core fresh = make_core(true, k.coast);
      fresh.intercept = k.intercept;
      fresh.tg = k.tg;
      fresh.last_piptime = k.last_piptime;
      fresh.cycles = k.cycles;
      fresh.lambert_failures = k.lambert_failures;
      k = fresh;
      f &= ~fl::kRestartFilter;
    }
    const Clock piptime = get<A, 28, dim::Cs>(e, *x_.piptime);
    const typename A::template M<1> refsmmat = read_refsmmat<A>(e, *x_.refsmmat);
    typename G::Nav nav =
        read_e_guidance_nav<A>(e, {x_.rn, x_.vn, x_.delvnav}, guidance_clock(e), piptime, k.last_piptime, refsmmat);
    // The filter takes a cycle only when the thrust was steady through it: not the cycle of the
    // abort or the staging (the throttle moved, the engines changed), not a cycle in which the
    // thrust axis turned (the reorientation reads the chord of the turn, as P12's pitch-over).
    const auto ux = getv<A, 1>(e, *x_.unitx);
    const auto cos_turn = fx::rescale<1>(fx::dot(ux, getv<A, 1>(e, *x_.unitxold)));
    nav.thrusting_whole_cycle = k.filter_cycles > 0 && !(f & fl::kIgnitionPending) &&
                                cos_turn > A::template q<1>(std::cos(3.14159265358979 / 180.0));
    const typename G::Output o = k.guid.step(nav, k.tg);
    k.last_piptime = piptime;
    ++k.cycles;
    ++k.filter_cycles;
    const bool have_guidance = o.t_go > Q<17, dim::Cs>{};
    if (have_guidance) {
      k.intercept.predict(o.r_bo, nav.t + fx::rescale<19>(o.t_go));
    } else if (k.coast) {
      // R-446 6.2.5's starting value, kept current until the E guidance has a T_go (two thrusting
      // cycles into the burn, for the 1/a_T filter): the LEM carried along its coast to the
      // expected burnout, the ignition (t1, or now) plus coast_burn_s. A coast abort's burn is
      // about that long, shorter than the guidance needs to converge from a stale prediction, so
      // the first targets must already be the right ones.
      const Clock t_ign = (f & fl::kIgnitionPending) ? std::max(get<A, 28, dim::Cs>(e, *x_.tigabt), piptime) : k.t_lit;
      const Clock t_bo = t_ign + A::template q<28, dim::Cs>(cfg_.coast_burn_s * 100.0);
      const Q<17, dim::Cs> ahead = t_bo < piptime ? Q<17, dim::Cs>{} : fx::rescale<17>(t_bo - piptime);
      k.intercept.predict(nav.r + fx::rescale<24>(nav.v * ahead), nav.t + fx::rescale<19>(ahead));
    }
    putv<A>(e, *x_.unitxold, ux);
    put<A>(e, *x_.tgo, o.t_go);
    put<A>(e, *x_.veest, o.v_e);

    // R-446 8.3.2: the preselected attitude while the LEM turns, then the E guidance's.
    const bool hold = piptime - get<A, 28, dim::Cs>(e, *x_.tabort) <
                      A::template q<28, dim::Cs>(cfg_.preselected_hold_s * 100.0);
    const V<1> pre = k.coast ? k.u_ignition : preselected(nav.r, nav.v);
    // From the coast the LEM turns along the first thrust direction and holds it until it is lit.
    const bool unlit_coast = k.coast && (f & fl::kIgnitionPending);
    const V<1> u = (hold || !have_guidance || unlit_coast) ? pre : o.u_thrust;
    // The search's injection time t1 (TIGABT, zero without a search) is the earliest ignition.
    if ((f & fl::kIgnitionPending) && !(piptime < get<A, 28, dim::Cs>(e, *x_.tigabt)) &&
        fx::rescale<1>(fx::dot(ux, pre)) > A::template q<1>(std::cos(10.0 * 3.14159265358979 / 180.0))) {
      light(ctx, !(f & fl::kP71));
      f &= ~fl::kIgnitionPending;
      k.filter_cycles = -1;  // the next cycle is lit part of the way only
      k.t_lit = piptime;
    }
    putv<A>(e, *x_.unfc, u);
    bool engaged = (f & fl::kSteering) != 0;
    steer_.drive(ctx, calcga<A>(u, k.tg.n_plane, refsmmat), engaged);
    if (engaged) f |= fl::kSteering;
    // As P12: the cutoff once T_go is under the window, even when a jump of the 1/a_T filter took
    // T_go through zero between two cycles (then at once: the time is already past).
    if (o.cutoff_due && !(f & fl::kCutoff)) {
      const Clock t_cut = get<A, 28, dim::Cs>(e, *x_.tguid) + fx::rescale<28>(o.t_cutoff);
      put<A>(e, *x_.tcutoff, t_cut);
      ctx.waitlist_at(std::max(ctx.time(), ns_of_cs(A::value(t_cut))), "ENGINOFF", [this](Context& c2) { cut_off(c2); });
      f |= fl::kCutoff;
    }
    commit_flags(ctx, f0, f);
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::done();
  }

  // 45 deg (preselected_pitch_deg) above the local horizontal, forward along the motion.
  V<1> preselected(const V<24, dim::M>& r, const V<7, dim::MPerCs>& v) const {
    const V<1> rhat = fx::unit(r);
    const V<1> n = fx::unit(fx::cross(r, v));
    const V<1> that = fx::unit(fx::rescale<1>(fx::cross(n, rhat)));
    const double p = cfg_.preselected_pitch_deg * 3.14159265358979 / 180.0;
    const Q<1> cp = A::template q<1>(std::cos(p)), sp = A::template q<1>(std::sin(p));
    return fx::unit(fx::rescale<1>(that * cp + rhat * sp));
  }

  void cut_off(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    ctx.set_channel(io::chan::kEngineOn, false);
    ctx.set_channel(io::chan::kEngineOff, true);
    Erasable& e = ctx.erasable();
    const int f0 = read_flags(e, *x_.abtflag);
    commit_flags(ctx, f0, f0 | fl::kEngineOff);
  }

  // The restart job of group 5.
  Step restart(Context& ctx) {
    mct::charge(kBookkeepingMct);
    Erasable& e = ctx.erasable();
    int f = read_flags(e, *x_.abtflag);
    const int f0 = f;
    // An abort job lost before its first step completed: requested again (the sampling sees the
    // discrete); lost after it, before the targeting completed: its step 1 again.
    f &= ~(fl::kRequested70 | fl::kRequested71);
    if ((f & (fl::kP70 | fl::kP71)) && !(f & fl::kTargeted)) {
      const int mode = (f & fl::kP71) ? 71 : 70;
      ctx.novac(mode == 71 ? "P71" : "P70", kAbortJobPriority,
                [this, mode](Context& c2) { return abort_targeting(c2, mode); }, 1);
    }
    if ((f & fl::kTargeted) && !(f & fl::kEngineOff) && !(f & fl::kIgnitionPending)) {
      light(ctx, !(f & fl::kP71));
      if (f & fl::kCutoff)
        ctx.waitlist_at(std::max(ctx.time(), ns_of_cs(read_dp(e, *x_.tcutoff))), "ENGINOFF",
                        [this](Context& c2) { cut_off(c2); });
    }
    if (!ctx.channels().test(io::chan::kEnableImuErrorCounters) && (f & fl::kSteering)) {
      CduSteering<A>::reset_after_restart(e);
      f &= ~fl::kSteering;
    }
    commit_flags(ctx, f0, f);
    return Step::done();
  }

  Computer& c_;
  Servicer& servicer_;
  LandingProgram* landing_;
  R12* r12_;
  AbortConfig cfg_;
  double mu_;
  int period_cs_;  // SERVICER's cycle: the sampling's span after each READACCS
  bool landed_stage_;  // loaded as the ascent stage alone: no descent engine to abort with
  bool have_csm_ = false;
  AbortErasable x_;
  // The last search's count of trials, its MCTs and the time it completed (for the readout: not the
  // LGC's words).
  int search_trials_ = 0;
  mct_t search_mct_ = 0;
  double search_done_s_ = -1.0;
  Core core_;
  Core pending_;
  CduSteering<A> steer_;
};

}  // namespace

std::unique_ptr<AbortProgram> make_abort_program(Computer& c, Servicer& servicer, const LgcConfig& cfg,
                                                 LandingProgram* landing, R12* r12) {
  if (cfg.abort.arithmetic == Arithmetic::reference)
    return std::make_unique<Abort<fx::RefArith>>(c, servicer, cfg, landing, r12);
  return std::make_unique<Abort<fx::FlightArith>>(c, servicer, cfg, landing, r12);
}

std::unique_ptr<Started> start_abort(StartContext& ctx) {
  Servicer* servicer = ctx.started.find<Servicer>();
  if (!servicer) throw std::invalid_argument("abort runs in servicer: list servicer before abort");
  // The DOI before a landing shares the E guidance's words (TGO, TCUTOFF, VEEST ...) one after the
  // other; P12 is a lift-off: an abort from the surface is a launch (abort_alarm::kLanded).
  if (std::find(ctx.cfg.programs.begin(), ctx.cfg.programs.end(), "p12") != ctx.cfg.programs.end())
    throw std::invalid_argument("lgc.programs: abort and p12 share the E guidance's erasable, and a lift-off is not an abort: list one");
  std::unique_ptr<AbortProgram> p =
      make_abort_program(ctx.computer, *servicer, ctx.cfg, ctx.started.find<LandingProgram>(), ctx.started.find<R12>());
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"ABTFLAG", "ABTFLAG", 0, false, 1.0, "-"});
  list.add(reg, {"TABORT", "TABORT", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"TARRABT", "TARRABT", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"ABTSRCH", "ABTSRCH", 0, false, 1.0, "-"});
  list.add(reg, {"TIGABT", "TIGABT", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"DV1ABT", "DV1ABT", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"DV2ABT", "DV2ABT", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"TGO", "TGO", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"TCUTOFF", "TCUTOFF", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"VEEST", "VEEST", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"RDOTD", "RDOTD", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"VTHETAD", "VTHETAD", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add_vector(reg, "UNFC", 1.0, "-");
  return hold(std::move(p));
}

}  // namespace lgc::programs
