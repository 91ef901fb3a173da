#pragma once
// Closed-loop midcourse rendezvous runs (R-446 7.4.2, Figs. 7.22, 7.26-7.32, 7.40): the LGC's
// rendezvous navigation (lgc::rendezvous::Navigator, W form) and its midcourse logic
// (lgc/rendezvous/midcourse.hpp) against a truth of both vehicles written here: two-body RK4
// (its own code, not lgc/rendezvous's propagator), radar or optics marks from the true geometry
// with the case's noise and biases, and the corrections flown with a pointing error.
//
// One run: injection at t = 0; a mark every interval (range rate, beta, theta; optics: the angles)
// processed one at a time; after the marks the logic decides (SVC or fixed time); when the LGC's
// estimated range reaches the final range (25 nm) the last correction; then the truth is flown to
// the closest approach (the final miss). The uncorrected miss is the closest approach of the truth
// with the injection errors and no corrections.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "lgc/rendezvous/midcourse.hpp"
#include "sim/core/random.hpp"
#include "test_rndz_mid_case.hpp"
#include "sim/core/units.hpp"

namespace rndz_mid {

namespace rv = lgc::rendezvous;
namespace fx = lgc::fixed;
using R = fx::RefArith;

using sim::units::kFtToM;
using sim::units::kNmToM;
inline constexpr double kMr = 1e-3;
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;

using V3 = std::array<double, 3>;
struct S6 {
  V3 r, v;
};

inline V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 mul(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const V3& a) { return std::sqrt(dot(a, a)); }
inline V3 unit(const V3& a) { return mul(a, 1.0 / norm(a)); }
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline rv::Vec<R> to_vec(const V3& a) { return {{a[0], a[1], a[2]}}; }
inline V3 from_vec(const rv::Vec<R>& a) { return {a[0], a[1], a[2]}; }

// ---- truth: two-body RK4 ----------------------------------------------------------------------
inline void rk4_step(S6& s, double h, double mu) {
  auto acc = [mu](const V3& r) { return mul(r, -mu / std::pow(dot(r, r), 1.5)); };
  const V3 k1r = s.v, k1v = acc(s.r);
  const V3 k2r = add(s.v, mul(k1v, h / 2)), k2v = acc(add(s.r, mul(k1r, h / 2)));
  const V3 k3r = add(s.v, mul(k2v, h / 2)), k3v = acc(add(s.r, mul(k2r, h / 2)));
  const V3 k4r = add(s.v, mul(k3v, h)), k4v = acc(add(s.r, mul(k3r, h)));
  for (int c = 0; c < 3; ++c) {
    s.r[c] += h / 6 * (k1r[c] + 2 * k2r[c] + 2 * k3r[c] + k4r[c]);
    s.v[c] += h / 6 * (k1v[c] + 2 * k2v[c] + 2 * k3v[c] + k4v[c]);
  }
}
// Steps of at most 2 s (a lunar orbit's 7000 s period: the RK4 error is below a millimetre here).
inline void fly(S6& s, double dt, double mu) {
  if (dt <= 0) return;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / 2.0)));
  for (int i = 0; i < n; ++i) rk4_step(s, dt / n, mu);
}

// Closest approach of two truth states flown from now for at most `horizon_s`: sampled every
// `step_s` and refined on the straight line through the closest sample (the relative motion
// curves by under a metre over a step here).
struct Approach {
  double miss_m = 0, t_s = 0;  // from the start of the search
};
inline Approach closest_approach(S6 a, S6 b, double mu, double horizon_s, double step_s) {
  Approach best{norm(sub(b.r, a.r)), 0.0};
  S6 ba = a, bb = b;
  double t = 0, tb = 0;
  while (t < horizon_s) {
    fly(a, step_s, mu);
    fly(b, step_s, mu);
    t += step_s;
    const double d = norm(sub(b.r, a.r));
    if (d < best.miss_m) best = {d, t}, ba = a, bb = b, tb = t;
    if (d > 2.0 * best.miss_m + 50e3) break;  // well past the minimum
  }
  const V3 p = sub(bb.r, ba.r), w = sub(bb.v, ba.v);
  const double ww = dot(w, w);
  if (ww > 0) {
    const double dt = std::clamp(-dot(p, w) / ww, -step_s, step_s);
    best = {norm(add(p, mul(w, dt))), tb + dt};
  }
  return best;
}

// ---- the case geometry (Fig. 7.26) ------------------------------------------------------------
struct Geometry {
  S6 lem0, csm0;            // nominal injection state of the LEM; the CSM (the LGC's ephemeris) at t = 0
  double t_arrival_s = 0;   // T_A from injection
  V3 r_aim{};               // R_CM(T_A)
  double phi_deg = 0;       // central angle injection -> aim point (R-446 132.5)
  double theta0_deg = 0;    // angle between the two position vectors at injection
  double theta0_along_track_deg = 0;  // CSM lead along its orbit over the injection point (8.5)
  double wedge_deg = 0;     // angle between the LEM's and the CSM's planes
  double perilune_ft = 0;   // of the reference ascent (49,000)
  std::array<V3, 3> lem_axes, csm_axes;  // local X, Y, Z at injection (rows)
};

inline double ecc_anomaly(double nu, double e) {
  // continuous in nu on [0, 2 pi)
  double E = std::atan2(std::sqrt(1 - e * e) * std::sin(nu), e + std::cos(nu));
  if (E < 0) E += 2 * kPi;
  return E;
}

inline Geometry make_geometry(const GeometrySpec& g, double mu) {
  Geometry out;
  const double r1 = g.moon_radius_m + g.injection_altitude_ft * kFtToM;
  const double v = g.injection_velocity_fps * kFtToM, gam = g.flight_path_angle_deg * kDeg;
  const double rc = g.moon_radius_m + g.csm_altitude_nm * kNmToM;
  const double h = r1 * v * std::cos(gam), p = h * h / mu;
  const double a = 1.0 / (2.0 / r1 - v * v / mu);
  const double e = std::sqrt(std::max(0.0, 1.0 - p / a));
  double nu1 = std::atan2(h * v * std::sin(gam) / mu, p / r1 - 1.0);
  if (nu1 < 0) nu1 += 2 * kPi;
  const double c2 = (p / rc - 1.0) / e;
  if (!(std::abs(c2) <= 1.0)) throw std::invalid_argument("the reference ascent does not reach the CSM radius");
  double nu2 = std::acos(c2);
  if (g.arrival == "descending") nu2 = 2 * kPi - nu2;
  if (nu2 <= nu1) nu2 += 2 * kPi;
  const double phi = nu2 - nu1;
  const double mean_motion = std::sqrt(mu / (a * a * a));
  auto mean = [&](double nu) {
    const double E = ecc_anomaly(std::fmod(nu, 2 * kPi), e);
    return E - e * std::sin(E) + (nu >= 2 * kPi ? 2 * kPi : 0.0);
  };
  out.t_arrival_s = (mean(nu2) - mean(nu1)) / mean_motion;
  out.phi_deg = phi / kDeg;
  out.perilune_ft = (a * (1 - e) - g.moon_radius_m) / kFtToM;

  const double inc = g.out_of_plane_deg * kDeg;
  double w = inc;
  if (g.out_of_plane_reading == "injection_offset") {
    const double s = std::sin(inc) / std::abs(std::sin(phi));
    if (!(s < 1.0)) throw std::invalid_argument("out_of_plane_deg too large for this central angle");
    w = std::asin(s);
  }
  out.wedge_deg = w / kDeg;
  // CSM orbit: the MCI x-y plane, motion about +z; the aim point on +x, the node of the two
  // planes. The LEM's plane has normal (0, -sin w, cos w); its injection point lies phi back along
  // it from the aim point.
  const V3 u_aim{1, 0, 0};
  const V3 n_lem{0, -std::sin(w), std::cos(w)};
  const V3 t_aim = cross(n_lem, u_aim);
  const V3 u_inj = sub(mul(u_aim, std::cos(phi)), mul(t_aim, std::sin(phi)));
  const V3 u_t = cross(n_lem, u_inj);
  out.lem0 = {mul(u_inj, r1), add(mul(u_inj, v * std::sin(gam)), mul(u_t, v * std::cos(gam)))};
  out.r_aim = mul(u_aim, rc);
  const double n_csm = std::sqrt(mu / (rc * rc * rc)), beta = -n_csm * out.t_arrival_s;
  const double vc = std::sqrt(mu / rc);
  out.csm0 = {{rc * std::cos(beta), rc * std::sin(beta), 0.0}, {-vc * std::sin(beta), vc * std::cos(beta), 0.0}};
  out.theta0_deg = std::acos(dot(unit(out.csm0.r), u_inj)) / kDeg;
  out.theta0_along_track_deg = std::acos(dot(unit(out.csm0.r), unit(V3{u_inj[0], u_inj[1], 0.0}))) / kDeg;
  // Local axes: X downrange (horizontal, along the motion), Y up, Z along the angular momentum
  // (orbit_normal) or X x Y.
  const bool z_normal = g.local_z == "orbit_normal";
  auto axes = [z_normal](const S6& s) {
    const V3 y = unit(s.r);
    const V3 x = unit(sub(s.v, mul(y, dot(s.v, y))));
    return std::array<V3, 3>{x, y, z_normal ? cross(y, x) : cross(x, y)};
  };
  out.lem_axes = axes(out.lem0);
  out.csm_axes = axes(out.csm0);
  return out;
}

// Local components -> inertial (axes as rows).
inline V3 from_local(const std::array<V3, 3>& ax, const V3& l) {
  return add(add(mul(ax[0], l[0]), mul(ax[1], l[1])), mul(ax[2], l[2]));
}

// (E_LEM)_0 on inertial axes, SI: T E_local T^T per block.
inline rv::M6<R> e_lem0_inertial(const ELem0Spec& s, const std::array<V3, 3>& ax, double scale) {
  rv::M6<R> e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double pp = 0, pv = 0, vv = 0;
      for (int k = 0; k < 3; ++k) {
        pp += ax[k][i] * s.position_ft2[k] * ax[k][j];
        pv += ax[k][i] * s.cross_ft_fps[k] * ax[k][j];
        vv += ax[k][i] * s.velocity_fps2[k] * ax[k][j];
      }
      e(i, j) = pp * kFtToM * kFtToM * scale;
      e(i, 3 + j) = e(3 + i, j) = pv * kFtToM * kFtToM * scale;
      e(3 + i, 3 + j) = vv * kFtToM * kFtToM * scale;
    }
  return e;
}

// ---- one run ----------------------------------------------------------------------------------
struct Correction {
  double t_s = 0;
  rv::CorrectionKind kind = rv::CorrectionKind::none;
  double dv_fps = 0;              // |Delta-V-hat| commanded
  V3 dv_mps{};                    // commanded, inertial
  double est_range_nm = 0, true_range_nm = 0;
  double ratio = 0;               // sqrt(DELU/DELV) when SVC called it
  bool projected = false;
  S6 lem, csm;                    // the truth states at the correction (the LEM's before it)
};
struct MarkLog {
  double t_s, ratio, delu, delv, est_range_nm;
  bool in_band;
};
struct RunResult {
  Geometry geo;
  double dv0_fps = 0, dr0_ft = 0;          // |injection error|
  double uncorrected_miss_nm = 0;
  double uncorrected_ca_from_arrival_s = 0;  // time of that closest approach minus T_A
  std::vector<Correction> corrections;
  std::vector<MarkLog> marks;
  double total_dv_fps = 0;
  double final_miss_ft = 0;
  double final_ca_s = 0;          // from injection
  double final_range_t_s = -1;    // time of the last (25 nm) correction
  double pos_err_at_final_ft = 0, vel_err_at_final_fps = 0;  // |estimate - truth| then
  int held_in_band = 0;           // SVC calls held off by the band
};

// The LGC's CSM ephemeris: its state at t = 0 on the LGC's conic (lgc::orbit::kepler).
struct CsmEphemeris {
  S6 s0;
  double mu;
  rv::CsmState<R> at(double t) const {
    namespace lo = lgc::orbit;
    if (t <= 0) return {to_vec(s0.r), to_vec(s0.v)};
    const auto k = lo::kepler<R>(lo::pos_m<R>(s0.r[0], s0.r[1], s0.r[2]),
                                 lo::vel_mps<R>(s0.v[0], s0.v[1], s0.v[2]), lo::time_s<R>(t), lo::mu_m3ps2<R>(mu));
    return {{{k.r[0], k.r[1], k.r[2]}}, {{k.v[0] * 100.0, k.v[1] * 100.0, k.v[2] * 100.0}}};
  }
};

// Everything of a case that does not depend on the seed; C* values are shared by the runs.
class CaseSetup {
 public:
  explicit CaseSetup(const MidcourseCaseSpec& spec)
      : spec_(spec), geo_(make_geometry(spec.geometry, spec.mu.lgc_mu_m3ps2)),
        ref_(rv::MidcourseTarget<R>{to_vec(geo_.lem0.r), to_vec(geo_.lem0.v), geo_.t_arrival_s, to_vec(geo_.r_aim),
                                    spec.mu.lgc_mu_m3ps2}) {}
  const MidcourseCaseSpec& spec() const { return spec_; }
  const Geometry& geometry() const { return geo_; }
  rv::ReferenceTrajectory<R>& reference() { return ref_; }

 private:
  MidcourseCaseSpec spec_;
  Geometry geo_;
  rv::ReferenceTrajectory<R> ref_;
};

// Radar/optics angles of the true line of sight on the measurement axes (rows i, j, k): beta the
// elevation out of the i-k plane, theta = atan2(-z, x) (R-446 Fig. 7.9's asin forms on x > 0).
struct TrueMeas {
  double range_m, range_rate_mps, beta_rad, theta_rad;
};
inline TrueMeas measure(const S6& lem, const S6& csm, const std::array<V3, 3>& ax) {
  const V3 p = sub(csm.r, lem.r), w = sub(csm.v, lem.v);
  const double x = dot(p, ax[0]), y = dot(p, ax[1]), z = dot(p, ax[2]);
  TrueMeas m;
  m.range_m = norm(p);
  m.range_rate_mps = dot(p, w) / m.range_m;
  m.beta_rad = std::atan2(y, std::hypot(x, z));
  m.theta_rad = std::atan2(-z, x);
  return m;
}

inline RunResult run_case(CaseSetup& setup, std::uint64_t seed) {
  const MidcourseCaseSpec& c = setup.spec();
  const Geometry& geo = setup.geometry();
  const double mu_lgc = c.mu.lgc_mu_m3ps2, mu_true = c.mu.lgc_mu_m3ps2 * c.mu.truth_over_lgc;
  sim::Rng rng_inj(seed, "injection"), rng_rr(seed, "rr"), rng_bias(seed, "rr.bias"), rng_exec(seed, "execution");
  RunResult out;
  out.geo = geo;

  // Injection errors (Fig. 7.27) on the LEM's local axes.
  V3 dr_l{}, dv_l{};
  const auto& ie = c.injection_errors;
  for (int a = 0; a < 3; ++a) {
    if (ie.draw) {
      const double sp = std::sqrt(c.e_lem0.position_ft2[a]), sv = std::sqrt(c.e_lem0.velocity_fps2[a]);
      const double rho = c.e_lem0.cross_ft_fps[a] / (sp * sv);
      const double z1 = rng_inj.normal(), z2 = rng_inj.normal();
      dr_l[a] = ie.scale * sp * z1 * kFtToM;
      dv_l[a] = ie.scale * sv * (rho * z1 + std::sqrt(1 - rho * rho) * z2) * kFtToM;
    } else {
      dr_l[a] = ie.scale * ie.position_ft[a] * kFtToM;
      dv_l[a] = ie.scale * ie.velocity_fps[a] * kFtToM;
    }
  }
  out.dr0_ft = norm(dr_l) / kFtToM;
  out.dv0_fps = norm(dv_l) / kFtToM;
  S6 lem{add(geo.lem0.r, from_local(geo.lem_axes, dr_l)), add(geo.lem0.v, from_local(geo.lem_axes, dv_l))};
  const auto& ce = c.csm_ephemeris_error;
  S6 csm{add(geo.csm0.r, from_local(geo.csm_axes, mul(V3{ce.position_ft[0], ce.position_ft[1], ce.position_ft[2]}, kFtToM))),
         add(geo.csm0.v, from_local(geo.csm_axes, mul(V3{ce.velocity_fps[0], ce.velocity_fps[1], ce.velocity_fps[2]}, kFtToM)))};

  {  // uncorrected: the truth with the injection errors and no correction
    const Approach u = closest_approach(lem, csm, mu_true, geo.t_arrival_s + 1200.0, 10.0);
    out.uncorrected_miss_nm = u.miss_m / kNmToM;
    out.uncorrected_ca_from_arrival_s = u.t_s - geo.t_arrival_s;
  }

  // Radar/optics errors.
  const auto& act = c.tracking.actual;
  const auto& est = c.tracking.estimated;
  const bool range_rate = c.tracking.kind != "optics", angles = c.tracking.kind != "range_rate";
  double bias_rad[2];
  for (int a = 0; a < 2; ++a) bias_rad[a] = (act.angle_bias_mr[a] + act.angle_bias_sd_mr * rng_bias.normal()) * kMr;

  // The LGC: navigator started on the nominal injection state (the reference), (E_LEM)_0, (E_BIAS)_0.
  rv::NavState<R> s0;
  s0.r_lem_m = to_vec(geo.lem0.r);
  s0.v_lem_mps = to_vec(geo.lem0.v);
  rv::M3<R> e_bias0;
  if (est.estimate_biases) {
    const double sd_rev = est.angle_bias_sd_mr * kMr * rv::kRevPerRad;
    e_bias0(1, 1) = e_bias0(2, 2) = sd_rev * sd_rev;
  }
  if (range_rate) e_bias0(0, 0) = std::pow(est.range_rate_bias_sd_fps * kFtToM, 2);
  rv::Navigator<R> nav({mu_lgc, rv::CovForm::W, 10.0}, s0, e_lem0_inertial(c.e_lem0, geo.lem_axes, c.e_lem0.scale),
                       e_bias0);
  const CsmEphemeris eph{geo.csm0, mu_lgc};
  rv::MidcourseLogic<R> logic(c.midcourse, setup.reference());

  auto execute = [&](const rv::MidcourseDecision<R>& d, double t) {
    // Flown with the RCS: Delta-V-hat's direction off by the pointing error (two axes normal to it),
    // its magnitude as commanded; the IMU measures what was applied (7.2.4.1, Fig. 7.12).
    const V3 dv = from_vec(d.dv_mps);
    const double mag = norm(dv);
    V3 applied = dv;
    if (mag > 0 && c.execution.pointing_error_mr > 0) {
      const V3 u = mul(dv, 1.0 / mag);
      const V3 seed_axis = std::abs(u[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
      const V3 e1 = unit(cross(u, seed_axis)), e2 = cross(u, e1);
      const double s = c.execution.pointing_error_mr * kMr;
      const double a1 = s * rng_exec.normal(), a2 = s * rng_exec.normal();
      applied = mul(unit(add(u, add(mul(e1, a1), mul(e2, a2)))), mag);
    }
    lem.v = add(lem.v, applied);
    Correction k;
    k.t_s = t;
    k.kind = d.kind;
    k.dv_fps = mag / kFtToM;
    k.dv_mps = dv;
    k.est_range_nm = norm(sub(from_vec(eph.at(t).r_cm_m), from_vec(nav.state().r_lem_m))) / kNmToM;
    k.true_range_nm = norm(sub(csm.r, lem.r)) / kNmToM;
    k.ratio = d.svc.ratio;
    k.projected = d.projected;
    k.lem = {lem.r, sub(lem.v, applied)};
    k.csm = csm;
    nav.apply_velocity_correction(to_vec(applied), d.cstar);
    out.corrections.push_back(k);
    out.total_dv_fps += k.dv_fps;
  };

  const double dt = c.tracking.interval_s;
  double t = 0;
  for (;;) {
    // The last correction when the estimated range reaches the final range before the next mark.
    const double dtc = logic.final_range_crossing_s(dt, nav.state(), eph.at(t));
    if (dtc > 0) {
      fly(lem, dtc, mu_true);
      fly(csm, dtc, mu_true);
      nav.extrapolate(dtc);
      t += dtc;
      out.final_range_t_s = t;
      out.pos_err_at_final_ft = norm(sub(from_vec(nav.state().r_lem_m), lem.r)) / kFtToM;
      out.vel_err_at_final_fps = norm(sub(from_vec(nav.state().v_lem_mps), lem.v)) / kFtToM;
      const auto d = logic.final_correction(t, nav);
      if (d.apply) execute(d, t);
      break;
    }
    if (t + dt >= geo.t_arrival_s) break;  // never reached the final range (reported as no final)
    fly(lem, dt, mu_true);
    fly(csm, dt, mu_true);
    nav.extrapolate(dt);
    t += dt;
    const rv::CsmState<R> cm = eph.at(t);
    // Measurement axes from the LGC's estimate: i along the estimated line of sight, j toward the
    // CSM orbit normal, k = i x j. The vehicle points the radar (or the AOT) there, so the angles
    // stay small and on the asin branch, and a fixed bias is fixed on these axes.
    const V3 i_ax = unit(sub(from_vec(cm.r_cm_m), from_vec(nav.state().r_lem_m)));
    const V3 n = unit(cross(from_vec(cm.r_cm_m), from_vec(cm.v_cm_mps)));
    const V3 j_ax = unit(sub(n, mul(i_ax, dot(n, i_ax))));
    const std::array<V3, 3> ax{i_ax, j_ax, cross(i_ax, j_ax)};
    rv::MeasFrame<R> frame;
    frame.i = to_vec(ax[0]);
    frame.j = to_vec(ax[1]);
    frame.k = to_vec(ax[2]);
    const TrueMeas m = measure(lem, csm, ax);
    if (range_rate) {
      const double sd_act = std::hypot(act.range_rate_pct / 100.0 * m.range_rate_mps, act.range_rate_floor_fps * kFtToM);
      const double q = m.range_rate_mps + act.range_rate_bias_fps * kFtToM + sd_act * rng_rr.normal();
      const double sd_est = std::hypot(est.range_rate_pct / 100.0 * q, est.range_rate_floor_fps * kFtToM);
      nav.mark(rv::Meas::RangeRate, q, sd_est * sd_est, cm, frame, 0);
    }
    const double a_sd = act.angle_noise_mr * kMr;
    const double alpha2 = std::pow(est.angle_noise_mr * kMr * rv::kRevPerRad, 2);
    if (angles) {
      nav.mark(rv::Meas::Beta, (m.beta_rad + bias_rad[0] + a_sd * rng_rr.normal()) * rv::kRevPerRad, alpha2, cm, frame,
               1);
      nav.mark(rv::Meas::Theta, (m.theta_rad + bias_rad[1] + a_sd * rng_rr.normal()) * rv::kRevPerRad, alpha2, cm,
               frame, 2);
    }

    const auto d = logic.after_marks(t, nav);
    out.marks.push_back({t, d.svc.ratio, d.svc.delu, d.svc.delv,
                         norm(sub(from_vec(cm.r_cm_m), from_vec(nav.state().r_lem_m))) / kNmToM, d.in_band});
    if (d.kind != rv::CorrectionKind::none && d.in_band && !d.apply) ++out.held_in_band;
    if (d.apply) execute(d, t);
  }

  const Approach f = closest_approach(lem, csm, mu_true, geo.t_arrival_s + 1200.0 - t, 2.0);
  out.final_miss_ft = f.miss_m / kFtToM;
  out.final_ca_s = t + f.t_s;
  return out;
}

}  // namespace rndz_mid

namespace rndz_mid {

// ---- ensembles --------------------------------------------------------------------------------
// R-446's Fig. 7.30/7.32 cases are single simulations: fixed injection errors, one (unknown)
// draw of the radar noise and of the pointing errors. Ours is the ensemble over seeds of those
// draws with the case's fixed errors; R-446's number is then one sample of it.
struct Ensemble {
  std::vector<RunResult> runs;

  std::vector<double> collect(double (*f)(const RunResult&)) const {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(f(r));
    std::sort(v.begin(), v.end());
    return v;
  }
  static double quantile(const std::vector<double>& sorted, double p) {
    const double x = p * (sorted.size() - 1);
    const std::size_t i = static_cast<std::size_t>(x);
    if (i + 1 >= sorted.size()) return sorted.back();
    return sorted[i] + (x - i) * (sorted[i + 1] - sorted[i]);
  }
  static double mean(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x / v.size();
    return m;
  }
  static double sd(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m) / (v.size() - 1);
    return std::sqrt(s);
  }
  std::vector<double> total_dv_fps() const { return collect([](const RunResult& r) { return r.total_dv_fps; }); }
  std::vector<double> final_miss_ft() const { return collect([](const RunResult& r) { return r.final_miss_ft; }); }
  std::vector<double> uncorrected_miss_nm() const {
    return collect([](const RunResult& r) { return r.uncorrected_miss_nm; });
  }
  // The most frequent number of corrections.
  int modal_corrections() const {
    std::map<std::size_t, int> n;
    for (const auto& r : runs) ++n[r.corrections.size()];
    std::size_t best = 0;
    int count = -1;
    for (const auto& [k, c] : n)
      if (c > count) best = k, count = c;
    return static_cast<int>(best);
  }
  // Over the runs with the modal number of corrections: the median time and the rms magnitude of
  // correction k (R-446 Figs. 7.22, 7.40 list "TIME" and "RMS Delta-V" per correction).
  double median_time_s(int k) const {
    std::vector<double> v;
    const std::size_t m = static_cast<std::size_t>(modal_corrections());
    for (const auto& r : runs)
      if (r.corrections.size() == m) v.push_back(r.corrections[static_cast<std::size_t>(k)].t_s);
    std::sort(v.begin(), v.end());
    return quantile(v, 0.5);
  }
  double rms_dv_fps(int k) const {
    double s = 0;
    int n = 0;
    const std::size_t m = static_cast<std::size_t>(modal_corrections());
    for (const auto& r : runs)
      if (r.corrections.size() == m) {
        const double d = r.corrections[static_cast<std::size_t>(k)].dv_fps;
        s += d * d, ++n;
      }
    return std::sqrt(s / n);
  }
  double sum_rms_dv_fps() const {
    double s = 0;
    for (int k = 0; k < modal_corrections(); ++k) s += rms_dv_fps(k);
    return s;
  }
  double fraction_with(int corrections) const {
    int n = 0;
    for (const auto& r : runs) n += static_cast<int>(r.corrections.size()) == corrections;
    return double(n) / runs.size();
  }
};

inline Ensemble run_ensemble(const MidcourseCaseSpec& spec, int seeds) {
  CaseSetup setup(spec);
  Ensemble e;
  for (int s = 0; s < seeds; ++s) e.runs.push_back(run_case(setup, spec.seed + static_cast<std::uint64_t>(s)));
  return e;
}

// The Fig. 7.22 statistical setting on a case: injection errors drawn from (E_LEM)_0, angle
// biases drawn from the filter's prior (a filter whose statistics are right, as a covariance
// study assumes), random angle error and range-rate accuracy set on both the truth and the filter.
inline std::vector<std::string> monte_carlo_sets(double angle_mr, double range_rate_pct) {
  const std::string a = std::to_string(angle_mr), p = std::to_string(range_rate_pct);
  return {"injection_errors.draw=true", "tracking.actual.angle_bias_mr=[0.0, 0.0]",
          "tracking.actual.angle_bias_sd_mr=10.0", "tracking.actual.angle_noise_mr=" + a,
          "tracking.estimated.angle_noise_mr=" + a, "tracking.actual.range_rate_pct=" + p,
          "tracking.estimated.range_rate_pct=" + p};
}

inline std::string case_path(const std::string& name) {
  return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/rendezvous/" + name + ".yaml";
}

}  // namespace rndz_mid
