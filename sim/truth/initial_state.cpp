#include "sim/truth/initial_state.hpp"

#include <algorithm>
#include <cmath>

#include "sim/core/units.hpp"

namespace sim {

using Eigen::Vector3d;

CartesianState disperse(const CartesianState& nominal, const StateDispersion& d, Rng& rng) {
  if (!d.enabled()) return nominal;
  const Vector3d y = nominal.r_mci_m.normalized();
  const Vector3d x = (nominal.v_mci_mps - y * nominal.v_mci_mps.dot(y)).normalized();
  const Vector3d axes[3] = {x, y, y.cross(x)};  // y x x is along r x v
  CartesianState out = nominal;
  for (int k = 0; k < 3; ++k) {
    const double sr = std::sqrt(d.position_ft2[k]), sv = std::sqrt(d.velocity_fps2[k]);
    const double rho = sr > 0.0 && sv > 0.0 ? std::clamp(d.cross_ft_fps[k] / (sr * sv), -1.0, 1.0) : 0.0;
    const double z1 = rng.normal(), z2 = rng.normal();
    out.r_mci_m += axes[k] * units::ft_to_m(sr * z1);
    out.v_mci_mps += axes[k] * units::ft_to_m(sv * (rho * z1 + std::sqrt(1.0 - rho * rho) * z2));
  }
  return out;
}

CartesianState circular_orbit(const OrbitInit& orbit, const MoonProfile& moon) {
  const double a = moon.radius_m + units::nm_to_m(orbit.altitude_nm);
  const double speed = std::sqrt(moon.mu_m3ps2 / a);
  const double u = units::deg_to_rad(orbit.phase_deg);
  // Orbital plane to MCI: Rz(node) * Rx(inclination).
  const Eigen::Matrix3d to_mci =
      (Eigen::AngleAxisd(units::deg_to_rad(orbit.node_deg), Vector3d::UnitZ()) *
       Eigen::AngleAxisd(units::deg_to_rad(orbit.inclination_deg), Vector3d::UnitX()))
          .toRotationMatrix();
  return {to_mci * Vector3d(a * std::cos(u), a * std::sin(u), 0.0),
          to_mci * Vector3d(-speed * std::sin(u), speed * std::cos(u), 0.0)};
}

CartesianState injection_state(const InjectionInit& in, const MoonProfile& moon) {
  const double r = moon.radius_m + units::ft_to_m(in.altitude_ft);
  const double speed = units::ft_to_m(in.speed_fps);
  const double u = units::deg_to_rad(in.phase_deg), gamma = units::deg_to_rad(in.flight_path_deg);
  const Eigen::Matrix3d to_mci =
      (Eigen::AngleAxisd(units::deg_to_rad(in.node_deg), Vector3d::UnitZ()) *
       Eigen::AngleAxisd(units::deg_to_rad(in.inclination_deg), Vector3d::UnitX()))
          .toRotationMatrix();
  // In the orbital plane: up = (cos u, sin u), the prograde horizontal = (-sin u, cos u).
  const Vector3d up(std::cos(u), std::sin(u), 0.0), horizontal(-std::sin(u), std::cos(u), 0.0);
  // INCL (R-446 9.2.3): the horizontal component's tangent of INCL added along the orbit normal.
  const Vector3d normal(0.0, 0.0, 1.0);
  const double out = std::cos(gamma) * std::tan(units::deg_to_rad(in.out_of_plane_deg));
  return {to_mci * (r * up), to_mci * (speed * (std::cos(gamma) * horizontal + std::sin(gamma) * up + out * normal))};
}

Eigen::Matrix3d moon_fixed_to_mci(const MoonProfile& moon, double t_s) {
  return Eigen::AngleAxisd(moon.rotation_rate_radps * t_s, Vector3d::UnitZ()).toRotationMatrix();
}

Vector3d site_position_fixed_m(const SurfaceSite& site, const MoonProfile& moon) {
  const double r = moon.radius_m + units::ft_to_m(site.altitude_ft);
  const double lat = units::deg_to_rad(site.latitude_deg);
  const double lon = units::deg_to_rad(site.longitude_deg);
  return r * Vector3d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}

Eigen::Quaterniond site_attitude_fixed(const SurfaceSite& site) {
  const double lat = units::deg_to_rad(site.latitude_deg);
  const double lon = units::deg_to_rad(site.longitude_deg);
  const Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  // Local north and east; at a pole "north" is taken along the meridian of the longitude.
  const Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon),
                       std::cos(lat));
  const Vector3d east = north.cross(up);
  const double h = units::deg_to_rad(site.heading_deg);
  const Vector3d z = std::cos(h) * north + std::sin(h) * east;
  const Vector3d y = z.cross(up);
  Eigen::Matrix3d c;
  c.col(0) = up;
  c.col(1) = y;
  c.col(2) = z;
  return Eigen::Quaterniond(c).normalized();
}

}  // namespace sim
