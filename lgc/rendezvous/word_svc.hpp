#pragma once
// P20 decides with this on the flight navigator's W (lgc/programs/midcourse_svc.hpp, in a job
// of its own below SERVICER: docs/lgc-rendezvous.md, "The midcourse decision on the words").
//
// The SVC decision on the LGC's words (R-446 7.2.4.1, Figs. 7.12, 7.13), written once over the
// arithmetic policy:
//   B = [C* -I] (3x6),  DELU = TRACE(B E_LEM B^T),  DELV = TRACE(B (X' - E_LEM) B^T),
// and the estimated correction is applied when (DELU / DELV)^1/2 < RATIO (0.3, Fig. 7.27).
//
// On board the test is made as DELU < RATIO^2 DELV, RATIO^2 a loaded word: no square root or
// division is needed to decide (a DELV <= 0 never applies). The ratio itself is formed only for
// the downlink (one DDV and one SQRT), saturating at 127.
//
// How each trace is taken:
// - DELU from W's state rows directly: E_LEM = W W^T, so TRACE(B W W^T B^T) is the sum of the
//   squares of the 27 elements of B W (3x9); E is never formed.
// - TRACE(B X' B^T) from X's words, then DELV = TRACE(B X' B^T) - DELU (the trace is linear). The
//   subtraction loses no precision where it decides: near the threshold DELU is 0.09 DELV, so
//   TRACE(B X' B^T) is within 9 % of DELV.
//
// Scales (the choice and why): DELU is a B3 word and DELV a B1 word, each with an exponent
// (DELU = delu 2^(2 exp_u), DELV = delv 2^(2 exp_v - 3), in (m/cs)^2), because their sizes run
// over orders (DELU falls as E_LEM shrinks with the marks, DELV grows with X) and a fixed scale
// would leave one of them a few bits near the threshold.
// - B W is formed in the velocity unit 2^su, su = max(ec + wp, wv) + 1 (ec C*'s exponent, wp, wv
//   the NORMed W rows'): its terms are below 3/8 and 1/4. It is then NORMed (largest in
//   [1/4, 1/2)) before the 27 squares are summed (below 8: B3), so DELU keeps 25 bits whatever
//   E's size.
// - TRACE(B X' B^T) = sum_a G_a x G_a^T, G_a = B_a D_X 2^-s, x X's words times 8 (exact; below
//   1/2), in two passes (below, in the code): the first finds the trace's order, the second
//   shifts G so that the trace sits at order -2 or -1 on B1 (24 bits), unless G's entries would
//   reach 1 (a trace far below |B|^2 |X|: cancellation no scale removes).
// - DELV = TRACE - DELU in the trace's unit; a DELU that reaches 2 there makes DELV negative.
// - The test DELU < RATIO^2 DELV compares the two as normalized numbers: their orders (NORM
//   counts plus exponents) first, their NORMed fractions (one DSU) only when the orders agree,
//   so neither side is shifted off its bits.
// - The ratio for the downlink: q 2^j from one DDV of the NORMed words (q in [1/4, 1)), its SQRT
//   with j even; B7, saturated at 127 when DELV <= 0 or the ratio reaches 128.
// What it costs (FlightArith, counted in tests/lgc/test_rndz_svc_words.cpp): 43k MCT (0.5 s).
#include <cstdint>

#include "lgc/rendezvous/word_cstar.hpp"
#include "lgc/rendezvous/word_ops.hpp"
#include "lgc/rendezvous/word_xmatrix.hpp"

namespace lgc::rendezvous::word {

template <class A>
struct SvcWords {
  typename A::template Q<3> delu{};  // DELU = delu 2^(2 exp_u) (m/cs)^2
  typename A::template Q<1> delv{};  // DELV = delv 2^(2 exp_v - 3) (m/cs)^2
  int exp_u = 0, exp_v = 0;
  int exp_tr = 0;  // the trace's velocity unit 2^exp_tr (m/cs), for the error budget
  typename A::template Q<7> ratio{};  // (DELU / DELV)^1/2 for the downlink, saturated at 127
  bool apply = false;                 // DELU < RATIO^2 DELV
};

// ratio2: RATIO^2 (0.09), a loaded word. x_prime: X at this time (extrapolated), ws / sc: the
// navigator's W after this time's marks.
template <class A>
SvcWords<A> svc_decide(const CStar<A>& cs, const WsMat<A>& ws, const Scales& sc, const XMat<A>& x_prime,
                       typename A::template Q<0> ratio2) {
  using fx::rescale;
  SvcWords<A> d;
  const WRows<A> w = w_rows<A>(ws, sc);
  // DELU: the squares of B W, (B W)(a, c) = sum_k C*(a, k) W(k, c) - W(3 + a, c), in 2^su m/cs.
  const int su = (cs.exp + w.pos > w.vel ? cs.exp + w.pos : w.vel) + 1;
  typename A::template Mat<3, 9, 0> bw;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 9; ++c) {
      typename A::template Q<1> t{};
      for (int k = 0; k < 3; ++k) t = t + rescale<1>(cs.m(a, k) * w.w(k, c));  // < 3/8
      bw(a, c) = shifted<0>(t, cs.exp + w.pos - su) - shifted<0>(w.w(3 + a, c), w.vel - su);  // < 3/8 + 1/4
    }
  const int lb = detail::order_of(bw);
  const int kb = lb == -127 ? 0 : -1 - lb;  // NORM: the largest in [1/4, 1/2)
  typename A::template Q<3> du{};           // 27 squares below 1/4: < 8
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 9; ++c) {
      const auto b = shifted<0>(bw(a, c), kb);
      du = du + rescale<3>(b * b);
    }
  const int eu = su - kb;  // DELU = du 2^(2 eu)
  // TRACE(B X' B^T) = sum_a G_a x G_a^T with G_a = B_a D_X / 2^s (4 terms: C*'s row and the -I's
  // 2^(xv - s)), in two passes. X's words (below 1/16, diagonal >= 1/64) are taken times 8
  // (exact: SL 3) for both.
  // Pass 1 finds the trace's order with G_a at s = max(ec + xp, xv) + 1 (entries <= 1/2): the
  // partial sums of G_a x are below 4 x 1/2 x 1/2 (B1), those of the trace below 12 x 1/2 (B3).
  // Pass 2 takes G_a 2^kg, kg the larger shift that keeps every entry below 1 and puts the trace
  // below 1/2 (at order -2 or -1 when G has the room): G_a x's terms are then below 1/2, their
  // sums below 2 (B1), and so are the trace's partial sums (B1). The trace keeps 24 bits unless G
  // has no room left (a trace far below |B|^2 |X|: heavy cancellation, which no scale removes).
  const int sx = (cs.exp + x_prime.pos > x_prime.vel ? cs.exp + x_prime.pos : x_prime.vel) + 1;
  typename A::template Mat<6, 6, 0> x8;
  for (int k = 0; k < 6; ++k)
    for (int l = 0; l < 6; ++l) x8(k, l) = shifted<0>(x_prime.x(k, l), 3);
  auto g_row = [&](int a, int shift, typename A::template Q<0> (&g)[4]) {
    for (int k = 0; k < 3; ++k) g[k] = shifted<0>(cs.m(a, k), cs.exp + x_prime.pos - sx + shift);
    g[3] = -shifted<0>(A::template q<0>(0.5), x_prime.vel - sx + 1 + shift);
  };
  auto row_form = [&](int a, const typename A::template Q<0> (&g)[4]) {
    const int idx[4] = {0, 1, 2, 3 + a};
    typename A::template Q<1> q{};
    for (int l = 0; l < 4; ++l) {
      typename A::template Q<1> gx{};
      for (int k = 0; k < 4; ++k) gx = gx + rescale<1>(g[k] * x8(idx[k], idx[l]));
      q = q + gx * g[l];  // B1
    }
    return q;
  };
  typename A::template Q<3> tr1{};
  int lg = -127;  // the largest G entry's order
  for (int a = 0; a < 3; ++a) {
    typename A::template Q<0> g[4];
    g_row(a, 0, g);
    for (const auto& gk : g) {
      const int l = order(gk);
      if (l > lg) lg = l;
    }
    tr1 = tr1 + rescale<3>(row_form(a, g));
  }
  const int l1 = order(tr1);
  d.exp_u = eu;
  d.delu = du;
  if (l1 == -127) {  // no trace: DELV = -DELU
    d.ratio = A::template q<7>(127.0);
    return d;
  }
  int kg = -lg;                          // G's largest into [1/2, 1)
  const int kt = detail::floor_half(-1 - l1);  // the trace at order -2 or -1
  if (kt < kg) kg = kt;
  typename A::template Q<1> tr{};
  for (int a = 0; a < 3; ++a) {
    typename A::template Q<0> g[4];
    g_row(a, kg, g);
    tr = tr + row_form(a, g);
  }
  // TRACE = tr 2^(2 exp_v) / 8 (the x 8): the unit of DELV is 2^exp_v, exp_v = sx - kg, and DELV's
  // word carries the 1/8 as three more bits of exponent: DELV = delv 2^(2 exp_v - 3).
  d.exp_tr = sx - kg;
  d.exp_v = d.exp_tr;
  // DELU in the trace's units: when it reaches 2 there (the trace is below 1/2), DELV < 0.
  const int su2 = 2 * (eu - d.exp_v) + 3;  // DELU = du 2^(2 eu) = (du 2^su2) 2^(2 exp_v - 3)
  if (order(du) + su2 >= 1) {
    d.delv = A::template q<1>(0.0);
    d.ratio = A::template q<7>(127.0);
    return d;
  }
  d.delv = tr - shifted<1>(du, su2);  // B1, in 2^(2 exp_v - 3)
  if (!(d.delv > A::template q<1>(0.0))) {
    d.ratio = A::template q<7>(127.0);
    return d;
  }
  // Fig. 7.13's (DELU / DELV)^1/2 < RATIO, squared: DELU < RATIO^2 DELV, compared as normalized
  // numbers (the orders first, then the NORMed fractions: one DSU), so neither side loses bits.
  const auto pv = ratio2 * d.delv;  // B1
  const int lu0 = order(du), lp = order(pv);
  if (lp == -127) {  // RATIO^2 DELV below the word: not applied
    d.ratio = A::template q<7>(127.0);
    return d;
  }
  const int ou = lu0 + su2, op = lp;  // orders in the unit 2^(2 exp_v - 3)
  if (ou != op)
    d.apply = ou < op;
  else
    d.apply = shifted<0>(du, -lu0) < shifted<0>(pv, -lp);
  // The downlink's ratio: DELU / DELV by one DDV after NORM (the dividend shifted below the
  // divisor: quotient q 2^j, q in [1/4, 1)), then SQRT with an even exponent.
  const int lv = order(d.delv);
  int j = ou - lv + 1;
  const auto vn = shifted<0>(d.delv, -lv);   // [1/2, 1)
  auto un = shifted<0>(du, su2 - lv - j);    // [1/4, 1/2)
  if ((j & 1) != 0) {
    un = shifted<0>(un, -1);
    ++j;
  }
  if (j > 14) {
    d.ratio = A::template q<7>(127.0);
    return d;
  }
  d.ratio = shifted<7>(fx::sqrt(un / vn), j / 2);
  return d;
}

}  // namespace lgc::rendezvous::word
