#include "tools/ground/descent_case.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/core/units.hpp"

namespace ground {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
using sim::units::kFtToM;
using sim::units::kG0Mps2;
using sim::units::kLbfToN;
using sim::units::kLbToKg;
using sim::units::kNmToM;

std::array<double, 3> radial(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }
std::array<double, 3> horizontal(double theta) { return {-std::sin(theta), std::cos(theta), 0.0}; }

PlanarState circular_state(double r, double v, double theta) {
  PlanarState s;
  const auto u = radial(theta), t = horizontal(theta);
  for (int i = 0; i < 3; ++i) {
    s.r_m[i] = r * u[i];
    s.v_mps[i] = v * t[i];
  }
  return s;
}
}  // namespace

PlanarState ellipse_state_from_perilune(double a, double e, double mu, double dt_s) {
  // Kepler's equation M = E - e sin E, Newton from E = M (converges for e < 0.2 in a few steps).
  const double n = std::sqrt(mu / (a * a * a));
  const double m = n * dt_s;
  double big_e = m;
  for (int i = 0; i < 30; ++i) {
    const double d = (big_e - e * std::sin(big_e) - m) / (1.0 - e * std::cos(big_e));
    big_e -= d;
    if (std::fabs(d) < 1e-15) break;
  }
  const double nu = 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(big_e / 2.0), std::sqrt(1.0 - e) * std::cos(big_e / 2.0));
  const double r = a * (1.0 - e * std::cos(big_e));
  const double h_over_p = std::sqrt(mu / (a * (1.0 - e * e)));  // sqrt(mu / p)
  const double rdot = h_over_p * e * std::sin(nu), vth = h_over_p * (1.0 + e * std::cos(nu));
  PlanarState s;
  const auto u = radial(nu), t = horizontal(nu);
  for (int i = 0; i < 3; ++i) {
    s.r_m[i] = r * u[i];
    s.v_mps[i] = rdot * u[i] + vth * t[i];
  }
  return s;
}

DescentCase make_descent_case(const DescentCaseSpec& s) {
  const double mu = s.mu_m3ps2;
  DescentCase c;
  c.r_csm_m = s.moon_radius_m + s.csm_altitude_nm * kNmToM;
  c.r_perilune_m = s.moon_radius_m + s.perilune_altitude_ft * kFtToM;
  if (!(s.perilune_altitude_ft > 0.0)) throw std::invalid_argument("perilune_altitude_ft: must be above the surface");
  if (!(c.r_perilune_m < c.r_csm_m - 1000.0))
    throw std::invalid_argument("perilune_altitude_ft: must lie below the CSM orbit (csm_altitude_nm)");
  if (!(s.site_range_deg > 0.0 && s.site_range_deg < 90.0))
    throw std::invalid_argument("site_range_deg: the site must lie 0..90 deg downrange of perilune (unreachable)");
  if (s.start == DescentStart::doi && !(s.doi_ignition_s >= 2.0))
    throw std::invalid_argument("doi_ignition_s: must be 2 s or more (SERVICER's first cycle is at 0)");
  if (s.start == DescentStart::perilune && !(s.perilune_s >= 0.0))
    throw std::invalid_argument("perilune_s: must not be negative");
  if (!(s.hover_from_ignition_s > 0.0)) throw std::invalid_argument("hover_from_ignition_s: must be positive");

  c.v_csm_mps = std::sqrt(mu / c.r_csm_m);
  c.n_csm_radps = c.v_csm_mps / c.r_csm_m;
  c.r_injection_m = c.r_csm_m;
  double big_e_inj = 0.0;  // eccentric anomaly of the injection point (negative: before perilune)
  if (s.kind == DescentKind::hohmann) {
    // R-446 8.2: the transfer ellipse touching both radii; the DOI at its apolune.
    c.a_m = 0.5 * (c.r_csm_m + c.r_perilune_m);
    c.e = (c.r_csm_m - c.r_perilune_m) / (c.r_csm_m + c.r_perilune_m);
    big_e_inj = -kPi;
  } else {
    // R-446 8.2, 8.4: the CSM's period (a = r_c), entered at r = a: E = -90 deg, where the speed
    // is the circular speed and only the flight-path angle turns (sin gamma = -e).
    c.a_m = c.r_csm_m;
    c.e = 1.0 - c.r_perilune_m / c.a_m;
    big_e_inj = -kPi / 2.0;
  }
  const double p = c.a_m * (1.0 - c.e * c.e);
  const double nu_inj = 2.0 * std::atan2(std::sqrt(1.0 + c.e) * std::sin(big_e_inj / 2.0),
                                         std::sqrt(1.0 - c.e) * std::cos(big_e_inj / 2.0));
  c.injection_angle_deg = -nu_inj / kDeg;
  const double sqrt_mu_p = std::sqrt(mu / p);
  c.rdot_injection_mps = sqrt_mu_p * c.e * std::sin(nu_inj);
  c.vtheta_injection_mps = sqrt_mu_p * (1.0 + c.e * std::cos(nu_inj));
  const double n_d = std::sqrt(mu / (c.a_m * c.a_m * c.a_m));
  c.coast_s = -(big_e_inj - c.e * std::sin(big_e_inj)) / n_d;
  c.v_perilune_mps = sqrt_mu_p * (1.0 + c.e);
  c.csm_behind_at_perilune_deg = c.injection_angle_deg - c.n_csm_radps * c.coast_s / kDeg;

  // The impulsive dV at the injection point, and the finite burn at full thrust (rocket equation).
  const auto u = radial(nu_inj), t = horizontal(nu_inj);
  double dv2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    c.doi_thrust_dir[i] = c.rdot_injection_mps * u[i] + (c.vtheta_injection_mps - c.v_csm_mps) * t[i];
    dv2 += c.doi_thrust_dir[i] * c.doi_thrust_dir[i];
  }
  c.dv_mps = std::sqrt(dv2);
  for (double& x : c.doi_thrust_dir) x /= c.dv_mps;
  const double ve = s.dps_isp_s * kG0Mps2;
  c.lem_weight_separated_lb = s.lem_weight_ignition_lb * std::exp(c.dv_mps / ve);
  const double m0 = c.lem_weight_separated_lb * kLbToKg;
  const double used = m0 * -std::expm1(-c.dv_mps / ve);
  c.burn_s = used * ve / (s.dps_thrust_lbf * kLbfToN);
  c.doi_propellant_lb = used / kLbToKg;
  {
    const PlanarState bo = ellipse_state_from_perilune(c.a_m, c.e, mu, -c.coast_s + 0.5 * c.burn_s);
    const double rm = std::hypot(bo.r_m[0], bo.r_m[1]);
    c.rdot_cutoff_mps = (bo.r_m[0] * bo.v_mps[0] + bo.r_m[1] * bo.v_mps[1]) / rm;
    c.vtheta_cutoff_mps = (bo.r_m[0] * bo.v_mps[1] - bo.r_m[1] * bo.v_mps[0]) / rm;
  }

  double csm_angle_t0 = 0.0;
  if (s.start == DescentStart::doi) {
    c.t_doi_ignition_s = s.doi_ignition_s;
    const double t_inj = s.doi_ignition_s + 0.5 * c.burn_s;
    c.t_perilune_s = t_inj + c.coast_s;
    csm_angle_t0 = nu_inj - c.n_csm_radps * t_inj;  // the LEM with it until the DOI
    c.lem_t0 = circular_state(c.r_csm_m, c.v_csm_mps, csm_angle_t0);
  } else {
    c.t_perilune_s = s.perilune_s;
    c.lem_t0 = ellipse_state_from_perilune(c.a_m, c.e, mu, -s.perilune_s);
    csm_angle_t0 = -c.csm_behind_at_perilune_deg * kDeg - c.n_csm_radps * s.perilune_s;
  }
  c.csm_phase_t0_deg = std::remainder(csm_angle_t0 / kDeg, 360.0);

  c.t_hover_s = c.t_perilune_s + s.hover_from_ignition_s;
  c.site_mci_angle_at_hover_deg = s.site_range_deg;
  c.site_longitude_t0_deg = std::remainder(s.site_range_deg - s.moon_rotation_radps * c.t_hover_s / kDeg, 360.0);
  const auto us = radial(s.site_range_deg * kDeg);
  for (int i = 0; i < 3; ++i) c.r_site_mci_hover_m[i] = s.moon_radius_m * us[i];
  return c;
}

}  // namespace ground
