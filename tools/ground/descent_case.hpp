#pragma once
// Ground planning (lgcb::ground): the initial conditions of an R-446 Ch. 8 descent, built from the
// geometry R-446 states for it (docs/descent-guidance.md sections 5 and 7):
//   the CSM in an 80 nm circular orbit; the descent orbit with a 50,000 ft perilune;
//   hohmann:      injection at the apolune, 180 deg before perilune (R-446 8.2, 8.3.1);
//   equal_period: the descent orbit has the CSM's period (a = r_c) and is entered where r = a,
//                 eccentric anomaly -90 deg, 94.03 deg before perilune (R-446 8.2, 8.4).
// Everything is two-body (vis-viva, Kepler's equation) on the profile's mu and radius.
//
// Frames: MCI, the orbits in the x-y plane, motion about +z; the perilune on MCI +x (central
// angle 0). The landing site lies downrange of perilune by the prototype's range (section 7:
// 13.8277 deg Hohmann, 11.7731 deg equal period), on the ground track, where the Moon's rotation
// carries it at the expected hover time (t_perilune + hover_from_ignition_s): the Moon-fixed frame
// equals MCI at t = 0, so its longitude at t = 0 is the MCI angle then less omega t_hover.
//
// Times: start doi: the DOI ignition (TIG) at doi_ignition_s; the impulsive injection point is
// the burn's mid-time, t_inj = TIG + burn/2 (the burn at full thrust, R-446 8.3.2's DPS, from the
// separated LEM, W0 e^(dV/v_e)), and the perilune is one coast later. Before TIG the LEM and the CSM share the
// CSM's orbit (co-located: R-446's 9.4 deg of CSM lag at perilune is the CSM's motion over the
// coast from a common injection point). start perilune: the LEM on the descent orbit, perilune at
// perilune_s (Kepler back from it to t = 0), the CSM where it would be after a co-located DOI.
#include <array>

namespace ground {

enum class DescentKind { hohmann, equal_period };
enum class DescentStart { doi, perilune };

struct DescentCaseSpec {
  DescentKind kind = DescentKind::hohmann;
  DescentStart start = DescentStart::doi;
  double csm_altitude_nm = 80.0;          // R-446 8.2
  double perilune_altitude_ft = 50000.0;  // R-446 8.2
  double doi_ignition_s = 20.0;           // start doi: TIG of the injection (sim time)
  double perilune_s = 10.0;               // start perilune: time of perilune (sim time)
  double site_range_deg = 13.8277;        // central angle perilune -> site (section 7)
  double hover_from_ignition_s = 461.5;   // expected hover, from the landing's TIG (section 7)
  double lem_weight_ignition_lb = 26290.0;  // W0, the LEM at perilune (section 8); separated: W0 e^(dV/v_e)
  double dps_thrust_lbf = 10500.0;        // R-446 8.3.2
  double dps_isp_s = 301.0;               // R-446 8.3.2
  double moon_radius_m = 1741.6e3;        // profile r446
  double mu_m3ps2 = 4.904e12;
  double moon_rotation_radps = 2.6616995e-6;
};

// A point of an orbit in the MCI x-y plane.
struct PlanarState {
  std::array<double, 3> r_m{}, v_mps{};
};

struct DescentCase {
  double r_csm_m = 0, v_csm_mps = 0, n_csm_radps = 0;
  double r_perilune_m = 0, a_m = 0, e = 0;
  double r_injection_m = 0;             // where the DOI happens (r_c)
  double rdot_injection_mps = 0;        // the descent orbit's radial rate at the (impulsive) injection
  double vtheta_injection_mps = 0;      // and its horizontal velocity (section 5's numbers)
  // The E guidance's targets: the descent orbit's r' and v_theta where the finite burn ends, half a
  // burn past the injection point (the burn is centred on it, so the orbit after cutoff is the
  // impulsive one). Targeting the injection point's values at the cutoff instead puts the Hohmann
  // apolune at the cutoff and the perilune half a burn (3.8 s) late.
  double rdot_cutoff_mps = 0, vtheta_cutoff_mps = 0;
  double dv_mps = 0;                    // impulsive DOI
  double injection_angle_deg = 0;       // central angle of the injection before perilune
  double coast_s = 0;                   // injection -> perilune (Kepler)
  double v_perilune_mps = 0;
  double csm_behind_at_perilune_deg = 0;
  double lem_weight_separated_lb = 0;   // before the DOI: W0 e^(dV/v_e) (section 8)
  double burn_s = 0;                    // the DOI at full thrust from the separated LEM
  double doi_propellant_lb = 0;
  double t_doi_ignition_s = -1;         // start doi only
  double t_perilune_s = 0;              // sim time of perilune: the landing's TIG
  double site_mci_angle_at_hover_deg = 0;
  double site_longitude_t0_deg = 0;     // Moon-fixed longitude (equator)
  double t_hover_s = 0;
  PlanarState lem_t0;                   // the LEM at t = 0
  double csm_phase_t0_deg = 0;          // the CSM's argument of latitude at t = 0 (node on +x)
  std::array<double, 3> doi_thrust_dir{};  // unit impulsive dV at the injection point (MCI)
  std::array<double, 3> r_site_mci_hover_m{};  // the site in MCI at the hover time
};

// Throws std::invalid_argument naming the spec field: a perilune not below the CSM orbit or below
// the surface, a site range outside (0, 90) deg, a DOI ignition before 2 s, a start time negative.
DescentCase make_descent_case(const DescentCaseSpec& spec);

// Kepler in the plane (two-body, double): the state at time dt_s after perilune on the ellipse
// (a, e) whose perilune lies on MCI +x, motion about +z.
PlanarState ellipse_state_from_perilune(double a_m, double e, double mu_m3ps2, double dt_s);

}  // namespace ground
