#include "tools/ground/ascent_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include "sim/core/units.hpp"

namespace ground {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
using sim::units::kFtToM;
using sim::units::kNmToM;

// The Moon-fixed frame equals MCI at t = 0: the site is where the Moon's rotation will carry it
// to the case's longitude at the nominal ignition.
double site_longitude_at_t0(const AscentCaseSpec& s) {
  return std::remainder(s.site_longitude_deg - s.moon_rotation_radps * s.ignition_s / kDeg, 360.0);
}
}  // namespace

AscentCase make_ascent_case(const AscentCaseSpec& s) {
  if (!(s.phi_ff_deg > s.theta0_deg && s.phi_ff_deg < 360.0))
    throw std::invalid_argument("phi_ff_deg: must lie in (theta0_deg, 360)");
  if (!(s.i0_deg >= 0.0 && s.i0_deg < 90.0)) throw std::invalid_argument("i0_deg: must be in [0, 90)");
  if (!(s.ignition_s >= 0.0)) throw std::invalid_argument("ignition_s: must not be negative");
  AscentCase c;
  const double r_csm = s.moon_radius_m + s.csm_altitude_nm * kNmToM;
  c.csm_rate_radps = std::sqrt(s.mu_m3ps2 / (r_csm * r_csm * r_csm));
  c.r_burnout_m = s.moon_radius_m + s.burnout_altitude_ft * kFtToM;
  // R-446 Secs. 5.3-5.4 (ascent_case.hpp): CSM plane = MCI x-y; the site at latitude I0; R'_LEM at
  // the same latitude, the powered range further along the CSM's track; the aim point on the CSM
  // orbit phi_FF (great circle) from R'_LEM: cos phi_FF = cos I0 cos dlon.
  const double lat = s.i0_deg * kDeg;
  const double lon_inj = (s.site_longitude_deg + s.powered_range_deg) * kDeg;
  const double cos_dlon = std::cos(s.phi_ff_deg * kDeg) / std::cos(lat);
  if (!(cos_dlon > -1.0 && cos_dlon < 1.0)) throw std::invalid_argument("phi_ff_deg: no aim point at that angle");
  double dlon = std::acos(cos_dlon);
  if (s.phi_ff_deg > 180.0) dlon = 2.0 * std::numbers::pi - dlon;
  const double lon_aim = lon_inj + dlon;
  // theta_0 is measured along the CSM track from R'_LEM's projection (longitude lon_inj), so the
  // CSM, theta_0 ahead at t_1, covers dlon - theta_0 (not phi_FF - theta_0: they differ by
  // 0.005 deg at I0 = 0.5 deg, 0.04 deg at 2.2 deg) in the free fall.
  c.t_ff_s = (dlon - s.theta0_deg * kDeg) / c.csm_rate_radps;
  if (!(c.t_ff_s > 0.0)) throw std::invalid_argument("theta0_deg: the CSM is past the aim point at injection");
  c.tof_s = s.powered_time_s + c.t_ff_s;
  c.t_arrival_s = s.ignition_s + c.tof_s;
  c.r_aim_mci_m = {r_csm * std::cos(lon_aim), r_csm * std::sin(lon_aim), 0.0};
  const double ri[3] = {std::cos(lat) * std::cos(lon_inj), std::cos(lat) * std::sin(lon_inj), std::sin(lat)};
  const double ra[3] = {std::cos(lon_aim), std::sin(lon_aim), 0.0};
  double nx = ri[1] * ra[2] - ri[2] * ra[1], ny = ri[2] * ra[0] - ri[0] * ra[2], nz = ri[0] * ra[1] - ri[1] * ra[0];
  const double nn = std::sqrt(nx * nx + ny * ny + nz * nz) * (s.phi_ff_deg > 180.0 ? -1.0 : 1.0);
  c.r_injection_mci_m = {c.r_burnout_m * ri[0], c.r_burnout_m * ri[1], c.r_burnout_m * ri[2]};
  c.n_plane = {nx / nn, ny / nn, nz / nn};
  c.wedge_deg = std::acos(std::clamp(c.n_plane[2], -1.0, 1.0)) / kDeg;
  c.csm.altitude_nm = s.csm_altitude_nm;
  c.csm.inclination_deg = 0.0;
  c.csm.node_deg = 0.0;
  c.csm.phase_deg = std::remainder(lon_aim / kDeg - c.csm_rate_radps * c.t_arrival_s / kDeg, 360.0);
  const double vc = std::sqrt(s.mu_m3ps2 / r_csm);
  c.v_csm_aim_mci_mps = {-vc * std::sin(lon_aim), vc * std::cos(lon_aim), 0.0};
  c.site.latitude_deg = s.i0_deg;
  c.site.longitude_deg = site_longitude_at_t0(s);
  c.site.altitude_ft = 0.0;
  c.site.heading_deg = 90.0;
  return c;
}

}  // namespace ground
