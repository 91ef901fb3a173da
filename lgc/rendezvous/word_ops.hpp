#pragma once
// The few operations P20's navigation needs beyond lgc/fixed's, for both policies: a shift by a
// count computed at run time (the interpreter's SL/SRR with an indexed count, after NORM), and
// NORM's count itself. The flight versions move the DP fraction and charge the SL/SR they are;
// the reference versions multiply by the power of two, so the two instances keep the same
// meaning number for number (lgc/fixed/arith.hpp).
//
// A run-time shift is how a quantity of known magnitude but unknown order (a range from 150 m to
// 700 km, a b-vector that grows as 1/R) is carried on a fixed word: its mantissa in a fixed scale
// and its exponent in an index word. docs/lgc-rendezvous.md ("P20's navigation on the words")
// lists where the navigation does this.
//
// This header holds the double overloads; the flight path (word_geometry.hpp,
// word_extrapolation.hpp, word_navigator.hpp) names no double itself
// (tests/lgc/compile/p20_flight_path.cpp).
#include <cstdint>

#include "lgc/fixed/arith.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/mct.hpp"

namespace lgc::rendezvous::detail {
// scaled_filter.hpp's run-time SL, its reference overload.
inline double shift_left(double x, int n) { return x * lgc::fixed::pow2(n); }
}  // namespace lgc::rendezvous::detail

namespace lgc::rendezvous::word {

namespace fx = lgc::fixed;

// x * 2^s held at scale Bo in unit Do: SL by s + B - Bo, or SRR when that count is negative.
// Bits shifted out at the top set OVFIND (SL), as the flown code's BOV after a shift would see.
template <int Bo, class Do = fx::dim::None, int B, class D>
inline fx::Q<Bo, Do> shifted(fx::Q<B, D> x, int s) {
  const int n = s + B - Bo;
  if (n > 0) return {fx::sl(x.x, n)};
  if (n < 0) return {fx::srr(x.x, -n > 40 ? 40 : -n)};
  return {x.x};
}
template <int Bo, class Do = fx::dim::None>
inline double shifted(double x, int s) {
  return x * fx::pow2(s);
}

// The order of x: the smallest L with |x| < 2^L (x in its unit), from the fraction's bits as NORM
// finds them; a zero gives -127. One NORM (an SL's cost).
template <int B, class D>
inline int order(fx::Q<B, D> x) {
  mct::charge(fx::cost(fx::Op::SL));
  std::int32_t m = x.lsbs();
  if (m < 0) m = -m;
  if (m == 0) return -127;
  int bits = 0;
  while (m != 0) {
    m >>= 1;
    ++bits;
  }
  return B - 28 + bits;
}
inline int order(double x) {
  if (x < 0) x = -x;
  if (!(x > 0)) return -127;
  int l = 0;
  while (fx::pow2(l) <= x) ++l;
  while (fx::pow2(l - 1) > x) --l;
  return l;
}

// |x|: a sign test and, when negative, DCOMP.
template <int B, class D>
inline fx::Q<B, D> abs(fx::Q<B, D> x) {
  return x < fx::Q<B, D>{} ? -x : x;
}
inline double abs(double x) { return x < 0 ? -x : x; }

// The largest order over a vector's components.
template <class T>
inline int order(const fx::Vec3<T>& v) {
  int l = order(v[0]);
  for (int i = 1; i < 3; ++i) {
    const int li = order(v[i]);
    if (li > l) l = li;
  }
  return l;
}

}  // namespace lgc::rendezvous::word

namespace lgc::rendezvous::word {

// A counter or index word (an integer) as a quantity of value n at scale B: the count's bits
// placed in the fraction (no rounding: |n| < 2^B).
template <class A, int B, class D = fx::dim::None>
inline typename A::template Q<B, D> count_word(std::int32_t n) {
  if constexpr (A::kFlight) {
    return fx::Q<B, D>::from_lsb(B <= 28 ? std::int64_t{n} * (std::int64_t{1} << (28 - B)) : std::int64_t{n} >> (B - 28));
  } else {
    return static_cast<double>(n);
  }
}

// A CDU counter (15 bits, 2^15 counts per revolution) as an angle, B0 rev: the counts are the
// angle's top bits (counts x 2^13 LSB).
template <class A>
inline typename A::template Q<0, fx::dim::Rev> cdu_angle(std::int32_t counts) {
  if constexpr (A::kFlight) {
    return fx::Q<0, fx::dim::Rev>::from_lsb(std::int64_t{counts} * 8192);
  } else {
    return counts / 32768.0;
  }
}

}  // namespace lgc::rendezvous::word
