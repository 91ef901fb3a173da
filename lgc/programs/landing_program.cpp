#include "lgc/programs/landing_program.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/guidance/landing_guidance.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/long_call.hpp"
#include "lgc/programs/r12_program.hpp"
#include "lgc/programs/servicer_avg.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

const char* landing_phase_name(LandingPhase p) {
  static constexpr const char* kNames[kLandingPhases] = {"idle",     "pre_ignition", "zoom",  "braking",
                                                         "approach", "vertical",     "hover", "descent"};
  const int i = static_cast<int>(p);
  return i >= 0 && i < kLandingPhases ? kNames[i] : "?";
}

namespace {

namespace lg = lgc::guidance;
namespace dim = fx::dim;
using guidance::div;
using guidance::mul;
using sim::units::kFtToM;

using DimForce = fx::Dim<1, -2, 0, 1>;  // kg m/cs^2 (10^4 N)

// Restart group 4: SERVICER has 1 and 2, P12 3; the aim point program (a surface program, never
// listed with the landing) also uses 4.
constexpr int kGroupLanding = 4;
constexpr int kRestartPriority = 30;
constexpr int kFlagIgnited = 1, kFlagSteering = 2, kFlagGuidance = 4, kFlagEnded = 8;
constexpr double kPreIgnitionS = 30.0;  // the attitude maneuver to the ignition attitude starts here
constexpr int kAlarmNoTgo = 1406;       // Luminary: TTF/8CL found no root
constexpr int kAlarmOverflow = 1410;    // Luminary: overflow in the guidance pass
// The phase logic, flag tests and erasable moves around the guidance equations (EXTLOGIC,
// STEER?, the display copies): about 120 basic instructions a pass.
constexpr mct_t kBookkeepingMct = 120 * fx::cost_basis::kTwo;
// One THRUST pulse: Luminary THROTTLE's FEXTRA = BIT13 = 4096 pulses = 5.13309e4 N.
constexpr double kThrustPulseN = 5.13309e4 / 4096.0;
constexpr double kNewtonToForce = 1e-4;  // N -> kg m/cs^2

struct LandingErasable {
  const ErasableVar *tig, *wchphase, *ttf8, *land, *cg, *rgu, *vgu, *mass, *afc, *fc, *fcold, *unfc, *thover,
      *landflag;
  // SERVICER's, read here.
  const ErasableVar *piptime, *rn, *vn, *gdt2, *delvnav, *rls, *lunrotr, *lunrot, *refsmmat;

  explicit LandingErasable(ErasableRegistry& reg) {
    tig = &reg.allocate("TIG", 2, 28, "cs");
    wchphase = &reg.allocate("WCHPHASE", 1, 14, "");
    ttf8 = &reg.allocate("TTF/8", 2, 14, "cs");
    land = &reg.allocate("LAND", 6, 24, "m");
    cg = &reg.allocate("CG", 18, 1, "");
    rgu = &reg.allocate("RGU", 6, 24, "m");
    vgu = &reg.allocate("VGU", 6, 10, "m/cs");
    mass = &reg.allocate("MASS", 2, 16, "kg");
    afc = &reg.allocate("/AFC/", 2, -4, "m/cs^2");
    fc = &reg.allocate("FC", 2, 3, "kg m/cs^2");
    fcold = &reg.allocate("FCOLD", 2, 3, "kg m/cs^2");
    const ErasableVar* u = reg.find("UNFC");
    unfc = u ? u : &reg.allocate("UNFC", 6, 1, "");
    thover = &reg.allocate("THOVER", 2, 28, "cs");
    landflag = &reg.allocate("LANDFLAG", 1, 14, "");
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("P63 needs SERVICER's ") + n);
      return v;
    };
    piptime = need("PIPTIME");
    rn = need("RN");
    vn = need("VN");
    gdt2 = need("GDT/2");
    delvnav = need("DELVNAV");
    rls = need("RLS");
    lunrotr = need("LUNROTR");
    lunrot = need("LUNROT");
    refsmmat = need("REFSMMAT");
  }
};

int read_flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
sim::time_ns ns_of_cs(double cs) { return static_cast<sim::time_ns>(std::llround(cs * 1e7)); }

template <class A>
class P63 final : public LandingProgram {
 public:
  using LG = lg::LandingGuidance<A>;
  template <int B, class D = dim::None>
  using Q = typename A::template Q<B, D>;
  template <int B, class D = dim::None>
  using V = typename A::template V<B, D>;
  using Force = Q<3, DimForce>;
  using Mass = Q<16, dim::Kg>;
  using Clock = Q<28, dim::Cs>;

  P63(Computer& c, Servicer& s, const LgcConfig& cfg, R12* r12)
      : c_(c), servicer_(s), r12_(r12), cfg_(cfg.landing), period_cs_(cfg.servicer.period_cs), x_(c.registry()), steer_(c) {
    load(cfg);
  }

  void start() override {
    // The Waitlist reaches 162.5 s ahead: TIG an hour after the DOI is reached by LONGCALL hops.
    const sim::time_ns t_pre = sim::from_seconds(std::max(cfg_.t_ignition_s - kPreIgnitionS, 0.0));
    long_call(c_, t_pre, "P63START", [this](Context& c2) { take_guidance(c2); });
    long_call(c_, sim::from_seconds(cfg_.t_ignition_s), "DPSIGN", [this](Context& c2) { ignite(c2); });
    c_.restart_table().define_job(kGroupLanding, 1,
                                  JobSpec{"P63RSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
    c_.phase_change(kGroupLanding, 1);
  }

  LandingReadout readout() const override {
    const Erasable& e = c_.erasable();
    LandingReadout r;
    r.phase = core_.phase;
    r.t_go_s = -8.0 * read_dp(e, *x_.ttf8) / 100.0;
    r.mass_lb = read_dp(e, *x_.mass) / sim::units::kLbToKg;
    r.thrust_cmd_lbf = read_dp(e, *x_.fcold) / kNewtonToForce / sim::units::kLbfToN;
    r.afc_mps2 = read_dp(e, *x_.afc) * 1e4;
    for (int i = 0; i < 3; ++i) {
      r.rg_m[i] = read_dp(e, *x_.rgu, i);
      r.vg_mps[i] = read_dp(e, *x_.vgu, i) * 100.0;
    }
    for (int i = 0; i < kLandingPhases; ++i) r.phase_start_s[i] = core_.phase_start_s[i];
    r.passes = core_.passes;
    r.tgo_failures = core_.tgo_failures;
    r.overflows = core_.overflows;
    r.command_latency_s = latency_n_ ? latency_sum_s_ / latency_n_ : 0.0;
    return r;
  }

  void end(Context& ctx) override {
    Erasable& e = ctx.erasable();
    e.write(x_.landflag->address, sp_raw(read_flags(e, *x_.landflag) | kFlagEnded));
    ctx.phase_change(kGroupLanding, 0);
  }

 private:
  bool ended(const Erasable& e) const { return (read_flags(e, *x_.landflag) & kFlagEnded) != 0; }

  // The pass's working state, committed at completion (see the header).
  struct Core {
    LandingPhase phase = LandingPhase::idle;
    typename A::template M<1> cg{};
    bool cg_valid = false;
    Q<17, dim::Cs> t_go{};
    bool t_go_valid = false;
    Clock last_piptime{};
    Clock t_hover{};
    double phase_start_s[kLandingPhases] = {-1, -1, -1, -1, -1, -1, -1, -1};
    int passes = 0, tgo_failures = 0, overflows = 0;
  };

  // The pad load (the ground's work: no cycles charged).
  void load(const LgcConfig& cfg) {
    if (!cfg_.enabled()) throw std::invalid_argument("lgc.landing.t_ignition_s: p63 needs the ignition time TIG");
    if (cfg_.t_ignition_s < cfg.servicer.start_s + 4.0)
      throw std::invalid_argument("lgc.landing.t_ignition_s: TIG must be at least 4 s after lgc.servicer.start_s "
                                  "(the guidance needs SERVICER's state)");
    const auto& s = cfg.load.site_fixed_m;
    const double site_r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (!(site_r > 1.5e6 && site_r < 2.0e6))
      throw std::invalid_argument("lgc.load.site_fixed_m: the landing site (RLS) must lie on the Moon (|RLS| "
                                  "within 1.5e6..2.0e6 m); got " + std::to_string(site_r) + " m");
    check_reach(cfg, site_r);
    Erasable& e = c_.erasable();
    write_dp(e, *x_.tig, std::round(cfg_.t_ignition_s * 100.0));
    write_dp(e, *x_.mass, cfg_.mass_ignition_lb * sim::units::kLbToKg);
    write_dp(e, *x_.fcold, lbf_to_force(cfg_.thrust_min_lbf));
    write_dp(e, *x_.thover, -1.0);
    write_sp(e, *x_.wchphase, 0.0);
    write_sp(e, *x_.landflag, 0.0);
    tg_[0] = targets(cfg_.braking);
    tg_[1] = targets(cfg_.approach);
    f_max_ = A::template q<3, DimForce>(lbf_to_force(cfg_.thrust_max_lbf));
    f_min_ = A::template q<3, DimForce>(lbf_to_force(cfg_.thrust_min_lbf));
    pulse_ = A::template q<-8, DimForce>(kThrustPulseN * kNewtonToForce);
    ve_ = A::template q<5, dim::MPerCs>(cfg_.isp_s * sim::units::kG0Mps2 / 100.0);
  }

  // The site must lie near the plane of the LEM's orbit (the ground's check of the pad load, in
  // double): the braking phase turns the velocity by the cross-range only at the cost of the
  // braking, and the quadratic guidance has no solution far out of plane. The limit: 1.5 deg of
  // central angle, 45 km (our choice: ten times the cross-range the R-446 landings need, 0).
  static void check_reach(const LgcConfig& cfg, double site_r) {
    if (cfg.load.lem_initial != LemLoad::orbit) return;
    const auto& r = cfg.load.lem.r_mci_m;
    const auto& v = cfg.load.lem.v_mci_mps;
    const double h[3] = {r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2], r[0] * v[1] - r[1] * v[0]};
    const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    if (!(hn > 0.0)) return;
    // The site at TIG (the Moon-fixed frame equals MCI at t = 0).
    const double a = cfg.moon.rotation_rate_radps * cfg.landing.t_ignition_s;
    const auto& s = cfg.load.site_fixed_m;
    const double site[3] = {std::cos(a) * s[0] - std::sin(a) * s[1], std::sin(a) * s[0] + std::cos(a) * s[1], s[2]};
    const double out_of_plane_deg = std::asin(std::clamp((h[0] * site[0] + h[1] * site[1] + h[2] * site[2]) / (hn * site_r), -1.0, 1.0)) * 180.0 / 3.14159265358979;
    if (std::abs(out_of_plane_deg) > 1.5)
      throw std::invalid_argument("lgc.load.site_fixed_m: the landing site is " + std::to_string(out_of_plane_deg) +
                                  " deg out of the LEM's orbit plane at TIG; P63 reaches 1.5 deg (45 km) of cross-range at most");
  }

  static double lbf_to_force(double lbf) { return lbf * sim::units::kLbfToN * kNewtonToForce; }

  static typename LG::Targets targets(const LandingTargetsConfig& t) {
    typename LG::Targets out;
    out.r = A::template v<24, dim::M>(t.r_ft[0] * kFtToM, t.r_ft[1] * kFtToM, t.r_ft[2] * kFtToM);
    const double v = kFtToM / 100.0, a = kFtToM / 1e4;
    out.v = A::template v<10, dim::MPerCs>(t.v_fps[0] * v, t.v_fps[1] * v, t.v_fps[2] * v);
    out.a = A::template v<-4, dim::MPerCs2>(t.a_fps2[0] * a, t.a_fps2[1] * a, t.a_fps2[2] * a);
    out.j_z = A::template q<-20, lg::ldim::MPerCs3>(t.j_z_fps3 * kFtToM / 1e6);
    return out;
  }

  // ---- tasks -------------------------------------------------------------------------------------


  // TIG - 30 s: LUNLAND becomes SERVICER's guidance (the attitude maneuver first).
  void take_guidance(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    Erasable& e = ctx.erasable();
    if (ended(e)) return;
    e.write(x_.landflag->address, sp_raw(read_flags(e, *x_.landflag) | kFlagGuidance));
    ctx.at_completion([this](sim::time_ns) { servicer_.set_guidance([this](Context& c2, int) { return pass(c2); }); });
  }

  // TIG: the descent engine lights at the manual minimum; the DECA's pulses are enabled.
  void ignite(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    if (ended(ctx.erasable())) return;
    ctx.set_channel(io::chan::kEngineOff, false);
    ctx.set_channel(io::chan::kEngineOn, true);
    ctx.set_channel(io::chan::kDriveThrust, true);
    Erasable& e = ctx.erasable();
    // The pass sees the flag and starts the zoom (a task never writes the pass's state: a pass
    // in progress would overwrite it at its completion).
    e.write(x_.landflag->address, sp_raw(read_flags(e, *x_.landflag) | kFlagIgnited));
  }

  // The restart job of group 4: re-establish the ignition, the burn and the drives.
  Step restart(Context& ctx) {
    mct::charge(kBookkeepingMct);
    Erasable& e = ctx.erasable();
    int f = read_flags(e, *x_.landflag);
    if (f & kFlagEnded) return Step::done();
    const sim::time_ns tig = std::max(ctx.time(), ns_of_cs(read_dp(e, *x_.tig)));
    if (!(f & kFlagGuidance)) {
      const sim::time_ns pre = std::max(ctx.time(), tig - sim::from_seconds(kPreIgnitionS));
      long_call(ctx, pre, "P63START", [this](Context& c2) { take_guidance(c2); });
    }
    if (!(f & kFlagIgnited)) {
      long_call(ctx, tig, "DPSIGN", [this](Context& c2) { ignite(c2); });
    } else {
      // A GOJAM dropped channels 11-14: the burn and the throttle drive go on.
      ctx.set_channel(io::chan::kEngineOff, false);
      ctx.set_channel(io::chan::kEngineOn, true);
      ctx.set_channel(io::chan::kDriveThrust, true);
    }
    if (!ctx.channels().test(io::chan::kEnableImuErrorCounters) && (f & kFlagSteering)) {
      CduSteering<A>::reset_after_restart(e);
      f &= ~kFlagSteering;
      e.write(x_.landflag->address, sp_raw(f));
    }
    return Step::done();
  }

  // ---- the guidance pass -------------------------------------------------------------------------

  static void enter(Core& k, LandingPhase p, sim::time_ns t) {
    k.phase = p;
    k.phase_start_s[static_cast<int>(p)] = sim::to_seconds(t);
  }

  Step pass(Context& ctx) {
    Erasable& e = ctx.erasable();
    if (ended(e)) return Step::done();
    pending_ = core_;
    Core& k = pending_;
    mct::charge(kBookkeepingMct);
    if constexpr (A::kFlight) fx::ovfind = false;
    const Clock piptime = get<A, 28, dim::Cs>(e, *x_.piptime);
    const sim::time_ns t_nav = ns_of_cs(A::value(piptime));
    if (k.phase == LandingPhase::idle) enter(k, LandingPhase::pre_ignition, t_nav);
    if ((read_flags(e, *x_.landflag) & kFlagIgnited) && k.phase < LandingPhase::zoom)
      enter(k, LandingPhase::zoom, sim::from_seconds(cfg_.t_ignition_s));
    update_mass(e, k);

    // The site at PIPTIME (RLS turned with the Moon) and the state relative to the surface.
    const auto omega = get<A, -25, DimPerCs>(e, *x_.lunrot);
    const NavState<A> site = AverageG<A>::surface(getv<A, 24, dim::M>(e, *x_.rls),
                                                  get<A, -27, dim::RevPerCs>(e, *x_.lunrotr) * piptime, omega);
    const V<24, dim::M> r = getv<A, 24, dim::M>(e, *x_.rn);
    const V<7, dim::MPerCs> v = getv<A, 7, dim::MPerCs>(e, *x_.vn);
    V<7, dim::MPerCs> v_rel = v;  // V - WM x R (Luminary's ANGTERM)
    v_rel[0] = v[0] + fx::rescale<7>(r[1] * omega);
    v_rel[1] = v[1] - fx::rescale<7>(r[0] * omega);
    const V<10, dim::MPerCs> v_rel10 = fx::rescale<10>(v_rel);
    putv<A>(e, *x_.land, site.r);

    // g at RN from SERVICER's GDT/2 (g times half the READACCS period), reference axes.
    const V<7, dim::MPerCs> gdt2 = getv<A, 7, dim::MPerCs>(e, *x_.gdt2);
    const auto half_period = A::template q<10, dim::Cs>(period_cs_ / 2.0);
    V<-4, dim::MPerCs2> g;
    for (int i = 0; i < 3; ++i) g[i] = div<-4>(gdt2[i], half_period);

    // TTFINCR: the time to go counts down by the time since the last pass (P63, P64).
    const bool quadratic = k.phase == LandingPhase::braking || k.phase == LandingPhase::approach;
    if (k.t_go_valid && quadratic) k.t_go = k.t_go - fx::rescale<17>(piptime - k.last_piptime);
    k.last_piptime = piptime;

    bool command = true;  // this pass commands throttle and attitude
    V<-4, dim::MPerCs2> afc_g{};  // thrust acceleration, guidance frame
    if (k.phase == LandingPhase::pre_ignition || k.phase == LandingPhase::zoom) {
      if (k.phase == LandingPhase::zoom && t_nav >= sim::from_seconds(cfg_.t_ignition_s + cfg_.zoom_s))
        enter(k, LandingPhase::braking, t_nav);
    }
    if (k.phase == LandingPhase::pre_ignition || k.phase == LandingPhase::zoom) {
      // Thrust axis retrograde along the surface-relative velocity, the DPS at its minimum.
      hold_retrograde(ctx, k, r, v_rel10, site.r);
      return finish(ctx, k);
    }
    if (!k.cg_valid) {
      k.cg = LG::frame(site.r, r, v_rel10);
      k.cg_valid = true;
    }
    const V<24, dim::M> rg = LG::rg(k.cg, r, site.r);
    const V<10, dim::MPerCs> vg = LG::vg(k.cg, v_rel10);
    putv<A>(e, *x_.rgu, rg);
    putv<A>(e, *x_.vgu, vg);

    if (k.phase == LandingPhase::braking || k.phase == LandingPhase::approach) {
      const typename LG::Targets& tg = tg_[k.phase == LandingPhase::braking ? 0 : 1];
      const LandingTargetsConfig& tc = k.phase == LandingPhase::braking ? cfg_.braking : cfg_.approach;
      if (!k.t_go_valid) k.t_go = first_guess(rg, vg, tg);
      const typename LG::TgoResult root = LG::time_to_go(rg[2], vg[2], tg, k.t_go);
      if (!root.ok) {
        ctx.alarm(kAlarmNoTgo);
        ++k.tgo_failures;
        command = false;
      } else {
        k.t_go = root.t;
        k.t_go_valid = true;
        const auto acg = LG::acceleration(rg, vg, tg, k.t_go, cs(cfg_.lead_time_s));
        const auto afc = LG::thrust_acceleration(acg, k.cg, g);
        afc_g = LG::limit(afc, div<-4>(f_max_, get<A, 16, dim::Kg>(e, *x_.mass)));
        // CGCALC: the frame for the next pass, frozen near the end of the phase.
        if (k.t_go >= cs(tc.t_cgf_s)) k.cg = LG::frame(site.r, r, v_rel10);
        // EXTLOGIC: at T_go <= TEND the next phase starts with the next pass (its T_go solved
        // afresh from this one: DELTTFAP = 0), in a frame of its own.
        if (k.t_go <= cs(tc.t_end_s)) {
          if (k.phase == LandingPhase::braking) {
            enter(k, LandingPhase::approach, t_nav);
            k.cg = LG::frame(site.r, r, v_rel10);
            // High gate: the landing radar's antenna to position 2 (Luminary HIGATJOB).
            if (r12_) r12_->high_gate(ctx);
          } else {
            enter(k, LandingPhase::vertical, t_nav);
            // P65-P67: the LR velocity updates take their final weight (LRWVFF).
            if (r12_) r12_->set_final_phases(ctx, true);
          }
        }
      }
    } else {
      afc_g = terminal_descent(k, rg, vg, g, t_nav);
    }
    bool overflow = false;
    if constexpr (A::kFlight) overflow = fx::bov();
    if (overflow) {
      ctx.alarm(kAlarmOverflow);
      ++k.overflows;
      command = false;
    }
    if (command) {
      throttle(ctx, e, afc_g);
      steer(ctx, k, fx::rescale<1>(fx::vxm(fx::unit(afc_g), k.cg)), k.cg);
    }
    return finish(ctx, k);
  }

  Q<17, dim::Cs> cs(double s) const { return A::template q<17, dim::Cs>(s * 100.0); }

  // The first T_go guess of a phase: the time to close the range at the mean of the present
  // speed and none, doubled for the jerk profile's slower end (the prototype's guess).
  Q<17, dim::Cs> first_guess(const V<24, dim::M>& rg, const V<10, dim::MPerCs>& vg,
                             const typename LG::Targets& tg) const {
    const auto floor = cs(10.0);
    const auto slow = A::template q<10, dim::MPerCs>(0.01);
    if (!(vg[2] > slow)) return floor;
    const auto quarter = div<15>(tg.r[2] - rg[2], vg[2]);  // (RD_z - RG_z) / VG_z, cs
    const auto guess = mul<17>(A::template q<3>(4.0), quarter);
    return guess > floor ? guess : floor;
  }

  // P65 (VERTGUID, V2FG = 0) to the hover, the hover, and P66's rate of descent (D8, D9).
  V<-4, dim::MPerCs2> terminal_descent(Core& k, const V<24, dim::M>& rg, const V<10, dim::MPerCs>& vg,
                                       const V<-4, dim::MPerCs2>& g_ref, sim::time_ns t_nav) {
    Erasable& e = c_.erasable();
    if (k.phase == LandingPhase::vertical &&
        fx::abval(vg) < A::template q<10, dim::MPerCs>(cfg_.hover_speed_fps * kFtToM / 100.0)) {
      enter(k, LandingPhase::hover, t_nav);
      k.t_hover = k.last_piptime;
      put<A>(e, *x_.thover, k.t_hover);
    }
    if (k.phase == LandingPhase::hover &&
        k.last_piptime - k.t_hover >= A::template q<28, dim::Cs>(cfg_.hover_s * 100.0))
      enter(k, LandingPhase::descent, t_nav);
    const auto tau_vert = A::template q<12, dim::Cs>(cfg_.tau_vert_s * 100.0);
    V<-4, dim::MPerCs2> acg;
    for (int i = 0; i < 3; ++i) acg[i] = div<-4>(-vg[i], tau_vert);
    if (k.phase == LandingPhase::descent) {
      const bool low = rg[0] < A::template q<24, dim::M>(cfg_.rod_low_below_ft * kFtToM);
      const double rod_fps = low ? cfg_.rod_low_fps : cfg_.rod_fps;
      const auto rod = A::template q<10, dim::MPerCs>(rod_fps * kFtToM / 100.0);
      acg[0] = div<-4>(rod - vg[0], A::template q<12, dim::Cs>(cfg_.tau_rod_s * 100.0));
    }
    return LG::thrust_acceleration(acg, k.cg, g_ref);
  }

  // Before the guidance: thrust axis along minus the surface-relative velocity.
  void hold_retrograde(Context& ctx, Core& k, const V<24, dim::M>& r, const V<10, dim::MPerCs>& v_rel,
                       const V<24, dim::M>& land) {
    const V<1> u = -fx::unit(v_rel);
    // The trajectory plane's frame (CGCALC's y) for the roll: windows up.
    const typename A::template M<1> frame = LG::frame(land, r, v_rel);
    steer(ctx, k, u, frame);
  }

  // THROTTLE: F_c = MASS |AFC| within the throttle's range, sent as the increment over what the
  // DECA holds, in whole pulses (FCOLD keeps the commanded value the pulses add up to).
  void throttle(Context& ctx, Erasable& e, const V<-4, dim::MPerCs2>& afc_g) {
    const auto afc_mag = fx::abval(afc_g);
    put<A>(e, *x_.afc, afc_mag);
    Force fc = mul<3>(get<A, 16, dim::Kg>(e, *x_.mass), afc_mag);
    fc = lg::limit(fc, f_min_, f_max_);
    put<A>(e, *x_.fc, fc);
    const Force fcold = get<A, 3, DimForce>(e, *x_.fcold);
    const auto pulses_q = div<13>(fc - fcold, pulse_);  // B13: up to +-8192 pulses
    std::int32_t pulses;
    if constexpr (A::kFlight) {
      const std::int32_t lsb = pulses_q.lsbs();  // 2^-15 pulse
      pulses = static_cast<std::int32_t>((lsb + (lsb >= 0 ? 1 << 14 : -(1 << 14))) >> 15);
    } else {
      pulses = static_cast<std::int32_t>(std::lround(pulses_q));
    }
    if (pulses == 0) return;
    put<A>(e, *x_.fcold, fcold + mul<3>(A::template q<13>(static_cast<double>(pulses)), pulse_));
    ctx.at_completion([this, pulses](sim::time_ns) {
      Erasable& m = c_.erasable();
      m.write(addr::kThrust, sp_raw(sp_value(m.read(addr::kThrust)) + pulses));
    });
    ctx.set_channel(io::chan::kDriveThrust, true);
  }

  // The attitude: body +X along u (reference axes), body +Y along the frame's y (cross-range, minus
  // the orbit normal), so body +Z (the windows, the LR's boresight side) is up while braking.
  void steer(Context& ctx, Core&, const V<1>& u, const typename A::template M<1>& frame) {
    Erasable& e = ctx.erasable();
    putv<A>(e, *x_.unfc, u);
    V<1> n_plane;
    for (int j = 0; j < 3; ++j) n_plane[j] = -frame(1, j);
    typename A::template M<1> refsmmat;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) refsmmat(i, j) = get<A, 1>(e, *x_.refsmmat, 3 * i + j);
    const GimbalCommand<A> gimbals = calcga<A>(u, n_plane, refsmmat);
    int f = read_flags(e, *x_.landflag);
    bool engaged = (f & kFlagSteering) != 0;
    steer_.drive(ctx, gimbals, engaged);
    if (engaged) f |= kFlagSteering;
    e.write(x_.landflag->address, sp_raw(f));
  }

  // MASS decremented by the propellant the sensed velocity change cost: m (1 - x + x^2/2),
  // x = |dv| / v_e (the rocket equation to second order; dv < 5 m/s per pass keeps x < 2e-3).
  void update_mass(Erasable& e, Core&) {
    const int f = read_flags(e, *x_.landflag);
    if (!(f & kFlagIgnited)) return;
    V<7, dim::MPerCs> dv;
    const auto kpip = A::template q<-13, dim::MPerCs>(kPipaMPerCs);
    for (int i = 0; i < 3; ++i) {
      const std::int32_t n = sp_value(e.read(static_cast<addr::address_t>(x_.delvnav->address + i)));
      dv[i] = fx::rescale<7>(A::template q<14>(static_cast<double>(n)) * kpip);
    }
    const auto x = div<-6>(fx::abval(dv), ve_);
    const auto loss = x - mul<-6>(mul<-6>(x, x), A::template q<0>(0.5));
    const Mass m = get<A, 16, dim::Kg>(e, *x_.mass);
    put<A>(e, *x_.mass, m - mul<16>(m, loss));
  }

  Step finish(Context& ctx, Core& k) {
    Erasable& e = ctx.erasable();
    ++k.passes;
    if (k.t_go_valid) put<A>(e, *x_.ttf8, -reinterpret_t8(k.t_go));
    e.write(x_.wchphase->address, sp_raw(static_cast<int>(k.phase)));
    if (k.cg_valid)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) put<A>(e, *x_.cg, k.cg(i, j), 3 * i + j);
    const sim::time_ns t_nav = ns_of_cs(A::value(k.last_piptime));
    ctx.at_completion([this, t_nav](sim::time_ns t) {
      core_ = pending_;
      if (core_.phase >= LandingPhase::braking) {
        latency_sum_s_ += sim::to_seconds(t - t_nav);
        ++latency_n_;
      }
    });
    return Step::done();
  }

  // T at B17 read as T/8 at B14 (the same word).
  static Q<14, dim::Cs> reinterpret_t8(Q<17, dim::Cs> t) {
    if constexpr (A::kFlight) {
      return fx::reinterpret<14, dim::Cs>(t);
    } else {
      return t / 8.0;
    }
  }

  Computer& c_;
  Servicer& servicer_;
  R12* r12_;  // the landing radar's reading and update, when r12 is listed before p63 (else none)
  LandingConfig cfg_;
  int period_cs_;
  LandingErasable x_;
  CduSteering<A> steer_;
  typename LG::Targets tg_[2];
  Force f_max_{}, f_min_{};
  Q<-8, DimForce> pulse_{};
  Q<5, dim::MPerCs> ve_{};
  Core core_;
  Core pending_;
  double latency_sum_s_ = 0;  // PIPTIME to the release of the pass's commands, summed
  int latency_n_ = 0;
};

}  // namespace

std::unique_ptr<LandingProgram> make_landing_program(Computer& c, Servicer& servicer, const LgcConfig& cfg, R12* r12) {
  if (cfg.landing.arithmetic == Arithmetic::reference) return std::make_unique<P63<fx::RefArith>>(c, servicer, cfg, r12);
  return std::make_unique<P63<fx::FlightArith>>(c, servicer, cfg, r12);
}

std::unique_ptr<Started> start_landing(StartContext& ctx) {
  Servicer* servicer = ctx.started.find<Servicer>();
  if (!servicer) throw std::invalid_argument("p63 runs in servicer: list servicer before p63");
  std::unique_ptr<LandingProgram> p = make_landing_program(ctx.computer, *servicer, ctx.cfg, ctx.started.find<R12>());
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"WCHPHASE", "WCHPHASE", 0, false, 1.0, "-"});
  list.add(reg, {"TTF/8", "TTF/8", 0, true, -8.0 * downlink::kSPerCs, "s"});
  list.add(reg, {"MASS", "MASS", 0, true, 1.0 / sim::units::kLbToKg, "lb"});
  list.add(reg, {"FCOLD", "FCOLD", 0, true, 1.0 / kNewtonToForce / sim::units::kLbfToN, "lbf"});
  list.add(reg, {"/AFC/", "/AFC/", 0, true, 1e4, "m/s^2"});
  list.add(reg, {"RGU.x", "RGU", 0, true, sim::units::kFtPerM, "ft"});
  list.add(reg, {"RGU.z", "RGU", 2, true, sim::units::kFtPerM, "ft"});
  for (int i = 0; i < 3; ++i)
    list.add(reg, {std::string("VGU.") + "xyz"[i], "VGU", i, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"LANDFLAG", "LANDFLAG", 0, false, 1.0, "-"});
  return hold(std::move(p));
}

}  // namespace lgc::programs
