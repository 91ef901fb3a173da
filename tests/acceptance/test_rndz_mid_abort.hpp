#pragma once
// The abort trajectories of R-446 Ch. 8 as midcourse cases (Sec. 8.5, Figs. 8.17, 8.18; Sec. 7.5,
// Fig. 7.40 items 4-5): D-2 and D-8.
//
// R-446 gives them by the injection altitude (8.3.1: 50,000 ft after a Hohmann descent; 8.4.1:
// 60,000 ft after an equal-period descent), coplanar (Fig. 7.40: I = 0), the phasing at injection
// (8.5: LEM 7 deg ahead of the CSM for D-2, CSM 12.4 deg ahead for D-8) and the central angle to the
// terminal aim point (8.5, Fig. 7.40: 237 and 206 deg). The injection velocity and flight-path
// angle are then fixed by the two-point (Lambert) problem: the free fall from the injection point
// must reach the CSM's 80 nm circle phi further on at the time the CSM gets there, i.e. after the
// CSM has covered phi - phasing at its mean motion.
//
// The solution here is the test's own (not lgc::orbit's Lambert, not make_geometry): for a trial
// flight-path angle gamma the conic through both radii with transfer angle phi has
//   V^2 = mu (1 - cos phi) / (r1 cos gamma [(r1/r2) cos gamma - cos(phi + gamma)])
// (the orbit equation r = p / (1 + e cos nu) written at both ends, p = (r1 V cos gamma)^2 / mu),
// and its time of flight follows from Kepler's equation; gamma is found by bisection on the time.
// The case files hold the resulting V_co, alpha_co in the harness's geometry keys
// (test_rndz_mid_case.hpp), which make_geometry turns back into phi, T_A and the CSM's position.
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "test_rndz_mid_support.hpp"

namespace rndz_mid {

struct TwoPointSolution {
  double v_fps = 0, gamma_deg = 0;   // at injection
  double t_flight_s = 0;             // injection to the aim point
  double perilune_ft = 0, apolune_nm = 0;
  double arrival_radial_fps = 0;     // the LEM's radial velocity at the aim point (< 0: descending)
  double closing_at_aim_fps = 0;     // |V_CSM - V_LEM| at the aim point (the impulsive Delta V2)
};

// Free fall from radius r1 with speed v at flight-path angle gam through the central angle phi:
// time of flight and the conic's elements (elliptic only; the aborts are).
struct ConicFlight {
  double t_s, a_m, e, p_m, nu1, nu2;
};
inline ConicFlight conic_flight(double r1, double v, double gam, double phi, double mu) {
  ConicFlight c{};
  const double h = r1 * v * std::cos(gam);
  c.p_m = h * h / mu;
  c.a_m = 1.0 / (2.0 / r1 - v * v / mu);
  if (!(c.a_m > 0)) throw std::invalid_argument("conic_flight: not an ellipse");
  c.e = std::sqrt(std::max(0.0, 1.0 - c.p_m / c.a_m));
  c.nu1 = std::atan2(h * v * std::sin(gam) / mu, c.p_m / r1 - 1.0);  // e sin nu = h Rdot / mu, e cos nu = p/r - 1
  c.nu2 = c.nu1 + phi;
  // Mean anomaly, continuous in nu (Kepler's equation M = E - e sin E, E from tan(E/2)).
  auto mean = [e = c.e](double nu) {
    const double k = std::floor((nu + kPi) / (2 * kPi));
    const double nr = nu - 2 * kPi * k;
    const double E = 2 * std::atan(std::sqrt((1 - e) / (1 + e)) * std::tan(nr / 2));
    return E - e * std::sin(E) + 2 * kPi * k;
  };
  c.t_s = (mean(c.nu2) - mean(c.nu1)) / std::sqrt(mu / (c.a_m * c.a_m * c.a_m));
  return c;
}

// The two-point solution from radius r1 to radius r2 through phi in t_flight_s.
inline TwoPointSolution solve_two_point(double r1, double r2, double phi_deg, double t_flight_s, double mu) {
  const double phi = phi_deg * kDeg;
  auto speed = [&](double gam) {
    const double d = r1 * std::cos(gam) * ((r1 / r2) * std::cos(gam) - std::cos(phi + gam));
    return d > 0 ? std::sqrt(mu * (1 - std::cos(phi)) / d) : -1.0;
  };
  auto tof_error = [&](double gam, bool& ok) {
    const double v = speed(gam);
    ok = v > 0 && v * v < 2 * mu / r1;
    return ok ? conic_flight(r1, v, gam, phi, mu).t_s - t_flight_s : 0.0;
  };
  // Scan gamma over +/-5 deg for the sign change of the time error (there is one for these
  // aborts: a single-revolution transfer), then bisect.
  std::vector<std::pair<double, double>> brackets;
  constexpr int kScan = 1000;
  bool ok_prev = false;
  double g_prev = 0, f_prev = 0;
  for (int i = 0; i <= kScan; ++i) {
    const double g = (-5.0 + 10.0 * i / kScan) * kDeg;
    bool ok;
    const double f = tof_error(g, ok);
    if (ok && ok_prev && f_prev * f <= 0) brackets.emplace_back(g_prev, g);
    ok_prev = ok, g_prev = g, f_prev = f;
  }
  if (brackets.size() != 1) throw std::runtime_error("solve_two_point: not exactly one solution within +/-5 deg");
  double lo = brackets[0].first, hi = brackets[0].second;
  bool ok;
  const double f_lo = tof_error(lo, ok);
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    ((tof_error(m, ok) > 0) == (f_lo > 0) ? lo : hi) = m;
  }
  const double gam = 0.5 * (lo + hi), v = speed(gam);
  const ConicFlight c = conic_flight(r1, v, gam, phi, mu);
  TwoPointSolution s;
  s.v_fps = v / kFtToM;
  s.gamma_deg = gam / kDeg;
  s.t_flight_s = c.t_s;
  s.perilune_ft = c.a_m * (1 - c.e);  // radius for now; the caller subtracts the Moon
  s.apolune_nm = c.a_m * (1 + c.e);
  const double h = r1 * v * std::cos(gam);
  s.arrival_radial_fps = mu / h * c.e * std::sin(c.nu2) / kFtToM;
  const double v_t = h / r2, v_r = mu / h * c.e * std::sin(c.nu2), v_csm = std::sqrt(mu / r2);
  s.closing_at_aim_fps = std::hypot(v_r, v_t - v_csm) / kFtToM;
  return s;
}

// An abort injection as R-446 states it: the LEM at injection_altitude_ft, the CSM on its circular
// orbit `phasing_deg` ahead of it (negative: behind, R-446 Fig. 8.4's sign), the aim point phi_deg
// on from the injection point. The CSM must cover phi - phasing to reach the aim point.
struct AbortSpec {
  const char* name;         // R-446's: "D-2", "D-8"
  const char* file;         // scenarios/r446/rendezvous/<file>.yaml
  double injection_altitude_ft, phasing_deg, phi_deg;
};
inline constexpr AbortSpec kAbortD2{"D-2", "fig8_17_abort_d2", 60000.0, -7.0, 237.0};
inline constexpr AbortSpec kAbortD8{"D-8", "fig8_18_abort_d8", 50000.0, 12.4, 206.0};
inline void PrintTo(const AbortSpec& a, std::ostream* os) { *os << a.name; }

inline TwoPointSolution solve_abort(const AbortSpec& a, const GeometrySpec& g, double mu) {
  const double r1 = g.moon_radius_m + a.injection_altitude_ft * kFtToM;
  const double rc = g.moon_radius_m + g.csm_altitude_nm * kNmToM;
  const double n_csm = std::sqrt(mu / (rc * rc * rc));
  TwoPointSolution s = solve_two_point(r1, rc, a.phi_deg, (a.phi_deg - a.phasing_deg) * kDeg / n_csm, mu);
  s.perilune_ft = (s.perilune_ft - g.moon_radius_m) / kFtToM;
  s.apolune_nm = (s.apolune_nm - g.moon_radius_m) / kNmToM;
  return s;
}

// The signed phasing of a built geometry: the CSM's angle ahead of the LEM at injection, about the
// LEM's orbit normal (coplanar here).
inline double phasing_deg(const Geometry& geo) {
  const V3 n = unit(cross(geo.lem0.r, geo.lem0.v));
  const V3 a = unit(geo.lem0.r), b = unit(geo.csm0.r);
  return std::atan2(dot(cross(a, b), n), dot(a, b)) / kDeg;
}

// The nominal coast (no errors) of both vehicles from injection: range and range rate against
// time, the time of the first crossing of `range_nm` and the range rate there.
struct NominalCrossing {
  double t_s = -1, range_rate_fps = 0;
};
inline NominalCrossing nominal_crossing(const Geometry& geo, double range_nm, double mu) {
  S6 l = geo.lem0, c = geo.csm0;
  double t = 0;
  const double target = range_nm * kNmToM;
  while (t < geo.t_arrival_s) {
    S6 l1 = l, c1 = c;
    fly(l1, 2.0, mu);
    fly(c1, 2.0, mu);
    if (norm(sub(c1.r, l1.r)) <= target) {
      double a = 0, b = 2.0;  // bisection inside the step
      for (int i = 0; i < 40; ++i) {
        const double m = 0.5 * (a + b);
        S6 lm = l, cm = c;
        fly(lm, m, mu);
        fly(cm, m, mu);
        (norm(sub(cm.r, lm.r)) > target ? a : b) = m;
      }
      fly(l, a, mu);
      fly(c, a, mu);
      const V3 p = sub(c.r, l.r), w = sub(c.v, l.v);
      return {t + a, dot(p, w) / norm(p) / kFtToM};
    }
    l = l1, c = c1, t += 2.0;
  }
  return {};
}
inline double nominal_range_nm(const Geometry& geo, double t_s, double mu) {
  S6 l = geo.lem0, c = geo.csm0;
  fly(l, t_s, mu);
  fly(c, t_s, mu);
  return norm(sub(c.r, l.r)) / kNmToM;
}
// The central angle from the nominal LEM position at t_s to the aim point (the 180 +/- 20 deg
// band's angle, 7.2.4.1).
inline double nominal_angle_to_aim_deg(const Geometry& geo, double t_s, double mu) {
  S6 l = geo.lem0;
  fly(l, t_s, mu);
  const V3 n = unit(cross(geo.lem0.r, geo.lem0.v));
  double a = std::atan2(dot(cross(unit(l.r), unit(geo.r_aim)), n), dot(unit(l.r), unit(geo.r_aim))) / kDeg;
  if (a < 0) a += 360.0;
  return a;
}

}  // namespace rndz_mid
