#include "tools/ground/abort_case.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/core/units.hpp"

namespace ground {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

AbortFig8_2Case make_abort_fig8_2_case(const AbortFig8_2Spec& s) {
  if (!(s.phi1_deg >= 0.0 && s.phi1_deg <= 180.0))
    throw std::invalid_argument("phi1_deg: the abort point must lie on the coast A -> P, 0..180 deg");
  DescentCaseSpec d;
  d.kind = DescentKind::hohmann;
  d.csm_altitude_nm = s.csm_altitude_nm;
  d.perilune_altitude_ft = s.perilune_altitude_ft;
  d.moon_radius_m = s.moon_radius_m;
  d.mu_m3ps2 = s.mu_m3ps2;
  AbortFig8_2Case c;
  c.descent = make_descent_case(d);
  c.phi1_deg = s.phi1_deg;
  const double a = c.descent.a_m, e = c.descent.e;
  // B's true anomaly on the descent ellipse: A is the apolune (-180 deg), B phi_1 after it.
  const double nu = (s.phi1_deg - 180.0) * kDeg;
  const double big_e = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(nu / 2.0), std::sqrt(1.0 + e) * std::cos(nu / 2.0));
  const double n_d = std::sqrt(s.mu_m3ps2 / (a * a * a));
  const double dt_from_perilune = (big_e - e * std::sin(big_e)) / n_d;  // Kepler's equation, <= 0
  c.t_b_s = c.descent.coast_s + dt_from_perilune;
  c.lem_b = ellipse_state_from_perilune(a, e, s.mu_m3ps2, dt_from_perilune);
  // The CSM at A at t = 0 (MCI -x), circular, motion about +z.
  const double rc = c.descent.r_csm_m, vc = c.descent.v_csm_mps;
  c.csm_t0.r_m = {-rc, 0.0, 0.0};
  c.csm_t0.v_mps = {0.0, -vc, 0.0};
  // Fig. 8.2's theta_0: the LEM's angle from A less the CSM's.
  c.theta0_fig8_2_deg = s.phi1_deg - c.descent.n_csm_radps * c.t_b_s / kDeg;
  c.lem_altitude_b_nm = (std::hypot(c.lem_b.r_m[0], c.lem_b.r_m[1]) - s.moon_radius_m) / sim::units::kNmToM;
  return c;
}

lgc::targeting::AbortAimInputs abort_inputs(const AbortFig8_2Case& c, const AbortFig8_2Spec& spec) {
  lgc::targeting::AbortAimInputs in;
  in.r_lem_mci_m = c.lem_b.r_m;
  in.v_lem_mci_mps = c.lem_b.v_mps;
  in.t1_s = c.t_b_s;
  in.r_csm_mci_m = c.csm_t0.r_m;
  in.v_csm_mci_mps = c.csm_t0.v_mps;
  in.t_csm_s = 0.0;
  in.moon_radius_m = spec.moon_radius_m;
  in.mu_m3ps2 = spec.mu_m3ps2;
  return in;
}

}  // namespace ground
