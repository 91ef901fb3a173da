#include "tools/ground/ascent_case_section.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>

#include "sim/truth/moon.hpp"

namespace ground {

void apply_ascent_case(const AscentCaseSection& c, sim::SimConfig& sim, lgc::LgcConfig& lgc,
                       std::array<double, 4>& imu_q_sm_to_mci) {
  if (!c.enabled) return;
  const sim::MoonProfile moon = sim::moon_profile(sim.profile);
  AscentCaseSpec spec;
  spec.phi_ff_deg = c.phi_ff_deg;
  spec.i0_deg = c.i0_deg;
  spec.theta0_deg = c.theta0_deg;
  spec.burnout_altitude_ft = c.burnout_altitude_ft;
  spec.powered_range_deg = c.powered_range_deg;
  spec.powered_time_s = c.powered_time_s;
  spec.csm_altitude_nm = c.csm_altitude_nm;
  spec.moon_radius_m = moon.radius_m;
  spec.mu_m3ps2 = moon.mu_m3ps2;
  spec.moon_rotation_radps = moon.rotation_rate_radps;
  spec.ignition_s = c.ignition_s;
  const AscentCase k = make_ascent_case(spec);

  sim.lem.enabled = true;
  sim.lem.initial = sim::LemInitial::on_surface;
  sim.lem.site = k.site;
  sim.csm.enabled = true;
  sim.csm.initial = sim::CsmInitial::orbit;
  sim.csm.orbit = k.csm;

  lgc.ascent.t_ignition_nominal_s = c.ignition_s;
  lgc.ascent.t_arrival_s = k.t_arrival_s;
  lgc.ascent.r_aim_mci_m = k.r_aim_mci_m;
  lgc.ascent.n_plane = k.n_plane;
  lgc.ascent.r_burnout_m = k.r_burnout_m;
  lgc.servicer.liftoff_s = c.ignition_s + c.launch_delay_s;
  // The whole chain (P12 then P20): P20's midcourse aims at the same arrival as P12, R_CM(T_A)
  // from the CSM ephemeris (R-446 7.2.4.1: the midcourse corrections keep P12's intercept).
  if (std::find(lgc.programs.begin(), lgc.programs.end(), "p20") != lgc.programs.end())
    lgc.rendezvous.midcourse.target.t_arrival_s = k.t_arrival_s;

  // The lift-off REFSMMAT: the site's vertical at the nominal ignition (where the case puts it).
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double lat = k.site.latitude_deg * kDeg, lon = spec.site_longitude_deg * kDeg;
  const Eigen::Vector3d x(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  const Eigen::Vector3d n(k.n_plane[0], k.n_plane[1], k.n_plane[2]);
  const Eigen::Vector3d z = n.cross(x).normalized();
  Eigen::Matrix3d c_sm_to_mci;
  c_sm_to_mci.col(0) = x;
  c_sm_to_mci.col(1) = z.cross(x);
  c_sm_to_mci.col(2) = z;
  const Eigen::Quaterniond q(c_sm_to_mci);
  imu_q_sm_to_mci = {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace ground
