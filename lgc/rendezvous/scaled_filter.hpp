#pragma once
// The square-root (W) covariance arithmetic of filter.hpp on a dimensionless, power-of-two scaled
// state, written once over the arithmetic policy so that it runs in the LGC's fixed point
// (FlightArith) and in double (RefArith).
//
// Scaling: each state component x_i is held as x_i / S_i (S_i a power of two: position, velocity,
// each bias slot), each measurement as q / S_q. Then W_s = D^-1 W (D = diag S_i), the scaled
// b-vector is b_s,i = b_i S_i / S_q, alpha_s^2 = alpha^2 / S_q^2, P_s = D^-1 P D, and
// b_s . x_s = (b . x) / S_q: the update algebra of filter.hpp is unchanged. The scales are chosen
// (ScaledNavScales) so that every W_s element, z, s = z.z + alpha_s^2 and P_s - fit their fixed-point
// ranges over a rendezvous: W_s and z in B0 (|x| < 1), P_s in B1, the weighting vector in B4.
// The weighting vector needs B4: an angle mark's scaled residual sd (~7e-3 after a few marks) is
// far below the scaled position sd (~0.1), and the scaled gain reached 6.7 on the test
// trajectory (tests/lgc/test_rndz_flight.cpp).
//
// Flight element types: W_s, b_s, z, s, alpha_s^2, residual: Q<0>; P_s: Q<1>; weighting vector
// w_s and the deviation estimate dx_s: Q<4>.
#include "lgc/rendezvous/nav_types.hpp"
#include "lgc/rendezvous/word_ops.hpp"

namespace lgc::rendezvous {

namespace detail {
// x * 2^n for a run-time n >= 0: the SL by a computed count (NORM) that interpretive code used
// before a DDV, so that a small divisor keeps all its bits.
template <int B, class D>
inline fx::Q<B, D> shift_left(fx::Q<B, D> x, int n) {
  return {fx::sl(x.x, n)};
}

// s = s_n 2^-k with s_n in [1/2, 1): the normalization count k (s > 0).
template <class A, class T>
inline int norm_count(T s) {
  const auto half = A::template q<0>(0.5);
  int k = 0;
  while (s < half && k < 27) {
    s = shift_left(s, 1);
    ++k;
  }
  return k;
}
}  // namespace detail

template <class A>
using WsMat = typename A::template Mat<9, 9, 0>;
template <class A>
using WsVec = typename A::template Mat<9, 1, 0>;
template <class A>
using GainVec = typename A::template Mat<9, 1, 4>;
template <class A>
using PsMat = typename A::template Mat<9, 9, 1>;

// W_s' = P_s W_s (the square root of P E P^T, R-446 Fig. 7.11).
template <class A>
void extrapolate_w_scaled(WsMat<A>& w, const PsMat<A>& p) {
  const auto pw = fx::mxm(p, w);  // B1
  for (int a = 0; a < 9; ++a)
    for (int c = 0; c < 9; ++c) w(a, c) = fx::rescale<0>(pw(a, c));
}

template <class A>
struct ScaledMark {
  GainVec<A> dx{};  // w_s * residual_s: the deviation estimate in scaled units (B4)
  GainVec<A> w{};   // weighting vector (R-446 Fig. 7.7), scaled (B4)
  typename A::template Q<0> s{};  // b^T E' b + alpha^2, scaled
};

// One mark: z = W'^T b, s = z.z + alpha^2, w = W' z / s, W = W' - gamma w z^T,
// gamma = 1 / (1 + sqrt(alpha^2 / s)) (filter.hpp; E = (I - w b^T) E' of R-446 Fig. 7.11).
template <class A>
ScaledMark<A> incorporate_w_scaled(WsMat<A>& w, const WsVec<A>& b, typename A::template Q<0> alpha2,
                                   typename A::template Q<0> residual) {
  ScaledMark<A> m;
  const WsVec<A> z = fx::mxm(fx::transpose(w), b);
  m.s = fx::mxm(fx::transpose(z), z)(0, 0) + alpha2;
  const WsVec<A> wz = fx::mxm(w, z);
  // s is small once the filter has converged (~1e-5 .. 1e-4 scaled): normalize it before the
  // divisions, or DDV keeps only the divisor's few significant bits. Both dividends get the same
  // shift: |w_s s_n| < 16 and alpha^2 2^k <= s_n < 1.
  const int k = detail::norm_count<A>(m.s);
  const auto s_n = detail::shift_left(m.s, k);
  for (int a = 0; a < 9; ++a) m.w(a, 0) = detail::shift_left(fx::rescale<4>(wz(a, 0)), k) / s_n;  // B4
  const auto t = fx::sqrt(detail::shift_left(alpha2, k) / s_n);  // B0, alpha^2 < s
  const auto one = A::template q<1>(1.0);                          // B1
  const auto gamma = one / (one + fx::rescale<1>(t));              // B0, in (1/2, 1]
  for (int a = 0; a < 9; ++a) {
    const auto gw = gamma * m.w(a, 0);  // B4
    for (int c = 0; c < 9; ++c) w(a, c) = w(a, c) - fx::rescale<0>(gw * z(c, 0));
    m.dx(a, 0) = m.w(a, 0) * residual;  // B4
  }
  return m;
}

}  // namespace lgc::rendezvous
