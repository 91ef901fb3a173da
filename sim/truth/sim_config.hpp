#pragma once
// Configuration of the truth simulation (scenario key `sim`). Plain structs, defaults in the
// member initialisers, one visit() each (see sim/core/config.hpp). Units follow R-446 (lb, lbf, ft,
// nm, deg) with the unit in the field name; sim::TruthSim converts to SI.
//
// Default masses are chosen to reproduce R-446's worked cases, not taken from Apollo records:
// the ascent stage weighs 10,500 lb at lift-off (R-446 Fig. 6.12) and carries enough ascent
// propellant for the 421.5 s powered ascent (3500 lbf / 306 s * 421.5 s = 4821 lb) plus a small
// reserve; the descent stage is a landed stage with a little propellant left.
#include <array>
#include <cstdint>
#include <string>

#include "sim/core/config.hpp"
#include "sim/truth/moon.hpp"

namespace sim {

// The integrator while a vehicle thrusts (IntegratorConfig::burn_method): automatic ("auto")
// picks ERK for short constant-force segments and CVODE Adams otherwise.
enum class BurnMethod : std::int8_t { automatic, adams, erk };
constexpr auto enum_names(BurnMethod) { return cfg::names("auto", "adams", "erk"); }

// Where a vehicle starts: standing at its site, in its circular orbit, at a given state, or (the
// LEM) at an injection given as altitude, speed and flight-path angle (InjectionInit).
enum class LemInitial : std::int8_t { on_surface, orbit, state, injection };
constexpr auto enum_names(LemInitial) { return cfg::names("on_surface", "orbit", "state", "injection"); }
enum class CsmInitial : std::int8_t { orbit, state };
constexpr auto enum_names(CsmInitial) { return cfg::names("orbit", "state"); }

// Circular orbit, placed by inclination, node and phase (argument of latitude at t = 0).
struct OrbitInit {
  double altitude_nm = 80.0;  // R-446 Ch. 5, 9: CSM in an 80 nm circular orbit
  double inclination_deg = 0.0;
  double node_deg = 0.0;
  double phase_deg = 0.0;
  template <class A> void visit(A& a) {
    a.field("altitude_nm", altitude_nm, "altitude above the reference radius [nm]");
    a.field("inclination_deg", inclination_deg, "inclination to the MCI x-y plane [deg]");
    a.check(inclination_deg >= 0.0 && inclination_deg <= 180.0, "must be in [0, 180]");
    a.field("node_deg", node_deg, "right ascension of the ascending node from MCI +x [deg]");
    a.field("phase_deg", phase_deg, "argument of latitude at t = 0, from the node [deg]");
  }
};

// An injection (ascent cut-off) in R-446's terms, 9.2.2 / Fig. 9.1: altitude H_co, speed V_co and
// flight-path angle alpha_co above the local horizontal, prograde in the orbital plane placed as
// OrbitInit's (inclination, node, the position's argument of latitude phase_deg). The orbit it
// starts need not clear the surface (R-446 9.2.2's injections have perilunes down to -118 nm):
// only the injection point itself must be above the LEM's site radius.
struct InjectionInit {
  double altitude_ft = 50000.0;   // R-446 9.2.2: H_co = 50,000 ft
  double speed_fps = 5500.0;      // R-446 Table 9.1: V_co = 5,500 fps
  double flight_path_deg = 0.0;   // alpha_co, positive above the local horizontal
  double inclination_deg = 0.0;
  double node_deg = 0.0;
  double phase_deg = 0.0;
  // R-446 9.2.3's INCL: "a 2 degree out-of-plane velocity component ... at injection". Added as a
  // velocity V_co cos(alpha_co) tan(INCL) along the orbit normal (the speed grows: R-446 Fig. 9.3's
  // H_P1/H_A1 at INCL 2, -84/116 against -85/115 at 0, show it; docs/emergency-launch.md).
  double out_of_plane_deg = 0.0;
  template <class A> void visit(A& a) {
    a.field("altitude_ft", altitude_ft, "injection altitude above the reference radius, H_co [ft]");
    a.field("speed_fps", speed_fps, "injection speed (inertial), V_co [fps]");
    a.check(speed_fps > 0.0, "must be positive");
    a.field("flight_path_deg", flight_path_deg, "flight-path angle above the local horizontal, alpha_co [deg]");
    a.check(flight_path_deg > -90.0 && flight_path_deg < 90.0, "must be within (-90, 90)");
    a.field("inclination_deg", inclination_deg, "inclination to the MCI x-y plane [deg]");
    a.check(inclination_deg >= 0.0 && inclination_deg <= 180.0, "must be in [0, 180]");
    a.field("node_deg", node_deg, "right ascension of the ascending node from MCI +x [deg]");
    a.field("phase_deg", phase_deg, "argument of latitude of the injection point, from the node [deg]");
    a.field("out_of_plane_deg", out_of_plane_deg,
            "R-446 9.2.3's INCL: an added out-of-plane velocity V_co cos(alpha_co) tan(INCL) [deg]");
    a.check(out_of_plane_deg > -45.0 && out_of_plane_deg < 45.0, "must be within (-45, 45)");
  }
};

// A seeded dispersion of the initial state: the truth starts at the given state plus an error
// drawn once per seed from a covariance on the vehicle's local axes at t = 0 (X downrange,
// horizontal along the motion; Y up; Z along the angular momentum r x v), one 2x2 position-
// velocity block per axis: R-446 Fig. 7.27's (E_LEM)_0 form, the injection errors R-446's
// Monte Carlo draws for Fig. 7.22 (7.4.1). All zero (the default): off, the state as given.
struct StateDispersion {
  std::array<double, 3> position_ft2{0.0, 0.0, 0.0};   // variance of the position error, X Y Z
  std::array<double, 3> velocity_fps2{0.0, 0.0, 0.0};  // variance of the velocity error
  std::array<double, 3> cross_ft_fps{0.0, 0.0, 0.0};   // position-velocity covariance per axis
  bool enabled() const {
    for (int k = 0; k < 3; ++k)
      if (position_ft2[k] != 0.0 || velocity_fps2[k] != 0.0 || cross_ft_fps[k] != 0.0) return true;
    return false;
  }
  template <class A> void visit(A& a) {
    a.field("position_ft2", position_ft2, "position error variance, local X (downrange) Y (up) Z (r x v) [ft^2]");
    a.check(position_ft2[0] >= 0.0 && position_ft2[1] >= 0.0 && position_ft2[2] >= 0.0, "variances must not be negative");
    a.field("velocity_fps2", velocity_fps2, "velocity error variance, local X Y Z [fps^2]");
    a.check(velocity_fps2[0] >= 0.0 && velocity_fps2[1] >= 0.0 && velocity_fps2[2] >= 0.0, "variances must not be negative");
    a.field("cross_ft_fps", cross_ft_fps, "position-velocity covariance, local X Y Z [ft fps]");
    bool psd = true;
    for (int k = 0; k < 3; ++k) psd = psd && cross_ft_fps[k] * cross_ft_fps[k] <= position_ft2[k] * velocity_fps2[k] * (1.0 + 1e-12);
    a.check(psd, "|cross| must not exceed sqrt(position_ft2 * velocity_fps2) on any axis (the covariance "
                 "must be positive semi-definite)");
  }
};

// Explicit Moon-centred inertial position and velocity at t = 0.
struct StateInit {
  std::array<double, 3> r_mci_m{0.0, 0.0, 0.0};
  std::array<double, 3> v_mci_mps{0.0, 0.0, 0.0};
  StateDispersion dispersion;
  template <class A> void visit(A& a) {
    a.field("r_mci_m", r_mci_m, "position, Moon-centred inertial [m]");
    a.field("v_mci_mps", v_mci_mps, "velocity, Moon-centred inertial [m/s]");
    a.child("dispersion", dispersion);
  }
};

// A landing site in the Moon-fixed frame (equal to MCI at t = 0).
struct SurfaceSite {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_ft = 0.0;
  double heading_deg = 0.0;
  template <class A> void visit(A& a) {
    a.field("latitude_deg", latitude_deg, "selenographic latitude [deg]");
    a.check(latitude_deg >= -90.0 && latitude_deg <= 90.0, "must be in [-90, 90]");
    a.field("longitude_deg", longitude_deg, "longitude from the Moon-fixed +x axis [deg]");
    a.field("altitude_ft", altitude_ft,
            "site altitude above the reference radius; also the LEM's impact altitude [ft]");
    a.field("heading_deg", heading_deg,
            "azimuth of body +Z from local north toward east, body +X up [deg]");
  }
};

struct IntegratorConfig {
  // Adams + fixed point (dependencies.md). Tight enough that an 80 nm orbit closes within
  // 1 m after one period (tests/sim/test_two_body.cpp). The sensed delta-v starts at zero,
  // so its absolute tolerance governs: 1e-11 m/s keeps it good to ~1e-9 m/s over a burn
  // (test_attitude.cpp), far inside a 1 cm/s PIPA pulse, without tightening the coast.
  double rtol = 1e-12;
  double atol_position_m = 1e-6;
  double atol_velocity_mps = 1e-9;
  double atol_dv_sensed_mps = 1e-11;
  double atol_mass_kg = 1e-6;
  // Thrusting flight: "auto" (ARKODE's one-step Verner 6(5) for short segments, CVODE Adams for
  // long ones; docs/sim.md "Cost of a burn"), "adams" (CVODE throughout, restarting at order 1
  // at every segment) or "erk" (Verner throughout). Same tolerances either way; "adams" and
  // "erk" are kept to compare (tools/bench/bench_sim_ascent).
  BurnMethod burn_method = BurnMethod::automatic;
  // While thrusting and holding, carry a new target that is a step of under 1 us of slew
  // (~1.7e-7 rad at 10 deg/s) in closed form instead of restarting (sim/truth/vehicle_truth.cpp,
  // "small attitude steps"); not with burn_method adams. false: restart for every one.
  bool defer_small_steps = true;
  template <class A> void visit(A& a) {
    a.field("rtol", rtol, "CVODE relative tolerance [-]");
    a.check(rtol > 0.0 && rtol < 1e-3, "must be in (0, 1e-3)");
    a.field("atol_position_m", atol_position_m, "absolute tolerance on position [m]");
    a.check(atol_position_m > 0.0, "must be positive");
    a.field("atol_velocity_mps", atol_velocity_mps, "absolute tolerance on velocity [m/s]");
    a.check(atol_velocity_mps > 0.0, "must be positive");
    a.field("atol_dv_sensed_mps", atol_dv_sensed_mps,
            "absolute tolerance on the sensed delta-v [m/s]");
    a.check(atol_dv_sensed_mps > 0.0, "must be positive");
    a.field("atol_mass_kg", atol_mass_kg, "absolute tolerance on mass [kg]");
    a.check(atol_mass_kg > 0.0, "must be positive");
    a.field("burn_method", burn_method, "integrator while thrusting: auto, adams or erk [-]");
    a.field("defer_small_steps", defer_small_steps,
            "carry sub-microsecond attitude steps while thrusting in closed form [-]");
  }
};

struct EngineConfig {
  double thrust_lbf = 0.0;
  double isp_s = 0.0;
  double min_throttle = 1.0;  // 1.0: fixed thrust
  template <class A> void visit(A& a) {
    a.field("thrust_lbf", thrust_lbf, "vacuum thrust at full throttle [lbf]");
    a.check(thrust_lbf > 0.0, "must be positive");
    a.field("isp_s", isp_s, "vacuum specific impulse [s]");
    a.check(isp_s > 0.0, "must be positive");
    a.field("min_throttle", min_throttle, "lowest throttle setting, 1 = not throttleable [-]");
    a.check(min_throttle > 0.0 && min_throttle <= 1.0, "must be in (0, 1]");
  }
};

// The LEM's descent engine (DPS), throttleable (docs/descent-guidance.md section 4): R-446 8.3.2
// gives the full thrust (10,500 lb) and Isp (301 s); the 10 % floor (1,050 lb) is issue 14's and
// Luminary THROTTLE's "10% - 94%"; the 0.2 s first-order lag of the thrust behind a throttle change
// is ours (Luminary's THROTLAG compensates such a lag). The effector command's descent_throttle is
// a fraction of thrust_max_lbf, clamped to [thrust_min_lbf, thrust_max_lbf] (the throttle's stops;
// sim/truth/throttle_lag.hpp).
struct DescentEngineConfig {
  double thrust_max_lbf = 10500.0;
  double thrust_min_lbf = 1050.0;
  double isp_s = 301.0;
  double throttle_lag_s = 0.2;
  template <class A> void visit(A& a) {
    a.field("thrust_max_lbf", thrust_max_lbf, "vacuum thrust at full throttle [lbf] (R-446 8.3.2: 10,500)");
    a.check(thrust_max_lbf > 0.0, "must be positive");
    a.field("thrust_min_lbf", thrust_min_lbf, "lowest throttle setting [lbf] (10 %: 1,050)");
    a.check(thrust_min_lbf > 0.0 && thrust_min_lbf <= thrust_max_lbf,
            "must be within 0 .. thrust_max_lbf (positive, not above the full thrust)");
    a.field("isp_s", isp_s, "vacuum specific impulse at every throttle setting [s] (R-446 8.3.2: 301)");
    a.check(isp_s > 0.0, "must be positive");
    a.field("throttle_lag_s", throttle_lag_s,
            "time constant of the thrust's first-order lag behind a throttle change [s]");
    a.check(throttle_lag_s >= 0.0 && throttle_lag_s <= 10.0, "must be within 0 .. 10 s");
  }
};

struct RcsConfig {
  double jet_thrust_lbf = 100.0;  // LEM RCS jet, 100 lbf class
  double isp_s = 270.0;
  // R-446 Fig. 7.27's thrust-pointing error (10 mr), as an effector error of the truth: each
  // firing episode of the jets (from all off to any on) turns their net thrust off its nominal
  // direction by two independent normal angles of this sigma about the axes normal to it, drawn
  // on the stream sim.lem.rcs.thrust_misalignment of the scenario seed (vehicle_truth.cpp). The
  // LGC points where it computes; the PIPAs see the thrust as it is. 0: off.
  double thrust_misalignment_mr = 0.0;
  // Episodes that start after this sim time fire exactly (negative: never). R-446 applies its
  // 10 mr to the midcourse velocity corrections (Fig. 7.27, Case 9 of Fig. 7.30); its terminal
  // analyses (Figs. 7.43-7.46) and the bench's terminal harness fire exactly, so a scenario
  // reproducing both phases ends the error between the last correction and the terminal phase.
  double thrust_misalignment_end_s = -1.0;
  template <class A> void visit(A& a) {
    a.field("jet_thrust_lbf", jet_thrust_lbf, "thrust of one RCS jet [lbf]");
    a.check(jet_thrust_lbf > 0.0, "must be positive");
    a.field("isp_s", isp_s, "RCS specific impulse [s]");
    a.check(isp_s > 0.0, "must be positive");
    a.field("thrust_misalignment_mr", thrust_misalignment_mr,
            "thrust-pointing error per firing episode, sigma per axis normal to the thrust [mr] (R-446 Fig. 7.27: 10)");
    a.check(thrust_misalignment_mr >= 0.0, "must not be negative");
    a.field("thrust_misalignment_end_s", thrust_misalignment_end_s,
            "firing episodes starting after this sim time are exact; negative: the error never ends [s]");
  }
};

struct AttitudeConfig {
  double rate_limit_dps = 10.0;  // R-446 Sec. 6.3: "maximum attitude rate (10 degrees/second)"
  std::array<double, 4> q_body_to_mci{1.0, 0.0, 0.0, 0.0};
  template <class A> void visit(A& a) {
    a.field("rate_limit_dps", rate_limit_dps, "eigen-axis slew rate limit [deg/s]");
    a.check(rate_limit_dps > 0.0, "must be positive");
    a.field("q_body_to_mci", q_body_to_mci,
            "initial attitude in flight (w, x, y, z), body -> MCI; ignored on the surface [-]");
  }
};

struct LemMassConfig {
  double ascent_dry_lb = 5100.0;
  double ascent_propellant_lb = 4900.0;
  double rcs_propellant_lb = 500.0;
  double descent_dry_lb = 4700.0;
  double descent_propellant_lb = 1000.0;
  template <class A> void visit(A& a) {
    a.field("ascent_dry_lb", ascent_dry_lb, "ascent stage without propellant, crew aboard [lb]");
    a.check(ascent_dry_lb > 0.0, "must be positive");
    a.field("ascent_propellant_lb", ascent_propellant_lb, "ascent engine propellant [lb]");
    a.check(ascent_propellant_lb >= 0.0, "must not be negative");
    a.field("rcs_propellant_lb", rcs_propellant_lb, "RCS propellant [lb]");
    a.check(rcs_propellant_lb >= 0.0, "must not be negative");
    a.field("descent_dry_lb", descent_dry_lb, "descent stage without propellant [lb]");
    a.check(descent_dry_lb > 0.0, "must be positive");
    a.field("descent_propellant_lb", descent_propellant_lb, "descent engine propellant [lb]");
    a.check(descent_propellant_lb >= 0.0, "must not be negative");
  }
};

// A LEM reaching the surface in flight (sim/truth/vehicle_touchdown.cpp): a landing when its
// velocity relative to the rotating surface is within both limits, else an impact (a crash,
// the run ends). The limits are the LM landing gear's design figures, about 10 fps vertical and
// 4 fps horizontal (public LM gear design figures, from general knowledge; R-446 gives none).
// The engine stop is the crew's: they stopped the descent engine at the contact light, modelled
// in the truth as a cut-off engine_stop_delay_s after contact that no later command undoes.
struct TouchdownConfig {
  double max_vertical_fps = 10.0;
  double max_horizontal_fps = 4.0;
  double engine_stop_delay_s = 0.0;
  template <class A> void visit(A& a) {
    a.field("max_vertical_fps", max_vertical_fps,
            "highest sink rate at contact that is a landing, relative to the surface [ft/s] (LM gear: ~10)");
    a.check(max_vertical_fps >= 0.0, "must not be negative");
    a.field("max_horizontal_fps", max_horizontal_fps,
            "highest horizontal speed at contact that is a landing, relative to the surface [ft/s] (LM gear: ~4)");
    a.check(max_horizontal_fps >= 0.0, "must not be negative");
    a.field("engine_stop_delay_s", engine_stop_delay_s,
            "the crew's descent engine stop after contact [s]");
    a.check(engine_stop_delay_s >= 0.0 && engine_stop_delay_s <= 10.0, "must be within 0 .. 10 s");
  }
};

struct LemConfig {
  bool enabled = true;
  LemInitial initial = LemInitial::on_surface;
  bool staged = false;                 // start as the ascent stage alone
  SurfaceSite site;
  OrbitInit orbit{60000.0 / 6076.12, 0.0, 0.0, 0.0};
  StateInit state;
  InjectionInit injection;
  LemMassConfig mass;
  EngineConfig ascent{3500.0, 306.0, 1.0};    // R-446 Sec. 6.3: 3500 lb, Isp 306 s
  DescentEngineConfig descent;                // R-446 8.3.2's DPS, throttleable (above)
  RcsConfig rcs;
  AttitudeConfig attitude;
  TouchdownConfig touchdown;
  double thrust_termination_sigma_fps = 0.5;  // R-446 Fig. 6.17 item 8
  template <class A> void visit(A& a) {
    a.field("enabled", enabled, "the scenario has a LEM [-]");
    a.field("initial", initial, "initial condition: on_surface, orbit, state or injection [-]");
    a.field("staged", staged, "start as the ascent stage alone (descent stage gone) [-]");
    a.child("site", site);
    a.child("orbit", orbit);
    a.child("state", state);
    a.child("injection", injection);
    a.child("mass", mass);
    a.child("ascent", ascent);
    a.child("descent", descent);
    a.child("rcs", rcs);
    a.child("attitude", attitude);
    a.child("touchdown", touchdown);
    a.field("thrust_termination_sigma_fps", thrust_termination_sigma_fps,
            "1-sigma impulse along the thrust axis at commanded main-engine cutoff [ft/s]");
    a.check(thrust_termination_sigma_fps >= 0.0, "must not be negative");
  }
};

struct CsmMassConfig {
  double dry_lb = 26000.0;  // representative lunar-orbit CSM (public figures), not from R-446
  double sps_propellant_lb = 10000.0;
  template <class A> void visit(A& a) {
    a.field("dry_lb", dry_lb, "CSM without SPS propellant [lb]");
    a.check(dry_lb > 0.0, "must be positive");
    a.field("sps_propellant_lb", sps_propellant_lb, "SPS propellant [lb]");
    a.check(sps_propellant_lb >= 0.0, "must not be negative");
  }
};

struct CsmConfig {
  bool enabled = true;
  CsmInitial initial = CsmInitial::orbit;
  OrbitInit orbit;
  StateInit state;
  CsmMassConfig mass;
  EngineConfig sps{20500.0, 314.0, 1.0};  // public Apollo SPS figures: 20,500 lbf, Isp 314 s
  AttitudeConfig attitude;
  double thrust_termination_sigma_fps = 0.5;  // R-446 Fig. 6.17's value, applied to the SPS too
  template <class A> void visit(A& a) {
    a.field("enabled", enabled, "the scenario has a CSM [-]");
    a.field("initial", initial, "initial condition: orbit or state [-]");
    a.child("orbit", orbit);
    a.child("state", state);
    a.child("mass", mass);
    a.child("sps", sps);
    a.child("attitude", attitude);
    a.field("thrust_termination_sigma_fps", thrust_termination_sigma_fps,
            "1-sigma impulse along the thrust axis at commanded SPS cutoff [ft/s]");
    a.check(thrust_termination_sigma_fps >= 0.0, "must not be negative");
  }
};

struct SimConfig {
  LunarProfile profile = LunarProfile::r446;  // lunar constants, sim/truth/moon.hpp
  IntegratorConfig integrator;
  LemConfig lem;
  CsmConfig csm;
  template <class A> void visit(A& a) {
    a.field("profile", profile, "lunar constants profile: r446 or modern [-]");
    a.child("integrator", integrator);
    a.child("lem", lem);
    a.child("csm", csm);
  }
};

// Checks every field (the visit() checks) and the cross-field consistency that needs the lunar
// profile (orbit below the surface, ...). Throws std::invalid_argument whose message starts with
// the dotted key path under `prefix` ("sim.csm.orbit.altitude_nm: ...").
void validate(const SimConfig& config, const std::string& prefix = "sim");

}  // namespace sim
