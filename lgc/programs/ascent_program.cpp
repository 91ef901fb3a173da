#include "lgc/programs/ascent_program.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/guidance/ascent_intercept.hpp"
#include "lgc/guidance/ascent_targets.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_angles.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/e_guidance_nav.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/long_call.hpp"
#include "lgc/programs/pinball.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {
namespace {

namespace lg = lgc::guidance;
namespace dim = fx::dim;

using sim::units::kFtToM;
constexpr double kNominalPoweredTimeS = 421.0;  // R-446 Fig. 6.8: the first burnout-time guess
constexpr int kGroupAscent = 3;       // SERVICER has 1 and 2, the aim point program 4
constexpr int kRestartPriority = 30;  // re-establish the burn before anything else runs
constexpr int kFlagIgnition = 1, kFlagSteering = 2, kFlagCutoff = 4, kFlagEngineOff = 8;
// The crew's go (V99): given, ignition time passed waiting for it, refused (V34).
constexpr int kFlagGo = 16, kFlagWaitGo = 32, kFlagNoGo = 64;
// The steering and cutoff bookkeeping around the E guidance (flag tests, CDU differences, the
// Waitlist call's own cost is charged by the Context): about 60 basic instructions.
constexpr mct_t kBookkeepingMct = 60 * fx::cost_basis::kTwo;

// Erasable of P12 (see the header).
struct AscentErasable {
  const ErasableVar *tignom, *tarrive, *raim, *unplane, *rdesired, *rdotd, *vthetad, *tgo, *tcutoff, *unfc, *veest,
      *cdud, *cduc, *unitxold, *ascflag;
  // SERVICER's, read here.
  const ErasableVar *piptime, *rn, *vn, *delv, *unitx, *surfflag, *tliftoff, *mum, *refsmmat;

  explicit AscentErasable(ErasableRegistry& reg) {
    tignom = &reg.allocate("TIGNOM", 2, 28, "cs");
    tarrive = &reg.allocate("TARRIVE", 2, 28, "cs");
    raim = &reg.allocate("RAIM", 6, 24, "m");
    unplane = &reg.allocate("UNPLANE", 6, 1, "");
    rdesired = &reg.allocate("RDESIRED", 2, 24, "m");
    rdotd = &reg.allocate("RDOTD", 2, 7, "m/cs");
    vthetad = &reg.allocate("VTHETAD", 2, 7, "m/cs");
    tgo = &reg.allocate("TGO", 2, 17, "cs");
    tcutoff = &reg.allocate("TCUTOFF", 2, 28, "cs");
    unfc = &reg.allocate("UNFC", 6, 1, "");
    veest = &reg.allocate("VEEST", 2, 6, "m/cs");
    cdud = &reg.allocate("CDUD", 3, -1, "rev");
    cduc = &reg.allocate("CDUC", 3, -1, "rev");
    unitxold = &reg.allocate("UNITXOLD", 6, 1, "");
    ascflag = &reg.allocate("ASCFLAG", 1, 14, "");
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("P12 needs SERVICER's ") + n);
      return v;
    };
    piptime = need("PIPTIME");
    rn = need("RN");
    vn = need("VN");
    delv = need("DELVNAV");
    unitx = need("UNITX");
    surfflag = need("SURFFLAG");
    tliftoff = need("TLIFTOFF");
    mum = need("MUM");
    refsmmat = need("REFSMMAT");
  }
};

int flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }

template <class A>
class P12 final : public AscentProgram {
 public:
  using G = lg::EGuidance<A>;
  template <int B, class D = dim::None>
  using Q = typename A::template Q<B, D>;
  template <int B, class D = dim::None>
  using V = typename A::template V<B, D>;

  P12(Computer& c, Servicer& s, const LgcConfig& cfg, const AscentBurn& burn)
      : c_(c), servicer_(s), cfg_(burn.guidance), liftoff_s_(burn.t_ignition_s), burn_(burn), x_(c.registry()),
        core_{make_core(cfg)}, pending_{core_} {
    load(cfg);
    pending_ = core_;
  }

  void set_go_no_go(std::function<void(Context&)> ask, double lead_s) override {
    ask_ = std::move(ask);
    ask_lead_s_ = lead_s;
  }

  void go(Context& ctx, bool proceed) override {
    Erasable& e = ctx.erasable();
    const int f = flags(e, *x_.ascflag);
    e.write(x_.ascflag->address, sp_raw(f | (proceed ? kFlagGo : kFlagNoGo)));
    if (proceed && (f & kFlagWaitGo) && !(f & kFlagIgnition)) ignite(ctx);  // TIG has passed: light now
  }

  void start() override {
    // R-446 6.3: the engine is lit at the ignition time the program was given.
    long_call(c_, sim::from_seconds(liftoff_s_), "IGNITION", [this](Context& ctx) { ignite(ctx); });
    if (ask_) {
      const sim::time_ns t = std::max<sim::time_ns>(c_.now(), sim::from_seconds(liftoff_s_ - ask_lead_s_));
      long_call(c_, t, "ENGINASK", [this](Context& ctx) { ask_(ctx); });
    }
    // Restart group 3: a restart clears the Waitlist (and a GOJAM channels 11-14), so P12
    // re-establishes its ignition, its burn and its cutoff from ASCFLAG, TLIFTOFF and TCUTOFF.
    c_.restart_table().define_job(kGroupAscent, 1,
                                  JobSpec{"P12RSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
    c_.phase_change(kGroupAscent, 1);
    servicer_.set_guidance([this](Context& ctx, int step) { return step == 0 ? targeting(ctx) : guidance(ctx); });
  }

  void ignite(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    if (ask_) {
      const int f = flags(ctx.erasable(), *x_.ascflag);
      if (f & kFlagNoGo) return;
      if (!(f & kFlagGo)) {  // no go yet: the engine waits for the crew
        ctx.erasable().write(x_.ascflag->address, sp_raw(f | kFlagWaitGo));
        return;
      }
    }
    ctx.set_channel(io::chan::kEngineOff, false);
    ctx.set_channel(io::chan::kEngineOn, true);
    Erasable& e = ctx.erasable();
    e.write(x_.ascflag->address, sp_raw(flags(e, *x_.ascflag) | kFlagIgnition));
  }

  void cut_off(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    ctx.set_channel(io::chan::kEngineOn, false);
    ctx.set_channel(io::chan::kEngineOff, true);
    Erasable& e = ctx.erasable();
    e.write(x_.ascflag->address, sp_raw(flags(e, *x_.ascflag) | kFlagEngineOff));
    ctx.phase_change(kGroupAscent, 0);  // the burn is over: nothing left to re-establish
  }

  // The restart job of group 3.
  Step restart(Context& ctx) {
    mct::charge(kBookkeepingMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *x_.ascflag);
    const auto at = [&](const ErasableVar& v) {
      return std::max(ctx.time(), static_cast<sim::time_ns>(std::llround(read_dp(e, v) * 1e7)));
    };
    if (!(f & kFlagIgnition)) {
      long_call(ctx, at(*x_.tliftoff), "IGNITION", [this](Context& c2) { ignite(c2); });
      if (ask_ && !(f & (kFlagGo | kFlagNoGo)))  // the question was lost with the restart: ask again
        ctx.waitlist_at(std::max(ctx.time() + 10'000'000, at(*x_.tliftoff) - sim::from_seconds(ask_lead_s_)), "ENGINASK",
                        [this](Context& c2) { ask_(c2); });
    } else if (!(f & kFlagEngineOff)) {
      // A GOJAM turned the engine off with channel 11: the burn goes on.
      ctx.set_channel(io::chan::kEngineOff, false);
      ctx.set_channel(io::chan::kEngineOn, true);
      if (f & kFlagCutoff) ctx.waitlist_at(at(*x_.tcutoff), "ENGINOFF", [this](Context& c2) { cut_off(c2); });
    }
    if (!ctx.channels().test(io::chan::kEnableImuErrorCounters) && (f & kFlagSteering)) {
      // The error counters were disabled (GOJAM): the CDUs will take their readings as the
      // commanded angles again, so the next guidance cycle starts the attitude drive afresh.
      for (int i = 0; i < 3; ++i) e.write(static_cast<addr::address_t>(addr::kCduXCmd + i), kPlusZero);
      f &= ~kFlagSteering;
      e.write(x_.ascflag->address, sp_raw(f));
    }
    return Step::done();
  }

  AscentReadout readout() const override {
    const Erasable& e = c_.erasable();
    AscentReadout r;
    const int f = flags(e, *x_.ascflag);
    r.ignited = f & kFlagIgnition;
    r.steering = f & kFlagSteering;
    r.cutoff_scheduled = f & kFlagCutoff;
    r.engine_off = f & kFlagEngineOff;
    r.t_go_s = read_dp(e, *x_.tgo) / 100.0;
    r.t_cutoff_s = read_dp(e, *x_.tcutoff) / 100.0;
    r.ve_mps = read_dp(e, *x_.veest) * 100.0;
    r.rdot_d_mps = read_dp(e, *x_.rdotd) * 100.0;
    r.vtheta_d_mps = read_dp(e, *x_.vthetad) * 100.0;
    r.cycles = core_.cycles;
    r.lambert_failures = core_.lambert_failures;
    return r;
  }

 private:
  // The program's working state beyond erasable (the E guidance's filter and loop state, the
  // intercept targeting's burnout prediction), at the guidance's scales.
  struct Core {
    G guid;
    lg::AscentIntercept<A> intercept;
    typename G::Targets tg;
    Q<28, dim::Cs> last_piptime{};
    int cycles = 0;
    int lambert_failures = 0;
  };

  Core make_core(const LgcConfig& cfg) const {
    lg::EGuidanceParams p;
    p.mu_m3ps2 = cfg.moon.mu_m3ps2;
    p.ve_nominal_mps = cfg_.ve_nominal_mps;
    p.freeze_s = cfg_.freeze_s;
    p.cutoff_s = cfg_.cutoff_s;
    p.t_go_from_speed = burn_.t_go_from_speed;
    const auto& a = cfg_.r_aim_mci_m;
    const double tof_cs = std::round((cfg_.t_arrival_s - cfg_.t_ignition_nominal_s) * 100.0);
    return Core{G(p),
                lg::AscentIntercept<A>(A::template v<24, dim::M>(a[0], a[1], a[2]),
                                       A::template q<19, dim::Cs>(tof_cs), lgc::orbit::mu_m3ps2<A>(cfg.moon.mu_m3ps2)),
                {}, {}, 0, 0};
  }

  // The pre-launch load (the ground's work: no cycles charged).
  void load(const LgcConfig& cfg) {
    if (liftoff_s_ < 0) throw std::invalid_argument(burn_.ignition_key + ": " + burn_.program + " needs the ignition time");
    if (cfg_.targeting == AscentTargeting::intercept && !(cfg_.t_arrival_s > cfg_.t_ignition_nominal_s + 60.0 &&
                                           cfg_.t_arrival_s < cfg_.t_ignition_nominal_s + 5200.0))
      throw std::invalid_argument("lgc.ascent.t_arrival_s: intercept needs a time of arrival 60..5200 s after "
                                  "t_ignition_nominal_s (write it, or enable ascent_case)");
    if (liftoff_s_ < cfg.servicer.start_s)
      throw std::invalid_argument(burn_.ignition_key + ": must not precede lgc.servicer.start_s");
    Erasable& e = c_.erasable();
    if (burn_.in_flight) {
      // A burn lit in flight (the DOI): TLIFTOFF is the LGC's one ignition time, read by SERVICER
      // only on the surface, so the load puts this burn's TIG there and the ignition task, the
      // restart and the steering clock below read it as they do for a lift-off.
      if (cfg.load.lem_initial != LemLoad::orbit)
        throw std::invalid_argument("lgc.load.lem_initial: " + burn_.program + " is lit in flight: the LEM must be loaded in orbit");
      write_dp(e, *x_.tliftoff, std::round(liftoff_s_ * 100.0));
    }
    write_dp(e, *x_.tignom, std::round(cfg_.t_ignition_nominal_s * 100.0));
    write_dp(e, *x_.tarrive, std::round(cfg_.t_arrival_s * 100.0));
    for (int i = 0; i < 3; ++i) {
      write_dp(e, *x_.raim, cfg_.r_aim_mci_m[i], i);
      write_dp(e, *x_.unplane, cfg_.n_plane[i], i);
    }
    write_dp(e, *x_.rdesired, cfg_.r_burnout_m);
    write_dp(e, *x_.tcutoff, -1.0);
    write_sp(e, *x_.ascflag, 0.0);
    // The targets for this flight (R-446 Fig. 6.2); intercept replaces rdot_d, vtheta_d each cycle.
    typename G::Targets& tg = core_.tg;
    tg.mode = cfg_.mode;
    tg.r_d = A::template q<24, dim::M>(cfg_.r_burnout_m);
    tg.n_plane = A::template v<1>(cfg_.n_plane[0], cfg_.n_plane[1], cfg_.n_plane[2]);
    tg.sin_alpha_d = A::template q<1>(cfg_.sin_alpha_d);
    tg.rdot_d = A::template q<7, dim::MPerCs>(cfg_.rdot_d_fps * kFtToM / 100.0);
    tg.vtheta_d = A::template q<7, dim::MPerCs>(cfg_.vtheta_d_fps * kFtToM / 100.0);
    if (cfg_.targeting == AscentTargeting::parking_orbit || cfg_.targeting == AscentTargeting::emergency) {
      const double over = cfg_.targeting == AscentTargeting::emergency ? cfg_.overspeed_fps * kFtToM / 100.0 : 0.0;
      tg = lg::circular_insertion_targets<A>(tg.r_d, A::template q<30, lg::gdim::M3PerCs2>(cfg.moon.mu_m3ps2 * 1e-4),
                                            tg.n_plane, A::template q<7, dim::MPerCs>(over));
    }
    // Before the first cycle the present position and the nominal burnout time stand in for the
    // burnout prediction (R-446 6.2.5: "the starting value is not critical").
    if (cfg_.targeting == AscentTargeting::intercept) {
      const double t_bo_cs = std::round((liftoff_s_ - cfg_.t_ignition_nominal_s + kNominalPoweredTimeS) * 100.0);
      const std::array<double, 3>& r0 = cfg.load.site_fixed_m;
      core_.intercept.predict(A::template v<24, dim::M>(r0[0], r0[1], r0[2]), A::template q<19, dim::Cs>(t_bo_cs));
    }
  }

  bool flying(const Erasable& e) const {
    const int f = flags(e, *x_.ascflag);
    return (f & kFlagIgnition) && !(f & kFlagEngineOff) && sp_value(e.read(x_.surfflag->address)) == 0;
  }

  Q<19, dim::Cs> guidance_clock(const Erasable& e) const {
    return fx::rescale<19>(get<A, 28, dim::Cs>(e, *x_.piptime) - get<A, 28, dim::Cs>(e, *x_.tignom));
  }

  // Step 0: R-446 Eqs. 6.70-6.71, the targets for this cycle from Lambert.
  Step targeting(Context& ctx) {
    Erasable& e = ctx.erasable();
    if (!flying(e)) return Step::done();
    pending_ = core_;
    if (cfg_.targeting == AscentTargeting::intercept) {
      if (pending_.intercept.update(guidance_clock(e), pending_.tg) != lgc::orbit::Status::ok)
        ++pending_.lambert_failures;
    }
    put<A>(e, *x_.rdotd, pending_.tg.rdot_d);
    put<A>(e, *x_.vthetad, pending_.tg.vtheta_d);
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::next(1);
  }

  // Step 1: the E guidance cycle (R-446 6.2.2-6.2.6), the attitude command and the cutoff.
  Step guidance(Context& ctx) {
    Erasable& e = ctx.erasable();
    pending_ = core_;
    Core& k = pending_;
    mct::charge(kBookkeepingMct);
    const auto piptime = get<A, 28, dim::Cs>(e, *x_.piptime);
    const typename A::template M<1> refsmmat = read_refsmmat<A>(e, *x_.refsmmat);
    typename G::Nav nav =
        read_e_guidance_nav<A>(e, {x_.rn, x_.vn, x_.delv}, guidance_clock(e), piptime, k.last_piptime, refsmmat);
    // A cycle in which the thrust axis turned (the pitch-over) reads the chord of the turn: keep
    // it out of the 1/a_T filter (docs/lgc-ascent.md), as the first, partly unpowered, cycle.
    const auto ux = getv<A, 1>(e, *x_.unitx);
    const auto ux_old = getv<A, 1>(e, *x_.unitxold);
    const auto cos_turn = fx::rescale<1>(fx::dot(ux, ux_old));
    nav.thrusting_whole_cycle = k.cycles > 0 && cos_turn > A::template q<1>(std::cos(1.0 * 3.14159265358979 / 180.0));
    const typename G::Output o = k.guid.step(nav, k.tg);
    k.last_piptime = piptime;
    ++k.cycles;
    const bool have_guidance = o.t_go > Q<17, dim::Cs>{};  // the filter has measured the thrust
    if (have_guidance) k.intercept.predict(o.r_bo, nav.t + fx::rescale<19>(o.t_go));
    putv<A>(e, *x_.unitxold, ux);
    put<A>(e, *x_.tgo, o.t_go);
    put<A>(e, *x_.veest, o.v_e);

    int f = flags(e, *x_.ascflag);
    // R-446 6.3: steer once the vertical rise is over and the filter has measured the thrust.
    const auto since_liftoff = piptime - get<A, 28, dim::Cs>(e, *x_.tliftoff);
    const bool rise_over = since_liftoff >= A::template q<28, dim::Cs>(cfg_.vertical_rise_s * 100.0);
    if (rise_over && have_guidance) {
      putv<A>(e, *x_.unfc, o.u_thrust);
      const GimbalCommand<A> g = calcga<A>(o.u_thrust, k.tg.n_plane, refsmmat);
      bool engaged = (f & kFlagSteering) != 0;
      steer_.drive(ctx, g, engaged);
      if (engaged) f |= kFlagSteering;
      // CDUD is the display copy (SP, for the downlink), within a count of 180 deg.
      const std::int32_t want[3] = {cdu_counts_of<A>(g.outer), cdu_counts_of<A>(g.inner), cdu_counts_of<A>(g.middle)};
      for (int i = 0; i < 3; ++i)
        e.write(static_cast<addr::address_t>(x_.cdud->address + i), sp_raw(wrap_counts(want[i])));
    }
    if (o.cutoff_due && !(f & kFlagCutoff)) {
      // The Waitlist cuts the engine at the exact T_go (to its centisecond).
      const auto t_cut = get<A, 28, dim::Cs>(e, *x_.tignom) + fx::rescale<28>(o.t_cutoff);
      put<A>(e, *x_.tcutoff, t_cut);
      const double t_cut_cs = A::value(t_cut);
      ctx.waitlist_at(static_cast<sim::time_ns>(std::llround(t_cut_cs * 1e7)), "ENGINOFF",
                      [this](Context& c2) { cut_off(c2); });
      f |= kFlagCutoff;
    }
    e.write(x_.ascflag->address, sp_raw(f));
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::done();
  }

  Computer& c_;
  Servicer& servicer_;
  AscentConfig cfg_;
  std::function<void(Context&)> ask_;  // the crew's go (set_go_no_go)
  double ask_lead_s_ = 0.0;
  double liftoff_s_;
  AscentBurn burn_;
  AscentErasable x_;
  Core core_;
  Core pending_;
  CduSteering<A> steer_{c_};
};

}  // namespace

AscentBurn lift_off_burn(const LgcConfig& cfg) {
  return AscentBurn{cfg.ascent, cfg.servicer.liftoff_s, "lgc.servicer.liftoff_s", "P12", false};
}

std::unique_ptr<AscentProgram> make_ascent_program(Computer& c, Servicer& servicer, const LgcConfig& cfg,
                                                   const AscentBurn& burn) {
  if (burn.guidance.arithmetic == Arithmetic::reference) return std::make_unique<P12<fx::RefArith>>(c, servicer, cfg, burn);
  return std::make_unique<P12<fx::FlightArith>>(c, servicer, cfg, burn);
}

std::unique_ptr<AscentProgram> make_ascent_program(Computer& c, Servicer& servicer, const LgcConfig& cfg) {
  return make_ascent_program(c, servicer, cfg, lift_off_burn(cfg));
}

std::unique_ptr<Started> start_e_guidance_burn(StartContext& ctx, const AscentBurn& burn, const char* name,
                                              const std::function<void(AscentProgram&)>& before_start) {
  Servicer* servicer = ctx.started.find<Servicer>();
  if (!servicer) throw std::invalid_argument(std::string(name) + " runs in servicer: list servicer before " + name);
  std::unique_ptr<AscentProgram> p = make_ascent_program(ctx.computer, *servicer, ctx.cfg, burn);
  if (before_start) before_start(*p);
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"TGO", "TGO", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"TCUTOFF", "TCUTOFF", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"RDOTD", "RDOTD", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"VTHETAD", "VTHETAD", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"VEEST", "VEEST", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add_vector(reg, "UNFC", 1.0, "-");
  for (int i = 0; i < 3; ++i)
    list.add(reg, {std::string("CDUD.") + "xyz"[i], "CDUD", i, false, downlink::kDegPerRev, "deg"});
  list.add(reg, {"ASCFLAG", "ASCFLAG", 0, false, 1.0, "-"});
  return hold(std::move(p));
}

std::unique_ptr<Started> start_ascent(StartContext& ctx) {
  // With PINBALL and lgc.dsky.p12_go_no_go, the crew's go: a flashing V99 N33 (TIG) before the
  // ignition, answered by PRO (go) or V34 (no go).
  Pinball* pin = ctx.started.find<Pinball>();
  const double lead_s = ctx.cfg.dsky.go_no_go_lead_s;
  const bool ask = pin != nullptr && ctx.cfg.dsky.p12_go_no_go;
  return start_e_guidance_burn(ctx, lift_off_burn(ctx.cfg), "p12", [pin, ask, lead_s](AscentProgram& p) {
    if (!ask) return;
    AscentProgram* prog = &p;
    // The task NOVACs the display job, as P12's GOFLASH runs in a job.
    p.set_go_no_go([pin, prog](Context& ctx) {
      ctx.novac("P12GO", 30, [pin, prog](Context& j) {
        pin->request(j, 99, 33, [prog](Context& c2, Response r) { prog->go(c2, r == Response::proceed); });
        return Step::done();
      });
    }, lead_s);
  });
}

}  // namespace lgc::programs
