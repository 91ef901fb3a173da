#include "lgc/programs/rendezvous_program.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "lgc/erasable/layout.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/orbit/kepler.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_angles.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/terminal_phase.hpp"
#include "lgc/programs/rr_acquisition.hpp"
#include "lgc/programs/rendezvous_instruments.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/midcourse.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"
#include "sim/core/random.hpp"

namespace lgc::programs {
namespace {

namespace rv = lgc::rendezvous;
namespace lo = lgc::orbit;
using Ref = fx::RefArith;
using V3 = Eigen::Vector3d;

constexpr double kFt = 0.3048;
constexpr double kTwoPi = 6.28318530717958647692;
// Luminary's RDOTBIAS and RDOTCONV: word = 17000 - rdot / 0.6278 fps (docs/sensors-radar.md).
constexpr double kRdotBiasCounts = 17000.0, kRdotConvFps = 0.6278;
constexpr int kCountsPerRev = kCduCountsPerRev;
constexpr int kStarted = 1, kImuOurs = 2, kReadRequested = 8, kReadIn = 16, kUpdate = 32;  // 4, 256.. rr_acquisition.hpp
// The terminal phase's range marks (R-446 7.2.4.2): a range reading requested, and its scale.
constexpr int kRangeMark = 64, kRangeHighScale = 128;
// RR range words (docs/sensors-radar.md): 9.38 ft per bit on the low scale, 8x on the high.
constexpr double kRangeLowFtPerBit = 9.38, kRangeHighFtPerBit = 75.04;
using rv::terminal::kLbf;
using rv::terminal::kLbm;
using rv::terminal::kNm;
// The LEM at 5 nm when nothing better is known (R-446 7.6.2: 4480 lb).
constexpr double kDefaultTerminalMassLb = 4480.0;
constexpr int kAscEngineOff = 8;  // P12's ASCFLAG bit
constexpr int kRetryCs = 200;     // search: re-point and look again every 2 s
constexpr int kReadWaitCs = 10, kReadTimeoutCs = 100;
// Flag tests, the CDU differences and the channel writes around the arithmetic: an estimate.
constexpr mct_t kBookkeepingMct = 80 * fx::cost_basis::kTwo;
constexpr mct_t kRadaruptMct = 30 * fx::cost_basis::kTwo;
constexpr mct_t kApplyMct = 6 * kDpMoveMct + 12 * fx::cost_basis::kTwo;
// MCFLAG (midcourse corrections): orienting, burning, cut off (waiting for the PIPA tail), the
// final (25 nm) correction scheduled, the midcourse phase over.
constexpr int kMcOrient = 1, kMcBurn = 2, kMcCut = 4, kMcFinalDue = 8, kMcDone = 16;
constexpr int kMcBusy = kMcOrient | kMcBurn | kMcCut;
constexpr int kSettleCheckCs = 50;
// Restart group 5 (SERVICER has 1 and 2, P12 3, the aim point program 4): a restart clears the
// Executive and the Waitlist and a GOJAM resets channels 11-14, so P20 re-establishes its mark
// cycle, a correction in progress, its cutoffs and the counters it drives.
constexpr int kGroupRendezvous = 5;
constexpr int kRestartPriority = 30;
constexpr int kMaxRepoints = 3;

struct RendezvousErasable {
  const ErasableVar *rrflag, *markcnt, *markmiss, *tradar, *rdotword, *markcdu, *delrn, *delvn, *tmark, *rnmark,
      *vnmark, *sigpos, *sigvel, *cduc, *rrc;
  const ErasableVar *piptime, *rn, *vn, *rlem, *vlem, *tlem, *rcsm, *vcsm, *tcsm, *refsmmat;
  // Midcourse corrections (allocated always; used with lem.lgc.rendezvous.midcourse.enabled).
  const ErasableVar *mcflag, *mccnt, *mcskip, *mckind, *mctime, *mctdec, *tdec, *tign, *tcut, *dvcmd, *dvmeas, *mcratio, *delvnav;
  const ErasableVar *ascflag = nullptr, *p12_cduc = nullptr;  // P12's, if it flies

  explicit RendezvousErasable(ErasableRegistry& reg) {
    rrflag = &reg.allocate("RRFLAG", 1, 14, "");
    markcnt = &reg.allocate("MARKCNT", 1, 14, "");
    markmiss = &reg.allocate("MARKMISS", 1, 14, "");
    tradar = &reg.allocate("TRADAR", 2, 28, "cs");
    rdotword = &reg.allocate("RDOTWORD", 1, 14, "");
    markcdu = &reg.allocate("MARKCDU", 5, -1, "rev");
    delrn = &reg.allocate("DELRN", 6, 24, "m");
    delvn = &reg.allocate("DELVN", 6, 7, "m/cs");
    tmark = &reg.allocate("TMARK", 2, 28, "cs");
    rnmark = &reg.allocate("RNMARK", 6, 24, "m");
    vnmark = &reg.allocate("VNMARK", 6, 7, "m/cs");
    sigpos = &reg.allocate("SIGPOS", 2, 24, "m");
    sigvel = &reg.allocate("SIGVEL", 2, 7, "m/cs");
    cduc = &reg.allocate("RNDCDUC", 3, -1, "rev");
    rrc = &reg.allocate("RNDRRC", 2, -1, "rev");
    mcflag = &reg.allocate("MCFLAG", 1, 14, "");
    mccnt = &reg.allocate("MCCNT", 1, 14, "");
    mcskip = &reg.allocate("MCSKIP", 1, 14, "");
    mckind = &reg.allocate("MCKIND", 1, 14, "");
    mctime = &reg.allocate("MCTIME", 2, 28, "cs");
    mctdec = &reg.allocate("MCTDEC", 2, 28, "cs");
    tdec = &reg.allocate("TDECMC", 2, 28, "cs");
    tign = &reg.allocate("TIGNMC", 2, 28, "cs");
    tcut = &reg.allocate("TCUTMC", 2, 28, "cs");
    dvcmd = &reg.allocate("DVCMD", 6, 7, "m/cs");
    dvmeas = &reg.allocate("DVMEAS", 6, 7, "m/cs");
    mcratio = &reg.allocate("MCRATIO", 2, 7, "");
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("P20 needs SERVICER's ") + n);
      return v;
    };
    piptime = need("PIPTIME");
    rn = need("RN");
    vn = need("VN");
    rlem = need("RLEM");
    vlem = need("VLEM");
    tlem = need("TLEM");
    rcsm = need("RCSM");
    vcsm = need("VCSM");
    tcsm = need("TCSM");
    refsmmat = need("REFSMMAT");
    delvnav = need("DELVNAV");
    ascflag = reg.find("ASCFLAG");
    p12_cduc = reg.find("CDUC");
  }
};

int flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
void set_flags(Erasable& e, const ErasableVar& v, int f) { e.write(v.address, sp_raw(f)); }
addr::address_t at(const ErasableVar& v, int i) { return static_cast<addr::address_t>(v.address + i); }

double counts_rad(std::int32_t c) { return wrap_counts(c) * kTwoPi / kCountsPerRev; }
std::int32_t rad_counts(double a) { return wrap_counts(static_cast<std::int32_t>(std::lround(a / kTwoPi * kCountsPerRev))); }

V3 read_v(const Erasable& e, const ErasableVar& v, double f = 1.0) {
  return {read_dp(e, v, 0) * f, read_dp(e, v, 1) * f, read_dp(e, v, 2) * f};
}
void write_v(Erasable& e, const ErasableVar& v, const V3& x, double f = 1.0) {
  for (int i = 0; i < 3; ++i) write_dp(e, v, x[i] * f, i);
}
rv::Vec<Ref> to_vec(const V3& a) { return {{a[0], a[1], a[2]}}; }
V3 from_vec(const rv::Vec<Ref>& a) { return {a[0], a[1], a[2]}; }

// C_body_to_sm = Ry(inner) Rz(middle) Rx(outer) (imu_model/gimbal.hpp; CDUX outer, CDUY inner,
// CDUZ middle).
Eigen::Matrix3d body_to_sm(double outer, double inner, double middle) {
  return (Eigen::AngleAxisd(inner, V3::UnitY()) * Eigen::AngleAxisd(middle, V3::UnitZ()) *
          Eigen::AngleAxisd(outer, V3::UnitX()))
      .toRotationMatrix();
}

// REFSMMAT (reference to stable member, rows the SM axes) in double and on the policy.
Eigen::Matrix3d read_refsmmat(const Erasable& e, const ErasableVar& v) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = read_dp(e, v, 3 * i + j);
  return m;
}
template <class A>
typename A::template M<1> read_refsmmat_a(const Erasable& e, const ErasableVar& v) {
  typename A::template M<1> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.a[i][j] = get<A, 1>(e, v, 3 * i + j);
  return m;
}

template <class A>
class P20 final : public RendezvousProgram {
 public:
  using Nav = rv::ScaledNavigator<A>;

  P20(Computer& c, Servicer& s, const LgcConfig& cfg)
      : c_(c), servicer_(s), cfg_(cfg.rendezvous), mcfg_(cfg.rendezvous.midcourse), period_cs_(cfg.servicer.period_cs), mu_(cfg.moon.mu_m3ps2), start_s_(cfg.servicer.start_s),
        x_(c.registry()), acq_(c.registry()), inst_(c.registry()) {
    if (cfg_.terminal.enabled) term_.emplace(cfg_.terminal, mu_, c.registry());
    Erasable& e = c_.erasable();
    acq_.init(e);
    set_flags(e, *x_.rrflag, 0);
    write_sp(e, *x_.markcnt, 0.0);
    write_sp(e, *x_.markmiss, 0.0);
    write_dp(e, *x_.tmark, -1.0);
    write_dp(e, *x_.tradar, -1.0);
    set_flags(e, *x_.mcflag, 0);
    write_sp(e, *x_.mccnt, 0.0);
    write_sp(e, *x_.mcskip, 0.0);
    write_sp(e, *x_.mckind, 0.0);
    write_dp(e, *x_.mctime, -1.0);
    write_dp(e, *x_.mcratio, 0.0);
  }

  void start() override {
    c_.set_interrupt_handler(Interrupt::kRadarRupt, [this](Context& ctx) { radarupt(ctx); });
    c_.restart_table().define_job(kGroupRendezvous, 1,
                                  JobSpec{"P20RSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
    c_.phase_change(kGroupRendezvous, 1);
    if (x_.ascflag != nullptr) {
      // After P12: the first SERVICER cycle that finds the engine off starts P20.
      c_.schedule_task_at(sim::from_seconds(start_s_ + 2.0), "P20WAIT", [this](Context& ctx) { wait_engine_off(ctx); });
    } else {
      c_.schedule_task_at(sim::from_seconds(start_s_), "P20START", [this](Context& ctx) { begin(ctx); });
    }
  }

  RendezvousReadout readout() const override {
    const Erasable& e = c_.erasable();
    RendezvousReadout r;
    r.marks = static_cast<int>(read_sp(e, *x_.markcnt));
    r.misses = static_cast<int>(read_sp(e, *x_.markmiss));
    r.rr_searches = acq_.searches(e);
    r.rr_losses = acq_.losses(e);
    r.rr_reacquisitions = acq_.reacquisitions(e);
    r.t_mark_s = read_dp(e, *x_.tmark) / 100.0;
    r.sigma_pos_m = read_dp(e, *x_.sigpos);
    r.sigma_vel_mps = read_dp(e, *x_.sigvel) * 100.0;
    if (core_.nav) {
      const auto& s = core_.nav->state();
      r.bias_rdot_mps = s.bias[0];
      r.bias_beta_rev = s.bias[1];
      r.bias_theta_rev = s.bias[2];
    }
    for (int i = 0; i < 3; ++i) r.last_residual[i] = core_.residual[i];
    return r;
  }

 private:
  struct Core {
    std::optional<Nav> nav;
    double t_nav_cs = 0;  // time of the navigator's state and W
    double residual[3] = {0, 0, 0};
    // The terminal phase's navigation changes (bias freeze, E inflation, range marks).
    std::optional<rv::terminal::TerminalNav> tnav;
  };

  void wait_engine_off(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    if (flags(ctx.erasable(), *x_.ascflag) & kAscEngineOff) {
      begin(ctx);
      return;
    }
    ctx.waitlist(200, "P20WAIT", [this](Context& c2) { wait_engine_off(c2); });
  }

  // P20's start: (E_LEM)_0 on the local axes of the LEM state now, the state update path in
  // SERVICER, and the mark cycle on the Waitlist.
  void begin(Context& ctx) {
    mct::charge(20 * fx::cost_basis::kTwo);
    Erasable& e = ctx.erasable();
    set_flags(e, *x_.rrflag, kStarted);
    const V3 r = read_v(e, *x_.rn), v = read_v(e, *x_.vn, 100.0);
    core_.t_nav_cs = read_dp(e, *x_.piptime);
    core_.nav.emplace(mu_, rv::NavState<Ref>{to_vec(r), to_vec(v), {0, 0, 0}}, initial_covariance(r, v));
    if (term_) core_.tnav.emplace(cfg_.terminal.program.nav);
    inst_.begin(cfg_.twin, mu_, core_.nav->state(), initial_covariance(r, v), core_.t_nav_cs);
    pending_ = core_;
    if (mcfg_.enabled) begin_midcourse(e, r, v);
    servicer_.set_guidance([this](Context& c2, int) { return apply_update(c2); });
    next_mark_ns_ = ctx.time() + sim::from_seconds(cfg_.first_mark_s);
    ctx.waitlist(static_cast<int>(std::lround(cfg_.first_mark_s * 100.0)), "P20MARK", [this](Context& c2) { mark_task(c2); });
  }

  // The restart job of group 5 (see kGroupRendezvous).
  Step restart(Context& ctx) {
    mct::charge(kBookkeepingMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *x_.rrflag);
    if (!(f & kStarted)) {
      if (x_.ascflag != nullptr)
        ctx.waitlist(200, "P20WAIT", [this](Context& c2) { wait_engine_off(c2); });
      else
        ctx.waitlist(1, "P20START", [this](Context& c2) { begin(c2); });
      return Step::done();
    }
    // Channels 12-14 were reset: the error counters are off and the drives stopped, so their
    // commands are dropped and the next look takes the counters again from the CDUs' readings;
    // a radar reading in flight is lost. A state change waiting for SERVICER (kUpdate) is whole
    // in erasable and stays. The RR acquisition starts again with a designation (a track the
    // restart broke is then seen as a loss of lock).
    f &= ~(kImuOurs | RrAcquisition::kChannel12Bits | kReadRequested | kReadIn | kRangeMark);
    set_flags(e, *x_.rrflag, f);
    for (int i = 0; i < 3; ++i) e.write(static_cast<addr::address_t>(addr::kCduXCmd + i), kPlusZero);
    e.write(addr::kOptXCmd, kPlusZero);
    e.write(addr::kOptYCmd, kPlusZero);
    retrying_ = false;
    ctx.waitlist_at(std::max(ctx.time() + sim::from_seconds(0.01), next_mark_ns_), "P20MARK",
                    [this](Context& c2) { mark_task(c2); });
    // A midcourse correction in progress.
    const int mf = flags(e, *x_.mcflag);
    if (mf & kMcOrient) {
      ctx.novac("P20MC", cfg_.priority, [this](Context& c2) { return correction_job(c2); });  // orient again
    } else if (mf & kMcBurn) {
      // Channels 5/6 are not reset: the jets burn on; only the cutoff task is lost.
      const double t_cut = mc_.t_cut_sched_cs;
      mc_.t_cut_sched_cs = -1;
      ++mc_.cut_seq;
      if (t_cut > 0) schedule_cutoff(ctx, t_cut);
    }
    if ((mf & kMcFinalDue) && final_pending_)
      ctx.waitlist_at(std::max(ctx.time() + sim::from_seconds(0.01), final_t_ns_), "P20FINAL", [this](Context& c2) { final_task(c2); });
    // The terminal phase: a thrust period's engine and cutoff (its attitude is driven again by
    // the next guidance cycle).
    if (term_ && term_->started() && term_cut_pending_) {
      if (term_ascent_on_) {
        ctx.set_channel(io::chan::kEngineOff, false);
        ctx.set_channel(io::chan::kEngineOn, true);
      }
      schedule_terminal_cutoff(ctx, term_cut_t_cs_);
    } else if (term_ && term_->started() && term_ascent_on_) {
      ctx.set_channel(io::chan::kEngineOff, false);
      ctx.set_channel(io::chan::kEngineOn, true);
    }
    return Step::done();
  }

  rv::M9<Ref> initial_covariance(const V3& r, const V3& v) const {
    const V3 y = r.normalized();
    const V3 x = (v - y * v.dot(y)).normalized();
    const V3 z = y.cross(x);  // along r x v
    const V3 ax[3] = {x, y, z};
    rv::M9<Ref> e;
    const double ft2 = kFt * kFt;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double pp = 0, pv = 0, vv = 0;
        for (int k = 0; k < 3; ++k) {
          pp += ax[k][i] * cfg_.e_lem0_position_ft2[k] * ax[k][j];
          pv += ax[k][i] * cfg_.e_lem0_cross_ft_fps[k] * ax[k][j];
          vv += ax[k][i] * cfg_.e_lem0_velocity_fps2[k] * ax[k][j];
        }
        e(i, j) = pp * ft2;
        e(i, 3 + j) = e(3 + i, j) = pv * ft2;
        e(3 + i, 3 + j) = vv * ft2;
      }
    const double b_rdot = cfg_.range_rate_bias_sd_fps * kFt, b_ang = cfg_.angle_bias_sd_mr * 1e-3 / kTwoPi;
    e(6, 6) = b_rdot * b_rdot;
    e(7, 7) = e(8, 8) = b_ang * b_ang;
    return e;
  }

  void mark_task(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    cycle_start_ns_ = ctx.time();
    Erasable& e = ctx.erasable();
    if ((flags(e, *x_.mcflag) & kMcBusy) || terminal_holds_attitude(e)) {
      // A correction holds the attitude: no marks this cycle (7.2.4.1: marks resume after it).
      write_sp(e, *x_.mcskip, read_sp(e, *x_.mcskip) + 1);
    } else {
      ctx.novac("P20", cfg_.priority, [this](Context& c2) { return mark_job(c2); });
    }
    next_mark_ns_ = ctx.time() + sim::from_seconds(cfg_.mark_interval_s);
    ctx.waitlist(static_cast<int>(std::lround(cfg_.mark_interval_s * 100.0)), "P20MARK", [this](Context& c2) { mark_task(c2); });
  }

  Step mark_job(Context& ctx) {
    switch (ctx.step()) {
      case 0: return point(ctx);
      case 1: return wait_reading(ctx);
      default: return incorporate(ctx);
    }
  }

  // Kepler on the policy's arithmetic (lgc/orbit), in SI at the interface.
  std::pair<V3, V3> kepler_si(const V3& r, const V3& v_mps, double dt_s) const {
    if (std::fabs(dt_s) < 0.005) return {r, v_mps};
    const auto k = lo::kepler<A>(lo::pos_m<A>(r[0], r[1], r[2]), lo::vel_mps<A>(v_mps[0], v_mps[1], v_mps[2]),
                                 lo::time_s<A>(dt_s), lo::mu_m3ps2<A>(mu_));
    if (k.status != lo::Status::ok) throw std::runtime_error("P20: Kepler failed");
    return {V3(A::value(k.r[0]), A::value(k.r[1]), A::value(k.r[2])),
            V3(A::value(k.v[0]), A::value(k.v[1]), A::value(k.v[2])) * 100.0};
  }

  // The CSM ephemeris at t_cs (sim centiseconds), from RCSM, VCSM at TCSM.
  std::pair<V3, V3> csm_at(const Erasable& e, double t_cs) const {
    return kepler_si(read_v(e, *x_.rcsm), read_v(e, *x_.vcsm, 100.0), (t_cs - read_dp(e, *x_.tcsm)) / 100.0);
  }

  // Adds `want` (counts) to the CDU error counter at cmd_addr, tracking what was sent in `sent`.
  static std::int32_t drive_to(Erasable& e, addr::address_t sent, std::int32_t want) {
    const std::int32_t d = wrap_counts(want - get_cdu(e, sent));
    put_cdu(e, sent, want);
    return d;
  }

  // Step 0: point the LEM and the RR at the CSM (designate, autotrack, search: one look of
  // lgc/programs/rr_acquisition.hpp); once the RR tracks, request the range rate.
  Step point(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    if (ctx.step() == 0 && !retrying_) waited_cs_ = 0;
    if (flags(e, *x_.mcflag) & kMcBusy) {  // a correction took the attitude during the search
      retrying_ = false;
      write_sp(e, *x_.mcskip, read_sp(e, *x_.mcskip) + 1);
      return Step::done();
    }
    int f = flags(e, *x_.rrflag);
    const double t_cs = read_dp(e, *x_.piptime);
    const V3 rl = read_v(e, *x_.rn), vl = read_v(e, *x_.vn, 100.0);
    const auto [rc, vc] = csm_at(e, t_cs);
    const V3 los = rc - rl;
    const V3 n = rl.cross(vl).normalized();
    // CALCGA: body +X = los x n (up), +Y = -n, so +Z = the line of sight in the orbit plane.
    const V3 xb = los.cross(n).normalized();
    const auto refsmmat = read_refsmmat_a<A>(e, *x_.refsmmat);
    const GimbalCommand<A> g =
        calcga<A>(A::template v<1>(xb[0], xb[1], xb[2]), A::template v<1>(n[0], n[1], n[2]), refsmmat);
    const double want_rev[3] = {A::value(g.outer), A::value(g.inner), A::value(g.middle)};
    // In the terminal phase its guidance owns the attitude (the braking attitude between thrust
    // periods keeps body +Z, the radar's face, on the CSM): the RR is designated through the
    // attitude the CDUs read.
    const bool terminal = term_ && term_->started();
    if (terminal) {
      for (int i = 0; i < 3; ++i) drive_imu_[i] = 0;
    } else if (!(f & kImuOurs)) {
      ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t now =
            x_.p12_cduc != nullptr && ctx.channels().test(io::chan::kEnableImuErrorCounters)
                ? get_cdu(e, at(*x_.p12_cduc, i))
                : io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i)));
        put_cdu(e, at(*x_.cduc, i), now);
      }
      f |= kImuOurs;
    }
    if (!terminal)
      for (int i = 0; i < 3; ++i)
        drive_imu_[i] = drive_to(e, at(*x_.cduc, i), static_cast<std::int32_t>(std::lround(want_rev[i] * kCountsPerRev)));
    // The RR designation along the line of sight through the commanded attitude: nav base = body
    // on the LM; boresight (sin S cos T, -sin T, cos S cos T) (docs/sensors-radar.md), mode 1.
    const V3 yb = -n, zb = xb.cross(yb);
    const V3 l = terminal ? V3((body_to_ref(e).transpose() * los).normalized())
                          : V3(V3(los.dot(xb), los.dot(yb), los.dot(zb)).normalized());
    const double shaft = std::atan2(l[0], l[2]), trunnion = std::asin(-l[1]);
    const bool good = ctx.channels().test(io::chan::kRrDataGood);
    // The LEM holds the attitude the designation is computed through when its CDUs read the
    // commanded angles (to within rr_held_deg): only then does a designation that does not lock
    // call for the search (lgc/programs/rr_acquisition.hpp).
    const auto held_counts = static_cast<std::int32_t>(std::lround(cfg_.rr_held_deg / 360.0 * kCountsPerRev));
    // (In the terminal phase the designation is through the attitude the CDUs read: held.)
    bool held = true;
    for (int i = 0; i < 3 && !terminal; ++i)
      held = held && std::abs(wrap_counts(io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i))) -
                                          get_cdu(e, at(*x_.cduc, i)))) <= held_counts;
    const std::int32_t want_rr[2] = {rad_counts(shaft), rad_counts(trunnion)};
    using Look = RrAcquisition::Look;
    const Look look = acq_.look(ctx, f, good, held, held_counts, want_rr, *x_.rrc, drive_rr_);
    if (look == Look::kSearch) mct::charge(20 * fx::cost_basis::kTwo);  // the counts and times kept
    if (look == Look::kTrack) {  // request the reading
      // Range replaces range rate in the terminal phase (R-446 7.2.4.2).
      const bool range = core_.tnav && core_.tnav->terminal();
      ctx.write_channel_masked(io::chan::kChan13, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                               static_cast<std::uint16_t>((range ? io::chan::kRadarSelectRrRange : io::chan::kRadarSelectRrRangeRate) |
                                                          io::chan::kRadarActivity.mask()));
      f = (f | kReadRequested) & ~(kReadIn | kRangeMark);
      if (range) f |= kRangeMark;
    }
    set_flags(e, *x_.rrflag, f);
    ctx.at_completion([this](sim::time_ns) {
      Erasable& m = c_.erasable();
      for (int i = 0; i < 3; ++i) {
        const auto a = static_cast<addr::address_t>(addr::kCduXCmd + i);
        m.write(a, sp_raw(sp_value(m.read(a)) + drive_imu_[i]));
      }
      m.write(addr::kOptXCmd, sp_raw(sp_value(m.read(addr::kOptXCmd)) + drive_rr_[0]));
      m.write(addr::kOptYCmd, sp_raw(sp_value(m.read(addr::kOptYCmd)) + drive_rr_[1]));
    });
    ctx.set_channel(io::chan::kDriveCduX, true);
    ctx.set_channel(io::chan::kDriveCduY, true);
    ctx.set_channel(io::chan::kDriveCduZ, true);
    ctx.set_channel(io::chan::kDriveOptX, true);
    ctx.set_channel(io::chan::kDriveOptY, true);
    if (good) {
      retrying_ = false;
      waited_cs_ = 0;
      return Step::delay(1, kReadWaitCs * 2);
    }
    // Not tracking yet: look again in 2 s while this cycle lasts.
    const double left_s = sim::to_seconds(cycle_start_ns_ - ctx.time()) + cfg_.mark_interval_s;
    if (left_s > kRetryCs / 100.0 + 3.0) {
      retrying_ = true;
      return Step::delay(0, kRetryCs);
    }
    retrying_ = false;
    write_sp(e, *x_.markmiss, read_sp(e, *x_.markmiss) + 1);
    return Step::done();
  }

  // RADARUPT: the reading and, with it, the angles of the mark.
  void radarupt(Context& ctx) {
    mct::charge(kRadaruptMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *x_.rrflag);
    if (!(f & kReadRequested)) return;
    ctx.set_channel(io::chan::kRadarActivity, false);
    f &= ~kReadRequested;
    if (ctx.channels().test(io::chan::kRrDataGood)) {
      e.write(x_.rdotword->address, e.read(addr::kRnrad));
      const addr::address_t src[5] = {addr::kOptX, addr::kOptY, addr::kCduX, addr::kCduY, addr::kCduZ};
      for (int i = 0; i < 5; ++i) e.write(at(*x_.markcdu, i), sp_raw(wrap_counts(io::cdu_count(e.read(src[i])))));
      write_dp(e, *x_.tradar, static_cast<double>(ctx.time3_tick()));
      f |= kReadIn;
      f = ctx.channels().test(io::chan::kRrRangeLowScale) ? (f & ~kRangeHighScale) : (f | kRangeHighScale);
    }
    set_flags(e, *x_.rrflag, f);
  }

  // Step 1: wait for the reading.
  Step wait_reading(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(5 * fx::cost_basis::kTwo);
    if (flags(e, *x_.rrflag) & kReadIn) return Step::next(2);
    waited_cs_ += kReadWaitCs;
    if (waited_cs_ < kReadTimeoutCs) return Step::delay(1, kReadWaitCs);
    set_flags(e, *x_.rrflag, flags(e, *x_.rrflag) & ~kReadRequested);
    ctx.set_channel(io::chan::kRadarActivity, false);
    write_sp(e, *x_.markmiss, read_sp(e, *x_.markmiss) + 1);
    return Step::done();
  }

  // Step 2: the marks of this time, one at a time (R-446 7.2.2), and the state change for SERVICER.
  Step incorporate(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct + cfg_.double_parts_mct);
    pending_ = core_;
    Core& k = pending_;
    Nav& nav = *k.nav;
    const double t_mark_cs = read_dp(e, *x_.tradar);
    const auto [rl, vl] = kepler_si(read_v(e, *x_.rn), read_v(e, *x_.vn, 100.0), (t_mark_cs - read_dp(e, *x_.piptime)) / 100.0);
    const auto [rc, vc] = csm_at(e, t_mark_cs);
    if (t_mark_cs > k.t_nav_cs) nav.extrapolate((t_mark_cs - k.t_nav_cs) / 100.0);
    k.t_nav_cs = t_mark_cs;
    rv::NavState<Ref> s = nav.state();
    s.r_lem_m = to_vec(rl);
    s.v_lem_mps = to_vec(vl);
    nav.set_state(s);
    const rv::NavState<Ref> s_before = s;
    if (k.tnav) {
      // The terminal phase's navigation changes at their ranges (7.2.4.2), and from the first of
      // them the W's block scaling (scaled_navigator.hpp), which the short ranges need.
      k.tnav->update(nav, (rc - rl).norm());
      if ((k.tnav->inflated() || k.tnav->terminal()) && !nav.block_scaling()) nav.set_block_scaling(true);
    }
    // Measurement axes: i along the estimated line of sight, j toward the CSM orbit normal, k = i x j.
    const V3 i_ax = (rc - rl).normalized();
    const V3 n_csm = rc.cross(vc).normalized();
    const V3 j_ax = (n_csm - i_ax * n_csm.dot(i_ax)).normalized();
    const V3 k_ax = i_ax.cross(j_ax);
    rv::MeasFrame<Ref> frame{to_vec(i_ax), to_vec(j_ax), to_vec(k_ax)};
    // The measured line of sight: RR angles -> nav base (= body) -> SM (the IMU gimbals) ->
    // reference (REFSMMAT transposed).
    std::int32_t cdu[5];
    for (int i = 0; i < 5; ++i) cdu[i] = sp_value(e.read(at(*x_.markcdu, i)));
    const double sh = counts_rad(cdu[0]), tr = counts_rad(cdu[1]);
    const V3 l_nb(std::sin(sh) * std::cos(tr), -std::sin(tr), std::cos(sh) * std::cos(tr));
    const Eigen::Matrix3d refsmmat = read_refsmmat(e, *x_.refsmmat);
    const V3 l = refsmmat.transpose() * (body_to_sm(counts_rad(cdu[2]), counts_rad(cdu[3]), counts_rad(cdu[4])) * l_nb);
    const double beta_rev = std::asin(std::clamp(l.dot(j_ax), -1.0, 1.0)) / kTwoPi;
    const double theta_rev = std::atan2(-l.dot(k_ax), l.dot(i_ax)) / kTwoPi;
    const double word = static_cast<double>(e.read(x_.rdotword->address) & 077777);
    const double rdot_mps = (kRdotBiasCounts - word) * kRdotConvFps * kFt;
    const double sd_rdot = std::hypot(cfg_.range_rate_pct / 100.0 * rdot_mps, cfg_.range_rate_floor_fps * kFt);
    const double sd_ang = cfg_.angle_noise_mr * 1e-3 / kTwoPi;
    const rv::CsmState<Ref> cm{to_vec(rc), to_vec(vc)};
    if (inst_.twin_on() && !(k.tnav && (k.tnav->inflated() || k.tnav->terminal()))) {
      // The double twin (bench instrument): the same marks from the same state, over the midcourse
      // phase (the terminal phase's inflation, freeze and range marks are not mirrored on it).
      inst_.cycle_begin(t_mark_cs, s_before, nav);
      inst_.mark(rv::Meas::RangeRate, rdot_mps, sd_rdot * sd_rdot, cm, frame, 0);
      inst_.mark(rv::Meas::Beta, beta_rev, sd_ang * sd_ang, cm, frame, 1);
      inst_.mark(rv::Meas::Theta, theta_rev, sd_ang * sd_ang, cm, frame, 2);
    }
    const int rf = flags(e, *x_.rrflag);
    if (rf & kRangeMark) {
      const double range_m = word * ((rf & kRangeHighScale) ? kRangeHighFtPerBit : kRangeLowFtPerBit) * kFt;
      const double sd_range = std::hypot(cfg_.terminal.range_pct / 100.0 * range_m, cfg_.terminal.range_floor_ft * kFt);
      k.residual[0] = nav.mark(rv::Meas::Range, range_m, sd_range * sd_range, cm, frame, -1).residual;
    } else {
      k.residual[0] = nav.mark(rv::Meas::RangeRate, rdot_mps, sd_rdot * sd_rdot, cm, frame, 0).residual;
    }
    k.residual[1] = nav.mark(rv::Meas::Beta, beta_rev, sd_ang * sd_ang, cm, frame, 1).residual;
    k.residual[2] = nav.mark(rv::Meas::Theta, theta_rev, sd_ang * sd_ang, cm, frame, 2).residual;
    if (mc_.logic && !(flags(e, *x_.mcflag) & (kMcBusy | kMcFinalDue | kMcDone))) {
      // The midcourse decision (R-446 Fig. 7.12) on E_LEM and X from the shadow navigator, fed
      // the same marks from the same state, then given the flight navigator's estimate.
      mct::charge(mcfg_.double_parts_mct);
      rv::Navigator<Ref>& sh = *mc_.nav;
      if (t_mark_cs > mc_.t_nav_cs) sh.extrapolate((t_mark_cs - mc_.t_nav_cs) / 100.0);
      mc_.t_nav_cs = t_mark_cs;
      sh.set_state(s_before);
      sh.mark(rv::Meas::RangeRate, rdot_mps, sd_rdot * sd_rdot, cm, frame, 0);  // the midcourse phase: no range marks
      sh.mark(rv::Meas::Beta, beta_rev, sd_ang * sd_ang, cm, frame, 1);
      sh.mark(rv::Meas::Theta, theta_rev, sd_ang * sd_ang, cm, frame, 2);
      sh.set_state(nav.state());
      const auto d = mc_.logic->after_marks(t_mark_cs / 100.0 - mcfg_.target.t_injection_s, sh);
      write_dp(e, *x_.mcratio, std::min(d.svc.ratio, 100.0));
      if (d.apply) {
        start_correction(ctx, d.kind, from_vec(d.dv_mps));
      } else {
        check_final_range(ctx, t_mark_cs, nav.state(), cm);
      }
    }
    const V3 r1 = from_vec(nav.state().r_lem_m), v1 = from_vec(nav.state().v_lem_mps);
    write_v(e, *x_.delrn, r1 - rl);
    write_v(e, *x_.delvn, v1 - vl, 0.01);
    write_dp(e, *x_.tmark, t_mark_cs);
    write_v(e, *x_.rnmark, r1);
    write_v(e, *x_.vnmark, v1, 0.01);
    const rv::M9<Ref> cov = nav.covariance();
    write_dp(e, *x_.sigpos, std::sqrt(cov(0, 0) + cov(1, 1) + cov(2, 2)));
    write_dp(e, *x_.sigvel, std::sqrt(cov(3, 3) + cov(4, 4) + cov(5, 5)) / 100.0);
    inst_.record(e, nav);
    write_sp(e, *x_.markcnt, read_sp(e, *x_.markcnt) + 1);
    set_flags(e, *x_.rrflag, (flags(e, *x_.rrflag) & ~kReadIn) | kUpdate);
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::done();
  }

  // SERVICER's guidance step: the mark cycle's state change, carried from TMARK to PIPTIME on
  // the straight line (2 s at most: the gravity gradient's part is below a millimetre).
  Step apply_update(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(10 * fx::cost_basis::kTwo);
    if (flags(e, *x_.mcflag) & (kMcBurn | kMcCut)) burn_cycle(ctx);
    const int f = flags(e, *x_.rrflag);
    if (f & kUpdate) apply_mark_update(ctx, f);
    if (term_) terminal_cycle(ctx);
    return Step::done();
  }

  void apply_mark_update(Context& ctx, int f) {
    Erasable& e = ctx.erasable();
    mct::charge(kApplyMct);
    const double dt_cs = read_dp(e, *x_.piptime) - read_dp(e, *x_.tmark);
    const V3 dv = read_v(e, *x_.delvn);  // m/cs
    const V3 r = read_v(e, *x_.rn) + read_v(e, *x_.delrn) + dv * dt_cs;
    const V3 v = read_v(e, *x_.vn) + dv;
    write_v(e, *x_.rn, r);
    write_v(e, *x_.vn, v);
    write_v(e, *x_.rlem, r);
    write_v(e, *x_.vlem, v);
    set_flags(e, *x_.rrflag, f & ~kUpdate);
  }

  // ---- midcourse corrections (R-446 7.2.4.1, Fig. 7.12) ----------------------------------------
  // The decision runs on a shadow Navigator<RefArith> (W in double, X in double): it extrapolates
  // E and X between mark times, takes the same marks from the same state as the flight
  // navigator, and is then given the flight navigator's estimate, so that Lambert starts from the
  // LGC's own R-hat, V-hat. Its E_LEM differs from the flight W only by the fixed-point error.
  struct Midcourse {
    std::optional<rv::Navigator<Ref>> nav;
    double t_nav_cs = 0;
    std::optional<rv::ReferenceTrajectory<Ref>> ref;
    std::optional<rv::MidcourseLogic<Ref>> logic;
    V3 r_aim{0, 0, 0};
    V3 dv_mps{0, 0, 0};  // Delta-V-hat of the correction in progress (reference axes)
    V3 u_thrust{0, 0, 0};  // the commanded thrust axis (with the pointing error)
    rv::CorrectionKind kind = rv::CorrectionKind::none;
    double err1_rad = 0, err2_rad = 0;  // this correction's pointing-error draws
    int repoints = 0;
    double settle_waited_s = 0;
    std::int32_t last_worst = -100;
    double accel_mps2 = 0;  // the RCS acceleration as last measured
    bool accel_measured = false;  // ... from a whole SERVICER period of thrust
    bool burning_whole_cycle = false;
    int cut_seq = 0;
    double t_cut_sched_cs = -1;
  };

  void begin_midcourse(Erasable& e, const V3& r, const V3& v) {
    MidcourseTargetConfig& tc = mcfg_.target;
    if (tc.reference == "at_start") {
      // The original reference trajectory for C* (R-446 Fig. 7.13) is the injection the LGC
      // navigated: SERVICER's state at P20's start (the first cycle after P12's cutoff).
      tc.t_injection_s = read_dp(e, *x_.piptime) / 100.0;
      tc.r_ref0_mci_m = {r[0], r[1], r[2]};
      tc.v_ref0_mci_mps = {v[0], v[1], v[2]};
    }
    if (!(tc.t_arrival_s > tc.t_injection_s)) throw std::runtime_error("P20 midcourse: target.t_arrival_s must follow t_injection_s");
    mc_.r_aim = tc.aim_point == "given" ? V3(tc.r_aim_mci_m[0], tc.r_aim_mci_m[1], tc.r_aim_mci_m[2])
                                        : csm_at(e, tc.t_arrival_s * 100.0).first;
    const rv::MidcourseTarget<Ref> tg{to_vec(V3(tc.r_ref0_mci_m[0], tc.r_ref0_mci_m[1], tc.r_ref0_mci_m[2])),
                                      to_vec(V3(tc.v_ref0_mci_mps[0], tc.v_ref0_mci_mps[1], tc.v_ref0_mci_mps[2])),
                                      tc.t_arrival_s - tc.t_injection_s, to_vec(mc_.r_aim), mu_};
    mc_.ref.emplace(tg);
    mc_.logic.emplace(mcfg_.logic, *mc_.ref);
    const rv::M9<Ref> e9 = initial_covariance(r, v);
    rv::M6<Ref> e6;
    rv::M3<Ref> eb;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) e6(a, b) = e9(a, b);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) eb(a, b) = e9(6 + a, 6 + b);
    mc_.nav.emplace(typename rv::Navigator<Ref>::Config{mu_, rv::CovForm::W, 10.0},
                    rv::NavState<Ref>{to_vec(r), to_vec(v), {0, 0, 0}}, e6, eb);
    mc_.t_nav_cs = read_dp(e, *x_.piptime);
    rng_.emplace(static_cast<std::uint64_t>(mcfg_.pointing_seed), "p20.pointing");
  }

  // The last midcourse correction when the estimated range reaches the final range (25 nm)
  // before the next mark cycle: a Waitlist task at the crossing (Fig. 7.22: at the crossing, not
  // at a mark time).
  void check_final_range(Context& ctx, double t_cs, const rv::NavState<Ref>& s, const rv::CsmState<Ref>& cm) {
    const double dtc = mc_.logic->final_range_crossing_s(cfg_.mark_interval_s, s, cm);
    if (!(dtc > 0)) return;
    Erasable& e = ctx.erasable();
    set_flags(e, *x_.mcflag, flags(e, *x_.mcflag) | kMcFinalDue);
    const auto t_ns = std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(std::llround((t_cs + dtc * 100.0) * 1e7)));
    final_t_ns_ = t_ns;
    final_pending_ = true;
    ctx.waitlist_at(t_ns, "P20FINAL", [this](Context& c2) { final_task(c2); });
  }

  void final_task(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    ctx.novac("P20FINAL", cfg_.priority, [this](Context& c3) { return final_job(c3); });
  }

  // The LGC's LEM state now: SERVICER's (RN, VN at PIPTIME) on a conic to t_cs.
  std::pair<V3, V3> lem_at(const Erasable& e, double t_cs) const {
    return kepler_si(read_v(e, *x_.rn), read_v(e, *x_.vn, 100.0), (t_cs - read_dp(e, *x_.piptime)) / 100.0);
  }

  Step final_job(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct + mcfg_.double_parts_mct);
    const double t_cs = static_cast<double>(ctx.time3_tick());
    const auto [rl, vl] = lem_at(e, t_cs);
    rv::Navigator<Ref>& sh = *mc_.nav;
    if (t_cs > mc_.t_nav_cs) sh.extrapolate((t_cs - mc_.t_nav_cs) / 100.0);
    mc_.t_nav_cs = t_cs;
    rv::NavState<Ref> s = sh.state();
    s.r_lem_m = to_vec(rl);
    s.v_lem_mps = to_vec(vl);
    sh.set_state(s);
    const auto d = mc_.logic->final_correction(t_cs / 100.0 - mcfg_.target.t_injection_s, sh);
    final_pending_ = false;
    int f = (flags(e, *x_.mcflag) & ~kMcFinalDue) | kMcDone;
    set_flags(e, *x_.mcflag, f);
    if (d.apply) start_correction(ctx, d.kind, from_vec(d.dv_mps));
    return Step::done();
  }

  void start_correction(Context& ctx, rv::CorrectionKind kind, const V3& dv_mps) {
    Erasable& e = ctx.erasable();
    set_flags(e, *x_.mcflag, flags(e, *x_.mcflag) | kMcOrient);
    mc_.kind = kind;
    mc_.dv_mps = dv_mps;
    mc_.repoints = 0;
    mc_.err1_rad = mc_.err2_rad = 0;
    if (mcfg_.pointing_error_mr > 0) {
      mc_.err1_rad = mcfg_.pointing_error_mr * 1e-3 * rng_->normal();
      mc_.err2_rad = mcfg_.pointing_error_mr * 1e-3 * rng_->normal();
    }
    write_v(e, *x_.dvcmd, dv_mps, 0.01);
    write_dp(e, *x_.tdec, static_cast<double>(ctx.time3_tick()));
    ctx.novac("P20MC", cfg_.priority, [this](Context& c2) { return correction_job(c2); });
  }

  Step correction_job(Context& ctx) {
    switch (ctx.step()) {
      case 0: return orient(ctx);
      case 1: return settle(ctx);
      default: return ignite(ctx);
    }
  }

  // Step 0: body +X along Delta-V-hat (turned by the pointing-error draws), +Y along minus the
  // LEM's orbit normal, through CALCGA and the IMU CDU error counters (as P12 steers).
  Step orient(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const V3 rl = read_v(e, *x_.rn), vl = read_v(e, *x_.vn, 100.0);
    const V3 n = rl.cross(vl).normalized();
    const V3 u = mc_.dv_mps.normalized();
    const V3 e1 = u.cross(n).normalized(), e2 = u.cross(e1);
    mc_.u_thrust = (u + e1 * mc_.err1_rad + e2 * mc_.err2_rad).normalized();
    point_body(ctx, mc_.u_thrust, n, drive_mc_);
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
      const std::int32_t d = wrap_counts(io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i))) -
                                         get_cdu(e, at(*x_.cduc, i)));
      worst = std::max(worst, std::abs(d));
    }
    const bool still = std::abs(worst - mc_.last_worst) <= 1;
    mc_.last_worst = worst;
    if (worst <= thr_counts || (still && worst <= 5 * thr_counts)) return Step::next(2);
    mc_.settle_waited_s += kSettleCheckCs / 100.0;
    if (mc_.settle_waited_s < mcfg_.settle_timeout_s) return Step::delay(1, kSettleCheckCs);
    set_flags(e, *x_.mcflag, flags(e, *x_.mcflag) & ~kMcOrient);  // not settled: given up
    return Step::done();
  }

  // Step 2: Delta-V-hat again from the state now (Lambert to R_CM(T_A) in T_A - now, Fig. 7.12),
  // re-orient if it turned, else fire the +X jets; the cutoff is a Waitlist task.
  Step ignite(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct + mcfg_.double_parts_mct / 4);
    const double t_cs = static_cast<double>(ctx.time3_tick());
    const auto [rl, vl] = lem_at(e, t_cs);
    const double t_go = mcfg_.target.t_arrival_s - t_cs / 100.0;
    if (t_go > 1.0) {
      const auto& tg = mc_.ref->target();
      const V3 h = from_vec(tg.r_ref0_m).cross(from_vec(tg.v_ref0_mps)).normalized();
      const auto lc = rv::lambert_correction<Ref>(
          lo::pos_m<Ref>(rl[0], rl[1], rl[2]), lo::vel_mps<Ref>(vl[0], vl[1], vl[2]),
          lo::pos_m<Ref>(mc_.r_aim[0], mc_.r_aim[1], mc_.r_aim[2]), lo::time_s<Ref>(t_go), lo::mu_m3ps2<Ref>(mu_),
          Ref::template v<1>(h[0], h[1], h[2]), mcfg_.logic.project_in_band(),
          Ref::template q<0, fx::dim::Rev>(mcfg_.logic.band_deg / 360.0));
      if (lc.status == lo::Status::ok) {
        const V3 dv(lc.dv[0] * 100.0, lc.dv[1] * 100.0, lc.dv[2] * 100.0);
        const double turn = std::acos(std::clamp(dv.normalized().dot(mc_.dv_mps.normalized()), -1.0, 1.0));
        mc_.dv_mps = dv;
        write_v(e, *x_.dvcmd, dv, 0.01);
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
    int f = flags(e, *x_.mcflag);
    f = (f & ~kMcOrient) | kMcBurn;
    set_flags(e, *x_.mcflag, f);
    write_dp(e, *x_.tign, t_cs);
    write_v(e, *x_.dvmeas, V3::Zero());
    set_jets(ctx, true);
    // A burn shorter than a SERVICER period is cut off on the nominal acceleration; longer ones
    // when SERVICER has measured it (one Waitlist task at a time: stale ones pile up otherwise).
    mc_.t_cut_sched_cs = -1;
    mc_.burning_whole_cycle = false;
    if (!(mc_.accel_mps2 > 0)) mc_.accel_mps2 = mcfg_.accel_guess_fps2 * kFt;
    const double t_guess = t_cs + mc_.dv_mps.norm() / mc_.accel_mps2 * 100.0;
    if (t_guess < t_cs + period_cs_) schedule_cutoff(ctx, t_guess);
  }

  void set_jets(Context& ctx, bool on) { set_jet_mask(ctx, on ? mcfg_.rcs_jets : 0); }

  void schedule_cutoff(Context& ctx, double t_cut_cs) {
    const int seq = ++mc_.cut_seq;
    mc_.t_cut_sched_cs = t_cut_cs;
    const auto t_ns = std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(std::llround(t_cut_cs * 1e7)));
    ctx.waitlist_at(t_ns, "P20JETOFF", [this, seq](Context& c2) {
      mct::charge(10 * fx::cost_basis::kTwo);
      if (seq == mc_.cut_seq) cut_off(c2);
    });
  }

  void cut_off(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int f = flags(e, *x_.mcflag);
    if (!(f & kMcBurn)) return;
    set_jets(ctx, false);
    ++mc_.cut_seq;  // any later cutoff task is stale
    write_dp(e, *x_.tcut, static_cast<double>(ctx.time3_tick()));
    set_flags(e, *x_.mcflag, (f & ~kMcBurn) | kMcCut);
  }

  // In SERVICER's guidance step, while a correction burns: DELVNAV (the counts this navigation
  // used, SM axes) into DVMEAS (reference axes); the cutoff re-timed from the measured
  // acceleration; after the cutoff's reading, the correction is complete.
  void burn_cycle(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kApplyMct);
    const Eigen::Matrix3d refsmmat = read_refsmmat(e, *x_.refsmmat);
    const V3 dv_sm(read_sp(e, *x_.delvnav, 0) * 1e-4, read_sp(e, *x_.delvnav, 1) * 1e-4, read_sp(e, *x_.delvnav, 2) * 1e-4);
    const V3 meas = read_v(e, *x_.dvmeas) + refsmmat.transpose() * dv_sm;  // m/cs
    write_v(e, *x_.dvmeas, meas);
    const int f = flags(e, *x_.mcflag);
    const double piptime = read_dp(e, *x_.piptime);
    if (f & kMcBurn) {
      // The acceleration from a whole period of thrust (the first, partial, period reads the
      // jets' start late by the frame and PIPA lags: 0.2-0.3 s here); until then the estimate
      // of the last burn, or the configured one.
      if (mc_.burning_whole_cycle) {
        mc_.accel_mps2 = dv_sm.norm() * 100.0 / (period_cs_ / 100.0);
        mc_.accel_measured = true;
      }
      mc_.burning_whole_cycle = true;
      {
        const double accel = mc_.accel_mps2 * 1e-4;  // m/cs per cs
        const double t_cut = piptime + (mc_.dv_mps.norm() / 100.0 - meas.norm()) / accel;
        // Re-timed only inside the last period before the cutoff (the next reading would be late).
        if (t_cut <= static_cast<double>(ctx.time3_tick()) + 1.0)
          cut_off(ctx);
        else if (t_cut < piptime + period_cs_ + 50.0 && std::fabs(t_cut - mc_.t_cut_sched_cs) >= 1.0)
          schedule_cutoff(ctx, t_cut);
      }
      return;
    }
    // Cut off: the reading after the cutoff (plus a frame for the jets and the PIPAs) holds the tail.
    if (piptime < read_dp(e, *x_.tcut) + 5.0) return;
    finish_correction(ctx, meas * 100.0, piptime);
  }

  // The correction the IMU measured into the decision's navigator (X, Fig. 7.11; the state is
  // SERVICER's, which integrated the same counts) with C* at the ignition time.
  void finish_correction(Context& ctx, const V3& dv_meas_mps, double piptime_cs) {
    Erasable& e = ctx.erasable();
    mct::charge(mcfg_.double_parts_mct);
    const double t_ign = read_dp(e, *x_.tign);
    rv::Navigator<Ref>& sh = *mc_.nav;
    if (t_ign > mc_.t_nav_cs) sh.extrapolate((t_ign - mc_.t_nav_cs) / 100.0);
    mc_.t_nav_cs = t_ign;
    sh.apply_velocity_correction(to_vec(dv_meas_mps), mc_.ref->c_star_at(t_ign / 100.0 - mcfg_.target.t_injection_s));
    write_sp(e, *x_.mccnt, read_sp(e, *x_.mccnt) + 1);
    write_sp(e, *x_.mckind, static_cast<double>(static_cast<int>(mc_.kind)));
    write_dp(e, *x_.mctime, t_ign);
    write_dp(e, *x_.mctdec, read_dp(e, *x_.tdec));
    const int f = flags(e, *x_.mcflag) & ~kMcBusy;
    set_flags(e, *x_.mcflag, f);
    if (!(f & (kMcDone | kMcFinalDue))) {
      const auto [rl, vl] = lem_at(e, piptime_cs);
      const auto [rc, vc] = csm_at(e, piptime_cs);
      rv::NavState<Ref> s = sh.state();
      s.r_lem_m = to_vec(rl);
      s.v_lem_mps = to_vec(vl);
      check_final_range(ctx, piptime_cs, s, rv::CsmState<Ref>{to_vec(rc), to_vec(vc)});
    }
  }

  // The IMU error counters: P20's from here on (their commanded angles from the CDUs now).
  void take_imu_counters(Context& ctx) {
    Erasable& e = ctx.erasable();
    int f = flags(e, *x_.rrflag);
    if (f & kImuOurs) return;
    ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
    for (int i = 0; i < 3; ++i)
      put_cdu(e, at(*x_.cduc, i), io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i))));
    set_flags(e, *x_.rrflag, f | kImuOurs);
  }

  // ---- the terminal phase (R-446 7.2.4.2, 7.6; terminal_phase.hpp) -------------------------------
  bool terminal_holds_attitude(const Erasable& e) const { return term_ && term_->holds_attitude(e); }

  // Body axes in reference coordinates (columns): the CDUs through REFSMMAT^T.
  Eigen::Matrix3d body_to_ref(const Erasable& e) const { return body_to_ref(e, read_refsmmat(e, *x_.refsmmat)); }
  Eigen::Matrix3d body_to_ref(const Erasable& e, const Eigen::Matrix3d& refsmmat) const {
    const auto cdu = [&](int i) { return counts_rad(io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i)))); };
    return refsmmat.transpose() * body_to_sm(cdu(0), cdu(1), cdu(2));
  }

  // The LEM mass at 5 nm: configured, or from the midcourse burns' measured acceleration with the
  // jets' rated thrust (m = n F / a), or R-446's 4480 lb.
  double terminal_mass_kg() const {
    const TerminalExecConfig& tc = cfg_.terminal;
    if (tc.mass_lb > 0) return tc.mass_lb * kLbm;
    if (mc_.accel_measured && mc_.accel_mps2 > 0) {
      int n = 0;
      for (int m = mcfg_.rcs_jets; m != 0; m &= m - 1) ++n;
      return n * tc.program.engines.rcs_jet_thrust_lbf * kLbf / mc_.accel_mps2;
    }
    return kDefaultTerminalMassLb * kLbm;
  }

  // In SERVICER's guidance step, every cycle: the start of the phase when the midcourse phase is
  // over and the estimated range is inside the start range; then the terminal program's cycle on
  // the LGC's words, and its commands to the IMU CDUs, the jets and the ascent engine.
  void terminal_cycle(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(10 * fx::cost_basis::kTwo);
    const double t_cs = read_dp(e, *x_.piptime);
    const V3 rl = read_v(e, *x_.rn), vl = read_v(e, *x_.vn, 100.0);
    const auto [rc, vc] = csm_at(e, t_cs);
    if (!term_->started()) {
      const int mf = flags(e, *x_.mcflag);
      const bool midcourse_over = !mcfg_.enabled || ((mf & kMcDone) && !(mf & kMcBusy));
      const V3 los = rc - rl;
      const double closing_mps = std::max(-los.dot(vc - vl) / los.norm(), 0.0);
      if (!midcourse_over || los.norm() - cfg_.terminal.lead_s * closing_mps > cfg_.terminal.program.nav.start_range_nm * kNm)
        return;
      take_imu_counters(ctx);
      term_->begin(e, t_cs, terminal_mass_kg());
    }
    mct::charge(cfg_.terminal.double_parts_mct);
    const Eigen::Matrix3d refsmmat = read_refsmmat(e, *x_.refsmmat);
    TerminalCycleIn in;
    in.t_cs = t_cs;
    in.r_lem_m = rl;
    in.v_lem_mps = vl;
    in.r_cm_m = rc;
    in.v_cm_mps = vc;
    const V3 dv_sm(read_sp(e, *x_.delvnav, 0) * 1e-4, read_sp(e, *x_.delvnav, 1) * 1e-4, read_sp(e, *x_.delvnav, 2) * 1e-4);
    in.dv_mps = refsmmat.transpose() * dv_sm * 100.0;
    in.body_to_ref = body_to_ref(e, refsmmat);
    const TerminalCycleOut out = term_->cycle(e, in);
    if (out.point) point_body(ctx, out.body_x_ref, out.normal_ref, drive_trm_);
    if (out.ignite) {
      set_jet_mask(ctx, out.jets);
      // The channel writes take effect when this step completes (its cycles run first): that is
      // the ignition.
      ctx.at_completion([this](sim::time_ns t) { term_->note_ignition(c_.erasable(), std::floor(sim::to_seconds(t) * 100.0)); });
      term_ascent_on_ = out.ascent_engine;
      if (out.ascent_engine) {
        ctx.set_channel(io::chan::kEngineOff, false);
        ctx.set_channel(io::chan::kEngineOn, true);
      }
    }
    if (out.cutoff) schedule_terminal_cutoff(ctx, out.t_cutoff_cs);
  }

  void schedule_terminal_cutoff(Context& ctx, double t_cs) {
    const int seq = ++term_cut_seq_;
    term_cut_t_cs_ = t_cs;
    term_cut_pending_ = true;
    const auto t_ns = std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(std::llround(t_cs * 1e7)));
    ctx.waitlist_at(t_ns, "P20TCUT", [this, seq](Context& c2) {
      mct::charge(10 * fx::cost_basis::kTwo);
      if (seq == term_cut_seq_) all_thrust_off(c2);
    });
  }

  void set_jet_mask(Context& ctx, int m) {
    ctx.write_channel_masked(05, 0377, static_cast<std::uint16_t>(m & 0377));
    ctx.write_channel_masked(06, 0377, static_cast<std::uint16_t>((m >> 8) & 0377));
  }
  void all_thrust_off(Context& ctx) {
    term_cut_pending_ = false;
    term_ascent_on_ = false;
    set_jet_mask(ctx, 0);
    if (ctx.channels().test(io::chan::kEngineOn)) {
      ctx.set_channel(io::chan::kEngineOn, false);
      ctx.set_channel(io::chan::kEngineOff, true);
    }
  }

  // CALCGA for body +X along x_ref, +Y along minus the part of the unit normal n_ref across it,
  // through the IMU CDU error counters (as P12 steers); `drive` holds the counts until the step
  // completes. A midcourse correction's orientation and the terminal phase's attitude.
  void point_body(Context& ctx, const V3& x_ref, const V3& n_ref, std::int32_t (&drive)[3]) {
    Erasable& e = ctx.erasable();
    const auto refsmmat = read_refsmmat_a<A>(e, *x_.refsmmat);
    const GimbalCommand<A> g =
        calcga<A>(A::template v<1>(x_ref[0], x_ref[1], x_ref[2]), A::template v<1>(n_ref[0], n_ref[1], n_ref[2]), refsmmat);
    const double want_rev[3] = {A::value(g.outer), A::value(g.inner), A::value(g.middle)};
    take_imu_counters(ctx);
    for (int i = 0; i < 3; ++i)
      drive[i] = drive_to(e, at(*x_.cduc, i), static_cast<std::int32_t>(std::lround(want_rev[i] * kCountsPerRev)));
    std::int32_t* d = drive;
    ctx.at_completion([this, d](sim::time_ns) {
      Erasable& m = c_.erasable();
      for (int i = 0; i < 3; ++i) {
        const auto a = static_cast<addr::address_t>(addr::kCduXCmd + i);
        m.write(a, sp_raw(sp_value(m.read(a)) + d[i]));
      }
    });
    ctx.set_channel(io::chan::kDriveCduX, true);
    ctx.set_channel(io::chan::kDriveCduY, true);
    ctx.set_channel(io::chan::kDriveCduZ, true);
  }

  std::optional<TerminalPhase> term_;
  std::int32_t drive_trm_[3] = {0, 0, 0};
  int term_cut_seq_ = 0;
  // What the restart job re-establishes (kept here, like the midcourse logic's state): the next
  // mark cycle, the final correction's task, a terminal thrust period's cutoff and engine.
  sim::time_ns next_mark_ns_ = 0, final_t_ns_ = 0;
  bool final_pending_ = false;
  double term_cut_t_cs_ = 0;
  bool term_cut_pending_ = false, term_ascent_on_ = false;

  Midcourse mc_;
  std::optional<sim::Rng> rng_;
  std::int32_t drive_mc_[3] = {0, 0, 0};

  Computer& c_;
  Servicer& servicer_;
  RendezvousConfig cfg_;
  MidcourseExecConfig mcfg_;
  double period_cs_;
  double mu_;
  double start_s_;
  RendezvousErasable x_;
  RrAcquisition acq_;
  RendezvousInstruments inst_;  // EIGMIN and the double twin (bench instruments, not charged)
  Core core_;
  Core pending_;
  std::int32_t drive_imu_[3] = {0, 0, 0};
  std::int32_t drive_rr_[2] = {0, 0};
  sim::time_ns cycle_start_ns_ = 0;
  bool retrying_ = false;
  int waited_cs_ = 0;
};

}  // namespace

std::unique_ptr<RendezvousProgram> make_rendezvous_program(Computer& c, Servicer& servicer, const LgcConfig& cfg) {
  if (cfg.rendezvous.arithmetic == "reference") return std::make_unique<P20<fx::RefArith>>(c, servicer, cfg);
  return std::make_unique<P20<fx::FlightArith>>(c, servicer, cfg);
}

}  // namespace lgc::programs
