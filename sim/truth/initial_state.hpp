#pragma once
// Initial conditions: circular orbits placed by elements, and landing sites on the rotating Moon.
#include <Eigen/Geometry>

#include "sim/truth/moon.hpp"
#include "sim/core/random.hpp"
#include "sim/truth/sim_config.hpp"

namespace sim {

struct CartesianState {
  Eigen::Vector3d r_mci_m;
  Eigen::Vector3d v_mci_mps;
};

// The state plus one draw of the dispersion (StateDispersion, sim_config.hpp) on its local axes
// at t = 0: per axis k two standard normals z1, z2, dr_k = s_r z1, dv_k = s_v (rho z1 +
// sqrt(1 - rho^2) z2) with rho = cross / (s_r s_v), so each (dr_k, dv_k) pair has the block's
// covariance. A zero dispersion returns the state unchanged and draws nothing.
CartesianState disperse(const CartesianState& nominal, const StateDispersion& d, Rng& rng);

// Circular orbit of the given altitude; the position at argument of latitude phase_deg.
CartesianState circular_orbit(const OrbitInit& orbit, const MoonProfile& moon);

// The state at an injection given by altitude, speed and flight-path angle (InjectionInit, R-446
// 9.2.2's H_co, V_co, alpha_co): the position at argument of latitude phase_deg in the plane of
// (inclination, node), the velocity alpha_co above the local horizontal, prograde.
CartesianState injection_state(const InjectionInit& injection, const MoonProfile& moon);

// The Moon-fixed frame turned by the lunar rotation angle at time t (about MCI +z).
Eigen::Matrix3d moon_fixed_to_mci(const MoonProfile& moon, double t_s);

// Site position in the Moon-fixed frame (which equals MCI at t = 0).
Eigen::Vector3d site_position_fixed_m(const SurfaceSite& site, const MoonProfile& moon);

// Attitude of a LEM standing at the site, body -> Moon-fixed: +X along the local vertical,
// +Z at heading_deg from local north toward east.
Eigen::Quaterniond site_attitude_fixed(const SurfaceSite& site);

}  // namespace sim
