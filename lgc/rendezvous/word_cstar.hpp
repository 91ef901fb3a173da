#pragma once
// C* on the LGC's words (R-446 7.2.4.1, Fig. 7.13), written once over the arithmetic policy:
// the partials of the velocity required to reach the fixed aim point at T_A with respect to the
// present position, along the original reference trajectory. With the forward transition matrix
// Phi(T_A, t) of that trajectory (svc.hpp derives it)
//   C* = -Phi_rv^-1 Phi_rr.
// Phi is not formed as a 6x6 product: its six columns are integrated as deviation vectors along
// the reference state from t to T_A by word_extrapolation.hpp's `extrapolate` (the state by
// Average-G in half steps, the columns by RK4 under the gravity gradient at the half steps'
// ends, steps of at most 30 s), the same machinery P20's W goes through between marks; only
// the position rows of the six columns are kept: Phi_rr (columns 0-2) and Phi_rv (columns 3-5).
//
// Scales (the choice and why):
// - The time to T_A is a count of centiseconds (T_A - TIME), at most 2^20 cs (10,486 s).
// - The columns start at 2^-6 (B0) in the rows they perturb, and the integration's position and
//   velocity units differ by 2^d cs: position rows in 2^d m when velocity rows are in 1 m/cs.
//   Only d enters the integration (tau = h 2^-d, sigma = (mu / R^3) h 2^d; w_step). d is chosen
//   from NORM of the time to go T: 2^d in (T/4, T/2] (and 2^d above the 30 s step, so that
//   tau < 1). Then over an arc of up to half an orbit (the midcourse's: 100 to 3000 s of the
//   7,000 s orbit) the columns stay in B0 with room: |Phi_rr| <= 6 (omega T - sin omega T) + 1
//   < 13, |Phi_rv| / 2^d < 4 |Phi_rv| / T < 9 (|Phi_rv| <= 2.2 T at omega T = 2.6),
//   |Phi_vr| 2^d < |Phi_vr| T / 2 < 15 (6 omega T (1 - cos omega T) = 29 at 2.6 rad),
//   |Phi_vv| < 8: all times 2^-6 below 1/4. A column started at 2^-6 keeps 22 significant bits.
// - C* is a mantissa matrix (B0) and an exponent: C* [(m/cs) per m = 1/cs] = m 2^exp, the
//   largest |m| in [1/8, 1/2). Its size runs from 1e-6 / cs (T_A - t = 3000 s) to 1e-4 / cs
//   (100 s), so it cannot sit on one fixed scale without losing 7 bits at one end.
// - The 3x3 inverse: Phi_rv's block (the columns' position rows) NORMed to a largest element in
//   [1/4, 1/2) before its cofactors (each below 1/2) and determinant (below 3/4), the
//   determinant NORMed to [1/2, 1), the product adj(Phi_rv) Phi_rr NORMed to [1/8, 1/4), so the
//   nine DDVs (|dividend| < |divisor|) give [1/8, 1/2) without a shift after them.
// A singular Phi_rv (the transfer angle at 180 deg, the band of 7.2.4.1) gives `ok = false`.
#include <cstdint>

#include "lgc/rendezvous/word_extrapolation.hpp"
#include "lgc/rendezvous/word_ops.hpp"

namespace lgc::rendezvous::word {

template <class A>
using Mant3 = typename A::template Mat<3, 3, 0>;  // a 3x3 of B0 mantissas

// C* [1/cs] = m 2^exp (m/cs of required velocity per m of position deviation).
template <class A>
struct CStar {
  Mant3<A> m{};
  int exp = 0;
  bool ok = false;
};

inline constexpr int kPhiColumnOrder = -6;  // the deviation columns start at 2^-6
inline constexpr std::int32_t kMaxTimeToGoCs = (1 << 20) - 1;

namespace detail {
template <class T, int R, int C>
int order_of(const fx::Mat<T, R, C>& m) {
  int l = order(m(0, 0));
  for (int a = 0; a < R; ++a)
    for (int b = 0; b < C; ++b) {
      const int lb = order(m(a, b));
      if (lb > l) l = lb;
    }
  return l;
}
template <class T, int R, int C>
fx::Mat<T, R, C> shifted_all(const fx::Mat<T, R, C>& m, int s) {
  fx::Mat<T, R, C> r;
  for (int a = 0; a < R; ++a)
    for (int b = 0; b < C; ++b) r(a, b) = shifted<0>(m(a, b), s);
  return r;
}
}  // namespace detail

// The integration's unit ratio d (2^d cs between the position and velocity rows' units) for a
// time to go of t_go_cs (see the header).
template <class A>
int phi_unit_order(std::int32_t t_go_cs) {
  const int lt = order(count_word<A, 20, dim::Cs>(t_go_cs));
  const int lh = order(count_word<A, 20, dim::Cs>(t_go_cs < kMaxStepCs ? t_go_cs : kMaxStepCs));
  return lt - 2 > lh ? lt - 2 : lh;
}

// The position rows of Phi(T_A, t)'s columns times c0 = 2^-6: rr = Phi_rr c0 (columns 0-2,
// position deviations), rv = Phi_rv 2^-d c0 (columns 3-5, velocity deviations), d the unit ratio.
template <class A>
struct PhiColumns {
  Mant3<A> rr{}, rv{};
  int d = 0;
};

// Phi's columns from the original reference state (r_ref, v_ref) at t to T_A, 0 < t_go_cs <=
// kMaxTimeToGoCs: six deviation vectors through word_extrapolation.hpp's `extrapolate`.
template <class A>
PhiColumns<A> phi_columns(const Pos<A>& r_ref, const Vel<A>& v_ref, std::int32_t t_go_cs, Mu<A> mu) {
  PhiColumns<A> out;
  out.d = phi_unit_order<A>(t_go_cs);
  WsMat<A> w{};
  const auto c0 = shifted<0>(A::template q<0>(0.5), kPhiColumnOrder + 1);
  for (int c = 0; c < 6; ++c) w(c, c) = c0;
  Pos<A> r = r_ref;
  Vel<A> v = v_ref;
  extrapolate<A>(r, v, w, t_go_cs, mu, out.d, 0, 6);  // the columns c0 Phi e_c, in (2^d m, m/cs)
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      out.rr(a, b) = w(a, b);
      out.rv(a, b) = w(a, 3 + b);
    }
  return out;
}

// C* = -Phi_rv^-1 Phi_rr from the columns (the 3x3 inverse by cofactors, NORMed as the header
// says).
template <class A>
CStar<A> c_star_from_columns(const PhiColumns<A>& pc) {
  using fx::rescale;
  CStar<A> out;
  const int d = pc.d;
  const Mant3<A>& p = pc.rr;
  const Mant3<A>& q = pc.rv;
  // Q NORMed: largest in [1/4, 1/2), Q_n = Q 2^kq.
  const int lq = detail::order_of(q);
  if (lq == -127) return out;
  const int kq = -1 - lq;
  const Mant3<A> qn = detail::shifted_all(q, kq);
  Mant3<A> adj;  // the cofactors, transposed
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      adj(i, j) = rescale<0>(qn(i1, j1) * qn(i2, j2) - qn(i1, j2) * qn(i2, j1));
    }
  typename A::template Q<0> det{};
  for (int k = 0; k < 3; ++k) det = det + rescale<0>(qn(0, k) * adj(k, 0));
  const int ld = order(det);
  if (ld == -127) return out;
  const int kd = -ld;  // det_n = det 2^kd in [1/2, 1)
  const auto det_n = shifted<0>(det, kd);
  Mant3<A> n;  // adj(Q_n) P
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      typename A::template Q<0> s{};
      for (int k = 0; k < 3; ++k) s = s + rescale<0>(adj(a, k) * p(k, b));
      n(a, b) = s;
    }
  const int ln = detail::order_of(n);
  if (ln == -127) return out;
  const int kn = -2 - ln;  // N_n = N 2^kn, largest in [1/8, 1/4)
  const Mant3<A> nn = detail::shifted_all(n, kn);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) out.m(a, b) = -(nn(a, b) / det_n);  // DDV: |N_n| < 1/4 < |det_n|
  // Phi_rv = Q 2^d / c0, Phi_rr = P / c0: Phi_rv^-1 Phi_rr = 2^-d Q^-1 P = 2^(kq + kd - kn - d) N_n / det_n.
  out.exp = kq + kd - kn - d;
  out.ok = true;
  return out;
}

// C* at t from the original reference state at t and the time to T_A (Fig. 7.13).
template <class A>
CStar<A> c_star(const Pos<A>& r_ref, const Vel<A>& v_ref, std::int32_t t_go_cs, Mu<A> mu) {
  return c_star_from_columns<A>(phi_columns<A>(r_ref, v_ref, t_go_cs, mu));
}

// ---- C* carried from mark time to mark time (the adjoint) ------------------------------------
// `c_star` integrates six columns over the whole time to go: 7.2 million MCT (85 s of the LGC)
// at T_A - t = 3000 s, more than a mark cycle. C* needs only Phi(T_A, t)'s position rows, and as
// t advances those rows obey the adjoint equation: with Psi(t) = Phi(T_A, t),
// Psi(t) Phi(t, t0) = Phi(T_A, t0) gives Psi' = -Psi F, F = [0 I; G 0], so a row
// psi = [psi_r psi_v] has psi_r' = -psi_v G, psi_v' = -psi_r. The column (p; q) =
// (psi_v^T; -psi_r^T) then obeys p' = q, q' = G p (G is symmetric): the deviation equations
// themselves, so word_extrapolation.hpp's `extrapolate` carries the three rows forward over a
// mark interval as three deviation columns along the reference state, exactly (no inverse of a
// transition matrix is formed). In the column's scaled units p = Phi_rv row 2^-d (as
// PhiColumns::rv), q = -Phi_rr row (as -PhiColumns::rr), ep - ev = d; each column may carry its
// own factor (C* = -(L Phi_rv)^-1 (L Phi_rr) for any diagonal L), so each is NORMed to a largest
// element in [1/8, 1/4) after an interval (a column grows by less than 2 over 60 s), and the
// p rows follow d as the time to go shrinks (shifted left by the change: p's size falls as T).
template <class A>
struct CStarRows {
  WsMat<A> w{};  // columns 0-2: (Phi_rv row i 2^-d; -Phi_rr row i) times a factor of the column
  int d = 0;
  std::int32_t t_go_cs = 0;
};

// The rows at t from Phi's columns at t (c_star's integration, once: at P20's start, or loaded).
template <class A>
CStarRows<A> c_star_rows(const PhiColumns<A>& pc, std::int32_t t_go_cs) {
  CStarRows<A> cr;
  cr.d = pc.d;
  cr.t_go_cs = t_go_cs;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      cr.w(c, i) = pc.rv(i, c);
      cr.w(3 + c, i) = -pc.rr(i, c);
    }
  return cr;
}

// The rows from t to t + dt_cs (dt_cs < t_go_cs), along the original reference state
// (r_ref, v_ref) at t.
template <class A>
void advance(CStarRows<A>& cr, const Pos<A>& r_ref, const Vel<A>& v_ref, std::int32_t dt_cs, Mu<A> mu) {
  Pos<A> r = r_ref;
  Vel<A> v = v_ref;
  extrapolate<A>(r, v, cr.w, dt_cs, mu, cr.d, 0, 3);  // the three rows' vectors
  cr.t_go_cs -= dt_cs;
  if (cr.t_go_cs <= 0) return;  // at or past T_A: no C* (the caller stops before)
  const int d = phi_unit_order<A>(cr.t_go_cs);
  for (int i = 0; i < 3; ++i) {
    if (d != cr.d)
      for (int c = 0; c < 3; ++c) cr.w(c, i) = shifted<0>(cr.w(c, i), cr.d - d);
    int top = -127;
    for (int a = 0; a < 6; ++a) {
      const int l = order(cr.w(a, i));
      if (l > top) top = l;
    }
    const int k = top == -127 ? 0 : -2 - top;
    if (k != 0)
      for (int a = 0; a < 6; ++a) cr.w(a, i) = shifted<0>(cr.w(a, i), k);
  }
  cr.d = d;
}

// The rows seeded again from the direct integration (c_star's) once the time to go first falls to
// reseed_cs or below: an error carried from the first seed grows as T0 / T toward T_A (above),
// one made at T_r only as T_r / T. At 600 s to go the direct integration is 1.5M MCT, once.
// Returns whether it seeded.
template <class A>
bool reseed(CStarRows<A>& cr, bool& done, std::int32_t reseed_cs, const Pos<A>& r_ref, const Vel<A>& v_ref, Mu<A> mu) {
  if (done || cr.t_go_cs > reseed_cs || cr.t_go_cs <= 0) return false;
  cr = c_star_rows<A>(phi_columns<A>(r_ref, v_ref, cr.t_go_cs, mu), cr.t_go_cs);
  done = true;
  return true;
}

template <class A>
PhiColumns<A> columns(const CStarRows<A>& cr) {
  PhiColumns<A> pc;
  pc.d = cr.d;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      pc.rv(i, c) = cr.w(c, i);
      pc.rr(i, c) = -cr.w(3 + c, i);
    }
  return pc;
}

}  // namespace lgc::rendezvous::word
