#pragma once
// The word navigator's estimate and covariance read out in SI (m, m/s, rev) as doubles: for the
// bench instruments, the reports and the midcourse decision's shadow navigator, never for the
// navigation itself (word_navigator.hpp's flight path names no double:
// tests/lgc/compile/p20_flight_path.cpp).
#include <cmath>

#include "lgc/rendezvous/nav_types.hpp"
#include "lgc/rendezvous/word_navigator.hpp"

namespace lgc::rendezvous::word {

using Ref = fx::RefArith;

// SI per state component of W's rows: velocities and the range-rate bias are held in m/cs.
inline double si_factor(int a) { return (a >= 3 && a < 7) ? 100.0 : 1.0; }

template <class A>
NavState<Ref> state_si(const WordNavigator<A>& n) {
  NavState<Ref> s;
  for (int c = 0; c < 3; ++c) {
    s.r_lem_m[c] = A::value(n.r()[c]);
    s.v_lem_mps[c] = A::value(n.v()[c]) * 100.0;
  }
  s.bias[0] = A::value(n.bias_rdot()) * 100.0;
  s.bias[1] = A::value(n.bias_angle(0));
  s.bias[2] = A::value(n.bias_angle(1));
  return s;
}

// W in SI: W_s's rows times their groups' scales.
template <class A>
M9<Ref> root_si(const WordNavigator<A>& n) {
  M9<Ref> w;
  for (int a = 0; a < 9; ++a)
    for (int c = 0; c < 9; ++c) w(a, c) = A::value(n.root_scaled()(a, c)) * std::ldexp(1.0, n.scales().state(a)) * si_factor(a);
  return w;
}

template <class A>
M9<Ref> covariance_si(const WordNavigator<A>& n) {
  const M9<Ref> w = root_si(n);
  M9<Ref> e;
  for (int a = 0; a < 9; ++a)
    for (int c = 0; c < 9; ++c) {
      double s = 0;
      for (int k = 0; k < 9; ++k) s += w(a, k) * w(c, k);
      e(a, c) = s;
    }
  return e;
}

}  // namespace lgc::rendezvous::word
