#pragma once
// Extrapolation of P20's estimate and of W between marks on the LGC's words (R-446 Figs. 7.9,
// 7.11), written once over the arithmetic policy.
//
// The state goes by Average-G (SERVICER's integrator, as the LGC carries its state):
//   r1 = r + v h + g0 h^2 / 2,  v1 = v + (g0 + g1) h / 2,  g = -mu r / R^3.
// In P20 this state only places the gravity gradient along the interval: at each mark the
// estimate is SERVICER's state carried to the mark (P20Common::lem_words). Half steps of 15 s
// leave it metres from the conic over a minute, which moves G by 1e-5 of itself and W by less
// than its LSB.
// W is not multiplied by a transition matrix: its columns are integrated as deviation vectors of
// the state (dp/dt = dv, dv/dt = G dp, G = mu / R^5 (3 R R^T - R^2 I), R-446 7.2.3), as
// Luminary integrated its W matrix alongside the state vector. For a column (p, v) in the
// navigator's scaled units (position 2^ep m, velocity 2^ev m/cs) the equations are
//   p' = tau v,  v' = sigma a,  a = 3 u (u . p) - p,
//   tau = h 2^(ev - ep),  sigma = (mu / R^3) h 2^(ep - ev)   (per step h),
// with u the unit position, and one RK4 step takes them over h with G at the step's start,
// middle and end (the state's half steps). W' = P W with P = diag(Phi, I) (Fig. 7.11) is what
// this computes, Phi never formed; the bias rows of W do not move (Phi_BIAS = I). Steps of at
// most 30 s (kMaxStepCs: two per 60 s mark interval) keep the truncation below W's LSB
// (tests/lgc/test_rndz_words.cpp, against the RK4 Phi of transition.hpp in double).
//
// Scales: a W step B12 cs, a state half step B11 cs; mu / R^3 as a B2 mantissa and an exponent
// (R normalised first, so R^3 keeps its bits); g B-11 m/cs^2 (|g| < 4.9e-4 m/cs^2: R > 1000 km
// at the Moon); a column's a B1, its increments B0.
#include <cstdint>

#include "lgc/fixed/arith.hpp"
#include "lgc/guidance/scaled_ops.hpp"
#include "lgc/orbit/units.hpp"
#include "lgc/rendezvous/scaled_filter.hpp"
#include "lgc/rendezvous/word_geometry.hpp"
#include "lgc/rendezvous/word_ops.hpp"

namespace lgc::rendezvous::word {

inline constexpr std::int32_t kMaxStepCs = 3000;

template <class A>
using Mu = typename A::template Q<30, lgc::orbit::MuDim>;  // B30 m^3/cs^2
template <class A>
using Accel = typename A::template V<-11, dim::MPerCs2>;  // B-11 m/cs^2
template <class A>
using StepTime = typename A::template Q<12, dim::Cs>;  // B12 cs (a W step, <= 30 s)
template <class A>
using HalfStep = typename A::template Q<11, dim::Cs>;  // B11 cs (a state step, <= 20.48 s)

// mu / R^3 = q 2^exp [1/cs^2], and the unit position, at r.
template <class A>
struct Gravity {
  typename A::template Q<2> q{};
  int exp = 0;
  Unit<A> u{};
  Accel<A> g{};  // -mu r / R^3
};

template <class A>
Gravity<A> gravity(const Pos<A>& r, Mu<A> mu) {
  using fx::rescale;
  Gravity<A> out;
  const auto range = fx::abval(r);
  const int l = order(range);
  const auto rn = shifted<0>(range, -l);            // [1/2, 1)
  const auto rn3 = rescale<0>(rn * rn) * rn;        // [1/8, 1)
  out.q = guidance::div<2>(shifted<0>(mu, -30), rn3);  // mu's fraction over Rn^3: < 3.7 (lunar mu)
  out.exp = 30 - 3 * l;
  out.u = fx::unit(r);
  for (int c = 0; c < 3; ++c) out.g[c] = -shifted<-11, dim::MPerCs2>(r[c] * out.q, out.exp);
  return out;
}

// One Average-G step of the state, h > 0.
template <class A>
void state_step(Pos<A>& r, Vel<A>& v, const Accel<A>& g0, Gravity<A>& g1, HalfStep<A> h, Mu<A> mu) {
  using fx::rescale;
  for (int c = 0; c < 3; ++c)
    r[c] = r[c] + rescale<24>(v[c] * h) + shifted<24, dim::M>(g0[c] * h * h, -1);
  g1 = gravity<A>(r, mu);
  for (int c = 0; c < 3; ++c) v[c] = v[c] + shifted<7, dim::MPerCs>((g0[c] + g1.g[c]) * h, -1);
}

namespace detail {
// a = 3 u (u . p) - p for a column's position part (B1: |a| <= 2 |p|).
template <class A>
Unit<A> shape(const Unit<A>& u, const typename A::template V<0>& p) {
  using fx::rescale;
  const auto t = fx::dot(u, p);  // B1
  const Unit<A> w = rescale<1>(u * t);
  return w + w + w - rescale<1>(p);
}
template <class A>
using Col = typename A::template V<0>;
// sigma a, B0 (|sigma| < 1e-2: far below 1).
template <class A>
Col<A> kick(typename A::template Q<0> sigma, const Unit<A>& a) {
  Col<A> r;
  for (int c = 0; c < 3; ++c) r[c] = fx::rescale<0>(sigma * a[c]);
  return r;
}
template <class A>
Col<A> times(typename A::template Q<0> s, const Col<A>& x) {
  Col<A> r;
  for (int c = 0; c < 3; ++c) r[c] = s * x[c];
  return r;
}
}  // namespace detail

// W's position and velocity rows over one step by RK4 on each column, the gravity gradient at the
// step's start (g0), middle (gm) and end (g1). ep, ev: the position and velocity groups'
// exponents. Only the first `cols` columns are integrated: the others are zero and stay so (the
// deviation equations are linear), so a caller that carries fewer vectors than W's nine (the C*
// rows' three, Phi's and X's six) pays for its own.
template <class A>
void w_step(WsMat<A>& w, const Gravity<A>& g0, const Gravity<A>& gm, const Gravity<A>& g1, StepTime<A> h, int ep,
            int ev, int cols = 9) {
  using detail::Col;
  using detail::kick;
  using detail::shape;
  using detail::times;
  const auto tau = shifted<0>(h, ev - ep);
  const auto s0 = shifted<0>(g0.q * h, g0.exp + ep - ev);
  const auto sm = shifted<0>(gm.q * h, gm.exp + ep - ev);
  const auto s1 = shifted<0>(g1.q * h, g1.exp + ep - ev);
  const auto half = A::template q<0>(0.5);
  const auto sixth = A::template q<0>(1.0 / 6.0);
  for (int col = 0; col < cols; ++col) {
    const Col<A> p{{w(0, col), w(1, col), w(2, col)}}, v{{w(3, col), w(4, col), w(5, col)}};
    const Col<A> k1p = times<A>(tau, v), k1v = kick<A>(s0, shape<A>(g0.u, p));
    const Col<A> p2 = p + times<A>(half, k1p), v2 = v + times<A>(half, k1v);
    const Col<A> k2p = times<A>(tau, v2), k2v = kick<A>(sm, shape<A>(gm.u, p2));
    const Col<A> p3 = p + times<A>(half, k2p), v3 = v + times<A>(half, k2v);
    const Col<A> k3p = times<A>(tau, v3), k3v = kick<A>(sm, shape<A>(gm.u, p3));
    const Col<A> p4 = p + k3p, v4 = v + k3v;
    const Col<A> k4p = times<A>(tau, v4), k4v = kick<A>(s1, shape<A>(g1.u, p4));
    const Col<A> dp = times<A>(sixth, k1p + k2p + k2p + k3p + k3p + k4p);
    const Col<A> dv = times<A>(sixth, k1v + k2v + k2v + k3v + k3v + k4v);
    for (int c = 0; c < 3; ++c) {
      w(c, col) = p[c] + dp[c];
      w(3 + c, col) = v[c] + dv[c];
    }
  }
}

// The state and W over dt_cs >= 0 (TIME3 centiseconds) in steps of at most kMaxStepCs, the
// state in two Average-G half steps per step (its middle is RK4's middle node); W's first `cols`
// columns (w_step).
template <class A>
void extrapolate(Pos<A>& r, Vel<A>& v, WsMat<A>& w, std::int32_t dt_cs, Mu<A> mu, int ep, int ev, int cols = 9) {
  if (dt_cs <= 0) return;
  const std::int32_t n = (dt_cs + kMaxStepCs - 1) / kMaxStepCs;
  Gravity<A> g0 = gravity<A>(r, mu);
  for (std::int32_t s = 0; s < n; ++s) {
    const std::int32_t h_cs = dt_cs / n + (s < dt_cs % n ? 1 : 0);
    const std::int32_t ha = h_cs / 2, hb = h_cs - ha;
    Gravity<A> gm, g1;
    state_step<A>(r, v, g0.g, gm, count_word<A, 11, dim::Cs>(ha), mu);
    state_step<A>(r, v, gm.g, g1, count_word<A, 11, dim::Cs>(hb), mu);
    w_step<A>(w, g0, gm, g1, count_word<A, 12, dim::Cs>(h_cs), ep, ev, cols);
    g0 = g1;
  }
}

}  // namespace lgc::rendezvous::word
