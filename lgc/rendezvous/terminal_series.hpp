#pragma once
// The two functions of the rocket equation the terminal thrust periods need, as truncated series
// on the flight arithmetic (the LGC had no EXP or LOG; the arguments are small: |dV| / v_e is
// below 0.03 for every terminal correction, T / tau below 0.03 for every thrust period).
//   one_minus_exp_neg(x) = 1 - e^-x                 (Eq. 6.40's form of T_go, the mass decrement)
//   thrust_path_factor(x) = [(1 - x) ln(1 - x) + x] / x^2 = sum_{n>=2} x^(n-2) / (n (n - 1))
//                                                   (Eq. B.10's double integral of a_T over T,
//                                                    v_e tau x^2 h(x) = a_T T^2 h(x))
// 1 - e^-x to x^9 (truncation x^10 / 10!: below 2^-28 for x <= 1/4), h(x) to x^7 (truncation
// about x^8 / 90: below 2^-28 for x <= 1/16), so that on those ranges the flight instance's
// error is its rounding alone (tests/lgc/test_rndz_term_words.cpp).
#include "lgc/fixed/arith.hpp"

namespace lgc::rendezvous::terminal {

template <class A>
typename A::template Q<0> one_minus_exp_neg(typename A::template Q<0> x) {
  namespace fx = lgc::fixed;
  // Horner, x (1 - x/2 (1 - x/3 (... (1 - x/9)))), every partial sum at B1.
  using Q1 = typename A::template Q<1>;
  const Q1 one = A::template q<1>(1.0);
  Q1 s = one;
  for (int k = 9; k >= 2; --k) s = one - fx::rescale<1>(fx::rescale<0>(x * A::template q<0>(1.0 / k)) * s);
  return fx::rescale<0>(x * s);
}

template <class A>
typename A::template Q<0> thrust_path_factor(typename A::template Q<0> x) {
  namespace fx = lgc::fixed;
  // Horner on the coefficients 1/(n (n-1)), n = 9 .. 2.
  using Q0 = typename A::template Q<0>;
  Q0 s = A::template q<0>(1.0 / 72.0);
  for (int n = 8; n >= 2; --n) s = A::template q<0>(1.0 / (n * (n - 1))) + fx::rescale<0>(x * s);
  return s;
}

}  // namespace lgc::rendezvous::terminal
