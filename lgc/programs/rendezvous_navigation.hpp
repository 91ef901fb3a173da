#pragma once
// P20's rendezvous navigation (R-446 Vol. II 7.2.2-7.2.3): the mark cycle's reading
// (mark_cycle.hpp) incorporated in the rendezvous navigator (lgc/rendezvous ScaledNavigator), the
// range rate (range in the terminal phase, 7.2.4.2) and the two RR angles one at a time, the
// angles taken to R-446's beta, theta on measurement axes i along the estimated line of sight, j
// toward the CSM orbit normal, k = i x j, through the IMU gimbals and REFSMMAT. The state change
// is left for SERVICER: its guidance step adds it to RN, VN (and RLEM, VLEM) in the same job as
// Average-G (apply_mark_update), so no SERVICER cycle overwrites it. In the terminal phase the
// navigation freezes the biases, inflates W and takes range (terminal_nav.hpp).
//
// Erasable block:
//   name       words  scale        what
//   MARKCNT    SP     B14          mark cycles incorporated
//   DELRN      DP x3  B24 m        position change of the last mark cycle, at TMARK
//   DELVN      DP x3  B7 m/cs      velocity change
//   TMARK      DP     B28 cs       time of DELRN, DELVN (the mark's time)
//   RNMARK     DP x3  B24 m        the LEM estimate after the last mark cycle, at TMARK
//   VNMARK     DP x3  B7 m/cs
//   SIGPOS     DP     B24 m        the filter's position sigma sqrt(trace E_rr) after the marks
//   SIGVEL     DP     B7 m/cs      velocity sigma sqrt(trace E_vv)
//   EIGMIN, EIGMINT, TW*: the bench instruments' (rendezvous_instruments.hpp)
// The covariance (W, 9x9) and the bias estimates are the navigator's, held in this object and
// committed at the completion of the step that changed them (like P12's Core).
// Flag bits (RRFLAG, RendezvousNavigation::kBits): 32 a state change waiting for SERVICER.
// No restart group: a restart leaves the state change whole in erasable (its flag bit stays) and
// the navigator as the last completed step left it.
#include <algorithm>
#include <cmath>
#include <optional>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/rendezvous_instruments.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"

namespace lgc::programs::p20 {

// A reading of the mark cycle, from its words (TRADAR, RDOTWORD, MARKCDU, RRFLAG's range bits).
struct RadarReading {
  double t_cs = 0;                // TRADAR
  double word = 0;                // RDOTWORD (RNRAD, 15 bits)
  std::int32_t cdu[5] = {0, 0, 0, 0, 0};  // OPTX, OPTY, CDUX, CDUY, CDUZ
  bool range = false, high_scale = false;
};

template <class A>
class RendezvousNavigation {
 public:
  using Nav = rv::ScaledNavigator<A>;
  static constexpr int kUpdate = 32;
  static constexpr int kBits = kUpdate;

  RendezvousNavigation(P20Common<A>& p, P20Links& links, const RendezvousConfig& cfg)
      : p_(p), links_(links), cfg_(cfg), markcnt_(alloc("MARKCNT", 1, 14, "")), delrn_(alloc("DELRN", 6, 24, "m")),
        delvn_(alloc("DELVN", 6, 7, "m/cs")), tmark_(alloc("TMARK", 2, 28, "cs")), rnmark_(alloc("RNMARK", 6, 24, "m")),
        vnmark_(alloc("VNMARK", 6, 7, "m/cs")), sigpos_(alloc("SIGPOS", 2, 24, "m")), sigvel_(alloc("SIGVEL", 2, 7, "m/cs")),
        inst_(p.computer().registry()) {}

  void init(Erasable& e) const {
    write_sp(e, markcnt_, 0.0);
    write_dp(e, tmark_, -1.0);
  }

  // (E_LEM)_0 (R-446 Fig. 7.27) on the local axes of the LEM state (r, v): X downrange, Y up, Z
  // along the angular momentum; (E_BIAS)_0 on the bias slots.
  rv::M9<Ref> initial_covariance(const V3& r, const V3& v) const {
    const V3 y = r.normalized();
    const V3 x = (v - y * v.dot(y)).normalized();
    const V3 z = y.cross(x);  // along r x v
    const V3 ax[3] = {x, y, z};
    rv::M9<Ref> e;
    const double ft2 = kFtToM * kFtToM;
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
    const double b_rdot = cfg_.range_rate_bias_sd_fps * kFtToM, b_ang = cfg_.angle_bias_sd_mr * 1e-3 / kTwoPi;
    e(6, 6) = b_rdot * b_rdot;
    e(7, 7) = e(8, 8) = b_ang * b_ang;
    return e;
  }

  // P20's start: the navigator on SERVICER's state (r, v at t_cs) with (E_LEM)_0.
  void begin(const V3& r, const V3& v, double t_cs, bool terminal) {
    core_.t_nav_cs = t_cs;
    core_.nav.emplace(p_.mu(), rv::NavState<Ref>{to_vec(r), to_vec(v), {0, 0, 0}}, initial_covariance(r, v));
    if (terminal) core_.tnav.emplace(cfg_.terminal.program.nav);
    inst_.begin(cfg_.twin, p_.mu(), core_.nav->state(), initial_covariance(r, v), core_.t_nav_cs);
    pending_ = core_;
  }

  // The terminal phase's range marks have begun (7.2.4.2).
  bool range_marks() const { return core_.tnav && core_.tnav->terminal(); }

  // The mark cycle's step 2: the marks of this time, one at a time (R-446 7.2.2), and the state
  // change for SERVICER.
  Step incorporate(Context& ctx, const RadarReading& rd) {
    Erasable& e = ctx.erasable();
    const ServicerWords& sv = p_.sv;
    mct::charge(kBookkeepingMct + cfg_.double_parts_mct);
    pending_ = core_;
    Core& k = pending_;
    Nav& nav = *k.nav;
    const double t_mark_cs = rd.t_cs;
    const auto [rl, vl] = p_.lem_at(e, t_mark_cs);
    const auto [rc, vc] = p_.csm_at(e, t_mark_cs);
    if (t_mark_cs > k.t_nav_cs) nav.extrapolate((t_mark_cs - k.t_nav_cs) / 100.0);
    k.t_nav_cs = t_mark_cs;
    rv::NavState<Ref> s = nav.state();
    s.r_lem_m = to_vec(rl);
    s.v_lem_mps = to_vec(vl);
    nav.set_state(s);
    MarkSet m;
    m.t_mark_cs = t_mark_cs;
    m.s_before = s;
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
    m.frame = rv::MeasFrame<Ref>{to_vec(i_ax), to_vec(j_ax), to_vec(k_ax)};
    // The measured line of sight: RR angles -> nav base (= body) -> SM (the IMU gimbals) ->
    // reference (REFSMMAT transposed).
    const double sh = counts_rad(rd.cdu[0]), tr = counts_rad(rd.cdu[1]);
    const V3 l_nb(std::sin(sh) * std::cos(tr), -std::sin(tr), std::cos(sh) * std::cos(tr));
    const Eigen::Matrix3d refsmmat = read_refsmmat(e, *sv.refsmmat);
    const V3 l = refsmmat.transpose() * (body_to_sm(counts_rad(rd.cdu[2]), counts_rad(rd.cdu[3]), counts_rad(rd.cdu[4])) * l_nb);
    m.beta_rev = std::asin(std::clamp(l.dot(j_ax), -1.0, 1.0)) / kTwoPi;
    m.theta_rev = std::atan2(-l.dot(k_ax), l.dot(i_ax)) / kTwoPi;
    m.rdot_mps = (kRdotBiasCounts - rd.word) * kRdotConvFps * kFtToM;
    const double sd_rdot = std::hypot(cfg_.range_rate_pct / 100.0 * m.rdot_mps, cfg_.range_rate_floor_fps * kFtToM);
    const double sd_ang = cfg_.angle_noise_mr * 1e-3 / kTwoPi;
    m.var_rdot = sd_rdot * sd_rdot;
    m.var_ang = sd_ang * sd_ang;
    m.cm = rv::CsmState<Ref>{to_vec(rc), to_vec(vc)};
    if (inst_.twin_on() && !(k.tnav && (k.tnav->inflated() || k.tnav->terminal()))) {
      // The double twin (bench instrument): the same marks from the same state, over the midcourse
      // phase (the terminal phase's inflation, freeze and range marks are not mirrored on it).
      inst_.cycle_begin(t_mark_cs, m.s_before, nav);
      inst_.mark(rv::Meas::RangeRate, m.rdot_mps, m.var_rdot, m.cm, m.frame, 0);
      inst_.mark(rv::Meas::Beta, m.beta_rev, m.var_ang, m.cm, m.frame, 1);
      inst_.mark(rv::Meas::Theta, m.theta_rev, m.var_ang, m.cm, m.frame, 2);
    }
    if (rd.range) {
      const double range_m = rd.word * (rd.high_scale ? kRangeHighFtPerBit : kRangeLowFtPerBit) * kFtToM;
      const double sd_range = std::hypot(cfg_.terminal.range_pct / 100.0 * range_m, cfg_.terminal.range_floor_ft * kFtToM);
      k.residual[0] = nav.mark(rv::Meas::Range, range_m, sd_range * sd_range, m.cm, m.frame, -1).residual;
    } else {
      k.residual[0] = nav.mark(rv::Meas::RangeRate, m.rdot_mps, m.var_rdot, m.cm, m.frame, 0).residual;
    }
    k.residual[1] = nav.mark(rv::Meas::Beta, m.beta_rev, m.var_ang, m.cm, m.frame, 1).residual;
    k.residual[2] = nav.mark(rv::Meas::Theta, m.theta_rev, m.var_ang, m.cm, m.frame, 2).residual;
    links_.after_marks(ctx, m, nav.state());
    const V3 r1 = from_vec(nav.state().r_lem_m), v1 = from_vec(nav.state().v_lem_mps);
    write_v(e, delrn_, r1 - rl);
    write_v(e, delvn_, v1 - vl, 0.01);
    write_dp(e, tmark_, t_mark_cs);
    write_v(e, rnmark_, r1);
    write_v(e, vnmark_, v1, 0.01);
    const rv::M9<Ref> cov = nav.covariance();
    write_dp(e, sigpos_, std::sqrt(cov(0, 0) + cov(1, 1) + cov(2, 2)));
    write_dp(e, sigvel_, std::sqrt(cov(3, 3) + cov(4, 4) + cov(5, 5)) / 100.0);
    inst_.record(e, nav);
    write_sp(e, markcnt_, read_sp(e, markcnt_) + 1);
    set_flags(e, *p_.rrflag, flags(e, *p_.rrflag) | kUpdate);
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::done();
  }

  // In SERVICER's guidance step: the mark cycle's state change, carried from TMARK to PIPTIME on
  // the straight line (2 s at most: the gravity gradient's part is below a millimetre).
  void apply_mark_update(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int f = flags(e, *p_.rrflag);
    if (!(f & kUpdate)) return;
    const ServicerWords& sv = p_.sv;
    mct::charge(kApplyMct);
    const double dt_cs = read_dp(e, *sv.piptime) - read_dp(e, tmark_);
    const V3 dv = read_v(e, delvn_);  // m/cs
    const V3 r = read_v(e, *sv.rn) + read_v(e, delrn_) + dv * dt_cs;
    const V3 v = read_v(e, *sv.vn) + dv;
    write_v(e, *sv.rn, r);
    write_v(e, *sv.vn, v);
    write_v(e, *sv.rlem, r);
    write_v(e, *sv.vlem, v);
    set_flags(e, *p_.rrflag, f & ~kUpdate);
  }

  // The readout's part (tests and reports).
  int marks(const Erasable& e) const { return static_cast<int>(read_sp(e, markcnt_)); }
  double t_mark_s(const Erasable& e) const { return read_dp(e, tmark_) / 100.0; }
  double sigma_pos_m(const Erasable& e) const { return read_dp(e, sigpos_); }
  double sigma_vel_mps(const Erasable& e) const { return read_dp(e, sigvel_) * 100.0; }
  const Nav* navigator() const { return core_.nav ? &*core_.nav : nullptr; }
  const double* last_residual() const { return core_.residual; }

 private:
  // Luminary's RDOTBIAS and RDOTCONV: word = 17000 - rdot / 0.6278 fps (docs/sensors-radar.md).
  static constexpr double kRdotBiasCounts = 17000.0, kRdotConvFps = 0.6278;
  // RR range words (docs/sensors-radar.md): 9.38 ft per bit on the low scale, 8x on the high.
  static constexpr double kRangeLowFtPerBit = 9.38, kRangeHighFtPerBit = 75.04;

  struct Core {
    std::optional<Nav> nav;
    double t_nav_cs = 0;  // time of the navigator's state and W
    double residual[3] = {0, 0, 0};
    // The terminal phase's navigation changes (bias freeze, E inflation, range marks).
    std::optional<rv::terminal::TerminalNav> tnav;
  };

  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit) {
    return p_.computer().registry().allocate(n, words, scale, unit);
  }

  P20Common<A>& p_;
  P20Links& links_;
  const RendezvousConfig& cfg_;
  const ErasableVar &markcnt_, &delrn_, &delvn_, &tmark_, &rnmark_, &vnmark_, &sigpos_, &sigvel_;
  RendezvousInstruments inst_;  // EIGMIN and the double twin (bench instruments, not charged)
  Core core_;
  Core pending_;
};

}  // namespace lgc::programs::p20
