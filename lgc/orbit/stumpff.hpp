#pragma once
// Stumpff functions c0..c3 of the universal-variable conic formulae (Battin, R-382, the
// "universal formulae" R-446 cites as Ref. 3.2), by power series in fixed point: no libm.
//
//   c_k(z) = sum_n (-z)^n / (2n + k)!,   c0 = cos(sqrt z), c1 = sin(sqrt z)/sqrt z,
//   c2 = (1 - c0)/z, c3 = (1 - c1)/z   (cosh/sinh forms for z < 0).
//
// A series over the whole range (z up to 4 pi^2) would add terms near 85 in size to get a result
// near zero, which fixed point cannot do; so z is first divided by 4^k until |z| < 1 (k <= 3),
// the series is summed there (7 terms: truncation below 2^-33), and the results are carried back
// up by the quadruple-argument identities
//   c0(4z) = 2 c0^2 - 1,  c1(4z) = c0 c1,  c2(4z) = c1^2 / 2,  c3(4z) = (c2 + c0 c3) / 4,
// each of which follows from the double-angle formulas for cos/sin (cosh/sinh).
//
// Scales: z B6 (|z| < 64), c0 B2, c1 B1, c2 B0, c3 B-2; valid for -4 <= z < 64 (cosh 2 < 4).
// The argument may also come at B4 (|z| < 16, at most two reductions): Lambert iterates on
// w = z/4 at B4 (lambert.hpp) and forms c(z) from c(w).
#include "lgc/orbit/detail.hpp"

namespace lgc::orbit {

template <class A>
struct Stumpff {
  typename A::template Q<2> c0;
  typename A::template Q<1> c1;
  typename A::template Q<0> c2;
  typename A::template Q<-2> c3;
};

template <class A, int Bz = 6>
Stumpff<A> stumpff(typename A::template Q<Bz> z) {
  namespace fx = lgc::fixed;
  using None = lgc::fixed::dim::None;
  static_assert(Bz == 4 || Bz == 6, "stumpff: z at B6 (or B4)");
  // Reduction count: the smallest k with |z| < 4^k.
  const auto mag = detail::absval(z);
  int k = 0;
  if (!(mag < A::template q<Bz>(1.0))) k = 1;
  if (!(mag < A::template q<Bz>(4.0))) k = 2;
  if constexpr (Bz == 6) {
    if (!(mag < A::template q<6>(16.0))) k = 3;
  }
  if constexpr (!A::kFlight) {
    while (k < 16 && !(mag < fx::pow2(2 * k))) ++k;  // the reference has no upper limit on |z|
  }
  // zr = z / 4^k at B0: z's fraction shifted left by Bz - 2k (exact).
  const auto zr = detail::shift_left(detail::times_pow2<-Bz, None>(z), Bz - 2 * k);

  // Horner sums of c2 and c3 at zr: coefficients (-1)^n / (2n + 2)! and (-1)^n / (2n + 3)!.
  constexpr double f[] = {1.0,         1.0,          2.0,           6.0,
                          24.0,        120.0,        720.0,         5040.0,
                          40320.0,     362880.0,     3628800.0,     39916800.0,
                          479001600.0, 6227020800.0, 87178291200.0, 1307674368000.0};
  auto c2 = A::template q<0>(1.0 / f[14]);
  auto c3 = A::template q<-2>(1.0 / f[15]);
  for (int n = 5; n >= 0; --n) {
    const double sgn = (n % 2 == 0) ? 1.0 : -1.0;
    c2 = c2 * zr + A::template q<0>(sgn / f[2 * n + 2]);
    c3 = c3 * zr + A::template q<-2>(sgn / f[2 * n + 3]);
  }
  auto c0 = A::template q<2>(1.0) - fx::rescale<2>(zr * c2);  // c0 = 1 - z c2
  auto c1 = A::template q<1>(1.0) - fx::rescale<1>(zr * c3);  // c1 = 1 - z c3

  for (int i = 0; i < k; ++i) {
    const auto c3n = detail::times_pow2<-2, None>(c2 + c0 * c3);
    const auto c2n = fx::rescale<0>(detail::times_pow2<-1, None>(c1 * c1));
    const auto c1n = fx::rescale<1>(c0 * c1);
    const auto c0sq = c0 * c0;
    const auto c0n = fx::rescale<2>(c0sq + c0sq - A::template q<4>(1.0));
    c0 = c0n;
    c1 = c1n;
    c2 = c2n;
    c3 = c3n;
  }
  return {c0, c1, c2, c3};
}

}  // namespace lgc::orbit
