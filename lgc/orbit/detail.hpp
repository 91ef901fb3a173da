#pragma once
// Small policy-generic helpers for the conic routines: exact power-of-two scale changes, division
// at a chosen result scale, the overflow test, and sign tests. Each works on a flight quantity
// (lgc::fixed::Q, charging MCTs as the interpreter op it stands for) and on double (the reference
// instance, free).
#include <cmath>
#include <cstdint>

#include "lgc/fixed/arith.hpp"
#include "lgc/fixed/ovfind.hpp"

namespace lgc::orbit::detail {

namespace fx = lgc::fixed;

// Multiply by 2^K and relabel the unit: free in flight (the fraction is unchanged, only its scale
// is reinterpreted, as Luminary did by convention), an exact multiply in the reference.
template <int K, class Dout, int B, class D>
constexpr fx::Q<B + K, Dout> times_pow2(fx::Q<B, D> x) {
  return fx::reinterpret<B + K, Dout>(x);
}
template <int K, class Dout>
constexpr double times_pow2(double x) {
  return x * fx::pow2(K);
}
template <int K, class Dout, int B, class D>
constexpr fx::Vec3<fx::Q<B + K, Dout>> times_pow2(const fx::Vec3<fx::Q<B, D>>& v) {
  return {{times_pow2<K, Dout>(v[0]), times_pow2<K, Dout>(v[1]), times_pow2<K, Dout>(v[2])}};
}
template <int K, class Dout>
constexpr fx::Vec3<double> times_pow2(const fx::Vec3<double>& v) {
  return {{v[0] * fx::pow2(K), v[1] * fx::pow2(K), v[2] * fx::pow2(K)}};
}

// x / y with the quotient at scale Bout: the dividend is first rescaled to Bout + By (DDV needs
// |dividend fraction| < |divisor fraction|; an out-of-range quotient sets OVFIND).
template <int Bout, int Bx, class Dx, int By, class Dy>
inline fx::Q<Bout, fx::dim_div<Dx, Dy>> div(fx::Q<Bx, Dx> x, fx::Q<By, Dy> y) {
  return fx::rescale<Bout + By>(x) / y;
}
template <int Bout>
inline double div(double x, double y) {
  return x / y;
}
template <int Bout, int Bx, class Dx, int By, class Dy>
inline fx::Vec3<fx::Q<Bout, fx::dim_div<Dx, Dy>>> vdiv(const fx::Vec3<fx::Q<Bx, Dx>>& v,
                                                        fx::Q<By, Dy> s) {
  return {{div<Bout>(v[0], s), div<Bout>(v[1], s), div<Bout>(v[2], s)}};
}
template <int Bout>
inline fx::Vec3<double> vdiv(const fx::Vec3<double>& v, double s) {
  return {{v[0] / s, v[1] / s, v[2] / s}};
}

// x * 2^n for a run-time n >= 0 (SL by a computed count; OVFIND if bits are lost).
template <int B, class D>
inline fx::Q<B, D> shift_left(fx::Q<B, D> x, int n) {
  return {fx::sl(x.x, n)};
}
inline double shift_left(double x, int n) { return x * fx::pow2(n); }

// The interpreter's BOV: true if an operation since the last test overflowed. The reference
// instance never overflows.
template <class A>
inline bool overflowed() {
  if constexpr (A::kFlight) {
    return fx::bov();
  } else {
    return false;
  }
}

// The nearest integer to x (rounded half away from zero), for a count held at B10 (|x| < 1024):
// SRR to the scale whose LSB is 1 (B28), then SL back, exact for an integer below 2^10.
template <int B, class D>
inline fx::Q<B, D> round_to_integer(fx::Q<B, D> x) {
  static_assert(B < 28, "round_to_integer: a scale with a fractional part");
  return fx::rescale<B>(fx::rescale<28>(x));
}
inline double round_to_integer(double x) { return std::round(x); }

template <class T>
inline bool negative(T x) {
  return x < T{};
}
template <class T>
inline T absval(T x) {
  return negative(x) ? -x : x;
}


// a1 b1 + a2 b2 + a3 b3, the products summed exactly in the MPAC's triple precision and rounded
// once at scale Bout, which may be finer than the products' own scales (a DMP, DMP, DAD, DMP, DAD
// chain with the TP kept, each product aligned by a left shift before the one final round;
// OVFIND if the sum no longer fits). Keeping the bits a DP product would drop is what holds the
// time-of-flight sums and Lambert's y to the resolution of their results. A shift of up to 16
// serves a difference of large terms whose result is small (Kepler's t/T - k P, terms at B12-B14
// rounded at B4): the TP holds 42 bits, so the terms' bits down to 2^-42 at their own scale are
// all kept (|product| < 2^42 units, shifted < 2^58: no int64 overflow for three terms).
template <int Bout, int B1, class D1, int B2, class D2, int B3, class D3, int B4, class D4,
          int B5, class D5, int B6, class D6>
inline fx::Q<Bout, fx::dim_mul<D1, D2>> tp_sum3(fx::Q<B1, D1> a1, fx::Q<B2, D2> b1,
                                                 fx::Q<B3, D3> a2, fx::Q<B4, D4> b2,
                                                 fx::Q<B5, D5> a3, fx::Q<B6, D6> b3) {
  constexpr int s1 = B1 + B2 - Bout, s2 = B3 + B4 - Bout, s3 = B5 + B6 - Bout;
  static_assert(s1 >= 0 && s2 >= 0 && s3 >= 0 && s1 <= 16 && s2 <= 16 && s3 <= 16,
                "tp_sum3: each product's scale must be Bout .. Bout + 16");
  lgc::mct::charge(3 * fx::cost(fx::Op::DMP) + 2 * fx::cost(fx::Op::DAD) + fx::cost(fx::Op::SL));
  // Units of 2^-42 at scale Bout (|products| < 2^56, shifted by <= 6: no int64 overflow).
  const std::int64_t tp = fx::detail::tp_product(a1.x, b1.x) * (std::int64_t{1} << s1) +
                          fx::detail::tp_product(a2.x, b2.x) * (std::int64_t{1} << s2) +
                          fx::detail::tp_product(a3.x, b3.x) * (std::int64_t{1} << s3);
  return {fx::detail::pack_wrap(fx::detail::round_shift(tp, 14), false)};
}
template <int Bout>
inline double tp_sum3(double a1, double b1, double a2, double b2, double a3, double b3) {
  return a1 * b1 + a2 * b2 + a3 * b3;
}

}  // namespace lgc::orbit::detail
