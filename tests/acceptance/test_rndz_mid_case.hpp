#pragma once
// The midcourse rendezvous case files (scenarios/r446/rendezvous/*.yaml): one R-446 simulation
// of Figs. 7.30/7.32 (or a Monte Carlo setting of Figs. 7.22/7.40) per file, loaded with the
// project's visitor (sim/core/config.hpp). The schema is plain so that the bench's P20 can fly the
// same files later. Readings of R-446 behind each default: docs/lgc-rendezvous.md, "Midcourse".
#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lgc/rendezvous/midcourse.hpp"
#include "sim/core/config.hpp"

namespace rndz_mid {

// Fig. 7.26: the injection (cut-off) state of the reference ascent and the CSM orbit. The free
// fall's central angle phi, the CSM lead theta_0, T_A and the perilune follow from these.
struct GeometrySpec {
  double injection_altitude_ft = 50600.0;  // h_co
  double injection_velocity_fps = 5594.0;  // V_co
  double flight_path_angle_deg = 0.26;     // alpha_co
  double out_of_plane_deg = 2.2;           // I, the "noncoplanar conditions"
  // injection_offset: I is the injection point's angular distance from the CSM orbit plane, the
  // LEM's plane passing through it and the aim point; wedge: I is the angle between the planes.
  std::string out_of_plane_reading = "injection_offset";
  std::string arrival = "ascending";  // the LEM meets the CSM radius rising (ascending) or falling
  double csm_altitude_nm = 80.0;      // circular
  double moon_radius_m = 1741.6e3;    // profile r446
  // The Z of the local axes the injection and CSM errors are given on (X downrange, Y up):
  // orbit_normal (along the angular momentum; X, Y, Z then left-handed) or x_cross_y.
  std::string local_z = "orbit_normal";

  template <class V>
  void visit(V& a) {
    a.field("injection_altitude_ft", injection_altitude_ft, "h_co, Fig. 7.26 [ft]");
    a.check(injection_altitude_ft > 0.0, "must be positive");
    a.field("injection_velocity_fps", injection_velocity_fps, "V_co, Fig. 7.26 [fps]");
    a.check(injection_velocity_fps > 0.0, "must be positive");
    a.field("flight_path_angle_deg", flight_path_angle_deg, "alpha_co, Fig. 7.26 [deg]");
    a.check(flight_path_angle_deg > -10.0 && flight_path_angle_deg < 10.0, "must be within +/-10 deg");
    a.field("out_of_plane_deg", out_of_plane_deg, "I, Fig. 7.26 [deg]");
    a.check(out_of_plane_deg >= 0.0 && out_of_plane_deg < 20.0, "must be in [0, 20)");
    a.field("out_of_plane_reading", out_of_plane_reading, "injection_offset | wedge");
    a.check(out_of_plane_reading == "injection_offset" || out_of_plane_reading == "wedge",
            "must be injection_offset or wedge");
    a.field("arrival", arrival, "ascending | descending: the branch on which the LEM reaches the CSM radius");
    a.check(arrival == "ascending" || arrival == "descending", "must be ascending or descending");
    a.field("csm_altitude_nm", csm_altitude_nm, "circular CSM orbit [nm]");
    a.check(csm_altitude_nm > injection_altitude_ft * 0.3048 / 1852.0, "must be above the injection altitude");
    a.field("moon_radius_m", moon_radius_m, "lunar radius [m] (profile r446: 1741.6 km)");
    a.check(moon_radius_m > 0.0, "must be positive");
    a.field("local_z", local_z, "orbit_normal | x_cross_y: Z of the local axes of the injection and CSM errors");
    a.check(local_z == "orbit_normal" || local_z == "x_cross_y", "must be orbit_normal or x_cross_y");
  }
};

struct MuSpec {
  double lgc_mu_m3ps2 = 4.904e12;  // the LGC's mu (profile r446); the reference design uses it
  double truth_over_lgc = 1.0;     // mu_act / mu_est (Fig. 7.32 case 10: 0.999)
  template <class V>
  void visit(V& a) {
    a.field("lgc_mu_m3ps2", lgc_mu_m3ps2, "the LGC's lunar mu [m^3/s^2]");
    a.check(lgc_mu_m3ps2 > 0.0, "must be positive");
    a.field("truth_over_lgc", truth_over_lgc, "mu_act / mu_est (Fig. 7.32 case 10: 0.999)");
    a.check(truth_over_lgc > 0.9 && truth_over_lgc < 1.1, "must be within 10% of 1");
  }
};

// Actual minus nominal LEM state at injection, on the LEM's local axes at injection: X downrange
// (horizontal, in the trajectory plane), Y up (radial), Z per geometry.local_z (Figs. 7.26/7.27
// list X, Y, Z; docs/lgc-rendezvous.md gives the reading).
struct InjectionErrorSpec {
  std::array<double, 3> position_ft{2580.0, 1810.0, 2730.0};  // Fig. 7.27, all positive
  std::array<double, 3> velocity_fps{3.5, 6.5, 6.6};
  double scale = 1.0;  // Fig. 7.30 cases 5, 6: 3 x standard
  // Monte Carlo: draw the errors from the e_lem0 entries (before e_lem0.scale) times scale^2
  // instead of using the fixed values.
  bool draw = false;
  template <class V>
  void visit(V& a) {
    a.field("position_ft", position_ft, "dX, dY, dZ [ft]");
    a.field("velocity_fps", velocity_fps, "dX', dY', dZ' [fps]");
    a.field("scale", scale, "factor on the errors (Fig. 7.30 cases 5, 6: 3)");
    a.check(scale >= 0.0, "must not be negative");
    a.field("draw", draw, "draw the errors from e_lem0 (Monte Carlo) instead");
  }
};

// (E_LEM)_0 of Fig. 7.27 on the same axes: per axis a 2x2 block (position, velocity).
struct ELem0Spec {
  std::array<double, 3> position_ft2{6.66e6, 3.28e6, 7.43e6};
  std::array<double, 3> cross_ft_fps{2010.0, 5938.0, 6451.0};
  std::array<double, 3> velocity_fps2{12.25, 42.25, 43.56};
  double scale = 1.0;  // factor on the matrix (Fig. 7.30 case 7: "10 X STD")
  template <class V>
  void visit(V& a) {
    a.field("position_ft2", position_ft2, "diagonal position variances [ft^2]");
    a.field("cross_ft_fps", cross_ft_fps, "X-X', Y-Y', Z-Z' covariances [ft fps]");
    a.field("velocity_fps2", velocity_fps2, "diagonal velocity variances [fps^2]");
    bool pd = true;
    for (int i = 0; i < 3; ++i)
      pd = pd && position_ft2[i] > 0 && velocity_fps2[i] > 0 &&
           cross_ft_fps[i] * cross_ft_fps[i] < position_ft2[i] * velocity_fps2[i];
    a.check_struct(pd, "each axis's 2x2 block (position_ft2, cross_ft_fps, velocity_fps2) must be positive definite");
    a.field("scale", scale, "factor on the matrix (Fig. 7.30 case 7: 10)");
    a.check(scale > 0.0, "must be positive");
  }
};

// Actual minus the LGC's CSM state at injection, on the CSM's local axes (X along track, Y up,
// Z per geometry.local_z): Fig. 7.32 case 11.
struct CsmEphemerisErrorSpec {
  std::array<double, 3> position_ft{0.0, 0.0, 0.0};
  std::array<double, 3> velocity_fps{0.0, 0.0, 0.0};
  template <class V>
  void visit(V& a) {
    a.field("position_ft", position_ft, "actual minus LGC CSM position [ft]");
    a.field("velocity_fps", velocity_fps, "actual minus LGC CSM velocity [fps]");
  }
};

// The tracking errors as they are (truth) and as the LGC's filter models them (Fig. 7.27:
// "ACTUAL" and "ESTIMATED").
struct ActualTrackingErrors {
  double angle_noise_mr = 1.0;                // random, 1 sigma, each angle
  std::array<double, 2> angle_bias_mr{5.0, 5.0};  // fixed bias of beta, theta
  double angle_bias_sd_mr = 0.0;              // Monte Carlo: plus a per-run draw of this sigma
  double range_rate_pct = 0.33;               // 1 sigma, proportional ...
  double range_rate_floor_fps = 1.0;          // ... RSS this floor ("0.33% +/- 1 fps")
  double range_rate_bias_fps = 0.0;
  template <class V>
  void visit(V& a) {
    a.field("angle_noise_mr", angle_noise_mr, "random angle error, 1 sigma [mr]");
    a.check(angle_noise_mr >= 0.0, "must not be negative");
    a.field("angle_bias_mr", angle_bias_mr, "fixed bias of beta and theta [mr]");
    a.field("angle_bias_sd_mr", angle_bias_sd_mr, "per-run random bias, 1 sigma [mr] (Monte Carlo)");
    a.check(angle_bias_sd_mr >= 0.0, "must not be negative");
    a.field("range_rate_pct", range_rate_pct, "range-rate error, proportional part, 1 sigma [%]");
    a.check(range_rate_pct >= 0.0, "must not be negative");
    a.field("range_rate_floor_fps", range_rate_floor_fps, "range-rate error floor, RSS [fps]");
    a.check(range_rate_floor_fps >= 0.0, "must not be negative");
    a.field("range_rate_bias_fps", range_rate_bias_fps, "range-rate bias [fps]");
  }
};
struct EstimatedTrackingErrors {
  double angle_noise_mr = 1.0;
  double angle_bias_sd_mr = 10.0;  // (E_BIAS)_0: 10 mr (Fig. 7.27)
  double range_rate_pct = 0.33;
  double range_rate_floor_fps = 1.0;
  double range_rate_bias_sd_fps = 0.0;  // (E_BIAS)_0's 0 for range rate
  bool estimate_biases = true;          // Fig. 7.30 case 3: false
  template <class V>
  void visit(V& a) {
    a.field("angle_noise_mr", angle_noise_mr, "the filter's random angle error, 1 sigma [mr]");
    a.check(angle_noise_mr > 0.0, "must be positive");
    a.field("angle_bias_sd_mr", angle_bias_sd_mr, "(E_BIAS)_0 angle sigma [mr]");
    a.check(angle_bias_sd_mr >= 0.0, "must not be negative");
    a.field("range_rate_pct", range_rate_pct, "the filter's range-rate error, proportional [%]");
    a.check(range_rate_pct >= 0.0, "must not be negative");
    a.field("range_rate_floor_fps", range_rate_floor_fps, "the filter's range-rate floor [fps]");
    a.check(range_rate_floor_fps > 0.0 || range_rate_pct > 0.0, "range rate needs a nonzero variance");
    a.field("range_rate_bias_sd_fps", range_rate_bias_sd_fps, "(E_BIAS)_0 range-rate sigma [fps]");
    a.check(range_rate_bias_sd_fps >= 0.0, "must not be negative");
    a.field("estimate_biases", estimate_biases, "estimate the angle biases (Fig. 7.30 case 3: false)");
  }
};
struct TrackingSpec {
  // radar: range rate and the two angles; optics: the two angles only (Fig. 7.32 cases 13, 14);
  // range_rate: range rate only (Fig. 7.24's last rows)
  std::string kind = "radar";
  double interval_s = 60.0;    // Fig. 7.27
  ActualTrackingErrors actual;
  EstimatedTrackingErrors estimated;
  template <class V>
  void visit(V& a) {
    a.field("kind", kind, "radar (range rate + angles) | optics (angles only) | range_rate (range rate only)");
    a.check(kind == "radar" || kind == "optics" || kind == "range_rate", "must be radar, optics or range_rate");
    a.field("interval_s", interval_s, "mark interval [s] (Fig. 7.27: 60)");
    a.check(interval_s >= 1.0 && interval_s <= 600.0, "must be in [1, 600] s");
    a.child("actual", actual);
    a.child("estimated", estimated);
  }
};

// How a commanded correction is flown (7.4.1: RCS, attitude by the LGC; Fig. 7.27: "velocity
// correction angle uncertainty (IMU + SCS): 10 mr"); the IMU measures what was applied.
struct ExecutionSpec {
  double pointing_error_mr = 10.0;  // 1 sigma about each of the two axes normal to Delta-V
  template <class V>
  void visit(V& a) {
    a.field("pointing_error_mr", pointing_error_mr, "thrust pointing error, 1 sigma per axis [mr] (Fig. 7.27: 10)");
    a.check(pointing_error_mr >= 0.0, "must not be negative");
  }
};

struct MidcourseCaseSpec {
  std::string name = "unnamed";
  std::string description;
  std::uint64_t seed = 1;
  GeometrySpec geometry;
  MuSpec mu;
  InjectionErrorSpec injection_errors;
  ELem0Spec e_lem0;
  CsmEphemerisErrorSpec csm_ephemeris_error;
  TrackingSpec tracking;
  lgc::rendezvous::MidcourseConfig midcourse;
  ExecutionSpec execution;

  template <class V>
  void visit(V& a) {
    a.field("name", name, "case name");
    a.field("description", description, "what the case reproduces");
    a.field("seed", seed, "seed of the radar noise, pointing errors and draws");
    a.child("geometry", geometry);
    a.child("mu", mu);
    a.child("injection_errors", injection_errors);
    a.child("e_lem0", e_lem0);
    a.child("csm_ephemeris_error", csm_ephemeris_error);
    a.child("tracking", tracking);
    a.child("midcourse", midcourse);
    a.child("execution", execution);
  }
};

// Parses a case from YAML text; `file` names it in errors. `sets` are key.path=value overrides.
inline MidcourseCaseSpec parse_case(const std::string& text, const std::string& file,
                                    const std::vector<std::string>& sets = {}) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw cfg::Error(file, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& s : sets) cfg::apply_set(root, file, s);
  MidcourseCaseSpec c;
  try {
    cfg::load(root, file, c);
  } catch (const cfg::Error&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw cfg::Error(file, "", e.what());
  }
  return c;
}

inline MidcourseCaseSpec load_case(const std::string& path, const std::vector<std::string>& sets = {}) {
  std::ifstream f(path);
  if (!f) throw cfg::Error(path, "", "cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_case(ss.str(), path, sets);
}

}  // namespace rndz_mid
