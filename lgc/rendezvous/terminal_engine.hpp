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
//
// ThrusterOn<A> / choose_engines_on<A>: on the terminal words (thrust B2 kg m/cs^2, exhaust
// velocity B6 m/cs, mass B16 kg; the rocket equation by terminal_series.hpp). ThrusterSpec and
// choose_engines: the reference instance in SI.
#include "lgc/orbit/detail.hpp"
#include "lgc/rendezvous/terminal_config.hpp"
#include "lgc/rendezvous/terminal_scales.hpp"
#include "lgc/rendezvous/terminal_series.hpp"
#include "sim/core/units.hpp"

namespace lgc::rendezvous::terminal {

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

// The thrust direction of a thruster in body axes: +Z axis jets push -Z, the others +X.
inline int body_axis_index(ThrusterKind k) { return k == ThrusterKind::rcs_2z ? 2 : 0; }
inline int body_axis_sign(ThrusterKind k) { return k == ThrusterKind::rcs_2z ? -1 : 1; }

// What the LGC assumes of a thruster (pad load, 7.6.2's thrust and Isp).
template <class A>
struct ThrusterOn {
  ThrusterKind kind = ThrusterKind::none;
  typename Words<A>::Thrust thrust{};  // kg m/cs^2, as F / 2^shift
  typename Words<A>::Ve v_e{};         // Isp g0, m/cs
  int shift = 0;  // the thrust word holds F / 2^shift (thrust_load, terminal_config.hpp)
};

template <class A>
ThrusterOn<A> thruster_on(ThrusterKind k, const EngineChoiceConfig& c) {
  ThrusterOn<A> s;
  s.kind = k;
  const int jets = k == ThrusterKind::rcs_2z ? 2 : (k == ThrusterKind::rcs_4x ? 4 : 0);
  const bool ascent = k == ThrusterKind::ascent;
  const ThrustLoad load = thrust_load(ascent ? c.ascent_thrust_lbf : jets * c.rcs_jet_thrust_lbf, A::kFlight);
  s.thrust = A::template q<2, ThrustDim>(load.scaled_kgm_cs2);
  s.shift = load.shift;
  s.v_e = A::template q<6, fdim::MPerCs>((ascent ? c.ascent_isp_s : c.rcs_isp_s) * kG0Mps2 * 0.01);
  return s;
}

// m (1 - e^(-dV / v_e)): the propellant a velocity change dV costs (rocket equation).
template <class A>
typename Words<A>::Mass propellant_for(typename Words<A>::Mass m, typename Words<A>::Speed dv,
                                       typename Words<A>::Ve v_e) {
  const typename Words<A>::Ratio x = lgc::orbit::detail::div<0>(dv, v_e);
  return m * one_minus_exp_neg<A>(x);
}

// The engines of one thrust period: `first`, and if `switch_engines` the first stops when the
// range rate reaches switch_rdot (-capability) and `second` completes the correction.
template <class A>
struct EnginePlanOn {
  ThrusterKind first = ThrusterKind::rcs_2z;
  bool switch_engines = false;
  ThrusterKind second = ThrusterKind::none;
  typename Words<A>::Rate switch_rdot{};
};

// rdot: estimated range rate at the thrust point; dv: magnitude of the impulsive correction
// (Fig. 7.15); mass: the LGC's mass estimate; ascent_prop: what it believes is left in the ascent
// tanks; cap: the RCS capability (B1 m/cs); ascent_ve: the ascent engine's exhaust velocity.
template <class A>
EnginePlanOn<A> choose_engines_on(typename Words<A>::Rate rdot, typename Words<A>::Speed dv,
                                  typename Words<A>::Mass mass, typename Words<A>::Mass ascent_prop,
                                  typename Words<A>::Rate cap, typename Words<A>::Ve ascent_ve,
                                  const EngineChoiceConfig& c) {
  EnginePlanOn<A> p;
  if (!(-rdot > cap)) return p;  // within the RCS capability: two +Z axis jets
  EnginePlanChoice plan = c.high_rate_plan;
  // Case 1 needs the whole correction's propellant (rocket equation).
  if (plan == EnginePlanChoice::ascent && propellant_for<A>(mass, dv, ascent_ve) > ascent_prop) plan = c.fallback_plan;
  p.first = ThrusterKind::ascent;
  if (plan == EnginePlanChoice::ascent) return p;
  p.switch_engines = true;
  p.switch_rdot = -cap;
  p.second = plan == EnginePlanChoice::ascent_rcs_x ? ThrusterKind::rcs_4x : ThrusterKind::rcs_2z;
  return p;
}

}  // namespace lgc::rendezvous::terminal
