#pragma once
// Lambert: the velocity V_C required at R^_LEM to reach the aim point R_CM(T_A) in the time
// T_A - TIME (R-446 7.2.4.1, Fig. 7.12; and 5.4, 6.2.5, where the same routine gives the injection
// and ascent-to-intercept velocities), by the universal variable z (Battin R-382; the iteration
// is the one of Bate, Mueller and White 5.3, with a bracketing Illinois regula falsi instead of
// Newton's method so that every step stays inside a bounded interval).
//
// Normalised (units.hpp): with A = +-sqrt(r1 r2 (1 + cos theta)) (+ below 180 deg, - above),
//   y(z) = r1 + r2 - A c1/sqrt(c2),   chi = sqrt(y/c2),   tau(z) = chi^3 c3 + A sqrt(y),
// solve tau(z) = tau_target for -4 <= z < 4 pi^2 (single revolution: tau increases with z), in
// the variable w = z/4 with the functions of z formed from those of w (lambert_eval).
// The velocities come in radial/transverse form, which stays finite at 180 deg (where the usual
// v1 = (r2 - f r1)/g is 0/0):
//   v_r1 = (A/r1 - c1/sqrt(c2))/sqrt(y),  v_r2 = (c1/sqrt(c2) - A/r2)/sqrt(y),
//   v_t = sqrt(p)/r  with  p = r1 r2 (1 - cos theta)/y  (sqrt(p) = sqrt(r1 r2/2)|u1 - u2|/sqrt(y)),
//   v = v_r u_r + v_t (n x u_r),  n the unit normal of the transfer plane (direction of motion).
// (From f = 1 - y/r1, g = A sqrt(y), gdot = 1 - y/r2 and (1 + cos theta) = A^2/(r1 r2).)
//
// Near 180 deg (R-446 7.2.4.1 and 7.5.2): the plane through r1 and r2 is ill-defined and a small
// out-of-plane position asks for a huge plane change. R-446's remedy: use the projection of the
// position into the original reference trajectory plane. Here, when a reference plane normal is
// given (the angular momentum direction of the reference orbit) and the transfer angle is within
// `band` of 180 deg, BOTH r1 and r2 are projected into that plane (R-446 projects R^_LEM; the aim
// point R_CM(T_A) lies in the reference plane by construction, so projecting it too changes
// nothing there and keeps the geometry defined when it does not), and the transfer plane normal
// is the reference normal. Without a reference plane, a transfer angle within about 0.06 deg of
// 180 deg is refused (plane_undefined). Multiple revolutions are refused (multi_rev_refused).
#include "lgc/orbit/status.hpp"
#include "lgc/orbit/stumpff.hpp"
#include "lgc/orbit/units.hpp"

namespace lgc::orbit {

inline constexpr int kLambertMaxIter = 40;

enum class Transfer {
  short_way,  // transfer angle below 180 deg
  long_way,   // above 180 deg
  by_normal,  // prograde about the reference normal: below 180 deg if (r1 x r2) . n > 0
};

template <class A>
struct LambertOptions {
  Transfer transfer = Transfer::short_way;
  bool has_normal = false;
  Unit<A> normal{};  // reference plane normal, B1 (e.g. unit(r x v) of the current orbit)
  // Half-width of the band about 180 deg where the projection applies (R-446 7.5.2: 160-200 deg).
  typename A::template Q<0, dim::Rev> band = A::template q<0, dim::Rev>(20.0 / 360.0);
  int revolutions = 0;  // whole revolutions before arrival; any value > 0 is refused
};

template <class A>
struct LambertResult {
  Status status = Status::bad_input;
  Vel<A> v1{};  // V_C: velocity required at r1, B7 m/cs
  Vel<A> v2{};  // velocity on arrival at r2, B7 m/cs
  Pos<A> r1{};  // the positions actually used (projected if `projected`), B27 m
  Pos<A> r2{};
  bool projected = false;
  bool long_way = false;
  int iterations = 0;
  // The transfer conic (R-446 5.4 checks the perilune of the ascent trajectory from the Lambert
  // routine's a and e): eccentricity (B1), perilune radius (B27 m), and whether the perilune is
  // passed between r1 and r2 (radial velocity negative at r1, positive at r2).
  typename A::template Q<1> ecc{};
  typename A::template Q<27, dim::M> r_perilune{};
  bool perilune_between = false;
};

namespace detail {

// One evaluation of the time-of-flight function at z.
template <class A>
struct LambertEval {
  enum Kind { value, too_small, too_large } kind = too_large;
  typename A::template Q<4> tau{};  // tau(z), B4
  typename A::template Q<4> y{};    // y(z), B4
  typename A::template Q<2> sqrt_y{};  // sqrt(y), B2 (from y at B0 when y < 1)
  typename A::template Q<2> k{};    // c1/sqrt(c2), B2
  typename A::template Q<0> c2{};   // c2(z), B0
};

// The iteration variable is w = z/4 (B4, -1 <= w < pi^2), and the functions of z are formed from
// the Stumpff functions of w by the quadruple-argument identities (stumpff.hpp):
//   c1(z)/sqrt(c2(z)) = sqrt(2) c0(w),  sqrt(c2(z)) = c1(w)/sqrt(2),
//   c3(z) = (c2(w) + c0(w) c3(w))/4.
// Near a full revolution (z -> 4 pi^2) c2(z) falls to 1e-4 and below, where its B0 LSB (2^-28)
// is a relative error of 1e-5 and more; sqrt(c2(z)) = c1(w)/sqrt(2) keeps the relative precision
// of c1(w) at B1 instead. (Formed from c2(z) directly, the flight velocity of a 357 deg long-way
// transfer was 60 m/s from the reference's; see docs/lgc-orbit.md.)
template <class A>
LambertEval<A> lambert_eval(typename A::template Q<4> w, typename A::template Q<3> r1,
                            typename A::template Q<3> r2, typename A::template Q<4> a) {
  namespace fx = lgc::fixed;
  using None = fx::dim::None;
  LambertEval<A> e;
  overflowed<A>();
  const Stumpff<A> c = stumpff<A, 4>(w);
  const auto sqrt_c2 = c.c1 * A::template q<0>(0.7071067811865476);  // sqrt(c2(z)), B1
  if (!(A::template q<1>(0.0) < sqrt_c2)) return e;  // z at or past 4 pi^2: tau -> infinity
  e.c2 = fx::rescale<0>(sqrt_c2 * sqrt_c2);  // c2(z) = c1(w)^2 / 2, B0 (for the conic)
  e.k = fx::rescale<2>(c.c0 * A::template q<1>(1.4142135623730951));  // sqrt(2) c0(w), B2
  // y = (r1 + r2) - A c1/sqrt(c2) in TP, rounded at B4: for short arcs the two terms nearly
  // cancel and y (whose square root sets tau and the velocities) needs every bit.
  e.y = tp_sum3<4>(r1 + r2, A::template q<3>(1.0), -a, e.k, typename A::template Q<3>{},
                   typename A::template Q<3>{});
  if (!(A::template q<4>(0.0) < e.y)) {
    e.kind = LambertEval<A>::too_small;
    return e;
  }
  // A short arc's y is small (about 1e-3 at 4 deg), where the B4 LSB (2^-24) is a relative error
  // of 1e-4 that sqrt(y) carries into every velocity (0.05 m/s on 100 s arcs): below 1 the same
  // TP sum is rounded at B0 instead, 16 times finer.
  if (e.y < A::template q<4>(1.0)) {
    const auto y0 = tp_sum3<0>(r1 + r2, A::template q<3>(1.0), -a, e.k,
                               typename A::template Q<3>{}, typename A::template Q<3>{});
    e.sqrt_y = fx::rescale<2>(fx::sqrt(y0));
  } else {
    e.sqrt_y = fx::sqrt(e.y);
  }
  const auto sqrt_y = e.sqrt_y;                           // B2
  const auto chi = div<3>(sqrt_y, sqrt_c2);               // sqrt(y / c2(z)), B3
  const auto chi2 = chi * chi;                            // B6
  const auto c3 = times_pow2<-2, None>(c.c2 + c.c0 * c.c3);  // c3(z), B-2
  // tau = chi^2 (chi c3) + A sqrt(y), the products summed in TP and rounded once at B4.
  e.tau = tp_sum3<4>(chi2, chi * c3, a, sqrt_y, typename A::template Q<6>{},
                     typename A::template Q<1>{});
  e.kind = overflowed<A>() ? LambertEval<A>::too_large : LambertEval<A>::value;
  return e;
}

}  // namespace detail

// r1, r2 B27 m; t B28 cs (> 0); mu B30 m^3/cs^2.
template <class A>
LambertResult<A> lambert(const Pos<A>& r1_in, const Pos<A>& r2_in, Time<A> t_in, Mu<A> mu,
                         const LambertOptions<A>& opt = {}) {
  namespace fx = lgc::fixed;
  using dim::None;
  using Eval = detail::LambertEval<A>;
  LambertResult<A> out;
  if (opt.revolutions > 0) {
    out.status = Status::multi_rev_refused;
    return out;
  }
  detail::overflowed<A>();
  const WorkUnits<A> u = work_units<A>(mu);
  auto r1v = fx::rescale<3>(detail::times_pow2<-kLog2L, None>(r1_in));  // B3
  auto r2v = fx::rescale<3>(detail::times_pow2<-kLog2L, None>(r2_in));
  // tau = t/T at B4 (t < 16 T, 21,900 s for the Moon: every single-revolution transfer of the
  // lunar envelope), the exact product rounded once; a longer time sets OVFIND (out_of_range).
  using T4 = typename A::template Q<4>;
  const T4 tau = detail::tp_sum3<4>(t_in, u.inv_t_unit, T4{}, typename A::template Q<0>{}, T4{},
                                    typename A::template Q<0>{});
  if (detail::overflowed<A>()) {
    out.status = Status::out_of_range;
    return out;
  }
  if (!(A::template q<4>(0.0) < tau) || !(A::template q<3>(0.0) < fx::abval(r1v)) ||
      !(A::template q<3>(0.0) < fx::abval(r2v)))
    return out;  // bad_input
  if ((opt.has_normal || opt.transfer == Transfer::by_normal) &&
      !(A::template q<1>(0.5) < fx::abval(opt.normal)))
    return out;  // bad_input: the reference normal must be a unit vector

  auto u1 = fx::unit(r1v);
  auto u2 = fx::unit(r2v);
  auto cos_theta = fx::dot(u1, u2);  // B2
  auto h = fx::cross(u1, u2);        // sin(theta) times the plane normal, B2

  // R-446 7.5.2: inside the band about 180 deg, project into the reference plane.
  if (opt.has_normal &&
      cos_theta < -fx::rescale<2>(fx::cos(opt.band))) {
    const auto n = opt.normal;
    r1v = r1v - fx::rescale<3>(fx::dot(r1v, n) * n);
    r2v = r2v - fx::rescale<3>(fx::dot(r2v, n) * n);
    if (!(A::template q<3>(0.0) < fx::abval(r1v)) || !(A::template q<3>(0.0) < fx::abval(r2v)))
      return out;  // bad_input: a position along the normal
    u1 = fx::unit(r1v);
    u2 = fx::unit(r2v);
    cos_theta = fx::dot(u1, u2);
    h = fx::cross(u1, u2);
    out.projected = true;
  }

  // Direction of motion: transfer plane normal nt and the sign of A.
  Unit<A> nt{};
  bool long_way = false;
  if (out.projected) {
    nt = opt.normal;
    long_way = detail::negative(fx::dot(h, opt.normal));
  } else {
    if (fx::abval(h) < A::template q<2>(fx::pow2(-10))) {
      // Within ~0.06 deg of 0 or 180 deg: the plane through r1 and r2 is undefined.
      out.status = Status::plane_undefined;
      return out;
    }
    const auto hu = fx::unit(h);
    if (opt.transfer == Transfer::by_normal) {
      long_way = detail::negative(fx::dot(h, opt.normal));
    } else {
      long_way = opt.transfer == Transfer::long_way;
    }
    nt = long_way ? -hu : hu;
  }
  out.long_way = long_way;

  const auto r1 = fx::abval(r1v);
  const auto r2 = fx::abval(r2v);
  // A = sqrt(r1 r2 (1 + cos theta)) = sqrt(r1 r2 / 2) |u1 + u2|: the chord of the unit vectors
  // keeps A's absolute precision near 180 deg, where 1 + cos theta from a DOT would leave A
  // (a square root of a number near zero) with a large error.
  // r1 r2 / 2 at B4 (r1 r2 < 32) so that its root is B2; |u1 + u2| < 2 at B1 (0 deg is refused
  // above as plane_undefined): the product is then formed at B3.
  const auto half_r1r2 = fx::rescale<4>(detail::times_pow2<-1, None>(r1 * r2));  // B4
  const auto sqrt_half_r1r2 = fx::sqrt(half_r1r2);  // B2
  auto a = fx::rescale<4>(sqrt_half_r1r2 * fx::abval(u1 + u2));
  if (long_way) a = -a;

  // Bracketing iteration on w = z/4 (Illinois regula falsi; bisection until both ends have a
  // value).
  using Z = typename A::template Q<4>;
  const T4 target = tau;
  const T4 tol = A::template q<4>(A::kFlight ? fx::pow2(-22) : 1e-12);  // flight: 4 LSB
  Z zl = A::template q<4>(-1.0);               // z = -4: the flight Stumpff range
  Z zh = A::template q<4>(9.869604401089358);  // pi^2, z = 4 pi^2: one revolution
  bool lv = false, hv = false;  // ends with a value
  T4 fl{}, fh{};                // tau - target at the ends (Illinois-weighted)
  T4 dl{}, dh{};                // tau - target at the ends as evaluated
  Eval el, eh;                  // the evaluations at the ends
  int last = 0;                 // which end moved last: -1 low, +1 high
  Eval e;
  Z z{};
  bool converged = false;
  int it = 0;
  for (; it < kLambertMaxIter && !converged; ++it) {
    if (lv && hv) {
      const auto frac = detail::div<0>(-fl, fh - fl);  // in (0, 1), B0
      z = zl + (zh - zl) * frac;
    } else {
      // Midpoint as zl + (zh - zl)/2: zl + zh reaches 64 (B6 wraps) once zl > 24.5, i.e. on
      // long-way transfers beyond about 300 deg, and the wrapped midpoint sent z back below zl.
      z = zl + (zh - zl) * A::template q<0>(0.5);
    }
    e = detail::lambert_eval<A>(z, r1, r2, a);
    if (e.kind == Eval::value) {
      const T4 d = e.tau - target;
      if (detail::absval(d) < tol) {
        converged = true;
        break;
      }
      if (detail::negative(d)) {
        zl = z, fl = d, dl = d, el = e, lv = true;
        if (last == -1 && hv) fh = fh * A::template q<0>(0.5);
        last = -1;
      } else {
        zh = z, fh = d, dh = d, eh = e, hv = true;
        if (last == 1 && lv) fl = fl * A::template q<0>(0.5);
        last = 1;
      }
    } else if (e.kind == Eval::too_small) {
      zl = z, lv = false, last = -1;
    } else {
      zh = z, hv = false, last = 1;
    }
    if (zh - zl < A::template q<4>(A::kFlight ? fx::pow2(-22) : 2.5e-15)) {  // z: 2^-20
      // The bracket has closed: with values at both ends, the root lies between two neighbouring
      // values of w; otherwise tau_target lies outside the range the scales (or the
      // single-revolution interval) can reach. On short arcs (w near 0) and near a full
      // revolution tau(w) is so steep that one LSB of w (2^-24) moves tau by tens of its LSBs,
      // and neither end meets the time tolerance (the end last evaluated was up to 3 ms off on
      // 100 s, 4 deg arcs: 0.05 m/s). The solution is then interpolated between the two ends,
      // linearly in tau: w, y, sqrt(y), c1/sqrt(c2) and c2.
      converged = lv && hv;
      if (converged) {
        const auto frac = detail::div<0>(-dl, dh - dl);  // in (0, 1), B0
        z = zl + (zh - zl) * frac;
        e = el;
        e.y = el.y + (eh.y - el.y) * frac;
        e.sqrt_y = el.sqrt_y + (eh.sqrt_y - el.sqrt_y) * frac;
        e.k = el.k + (eh.k - el.k) * frac;
        e.c2 = el.c2 + (eh.c2 - el.c2) * frac;
      }
      break;
    }
  }
  out.iterations = it < kLambertMaxIter ? it + 1 : it;
  if (!converged) {
    out.status = (lv && hv) ? Status::no_convergence : Status::out_of_range;
    return out;
  }

  // Velocities in radial/transverse form (finite at 180 deg).
  detail::overflowed<A>();
  const auto sqrt_y = e.sqrt_y;  // B2
  // sqrt(p) = sqrt(r1 r2 (1 - cos theta) / y) = sqrt(r1 r2 / 2) |u1 - u2| / sqrt(y): the chord
  // form again, since 1 - cos theta from a DOT loses its precision on short arcs.
  const auto chord = fx::abval(fx::rescale<2>(u1) - fx::rescale<2>(u2));  // B2: reaches 2
  const auto sqrt_p = detail::div<2>(sqrt_half_r1r2 * chord, sqrt_y);     // B2
  const auto vr1 = detail::div<2>(detail::div<2>(a, r1) - e.k, sqrt_y);                  // B2
  const auto vr2 = detail::div<2>(e.k - detail::div<2>(a, r2), sqrt_y);
  const auto vt1 = detail::div<2>(sqrt_p, r1);
  const auto vt2 = detail::div<2>(sqrt_p, r2);
  const auto v1 = fx::rescale<2>(vr1 * u1 + fx::rescale<3>(vt1 * fx::cross(nt, u1)));  // B2
  const auto v2 = fx::rescale<2>(vr2 * u2 + fx::rescale<3>(vt2 * fx::cross(nt, u2)));
  // Conic: alpha = L/a = z c2 / y (z = 4 w); p = sqrt(p)^2; e^2 = 1 - p alpha; r_p = p / (1 + e).
  const auto alpha = detail::div<2>(detail::times_pow2<2, None>(z * e.c2), e.y);        // B2
  const auto p = sqrt_p * sqrt_p;                                                     // B4
  auto e2 = fx::rescale<2>(A::template q<6>(1.0) - p * alpha);                        // B2
  if (detail::negative(e2)) e2 = A::template q<2>(0.0);  // a circle, to rounding
  out.ecc = fx::sqrt(e2);                                                             // B1
  const auto rp = detail::div<6>(p, A::template q<2>(1.0) + fx::rescale<2>(out.ecc));  // B6
  out.r_perilune = detail::times_pow2<kLog2L, dim::M>(rp);
  out.perilune_between = detail::negative(vr1) && A::template q<2>(0.0) < vr2;
  out.v1 = v1 * u.v_unit;
  out.v2 = v2 * u.v_unit;
  out.r1 = detail::times_pow2<kLog2L, dim::M>(fx::rescale<6>(r1v));
  out.r2 = detail::times_pow2<kLog2L, dim::M>(fx::rescale<6>(r2v));
  out.status = detail::overflowed<A>() ? Status::out_of_range : Status::ok;
  return out;
}

}  // namespace lgc::orbit
