#pragma once
// The X matrix of the SVC logic on the LGC's words (R-446 7.2.3, Figs. 7.5, 7.11), written once
// over the arithmetic policy. X is the covariance of the LEM's true position and velocity
// deviations from the original reference trajectory, X_0 = (E_LEM)_0; it is extrapolated
//   X' = Phi X Phi^T                                                              (Fig. 7.11)
// between mark times and changed only by a velocity correction:
//   X = (I + J B)(X' - E'_LEM)(I + J B)^T + E'_LEM,  J = [0; I], B = [C* -I]          (Fig. 7.11)
// (the printed figure has no transpose on the right-hand factor; svc.hpp says why it is needed).
//
// Extrapolation without forming Phi: X is symmetric, so Phi X Phi^T = Phi (Phi X)^T. The six
// columns of X are integrated as deviation vectors (word_extrapolation.hpp's `extrapolate`, the
// machinery of P20's W) to give M = Phi X; M is transposed and its columns integrated again over
// the same interval from the same state to give Phi M^T = X'. The result is then made exactly
// symmetric by averaging it with its transpose (the two passes round differently).
//
// Scales (the choice and why):
// - X is held as a 6x6 of B0 words and two group exponents, like W's Scales:
//   X(a, b) = x(a, b) 2^(e_a + e_b), e = pos (m) for a < 3, vel (m/cs) otherwise. The deviations
//   run over km and m/s and grow along the arc, and X_vv changes by orders at a correction, so
//   no fixed scale fits: after each operation each group is NORMed so that its largest diagonal
//   element lies in [1/64, 1/16). Then every element is below 1/16 (Cauchy-Schwarz), and the
//   two passes over a mark interval (<= 60 s) can grow a column by (1 + 60 s sigma_v / sigma_p)
//   each, at most 2.5 each with the units below: 1/16 x 2.5^2 < 1/2 stays in B0.
// - The integration needs tau = h 2^(ev - ep) < 1 and sigma = (mu / R^3) h 2^(ep - ev) < 1
//   (w_step, h <= 30 s): 12 <= ep - ev <= 21. When X's own exponents fall outside (sigma_p /
//   sigma_v below 41 s or above 6 hours, not met in the midcourse) the rows of the smaller group
//   are shifted right into the integration's units first.
// - E_LEM comes from W (E = W W^T) through `WRows`: W's position and velocity rows NORMed per
//   group (largest in [1/4, 1/2)), so E's blocks are sums of nine products below 1/4: B2 (no
//   overflow for any W), with 24 significant bits for the largest.
#include <cstdint>

#include "lgc/rendezvous/word_cstar.hpp"
#include "lgc/rendezvous/word_extrapolation.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_ops.hpp"

namespace lgc::rendezvous::word {

template <class A>
using XWords = typename A::template Mat<6, 6, 0>;

template <class A>
struct XMat {
  XWords<A> x{};
  int pos = 0, vel = 0;  // X(a, b) = x(a, b) 2^(e(a) + e(b)): m, m/cs
  int e(int a) const { return a < 3 ? pos : vel; }
};

// W's state rows (E_LEM = W W^T's upper 6x6) NORMed per group: W(a, c) = w(a, c) 2^e(a).
template <class A>
struct WRows {
  typename A::template Mat<6, 9, 0> w{};
  int pos = 0, vel = 0;
  int e(int a) const { return a < 3 ? pos : vel; }
};

namespace detail {
inline int floor_half(int n) { return n >= 0 ? n / 2 : -((1 - n) / 2); }
}  // namespace detail

template <class A>
WRows<A> w_rows(const WsMat<A>& ws, const Scales& sc) {
  WRows<A> out;
  for (int g = 0; g < 2; ++g) {
    int top = -127;
    for (int a = 3 * g; a < 3 * g + 3; ++a)
      for (int c = 0; c < 9; ++c) {
        const int l = order(ws(a, c));
        if (l > top) top = l;
      }
    const int k = top == -127 ? 0 : -1 - top;  // rows times 2^k: largest in [1/4, 1/2)
    for (int a = 3 * g; a < 3 * g + 3; ++a)
      for (int c = 0; c < 9; ++c) out.w(a, c) = shifted<0>(ws(a, c), k);
    (g == 0 ? out.pos : out.vel) = (g == 0 ? sc.pos : sc.vel) - k;
  }
  return out;
}

// One element of E_LEM, (W W^T)(a, b) = e 2^(e(a) + e(b)) of the WRows: B2.
template <class A>
typename A::template Q<2> e_element(const WRows<A>& w, int a, int b) {
  typename A::template Q<2> s{};
  for (int c = 0; c < 9; ++c) s = s + fx::rescale<2>(w.w(a, c) * w.w(b, c));
  return s;
}

// Each group's largest diagonal element into [1/64, 1/16): its rows and columns shifted by g,
// its exponent less g.
template <class A>
void normalize(XMat<A>& m) {
  for (int grp = 0; grp < 2; ++grp) {
    int top = -127;
    for (int a = 3 * grp; a < 3 * grp + 3; ++a) {
      const int l = order(m.x(a, a));
      if (l > top) top = l;
    }
    if (top == -127) continue;
    const int g = detail::floor_half(-4 - top);  // the diagonal's order moves by 2g into {-5, -4}
    if (g == 0) continue;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        const int s = (a / 3 == grp ? g : 0) + (b / 3 == grp ? g : 0);
        if (s != 0) m.x(a, b) = shifted<0>(m.x(a, b), s);
      }
    (grp == 0 ? m.pos : m.vel) -= g;
  }
}

// X_0 = (E_LEM)_0 from the navigator's W_0 (7.2.3).
template <class A>
XMat<A> x_from_w(const WsMat<A>& ws, const Scales& sc) {
  const WRows<A> w = w_rows<A>(ws, sc);
  XMat<A> m;
  m.pos = w.pos + 1;  // B2 sums into B0: a factor 2 on each side
  m.vel = w.vel + 1;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) m.x(a, b) = shifted<0>(e_element<A>(w, a, b), -2);
  normalize<A>(m);
  return m;
}

namespace detail {
// X' over dt_cs along (r, v), which are carried to the interval's end (the first pass's state).
template <class A>
void extrapolate_x_carry(XMat<A>& m, Pos<A>& r, Vel<A>& v, std::int32_t dt_cs, Mu<A> mu);
}  // namespace detail

// X' = Phi X Phi^T over dt_cs (0 < dt_cs, a mark interval) along the estimated state (r, v),
// which is not changed (the navigator carries it).
template <class A>
void extrapolate_x(XMat<A>& m, const Pos<A>& r, const Vel<A>& v, std::int32_t dt_cs, Mu<A> mu) {
  Pos<A> r1 = r;
  Vel<A> v1 = v;
  detail::extrapolate_x_carry<A>(m, r1, v1, dt_cs, mu);
}

// X' over any interval (mark cycles skipped while a correction held the attitude): in pieces of
// at most one mark interval (60 s), so that the two passes' growth stays inside B0 (the header's
// 2.5 each), NORMed after each; (r, v) are carried along to the end.
inline constexpr std::int32_t kMaxXIntervalCs = 6000;
template <class A>
void extrapolate_x_over(XMat<A>& m, Pos<A>& r, Vel<A>& v, std::int32_t dt_cs, Mu<A> mu) {
  while (dt_cs > 0) {
    const std::int32_t n = (dt_cs + kMaxXIntervalCs - 1) / kMaxXIntervalCs;
    const std::int32_t h = dt_cs / n;
    detail::extrapolate_x_carry<A>(m, r, v, h, mu);
    dt_cs -= h;
  }
}

template <class A>
void detail::extrapolate_x_carry(XMat<A>& m, Pos<A>& r, Vel<A>& v, std::int32_t dt_cs, Mu<A> mu) {
  normalize<A>(m);
  // The integration's units (header): 12 <= ep - ev <= 21; a group moved to a larger exponent is
  // shifted right in the rows it owns (the columns' scale is free: the equations are linear).
  int ep = m.pos, ev = m.vel;
  if (ep - ev < 12) ep = ev + 12;
  if (ep - ev > 21) ev = ep - 21;
  const int sp = m.pos - ep, sv = m.vel - ev;  // row shifts (<= 0)
  WsMat<A> w{};
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) w(a, b) = shifted<0>(m.x(a, b), a < 3 ? sp : sv);
  const Pos<A> r0 = r;
  const Vel<A> v0 = v;
  extrapolate<A>(r, v, w, dt_cs, mu, ep, ev, 6);  // M = Phi X: rows in (ep, ev), columns in X's
  WsMat<A> wt{};
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) wt(a, b) = shifted<0>(w(b, a), a < 3 ? sp : sv);  // M^T, rows into (ep, ev)
  Pos<A> r1 = r0;
  Vel<A> v1 = v0;
  extrapolate<A>(r1, v1, wt, dt_cs, mu, ep, ev, 6);  // X' = Phi M^T, rows and columns in (ep, ev)
  const auto half = A::template q<0>(0.5);
  for (int a = 0; a < 6; ++a) {
    m.x(a, a) = wt(a, a);
    for (int b = a + 1; b < 6; ++b) {
      const auto s = fx::rescale<0>(half * (wt(a, b) + wt(b, a)));
      m.x(a, b) = s;
      m.x(b, a) = s;
    }
  }
  m.pos = ep;
  m.vel = ev;
  normalize<A>(m);
}

// X after a velocity correction (Fig. 7.11): with I + J B = [I 0; C* 0] and Y = X' - E',
//   X_rr = X'_rr (a correction does not move the position),
//   X_vr = C* Y_rr + E_vr,  X_vv = C* Y_rr C*^T + E_vv.
// w: the navigator's W at the correction (E'), cs: C* at that time.
template <class A>
void update_x_after_correction(XMat<A>& m, const WsMat<A>& ws, const Scales& sc, const CStar<A>& cs) {
  using fx::rescale;
  normalize<A>(m);
  const WRows<A> w = w_rows<A>(ws, sc);
  // Y_rr in X's position units (B0: E_rr <= X_rr, so |Y_rr| < 1/16 + 1/16).
  typename A::template Mat<3, 3, 0> y;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) y(a, b) = m.x(a, b) - shifted<0>(e_element<A>(w, a, b), 2 * (w.pos - m.pos));
  // Z = Cm Y (|Cm| < 1/2, |Y| < 1/8: |Z| < 3/16) and Cm Y Cm^T (< 9/32), in units
  // 2^(ec + xp) 2^xp and 2^(2 (ec + xp)).
  typename A::template Mat<3, 3, 0> z, zz;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      typename A::template Q<0> s{};
      for (int k = 0; k < 3; ++k) s = s + rescale<0>(cs.m(a, k) * y(k, b));
      z(a, b) = s;
    }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      typename A::template Q<0> s{};
      for (int k = 0; k < 3; ++k) s = s + rescale<0>(z(a, k) * cs.m(b, k));
      zz(a, b) = s;
    }
  // The new velocity exponent from the two terms' sizes (NORM of their diagonals): the smallest
  // xv that puts each diagonal term at or below 1/16 (order -4), so that the terms keep their
  // bits and their sum stays below 1/8; the cross terms are then below 1/16 each
  // (Cauchy-Schwarz: |C* Y|_ab^2 <= (C* Y C*^T)_aa Y_bb, |E_vr|_ab^2 <= E_vv,aa E_rr,bb, with
  // Y_rr and E_rr at most X'_rr's 1/16).
  const int u = cs.exp + m.pos;
  typename A::template Q<2> evv[3];
  int lz = -127, le = -127;
  for (int a = 0; a < 3; ++a) {
    evv[a] = e_element<A>(w, 3 + a, 3 + a);
    const int l1 = order(zz(a, a)), l2 = order(evv[a]);
    if (l1 > lz) lz = l1;
    if (l2 > le) le = l2;
  }
  auto ceil_half = [](int n) { return n >= 0 ? (n + 1) / 2 : -((-n) / 2); };
  int xv = ceil_half(lz + 2 * u + 4);
  if (le != -127 && ceil_half(le + 2 * w.vel + 4) > xv) xv = ceil_half(le + 2 * w.vel + 4);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const auto vr = shifted<0>(z(a, b), u - xv) + shifted<0>(e_element<A>(w, 3 + a, b), w.vel + w.pos - xv - m.pos);
      m.x(3 + a, b) = vr;
      m.x(b, 3 + a) = vr;
      m.x(3 + a, 3 + b) = shifted<0>(zz(a, b), 2 * (u - xv)) + shifted<0>(e_element<A>(w, 3 + a, 3 + b), 2 * (w.vel - xv));
    }
  m.vel = xv;
  normalize<A>(m);
}

}  // namespace lgc::rendezvous::word
