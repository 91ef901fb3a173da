#pragma once
// Ground planning (lgcb::ground): the initial conditions of an R-446 powered-ascent case, built from the parameters R-446 states
// for it (Sec. 5.4, 6.3, Figs. 5.5, 6.8-6.13):
//   phi_FF  central angle of the free fall, from injection to the aim point on the CSM orbit;
//   theta_0 phase angle of the CSM ahead of the LEM at injection ("initial separation angle");
//   I_0     the out-of-plane ("noncoplanar") launch condition;
//   the nominal powered ascent: 10 deg of central angle, 421 s, burnout altitude 60,000 ft;
//   the CSM in an 80 nm circular orbit.
// The aim point is the CSM's position at the time of arrival TOF = t_1 + t_FF (measured from the
// nominal ignition, R-446 Eq. 6.70), with t_FF = (phi_FF - theta_0) / n_CSM: the CSM, theta_0
// ahead of the injection point at t_1, covers the rest of phi_FF in t_FF.
//
// Frames: MCI, t = 0 at the nominal ignition. The LEM's ascent plane (the plane through the launch
// site and the aim point) is the MCI x-y plane, motion toward +y about +z; the site is on the
// equator of the Moon-fixed frame (equal to MCI at t = 0), launching due east, so the Moon's
// rotation carries the LEM within its plane. The CSM's orbit plane contains the aim point (its
// node) and is tilted from the LEM's plane by the wedge angle.
//
// I_0 convention (docs/lgc-ascent.md): `wedge` takes I_0 as the angle between the LEM's ascent
// plane and the CSM's orbit plane; `site_offset` as the site's angular distance from the CSM's
// orbit plane (R-446 Fig. 5.2's "central angle away from the track"), which with the plane through
// site and aim point gives a wedge of asin(sin I_0 / sin phi); `injection_offset` as the site's
// distance from the CSM plane kept at the nominal injection point R'_LEM, 10 deg downrange parallel
// to the CSM's track (R-446 Fig. 5.5's R'_LEM), the target plane then being the plane of R'_LEM and
// the aim point: the site lies off that plane and the ascent steers out of plane (yaw) to it.
// In this convention the CSM's orbit is the MCI x-y plane and the site is at latitude I_0.
#include <array>

#include "sim/truth/sim_config.hpp"

// What the ground computes, in the truth's terms (a site and an orbit for the run) and the LGC's
// (aim point, plane, times for P12's load). No flight code uses it: the LGC is given the result.
namespace ground {

enum class I0Convention { wedge, site_offset, injection_offset };

struct AscentCaseSpec {
  double phi_ff_deg = 153.5;
  double i0_deg = 0.5;
  double theta0_deg = 8.5;
  double burnout_altitude_ft = 60000.0;
  double powered_range_deg = 10.0;  // central angle of the powered ascent (R-446 Sec. 6.3)
  double powered_time_s = 421.0;    // duration of the powered ascent (Fig. 6.8 text)
  double csm_altitude_nm = 80.0;
  double site_longitude_deg = 0.0;
  I0Convention convention = I0Convention::wedge;
  double moon_radius_m = 1741.6e3;  // profile r446
  double mu_m3ps2 = 4.904e12;
  // Sim time of the nominal ignition. The geometry above is the one at that time: the site is
  // placed earlier in the Moon's rotation and the CSM earlier on its orbit, so that a run can
  // stand on the surface (SERVICER on the surface, the prelaunch programs) before lift-off.
  double ignition_s = 0.0;
  double moon_rotation_radps = 2.6616995e-6;  // profile r446 (sim/truth/moon.hpp)
};

struct AscentCase {
  sim::SurfaceSite site;  // for sim.lem.site (equator, heading east)
  sim::OrbitInit csm;     // for sim.csm.orbit
  double tof_s = 0.0;     // time of arrival at the aim point, from the nominal ignition
  double t_arrival_s = 0.0;  // the same in sim time (ignition_s + tof_s)
  double t_ff_s = 0.0;    // nominal free-fall time
  double wedge_deg = 0.0;
  double csm_rate_radps = 0.0;
  double r_burnout_m = 0.0;
  std::array<double, 3> r_aim_mci_m{};      // the aim point
  std::array<double, 3> v_csm_aim_mci_mps{};  // the CSM's velocity there
  std::array<double, 3> n_plane{};          // unit normal of the LEM's ascent plane (+z)
};

// Throws std::invalid_argument for a spec outside its meaning (phi_FF not in (theta_0, 360),
// I_0 negative or the site-offset wedge undefined).
AscentCase make_ascent_case(const AscentCaseSpec& spec);

}  // namespace ground
