#pragma once
// Harness for R-446 Table 5.2 (5.3.2): the LEM on the lunar surface updates the CSM orbit from RR
// marks, with lgc::rendezvous::SurfaceNavigator (the rendezvous navigation with the roles of the
// vehicles exchanged).
//
// Geometry (R-446 gives the 80 nm orbit of Ch. 7 and 5.3's "directly overhead"; the rest is ours):
// CSM on a circular 80 nm orbit in the Moon's equatorial plane, prograde; the landing site on the
// equator, so every pass goes through the zenith; the Moon turns at its sidereal rate. Sightings at
// 37, 24, 5, -15, -31, -41 deg from the LEM vertical (5.3.2), positive while the CSM approaches;
// the second pass one synodic CSM period later at 37, 24, 5 deg, and the "overhead at launch" point
// at 0 deg of that pass. Time 0 is the first sighting, where the initial CSM uncertainties of
// Table 5.2 hold.
//
// Readings of Table 5.2 (docs/lgc-rendezvous.md, "Surface tracking"):
//  - Landing site: dX 3060, dY 1500 (the altitude, 5.3.2's text), dZ 1420 ft; dX downrange,
//    dZ crossrange of the CSM track; fixed on the Moon.
//  - Initial CSM position: 31,780 / 1712 / 685 ft, the column printed with dotted labels and an
//    "RSS = 31,800 fps": feet (its RSS is 31,834 ft; a 31,780 fps velocity error is impossible).
//    Initial CSM velocity 0.8 / 27.9 / 1.4 fps (RSS 27.96). CSM axes X downrange, Y radial,
//    Z out of plane, the same as the site's: the along-track position error is the radial
//    velocity error over the orbital rate (27.9 fps / n = 32,700 ft), which a propagated orbit
//    error gives. Taken as uncorrelated (the table gives sigmas only).
//  - Radar: angle 1 mr, range rate and range 0.33% or 2.0% of the measured value (1 sigma).
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "../lgc/test_rndz_truth.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"
#include "lgc/rendezvous/surface_navigator.hpp"
#include "sim/truth/moon.hpp"
#include "sim/core/random.hpp"
#include "sim/core/units.hpp"

namespace surf_test {

namespace rv = lgc::rendezvous;
using R = lgc::fixed::RefArith;
using Eigen::Matrix;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using M6d = Matrix<double, 6, 6>;
using M9d = Matrix<double, 9, 9>;
using V6d = Matrix<double, 6, 1>;

using sim::units::kFtToM;
using sim::units::kNmToM;
inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kMu = rndz_truth::kMu;        // r446 profile (sim/truth/moon.hpp)
inline constexpr double kRMoon = rndz_truth::kRMoon;  // r446 profile
inline constexpr double kOmegaMoon = 2 * std::numbers::pi / sim::kLunarSiderealDay_s;

// ---- nominal geometry ----------------------------------------------------------------------
struct Geometry {
  double r_site = kRMoon;
  double r_csm = kRMoon + 80 * kNmToM;
  double n = std::sqrt(kMu / (r_csm * r_csm * r_csm));
  double rel = n - kOmegaMoon;  // rate of the CSM over the site
  double t_over1 = 0;           // first overhead (set from the first sighting at t = 0)

  // Central angle CSM-behind-site for an angle psi from the vertical (law of sines).
  double phi_of(double psi) const { return psi - std::asin(r_site / r_csm * std::sin(psi)); }
  Geometry() { t_over1 = phi_of(37 * kDeg) / rel; }
  double synodic() const { return 2 * std::numbers::pi / rel; }
  // Time of the sighting at psi (deg) on pass 1 or 2.
  double t_of(double psi_deg, int pass) const {
    return t_over1 + (pass - 1) * synodic() - phi_of(psi_deg * kDeg) / rel;
  }
  double csm_angle(double t) const { return n * (t - t_over1); }
  double site_angle(double t) const { return kOmegaMoon * (t - t_over1); }
  rndz_truth::S6 csm(double t) const {
    const double a = csm_angle(t), v = n * r_csm;
    return {r_csm * std::cos(a), r_csm * std::sin(a), 0, -v * std::sin(a), v * std::cos(a), 0};
  }
  // Site (Moon-fixed point rotating with the Moon) plus a Moon-fixed local offset
  // (downrange, up, crossrange) in m.
  rndz_truth::S6 site(double t, const Vector3d& d_local = Vector3d::Zero()) const {
    const double a = site_angle(t);
    const Vector3d up(std::cos(a), std::sin(a), 0), down(-std::sin(a), std::cos(a), 0), cross(0, 0, 1);
    const Vector3d r = up * r_site + down * d_local.x() + up * d_local.y() + cross * d_local.z();
    const Vector3d v = Vector3d(0, 0, kOmegaMoon).cross(r);
    return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
  }
  // Site local axes as rows: downrange, up, crossrange (the table's X, Y, Z).
  Matrix3d site_axes(double t) const {
    const double a = site_angle(t);
    Matrix3d m;
    m << -std::sin(a), std::cos(a), 0, std::cos(a), std::sin(a), 0, 0, 0, 1;
    return m;
  }
  // CSM orbit axes as rows: downrange (along v), radial, out of plane.
  Matrix3d csm_axes(double t) const {
    const double a = csm_angle(t);
    Matrix3d m;
    m << -std::sin(a), std::cos(a), 0, std::cos(a), std::sin(a), 0, 0, 0, 1;
    return m;
  }
  // Measurement frame: i the site vertical (every line of sight at x > 0, theta's branch),
  // j towards the approaching CSM (beta = the in-plane angle from the vertical, 37 deg at the first
  // sighting), k = i x j.
  rndz_truth::Axes radar_axes(double t) const {
    const Matrix3d s = site_axes(t);
    const Vector3d i = s.row(1), j = -s.row(0).transpose(), k = i.cross(j);
    return {{{i.x(), i.y(), i.z()}, {j.x(), j.y(), j.z()}, {k.x(), k.y(), k.z()}}};
  }
};

inline rv::Vec<R> vec(const double* p) { return {{p[0], p[1], p[2]}}; }
inline rv::SiteState<R> site_state(const rndz_truth::S6& s) { return {vec(&s[0]), vec(&s[3])}; }
inline rv::MeasFrame<R> frame(const rndz_truth::Axes& a) {
  return {vec(a[0].data()), vec(a[1].data()), vec(a[2].data())};
}

// ---- Table 5.2 -----------------------------------------------------------------------------
enum class Obs { Angle, RangeRate, Range };

struct TableCase {
  int number;
  std::vector<Obs> pass1, pass2;  // one observation per sighting, in sighting order
  double angle_mr, rate_frac, range_frac;
  // RSS at the end of the first sector and overhead at launch.
  double pos1_ft, vel1_fps, pos2_ft, vel2_fps;
};

inline std::vector<TableCase> table_5_2() {
  using enum Obs;
  // Cases 1 and 2: 3 angle + 3 rate (range) sightings on the first pass, 1 + 2 on the second,
  // alternating, angle first (our reading: R-446 gives the counts, not the order).
  const std::vector<Obs> ar1{Angle, RangeRate, Angle, RangeRate, Angle, RangeRate}, ar2{RangeRate, Angle, RangeRate};
  const std::vector<Obs> ag1{Angle, Range, Angle, Range, Angle, Range}, ag2{Range, Angle, Range};
  const std::vector<Obs> rr1(6, RangeRate), rr2(3, RangeRate), rg1(6, Range), rg2(3, Range);
  return {{1, ar1, ar2, 1.0, 0.0033, 0.0033, 2650, 3.0, 3890, 4.1},
          {2, ag1, ag2, 1.0, 0.0033, 0.0033, 2830, 3.1, 3770, 3.8},
          {3, rr1, rr2, 1.0, 0.0033, 0.0033, 2650, 2.7, 4050, 3.8},
          {4, rr1, rr2, 1.0, 0.020, 0.020, 3230, 3.2, 5690, 5.2},
          {5, rg1, rg2, 1.0, 0.0033, 0.0033, 4340, 3.5, 3760, 3.6},
          {6, rg1, rg2, 1.0, 0.020, 0.020, 11030, 9.9, 13250, 11.6}};
}

inline const double kPass1Deg[6] = {37, 24, 5, -15, -31, -41};
inline const double kPass2Deg[3] = {37, 24, 5};

// The readings the text leaves open (docs/lgc-rendezvous.md, "Surface tracking"): the defaults
// are the primary reading, the others its alternatives.
struct Reading {
  bool angle_pair = false;    // an "angle" sighting is both RR angles (else the in-plane one only)
  bool site_x_cross = false;  // the site's dX (3060 ft) is crossrange, dZ downrange
  double rho_x_ydot = 0.0;    // correlation of the CSM's X position and Y velocity errors
  bool with_site = true;      // the site error acts (a consider parameter); false: site exact
  double error_scale = 1.0;   // multiplies the initial CSM and site sigmas (linearity check)
};

// Rows: the table's X (downrange), Y (radial), Z (out of plane) in inertial coordinates.
inline M6d csm_cov0(const Geometry& g, double t, const Reading& rd) {
  const Matrix3d a = g.csm_axes(t).transpose();  // table axes -> inertial
  const Vector3d sp = Vector3d(31780, 1712, 685) * (kFtToM * rd.error_scale);
  const Vector3d sv = Vector3d(0.8, 27.9, 1.4) * (kFtToM * rd.error_scale);
  Matrix<double, 6, 6> local = Matrix<double, 6, 6>::Zero();
  local.topLeftCorner<3, 3>() = sp.cwiseAbs2().asDiagonal();
  local.bottomRightCorner<3, 3>() = sv.cwiseAbs2().asDiagonal();
  local(0, 4) = local(4, 0) = rd.rho_x_ydot * sp.x() * sv.y();
  Matrix<double, 6, 6> t6 = Matrix<double, 6, 6>::Zero();
  t6.topLeftCorner<3, 3>() = a;
  t6.bottomRightCorner<3, 3>() = a;
  return t6 * local * t6.transpose();
}
// Landing-site sigmas on the site's (downrange, up, crossrange) axes, m.
inline Vector3d site_sigma_m(const Reading& rd) {
  return (rd.site_x_cross ? Vector3d(1420, 1500, 3060) : Vector3d(3060, 1500, 1420)) * (kFtToM * rd.error_scale);
}

// The navigators' initial covariance: the 6x6 CSM block of an N x N (E_LEM 6x6, or the scaled
// navigator's 9x9 with zero bias rows).
template <int N>
lgc::fixed::Mat<double, N, N> nav_matrix(const M6d& c) {
  lgc::fixed::Mat<double, N, N> m;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) m(a, b) = c(a, b);
  return m;
}

// One scalar mark of a sighting: the navigator's type, its sd (in the navigator's unit: m, m/s,
// rev) from the true measurement value.
struct Mark {
  rv::Meas type;
  double value;  // truth value (m, m/s, rev)
};
// The marks of one observation from the truth radar values. `angle_pair`: an angle observation
// is both RR angles (beta and theta marks); otherwise the in-plane angle beta only.
inline std::vector<Mark> marks_of(Obs o, const rndz_truth::Radar& m, bool angle_pair) {
  using rndz_truth::kRadPerRev;
  switch (o) {
    case Obs::Angle:
      if (angle_pair) return {{rv::Meas::Beta, m.beta_rad / kRadPerRev}, {rv::Meas::Theta, m.theta_rad / kRadPerRev}};
      return {{rv::Meas::Beta, m.beta_rad / kRadPerRev}};
    case Obs::RangeRate: return {{rv::Meas::RangeRate, m.range_rate_mps}};
    case Obs::Range: return {{rv::Meas::Range, m.range_m}};
  }
  return {};
}
inline double sd_of(const Mark& k, const TableCase& c) {
  switch (k.type) {
    case rv::Meas::RangeRate: return c.rate_frac * std::abs(k.value);
    case rv::Meas::Range: return c.range_frac * std::abs(k.value);
    default: return c.angle_mr * 1e-3 / rndz_truth::kRadPerRev;
  }
}

// The schedule: (time, observation) in order, the two checkpoint times.
struct Event {
  double t;
  Obs obs;
};
struct Schedule {
  std::vector<Event> events;
  int n_pass1 = 0;
  double t_end1 = 0, t_overhead2 = 0;
};
inline Schedule schedule(const Geometry& g, const TableCase& c) {
  Schedule s;
  for (int i = 0; i < 6; ++i) s.events.push_back({g.t_of(kPass1Deg[i], 1), c.pass1[i]});
  s.n_pass1 = 6;
  for (int i = 0; i < 3; ++i) s.events.push_back({g.t_of(kPass2Deg[i], 2), c.pass2[i]});
  s.t_end1 = g.t_of(kPass1Deg[5], 1);  // the last first-pass mark ends the first sector
  s.t_overhead2 = g.t_of(0, 2);
  return s;
}

// RSS position (ft) and velocity (fps) of a 6x6 covariance.
struct Rss {
  double pos_ft, vel_fps;
};
inline Rss rss(const M6d& c) {
  return {std::sqrt(c.topLeftCorner<3, 3>().trace()) / kFtToM, std::sqrt(c.bottomRightCorner<3, 3>().trace()) / kFtToM};
}

template <class Nav>
M6d upper6(const Nav& nav) {
  const auto e = nav.covariance();
  M6d m;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) m(a, b) = e(a, b);
  return m;
}

}  // namespace surf_test

namespace surf_test {

// ---- the test's own sensitivities (central differences of the truth radar) -----------------
inline double radar_value(rv::Meas t, const rndz_truth::S6& site, const rndz_truth::S6& csm, const rndz_truth::Axes& ax) {
  return rndz_truth::value_of(rndz_truth::radar(site, csm, ax), t);
}
// dq/d(CSM state) (6) and dq/d(site offset, Moon-fixed local downrange/up/cross) (3).
struct Sens {
  V6d b_csm;
  Vector3d b_site;
};
inline Sens sensitivities(rv::Meas type, const Geometry& g, double t, const rndz_truth::S6& csm) {
  const auto ax = g.radar_axes(t);
  const rndz_truth::S6 site = g.site(t);
  Sens s;
  for (int a = 0; a < 6; ++a) {
    const double h = a < 3 ? 1.0 : 1e-3;
    rndz_truth::S6 p = csm, m = csm;
    p[a] += h;
    m[a] -= h;
    s.b_csm(a) = (radar_value(type, site, p, ax) - radar_value(type, site, m, ax)) / (2 * h);
  }
  for (int a = 0; a < 3; ++a) {
    Vector3d d = Vector3d::Zero();
    d(a) = 1.0;
    s.b_site(a) = (radar_value(type, g.site(t, d), csm, ax) - radar_value(type, g.site(t, -d), csm, ax)) / 2.0;
  }
  return s;
}

// ---- covariance recursion -------------------------------------------------------------------
// The LGC's filter takes the landing site as known (the surface navigation's CSM-only state), so
// the site error is a consider parameter: C is the covariance of the true error
// [x-hat - x (6), s-hat - s (3, Moon-fixed local)], with the filter's own gain K:
//   e+ = (I - K b_c^T) e - K b_s^T ds + K nu,  ds constant;  between marks e' = Phi e.
// With zero site variance C is the filter's own E (checked).
struct CovResult {
  M6d c1, c2;      // true-error covariance of the CSM at the end of the first sector / overhead
  M6d e1, e2;      // the filter's own E_LEM there
  Rss rss1, rss2;  // of c1, c2
};
inline CovResult covariance_run(const TableCase& c, const Reading& rd, rv::CovForm form = rv::CovForm::E) {
  const Geometry g;
  const Schedule sch = schedule(g, c);
  const rndz_truth::S6 x0 = g.csm(0);
  const M6d c0 = csm_cov0(g, 0, rd);
  using SN = rv::SurfaceNavigator<rv::Navigator<R>, R>;
  SN nav(rv::Navigator<R>::Config{kMu, form, 10.0}, SN::initial_state({vec(&x0[0]), vec(&x0[3])}), nav_matrix<6>(c0),
         rv::M3<R>{});
  M9d cc = M9d::Zero();
  cc.topLeftCorner<6, 6>() = c0;
  if (rd.with_site) cc.bottomRightCorner<3, 3>() = site_sigma_m(rd).cwiseAbs2().asDiagonal();
  double t = 0;
  CovResult out;
  auto advance = [&](double t_to) {
    const rv::M6<R> phi = nav.extrapolate(t_to - t);
    t = t_to;
    M9d p = M9d::Identity();
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) p(a, b) = phi(a, b);
    cc = p * cc * p.transpose();
  };
  for (std::size_t i = 0; i < sch.events.size(); ++i) {
    const Event& ev = sch.events[i];
    advance(ev.t);
    const rv::CsmState<R> est = nav.csm();
    const rndz_truth::S6 xc{est.r_cm_m[0], est.r_cm_m[1], est.r_cm_m[2], est.v_cm_mps[0], est.v_cm_mps[1], est.v_cm_mps[2]};
    const auto ax = g.radar_axes(t);
    for (const Mark& k : marks_of(ev.obs, rndz_truth::radar(g.site(t), xc, ax), rd.angle_pair)) {
      const double sd = sd_of(k, c);
      const Sens s = sensitivities(k.type, g, t, xc);
      const auto m = nav.mark(k.type, k.value, sd * sd, site_state(g.site(t)), frame(ax), -1);
      V6d kk;
      for (int a = 0; a < 6; ++a) kk(a) = m.w(a, 0);
      M9d a = M9d::Identity();
      a.topLeftCorner<6, 6>() -= kk * s.b_csm.transpose();
      a.topRightCorner<6, 3>() = -kk * s.b_site.transpose();
      Matrix<double, 9, 1> k9 = Matrix<double, 9, 1>::Zero();
      k9.head<6>() = kk;
      cc = a * cc * a.transpose() + k9 * k9.transpose() * (sd * sd);
    }
    if (static_cast<int>(i) + 1 == sch.n_pass1) {
      advance(sch.t_end1);
      out.c1 = cc.topLeftCorner<6, 6>();
      out.e1 = upper6(nav.navigator());
    }
  }
  advance(sch.t_overhead2);
  out.c2 = cc.topLeftCorner<6, 6>();
  out.e2 = upper6(nav.navigator());
  out.rss1 = rss(out.c1);
  out.rss2 = rss(out.c2);
  return out;
}

// Local (downrange, radial, out-of-plane) sigmas of a CSM covariance at time t: ft and fps.
inline std::array<double, 6> local_sigmas(const M6d& c, const Geometry& g, double t) {
  const Matrix3d a = g.csm_axes(t);
  const Matrix3d p = a * c.topLeftCorner<3, 3>() * a.transpose(), v = a * c.bottomRightCorner<3, 3>() * a.transpose();
  return {std::sqrt(p(0, 0)) / kFtToM, std::sqrt(p(1, 1)) / kFtToM, std::sqrt(p(2, 2)) / kFtToM,
          std::sqrt(v(0, 0)) / kFtToM, std::sqrt(v(1, 1)) / kFtToM, std::sqrt(v(2, 2)) / kFtToM};
}

}  // namespace surf_test

namespace surf_test {

// ---- noise-draw Monte Carlo (the second method) --------------------------------------------
// Each draw: the true CSM starts at the nominal plus an error drawn from the initial covariance,
// the true site is off by an error drawn from the site sigmas (when the site error acts), and the
// test's own two-body RK4 flies the truth. The LGC side is SurfaceNavigator over Navigator<R> in
// the flown W form, started at the nominal CSM with the nominal site known; marks are the truth
// radar values plus noise. The ensemble covariance of (estimate - truth) is compared with the
// recursion's.
struct McResult {
  M6d s1 = M6d::Zero(), s2 = M6d::Zero();  // ensemble second moments
  double nees1 = 0, nees2 = 0;              // mean NEES against the recursion's covariance
  int draws = 0;
};
inline McResult monte_carlo(const TableCase& c, const Reading& rd, int draws, std::uint64_t seed) {
  const Geometry g;
  const Schedule sch = schedule(g, c);
  const CovResult cov = covariance_run(c, rd);
  const M6d c0 = csm_cov0(g, 0, rd);
  const Eigen::LLT<M6d> l0(c0);
  const Vector3d ss = rd.with_site ? site_sigma_m(rd) : Vector3d::Zero();
  const rv::M6<R> e0 = nav_matrix<6>(c0);
  sim::Rng rng(seed, "table5_2/case" + std::to_string(c.number));
  const rndz_truth::S6 nominal = g.csm(0);
  const M6d i1 = cov.c1.inverse(), i2 = cov.c2.inverse();
  McResult out;
  using SN = rv::SurfaceNavigator<rv::Navigator<R>, R>;
  for (int d = 0; d < draws; ++d) {
    V6d z;
    for (int a = 0; a < 6; ++a) z(a) = rng.normal();
    const V6d dx = l0.matrixL() * z;
    const Vector3d ds(ss.x() * rng.normal(), ss.y() * rng.normal(), ss.z() * rng.normal());
    rndz_truth::S6 truth = nominal;
    for (int a = 0; a < 6; ++a) truth[a] += dx(a);
    SN nav(rv::Navigator<R>::Config{kMu, rv::CovForm::W, 10.0}, SN::initial_state({vec(&nominal[0]), vec(&nominal[3])}),
           e0, rv::M3<R>{});
    double t = 0;
    auto advance = [&](double t_to) {
      const double dt = t_to - t;
      if (dt <= 0) return;
      truth = rndz_truth::propagate(truth, dt, kMu, static_cast<int>(std::ceil(dt / 10.0)));
      nav.extrapolate(dt);
      t = t_to;
    };
    auto error = [&]() {
      const rv::CsmState<R> e = nav.csm();
      V6d err;
      for (int a = 0; a < 3; ++a) {
        err(a) = e.r_cm_m[a] - truth[a];
        err(3 + a) = e.v_cm_mps[a] - truth[3 + a];
      }
      return err;
    };
    for (std::size_t i = 0; i < sch.events.size(); ++i) {
      advance(sch.events[i].t);
      const auto ax = g.radar_axes(t);
      for (const Mark& k : marks_of(sch.events[i].obs, rndz_truth::radar(g.site(t, ds), truth, ax), rd.angle_pair)) {
        const double sd = sd_of(k, c);
        nav.mark(k.type, k.value + sd * rng.normal(), sd * sd, site_state(g.site(t)), frame(ax), -1);
      }
      if (static_cast<int>(i) + 1 == sch.n_pass1) {
        advance(sch.t_end1);
        const V6d e = error();
        out.s1 += e * e.transpose();
        out.nees1 += e.dot(i1 * e);
      }
    }
    advance(sch.t_overhead2);
    const V6d e = error();
    out.s2 += e * e.transpose();
    out.nees2 += e.dot(i2 * e);
  }
  out.draws = draws;
  out.s1 /= draws;
  out.s2 /= draws;
  out.nees1 /= draws;
  out.nees2 /= draws;
  return out;
}

// ---- the filter's own covariance on another navigator (the fixed-point W) ------------------
// SurfaceNavigator over ScaledNavigator<A>, marks at the nominal values (as in covariance_run);
// returns the filter's E_LEM at the two checkpoints (site exact: the filter's own E).
template <class A>
std::pair<M6d, M6d> scaled_run(const TableCase& c, const Reading& rd, const rv::ScaledNavScales& sc) {
  using Ref = lgc::fixed::RefArith;
  const Geometry g;
  const Schedule sch = schedule(g, c);
  const rndz_truth::S6 x0 = g.csm(0);
  using SN = rv::SurfaceNavigator<rv::ScaledNavigator<A>, Ref>;
  SN nav(kMu, SN::initial_state({vec(&x0[0]), vec(&x0[3])}), nav_matrix<9>(csm_cov0(g, 0, rd)), sc);
  double t = 0;
  // In steps of at most 60 s (a navigation cycle): P_s is held in B1, and Phi's position-by-
  // velocity block (dt s) scaled by S_vel / S_pos leaves it over a long coast.
  auto advance = [&](double t_to) {
    while (t_to - t > 1e-9) {
      const double dt = std::min(60.0, t_to - t);
      nav.extrapolate(dt);
      t += dt;
    }
  };
  std::pair<M6d, M6d> out;
  for (std::size_t i = 0; i < sch.events.size(); ++i) {
    advance(sch.events[i].t);
    const rv::CsmState<Ref> est = nav.csm();
    const rndz_truth::S6 xc{est.r_cm_m[0], est.r_cm_m[1], est.r_cm_m[2], est.v_cm_mps[0], est.v_cm_mps[1], est.v_cm_mps[2]};
    const auto ax = g.radar_axes(t);
    for (const Mark& k : marks_of(sch.events[i].obs, rndz_truth::radar(g.site(t), xc, ax), rd.angle_pair)) {
      const double sd = sd_of(k, c);
      nav.mark(k.type, k.value, sd * sd, site_state(g.site(t)), frame(ax), -1);
    }
    if (static_cast<int>(i) + 1 == sch.n_pass1) {
      advance(sch.t_end1);
      out.first = upper6(nav.navigator());
    }
  }
  advance(sch.t_overhead2);
  out.second = upper6(nav.navigator());
  return out;
}

}  // namespace surf_test
