#pragma once
// Engine choice for a terminal thrust period (R-446 7.2.4.2, 7.6.1, 7.6.2 and Fig. 7.45).
//
// "The terminal rendezvous maneuver is nominally controlled by the LEM RCS jets provided that the
// terminal trajectory initial conditions are within the RCS capability ... 200 fps. The ascent
// engine would be used to reduce the final closing velocity to within this range" (7.2.4.2).
// Fig. 7.45 (Rdot_0 = -319 fps) shows three ways of making the first correction:
//   Case 1  the ascent engine makes the whole correction to -100 fps (8.9 s at 4480 lb);
//   Case 2  the ascent engine to -200 fps, then "the four -X axis RCS jets" in the same attitude;
//   Case 3  the ascent engine to -200 fps, a 90 deg reorientation, then "the two Z axis RCS jets".
// The later corrections use "2 RCS jets (normally the +Z axis jets)".
//
// Jet naming, our reading: a jet is named by the axis it fires along, so its thrust is opposite.
// "The four -X axis jets" fire along -X and push +X, the ascent engine's direction: that is why
// Case 2 needs no reorientation. "The +Z axis jets" fire along +Z and push -Z: braking thrust points
// away from the CSM, so the front face (+Z, where the rendezvous radar looks) faces the CSM.
// (sim/truth/rcs.hpp names jets by their thrust: the same jets are its "+X thrust" and "-Z thrust" jets.)
#include <cmath>
#include <string>

#include "lgc/fixed/vector.hpp"
#include "lgc/rendezvous/terminal_config.hpp"
#include "sim/core/units.hpp"

namespace lgc::rendezvous::terminal {

using V3 = lgc::fixed::Vec3<double>;

enum class ThrusterKind { none, rcs_2z, rcs_4x, ascent };

inline const char* to_string(ThrusterKind k) {
  switch (k) {
    case ThrusterKind::none: return "none";
    case ThrusterKind::rcs_2z: return "rcs_2z";
    case ThrusterKind::rcs_4x: return "rcs_4x";
    case ThrusterKind::ascent: return "ascent";
  }
  return "?";
}

struct ThrusterSpec {
  ThrusterKind kind = ThrusterKind::none;
  double thrust_n = 0.0;
  double v_e_mps = 0.0;    // effective exhaust velocity, Isp g0
  V3 body_axis{{1, 0, 0}};  // direction of its thrust in body axes
};

inline ThrusterSpec thruster_spec(ThrusterKind k, const EngineChoiceConfig& c) {
  ThrusterSpec s;
  s.kind = k;
  switch (k) {
    case ThrusterKind::none: break;
    case ThrusterKind::rcs_2z:
      s.thrust_n = 2.0 * c.rcs_jet_thrust_lbf * kLbfToN;
      s.v_e_mps = c.rcs_isp_s * kG0Mps2;
      s.body_axis = {{0, 0, -1}};
      break;
    case ThrusterKind::rcs_4x:
      s.thrust_n = 4.0 * c.rcs_jet_thrust_lbf * kLbfToN;
      s.v_e_mps = c.rcs_isp_s * kG0Mps2;
      s.body_axis = {{1, 0, 0}};
      break;
    case ThrusterKind::ascent:
      s.thrust_n = c.ascent_thrust_lbf * kLbfToN;
      s.v_e_mps = c.ascent_isp_s * kG0Mps2;
      s.body_axis = {{1, 0, 0}};
      break;
  }
  return s;
}

// The engines of one thrust period: `first`, and if `switch_engines` the first stops when the
// range rate reaches switch_rdot_mps (-capability) and `second` completes the correction.
struct EnginePlan {
  ThrusterKind first = ThrusterKind::rcs_2z;
  bool switch_engines = false;
  ThrusterKind second = ThrusterKind::none;
  double switch_rdot_mps = 0.0;
};

// rdot_mps: estimated range rate at the thrust point; dv_mps: magnitude of the impulsive
// correction (Fig. 7.15); mass_kg: the LGC's mass estimate; ascent_propellant_kg: what it believes
// is left in the ascent tanks.
inline EnginePlan choose_engines(double rdot_mps, double dv_mps, double mass_kg, double ascent_propellant_kg,
                                 const EngineChoiceConfig& c) {
  EnginePlan p;
  const double cap = c.rcs_capability_fps * kFtToM;
  if (-rdot_mps <= cap) return p;  // within the RCS capability: two +Z axis jets
  EnginePlanChoice plan = c.high_rate_plan;
  if (plan == EnginePlanChoice::ascent) {
    // Case 1 needs the whole correction's propellant (rocket equation).
    const double need_kg = mass_kg * (1.0 - std::exp(-dv_mps / (c.ascent_isp_s * kG0Mps2)));
    if (need_kg > ascent_propellant_kg) plan = c.fallback_plan;
  }
  p.first = ThrusterKind::ascent;
  if (plan == EnginePlanChoice::ascent) return p;
  p.switch_engines = true;
  p.switch_rdot_mps = -cap;
  p.second = plan == EnginePlanChoice::ascent_rcs_x ? ThrusterKind::rcs_4x : ThrusterKind::rcs_2z;
  return p;
}

}  // namespace lgc::rendezvous::terminal
