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
#include "lgc/programs/erasable_access.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"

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
constexpr int kCountsPerRev = 32768;  // CDU counters: 2^15 per revolution
constexpr int kStarted = 1, kImuOurs = 2, kRrOurs = 4, kReadRequested = 8, kReadIn = 16, kUpdate = 32;
constexpr int kAscEngineOff = 8;  // P12's ASCFLAG bit
constexpr int kRetryCs = 200;     // search: re-point and look again every 2 s
constexpr int kReadWaitCs = 10, kReadTimeoutCs = 100;
// Flag tests, the CDU differences and the channel writes around the arithmetic: an estimate.
constexpr mct_t kBookkeepingMct = 80 * fx::cost_basis::kTwo;
constexpr mct_t kRadaruptMct = 30 * fx::cost_basis::kTwo;
constexpr mct_t kApplyMct = 6 * kDpMoveMct + 12 * fx::cost_basis::kTwo;

struct RendezvousErasable {
  const ErasableVar *rrflag, *markcnt, *markmiss, *tradar, *rdotword, *markcdu, *delrn, *delvn, *tmark, *rnmark,
      *vnmark, *sigpos, *sigvel, *cduc, *rrc;
  const ErasableVar *piptime, *rn, *vn, *rlem, *vlem, *tlem, *rcsm, *vcsm, *tcsm, *refsmmat;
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
    ascflag = reg.find("ASCFLAG");
    p12_cduc = reg.find("CDUC");
  }
};

int flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
void set_flags(Erasable& e, const ErasableVar& v, int f) { e.write(v.address, sp_raw(f)); }
addr::address_t at(const ErasableVar& v, int i) { return static_cast<addr::address_t>(v.address + i); }

std::int32_t wrap_counts(std::int32_t d) {
  d %= kCountsPerRev;
  if (d > kCountsPerRev / 2) d -= kCountsPerRev;
  if (d < -kCountsPerRev / 2) d += kCountsPerRev;
  return d;
}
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

template <class A>
class P20 final : public RendezvousProgram {
 public:
  using Nav = rv::ScaledNavigator<A>;

  P20(Computer& c, Servicer& s, const LgcConfig& cfg)
      : c_(c), servicer_(s), cfg_(cfg.rendezvous), mu_(cfg.moon.mu_m3ps2), start_s_(cfg.servicer.start_s),
        x_(c.registry()) {
    Erasable& e = c_.erasable();
    set_flags(e, *x_.rrflag, 0);
    write_sp(e, *x_.markcnt, 0.0);
    write_sp(e, *x_.markmiss, 0.0);
    write_dp(e, *x_.tmark, -1.0);
    write_dp(e, *x_.tradar, -1.0);
  }

  void start() override {
    c_.set_interrupt_handler(Interrupt::kRadarRupt, [this](Context& ctx) { radarupt(ctx); });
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
    pending_ = core_;
    servicer_.set_guidance([this](Context& c2, int) { return apply_update(c2); });
    ctx.waitlist(static_cast<int>(std::lround(cfg_.first_mark_s * 100.0)), "P20MARK", [this](Context& c2) { mark_task(c2); });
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
    ctx.novac("P20", cfg_.priority, [this](Context& c2) { return mark_job(c2); });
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
    const std::int32_t d = wrap_counts(want - sp_value(e.read(sent)));
    e.write(sent, sp_raw(want > kCountsPerRev / 2 - 1 ? want - kCountsPerRev : want));
    return d;
  }

  // Step 0: point the LEM and the RR at the CSM; once the RR tracks, request the range rate.
  Step point(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    if (ctx.step() == 0 && !retrying_) waited_cs_ = 0;
    int f = flags(e, *x_.rrflag);
    const double t_cs = read_dp(e, *x_.piptime);
    const V3 rl = read_v(e, *x_.rn), vl = read_v(e, *x_.vn, 100.0);
    const auto [rc, vc] = csm_at(e, t_cs);
    const V3 los = rc - rl;
    const V3 n = rl.cross(vl).normalized();
    // CALCGA: body +X = los x n (up), +Y = -n, so +Z = the line of sight in the orbit plane.
    const V3 xb = los.cross(n).normalized();
    typename A::template M<1> refsmmat;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) refsmmat.a[i][j] = get<A, 1>(e, *x_.refsmmat, 3 * i + j);
    const GimbalCommand<A> g =
        calcga<A>(A::template v<1>(xb[0], xb[1], xb[2]), A::template v<1>(n[0], n[1], n[2]), refsmmat);
    const double want_rev[3] = {A::value(g.outer), A::value(g.inner), A::value(g.middle)};
    if (!(f & kImuOurs)) {
      ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t now =
            x_.p12_cduc != nullptr && ctx.channels().test(io::chan::kEnableImuErrorCounters)
                ? sp_value(e.read(at(*x_.p12_cduc, i)))
                : io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i)));
        e.write(at(*x_.cduc, i), sp_raw(wrap_counts(now)));
      }
      f |= kImuOurs;
    }
    for (int i = 0; i < 3; ++i)
      drive_imu_[i] = drive_to(e, at(*x_.cduc, i), static_cast<std::int32_t>(std::lround(want_rev[i] * kCountsPerRev)));
    // The RR designation along the line of sight through the commanded attitude: nav base = body
    // on the LM; boresight (sin S cos T, -sin T, cos S cos T) (docs/sensors-radar.md), mode 1.
    const V3 yb = -n, zb = xb.cross(yb);
    const V3 l = V3(los.dot(xb), los.dot(yb), los.dot(zb)).normalized();
    const double shaft = std::atan2(l[0], l[2]), trunnion = std::asin(-l[1]);
    const bool good = ctx.channels().test(io::chan::kRrDataGood);
    drive_rr_[0] = drive_rr_[1] = 0;
    if (!good && !(f & kRrOurs)) {
      // Designate: the error counters drive the antenna to the line of sight (2 s at the RR's
      // 10 deg/s covers 20 deg); the next look hands it to the tracker.
      ctx.set_channel(io::chan::kEnableRrErrorCounters, true);
      ctx.set_channel(io::chan::kRrAutotrackEnable, false);
      e.write(at(*x_.rrc, 0), sp_raw(wrap_counts(io::cdu_count(e.read(addr::kOptX)))));
      e.write(at(*x_.rrc, 1), sp_raw(wrap_counts(io::cdu_count(e.read(addr::kOptY)))));
      f |= kRrOurs;
      drive_rr_[0] = drive_to(e, at(*x_.rrc, 0), rad_counts(shaft));
      drive_rr_[1] = drive_to(e, at(*x_.rrc, 1), rad_counts(trunnion));
    } else if (!good) {
      // Auto-track where the antenna was designated: it locks if the CSM is in the beam (the
      // line of sight is known to well under the 2 deg half beam); if not, designate again.
      ctx.set_channel(io::chan::kEnableRrErrorCounters, false);
      ctx.set_channel(io::chan::kRrAutotrackEnable, true);
      f &= ~kRrOurs;
    } else {
      if (f & kRrOurs) ctx.set_channel(io::chan::kEnableRrErrorCounters, false);  // track
      f &= ~kRrOurs;
      ctx.set_channel(io::chan::kRrAutotrackEnable, true);
      ctx.write_channel_masked(io::chan::kChan13, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                               static_cast<std::uint16_t>(io::chan::kRadarSelectRrRangeRate | io::chan::kRadarActivity.mask()));
      f = (f | kReadRequested) & ~kReadIn;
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
    Eigen::Matrix3d refsmmat;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) refsmmat(i, j) = read_dp(e, *x_.refsmmat, 3 * i + j);
    const V3 l = refsmmat.transpose() * (body_to_sm(counts_rad(cdu[2]), counts_rad(cdu[3]), counts_rad(cdu[4])) * l_nb);
    const double beta_rev = std::asin(std::clamp(l.dot(j_ax), -1.0, 1.0)) / kTwoPi;
    const double theta_rev = std::atan2(-l.dot(k_ax), l.dot(i_ax)) / kTwoPi;
    const double word = static_cast<double>(e.read(x_.rdotword->address) & 077777);
    const double rdot_mps = (kRdotBiasCounts - word) * kRdotConvFps * kFt;
    const double sd_rdot = std::hypot(cfg_.range_rate_pct / 100.0 * rdot_mps, cfg_.range_rate_floor_fps * kFt);
    const double sd_ang = cfg_.angle_noise_mr * 1e-3 / kTwoPi;
    const rv::CsmState<Ref> cm{to_vec(rc), to_vec(vc)};
    k.residual[0] = nav.mark(rv::Meas::RangeRate, rdot_mps, sd_rdot * sd_rdot, cm, frame, 0).residual;
    k.residual[1] = nav.mark(rv::Meas::Beta, beta_rev, sd_ang * sd_ang, cm, frame, 1).residual;
    k.residual[2] = nav.mark(rv::Meas::Theta, theta_rev, sd_ang * sd_ang, cm, frame, 2).residual;
    const V3 r1 = from_vec(nav.state().r_lem_m), v1 = from_vec(nav.state().v_lem_mps);
    write_v(e, *x_.delrn, r1 - rl);
    write_v(e, *x_.delvn, v1 - vl, 0.01);
    write_dp(e, *x_.tmark, t_mark_cs);
    write_v(e, *x_.rnmark, r1);
    write_v(e, *x_.vnmark, v1, 0.01);
    const rv::M9<Ref> cov = nav.covariance();
    write_dp(e, *x_.sigpos, std::sqrt(cov(0, 0) + cov(1, 1) + cov(2, 2)));
    write_dp(e, *x_.sigvel, std::sqrt(cov(3, 3) + cov(4, 4) + cov(5, 5)) / 100.0);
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
    const int f = flags(e, *x_.rrflag);
    if (!(f & kUpdate)) return Step::done();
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
    return Step::done();
  }

  Computer& c_;
  Servicer& servicer_;
  RendezvousConfig cfg_;
  double mu_;
  double start_s_;
  RendezvousErasable x_;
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
