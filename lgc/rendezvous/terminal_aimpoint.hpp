#pragma once
// The terminal-phase velocity correction computation (R-446 7.2.4.2, Figs. 7.14 and 7.15): at a
// thrust point the criterion's desired range rate Rdot_d sets a new time to go and aim point,
//   T_GO = R / |Rdot_d|,  T'_A = TIME + T_GO,  R_CM(T'_A) = the CM integrated ahead by T_GO,
// and, as in the midcourse correction (Fig. 7.12), Lambert from R-hat_LEM to R_CM(T'_A) in T_GO
// gives the velocity V_C required for an intercept at T'_A; Delta-V-hat = V_C - V-hat_LEM.
// "Besides taking out the required Rdot, [it] also makes appropriate corrections normal to the
// line of sight to maintain the vehicles on a collision course" (7.2.4.2).
//
// Written once over the arithmetic policy on lgc/orbit's interface types (position B27 m,
// velocity B7 m/cs, time B28 cs, mu B30 m^3/cs^2) and instantiated for FlightArith and RefArith
// (terminal.cpp). T_GO is formed from the estimated range as R-446 says ("R (PRESENT RANGE)").
#include "lgc/orbit/orbit.hpp"

namespace lgc::rendezvous::terminal {

namespace lo = lgc::orbit;

template <class A>
using Speed = typename A::template Q<7, lgc::fixed::dim::MPerCs>;  // B7 m/cs

template <class A>
struct AimPoint {
  lo::Status status = lo::Status::bad_input;
  lo::Time<A> t_go{};     // T_GO = R / |Rdot_d| (Fig. 7.14)
  lo::Pos<A> r_aim{};     // R_CM(T'_A) (Fig. 7.14: "integrate CM position ahead by T_GO")
  lo::Vel<A> v_cm_aim{};  // the CM's velocity there
  lo::Vel<A> v_c{};       // V_C, the Lambert velocity at R-hat_LEM (Fig. 7.15)
  lo::Vel<A> dv{};        // Delta-V-hat = V_C - V-hat_LEM (Fig. 7.15)
};

// At a thrust point with the estimated range R (B16 m, formed by the caller at its relative scale,
// terminal_scales.hpp) and the desired range rate rdot_d (negative, closing; B1 m/cs).
template <class A>
AimPoint<A> terminal_aim_point_at(const lo::Pos<A>& r_lem, const lo::Vel<A>& v_lem, const lo::Pos<A>& r_cm,
                                  const lo::Vel<A>& v_cm, typename A::template Q<16, lgc::fixed::dim::M> range,
                                  typename A::template Q<1, lgc::fixed::dim::MPerCs> rdot_d, lo::Mu<A> mu) {
  namespace fx = lgc::fixed;
  AimPoint<A> out;
  if (!(rdot_d < typename A::template Q<1, lgc::fixed::dim::MPerCs>{})) return out;  // bad_input: Rdot_d must close
  // T_GO = R / |Rdot_d| with the range at B16 m and the rate at B-1 m/cs (below 164 fps), so that
  // the dividend keeps its bits: at the interface scales (B27 m over B7 m/cs) the quotient would
  // carry only the 0.5 m position LSB, 0.1 % of T_GO at 0.25 nm. The quotient at B17 cs
  // (T_GO < 1310 s), then to the interface's B28.
  lo::detail::overflowed<A>();
  const auto t17 = lo::detail::div<17>(range, fx::rescale<-1>(-rdot_d));
  if (lo::detail::overflowed<A>()) {
    out.status = lo::Status::out_of_range;
    return out;
  }
  out.t_go = fx::rescale<28>(t17);
  const auto k = lo::kepler<A>(r_cm, v_cm, out.t_go, mu);
  if (k.status != lo::Status::ok) {
    out.status = k.status;
    return out;
  }
  out.r_aim = k.r;
  out.v_cm_aim = k.v;
  // Terminal arcs cover a few tens of degrees of the orbit: the short way.
  const auto l = lo::lambert<A>(r_lem, out.r_aim, out.t_go, mu, lo::LambertOptions<A>{});
  out.status = l.status;
  if (l.status != lo::Status::ok) return out;
  out.v_c = l.v1;
  out.dv = l.v1 - v_lem;
  return out;
}

// The same from the two states alone (the range from the B27 positions, 0.5 m LSB).
template <class A>
AimPoint<A> terminal_aim_point(const lo::Pos<A>& r_lem, const lo::Vel<A>& v_lem, const lo::Pos<A>& r_cm,
                               const lo::Vel<A>& v_cm, Speed<A> rdot_d, lo::Mu<A> mu) {
  namespace fx = lgc::fixed;
  lo::detail::overflowed<A>();
  const auto range = fx::abval(fx::rescale<16>(r_cm - r_lem));
  const auto rdot_d1 = fx::rescale<1>(rdot_d);
  if (lo::detail::overflowed<A>()) {
    AimPoint<A> out;
    out.status = lo::Status::out_of_range;
    return out;
  }
  return terminal_aim_point_at<A>(r_lem, v_lem, r_cm, v_cm, range, rdot_d1, mu);
}

// Lambert's V_C from r1 to r2 in t (the burn guidance's burnout targeting, 7.6.1 item 2).
template <class A>
lo::LambertResult<A> intercept_velocity(const lo::Pos<A>& r1, const lo::Pos<A>& r2, lo::Time<A> t, lo::Mu<A> mu) {
  return lo::lambert<A>(r1, r2, t, mu, lo::LambertOptions<A>{});
}

extern template AimPoint<lgc::fixed::FlightArith> terminal_aim_point<lgc::fixed::FlightArith>(
    const lo::Pos<lgc::fixed::FlightArith>&, const lo::Vel<lgc::fixed::FlightArith>&,
    const lo::Pos<lgc::fixed::FlightArith>&, const lo::Vel<lgc::fixed::FlightArith>&,
    Speed<lgc::fixed::FlightArith>, lo::Mu<lgc::fixed::FlightArith>);
extern template AimPoint<lgc::fixed::RefArith> terminal_aim_point<lgc::fixed::RefArith>(
    const lo::Pos<lgc::fixed::RefArith>&, const lo::Vel<lgc::fixed::RefArith>&, const lo::Pos<lgc::fixed::RefArith>&,
    const lo::Vel<lgc::fixed::RefArith>&, Speed<lgc::fixed::RefArith>, lo::Mu<lgc::fixed::RefArith>);

}  // namespace lgc::rendezvous::terminal
