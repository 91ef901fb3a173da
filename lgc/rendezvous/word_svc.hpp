#pragma once
// The SVC decision on the LGC's words (R-446 7.2.4.1, Figs. 7.12, 7.13), written once over the
// arithmetic policy:
//   B = [C* -I] (3x6),  DELU = TRACE(B E_LEM B^T),  DELV = TRACE(B (X' - E_LEM) B^T),
// and the estimated correction is applied when (DELU / DELV)^1/2 < RATIO (0.3, Fig. 7.27).
//
// On board the test is made as DELU < RATIO^2 DELV, RATIO^2 a loaded word: no square root or
// division is needed to decide (a DELV <= 0 never applies). The ratio itself is formed only for
// the downlink (one DDV and one SQRT), saturating at 128.
//
// How each trace is taken:
// - DELU from W's state rows directly: E_LEM = W W^T, so TRACE(B W W^T B^T) is the sum of the
//   squares of the 27 elements of B W (3x9); E is never formed.
// - TRACE(B X' B^T) from X's words, then DELV = TRACE(B X' B^T) - DELU (the trace is linear). The
//   subtraction loses no precision where it decides: near the threshold DELU is 0.09 DELV, so
//   TRACE(B X' B^T) is within 9 % of DELV.
//
// Scales (the choice and why): DELU and DELV are B3 words with an exponent each,
// DELx [(m/cs)^2] = d 2^(2 e); the test is one DMPR, a shift and one DSU.
// - B W is formed in the velocity unit 2^su, su = max(ec + wp, wv) + 1 (ec C*'s exponent, wp, wv
//   the NORMed W rows'): its terms are below 3/8 and 1/4. It is then NORMed (largest in
//   [1/4, 1/2)) before the 27 squares are summed (below 8: B3), so DELU keeps 25 bits whatever
//   E's size.
// - TRACE(B X' B^T) in 2^sx, sx = max(ec + xp, xv) + 1 (xp, xv X's): the rows of B D_X are below
//   1/4 (C*) and 1/2 (-I); X's words are below 1/16 (normalized), so the row times X is below
//   5/64, shifted up by 2 before the second product, and 4 TRACE is below 2 (B1).
// - DELV = TRACE - DELU at the larger of the two exponents; for the test the smaller side is
//   shifted to the other's: it loses its low bits only when it is small beside the other,
//   where the decision is not close. DELU itself keeps its own exponent (for the downlink).
// - The ratio for the downlink: q 2^j from one DDV of the NORMed words (q in [1/4, 1)), its SQRT
//   with j even; B7, saturated at 127 when DELV <= 0 or the ratio reaches 128.
#include <cstdint>

#include "lgc/rendezvous/word_cstar.hpp"
#include "lgc/rendezvous/word_ops.hpp"
#include "lgc/rendezvous/word_xmatrix.hpp"

namespace lgc::rendezvous::word {

template <class A>
struct SvcWords {
  typename A::template Q<3> delu{};  // DELU = delu 2^(2 exp_u) (m/cs)^2
  typename A::template Q<3> delv{};  // DELV = delv 2^(2 exp_v) (m/cs)^2
  int exp_u = 0, exp_v = 0;
  int exp_tr = 0;  // the trace's velocity unit 2^exp_tr (m/cs), for the error budget
  typename A::template Q<7> ratio{};  // (DELU / DELV)^1/2 for the downlink, saturated at 128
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
  // TRACE(B X' B^T) = sum_a G_a x G_a^T with G_a = B_a D_X / 2^sx (C*'s part below 1/4, the -I's
  // 2^(xv - sx) <= 1/2). X's words are below 1/16, so G_a x is below 5/64: it is shifted up by 2
  // (x 4, below 5/16) before its products with G_a, and 4 TRACE is summed at B1 (each row's
  // quadratic form is below |G_a|^2 trace(x) < 0.44 x 6/16: 4 TRACE < 2).
  const int sx = (cs.exp + x_prime.pos > x_prime.vel ? cs.exp + x_prime.pos : x_prime.vel) + 1;
  typename A::template Q<1> tr4{};
  for (int a = 0; a < 3; ++a) {
    typename A::template Q<0> g[4];  // the three C* terms and the -I term of row a
    for (int k = 0; k < 3; ++k) g[k] = shifted<0>(cs.m(a, k), cs.exp + x_prime.pos - sx);
    g[3] = -shifted<0>(A::template q<0>(0.5), x_prime.vel - sx + 1);
    const int idx[4] = {0, 1, 2, 3 + a};
    for (int l = 0; l < 4; ++l) {
      typename A::template Q<0> gx{};
      for (int k = 0; k < 4; ++k) gx = gx + g[k] * x_prime.x(idx[k], idx[l]);
      tr4 = tr4 + rescale<1>(shifted<0>(gx, 2) * g[l]);
    }
  }
  d.exp_tr = sx;
  // DELV = TRACE - DELU (the trace is linear), at the trace's exponent or DELU's if larger.
  const int ev = eu > sx ? eu : sx;
  d.exp_u = eu;
  d.exp_v = ev;
  d.delu = du;
  d.delv = shifted<3>(tr4, 2 * (sx - ev) - 2) - shifted<3>(du, 2 * (eu - ev));
  if (!(d.delv > A::template q<3>(0.0))) {
    d.ratio = A::template q<7>(127.0);
    return d;
  }
  // Fig. 7.13's (DELU / DELV)^1/2 < RATIO, squared: DELU < RATIO^2 DELV, the smaller side shifted
  // to the other's exponent (it loses low bits only when it is far below the other).
  const auto rv2 = rescale<3>(ratio2 * d.delv);
  d.apply = shifted<3>(d.delu, 2 * (eu - ev)) < rv2;
  // The downlink's ratio: DELU / DELV by one DDV after NORM (the dividend shifted below the
  // divisor: quotient q 2^j, q in [1/4, 1)), then SQRT with an even exponent.
  const int lu = order(d.delu), lv = order(d.delv);
  if (lu == -127) {
    d.ratio = A::template q<7>(0.0);
    return d;
  }
  int j = lu - lv + 1;
  const auto vn = shifted<0>(d.delv, -lv);  // [1/2, 1)
  auto un = shifted<0>(d.delu, -lv - j);    // [1/4, 1/2)
  j += 2 * (eu - ev);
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
