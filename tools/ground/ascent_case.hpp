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
// I_0, one geometry for the ascent and the prelaunch targeting (lgc/targeting reads it the same
// way: its R'_LEM is the site rotated about the CSM orbit normal, aimpoint_geometry.hpp):
//   - I_0 is the landing site's angular distance from the CSM orbit plane. R-446 defines the
//     "noncoplanar launch condition" so twice: Sec. 5.3 (Table 5.1, "the CSM orbital track passes
//     within 8 nm (~0.5 deg central angle) of the LEM landing site") and Sec. 5.4 (Fig. 5.2, the
//     site "2.2 deg central angle ... away from the track of the CSM orbit at the time of launch").
//   - The nominal injection point R'_LEM (Fig. 5.5) is the site carried the powered ascent's
//     central angle parallel to the CSM track, so it keeps the offset I_0: Sec. 5.4 measures the
//     launch phase along that track ("the CSM reaches a position 13.2 degrees (10 deg plus theta_0
//     of 3.2 deg) ahead of the launch site") and keeps R'_LEM fixed while theta_0 varies.
//   - The aim point is on the CSM orbit, phi_FF (a great-circle angle) from R'_LEM; the target
//     plane of the E guidance (Sec. 6.2.1, "constrain the burnout position and velocity vectors
//     to lie in a specified plane") is the plane of R'_LEM and the aim point. The site lies off it,
//     and the ascent steers out of plane (yaw) into it.
// tools/proto/i0_reading.py compares this with the other readings against R-446's printed
// Delta V2 (docs/lgc-ascent.md, "The I0 reading").
// Frames: MCI, t = 0 at the nominal ignition; the CSM orbit is the MCI x-y plane (motion about
// +z), the site at latitude I_0 on the Moon-fixed frame (equal to MCI at t = 0), heading east.
#include <array>

#include "sim/truth/sim_config.hpp"

// What the ground computes, in the truth's terms (a site and an orbit for the run) and the LGC's
// (aim point, plane, times for P12's load). No flight code uses it: the LGC is given the result.
namespace ground {

struct AscentCaseSpec {
  double phi_ff_deg = 153.5;
  double i0_deg = 0.5;
  double theta0_deg = 8.5;
  double burnout_altitude_ft = 60000.0;
  double powered_range_deg = 10.0;  // central angle of the powered ascent (R-446 Sec. 6.3)
  double powered_time_s = 421.0;    // duration of the powered ascent (Fig. 6.8 text)
  double csm_altitude_nm = 80.0;
  double site_longitude_deg = 0.0;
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
  double wedge_deg = 0.0;  // angle between the target plane and the CSM orbit plane
  double csm_rate_radps = 0.0;
  double r_burnout_m = 0.0;
  std::array<double, 3> r_aim_mci_m{};      // the aim point
  std::array<double, 3> v_csm_aim_mci_mps{};  // the CSM's velocity there
  std::array<double, 3> r_injection_mci_m{};  // R'_LEM, the nominal injection point (Fig. 5.5)
  std::array<double, 3> n_plane{};          // unit normal of the target plane (R'_LEM, aim point)
};

// Throws std::invalid_argument for a spec outside its meaning (phi_FF not in (theta_0, 360),
// I_0 negative, or no point of the CSM orbit phi_FF from R'_LEM).
AscentCase make_ascent_case(const AscentCaseSpec& spec);

}  // namespace ground
