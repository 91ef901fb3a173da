#pragma once
// Kepler: position and velocity after a time of flight on a conic, by the universal variable
// (Battin's universal formulae, R-382, R-446 Ref. 3.2). R-446 5.4 (Fig. 5.6) advances the CSM by
// t_A with "a Kepler routine"; the same routine advances the LEM from injection to the aim point.
//
// Normalised working units (units.hpp): r^ = r/L, v^ = v/V, tau = t/T. With sigma = r^0 . v^0,
// alpha = 2/r^0 - v^0^2 (= L/a) and z = alpha chi^2, the universal functions
//   U0 = c0(z), U1 = chi c1(z), U2 = chi^2 c2(z), U3 = chi^3 c3(z)
// give Kepler's equation and the radius
//   tau(chi) = r^0 U1 + sigma U2 + U3,      r^(chi) = r^0 U0 + sigma U1 + U2 = dtau/dchi,
// solved for chi by Newton's method inside a bracket (at most kKeplerMaxIter steps; the time sums
// formed in TP), then the f and g series
//   f = 1 - U2/r^0,  g = tau - U3,  fdot = -U1/(r^0 r^),  gdot = 1 - U2/r^.
// A time longer than half a period of an ellipse is first reduced by whole periods
// P = 2 pi / alpha^(3/2) into (-P/2, P/2] (the count an integer, the remainder formed in TP), so
// any number of revolutions is one call; a time beyond the normalised scale (16 T) on an orbit
// whose period does not fit it (a hyperbola, or an ellipse with a > 1.82 L) is flown in a chain
// of steps.
#include "lgc/orbit/status.hpp"
#include "lgc/orbit/stumpff.hpp"
#include "lgc/orbit/units.hpp"

namespace lgc::orbit {

inline constexpr int kKeplerMaxIter = 20;

template <class A>
struct KeplerResult {
  Status status = Status::bad_input;
  Pos<A> r{};  // position after t, B27 m
  Vel<A> v{};  // velocity after t, B7 m/cs
  int iterations = 0;
};

namespace detail {

// Universal functions at chi (B3) for alpha (B2): U0 B2, U1 B4, U2 B6, U3 B7.
template <class A>
struct Universal {
  typename A::template Q<2> u0;
  typename A::template Q<4> u1;
  typename A::template Q<6> u2;
  typename A::template Q<7> u3;
  typename A::template Q<6> chi2;    // chi^2
  typename A::template Q<1> chi_c3;  // chi c3, with chi2: U3 = chi2 * chi_c3
};

template <class A>
Universal<A> universal(typename A::template Q<3> chi, typename A::template Q<2> alpha) {
  namespace fx = lgc::fixed;
  const auto chi2 = chi * chi;                       // B6
  const auto z = fx::rescale<6>(alpha * chi2);       // B8 -> B6
  const Stumpff<A> c = stumpff<A>(z);
  const auto chi_c3 = chi * c.c3;
  return {c.c0, chi * c.c1, chi2 * c.c2, chi2 * chi_c3, chi2, chi_c3};
}

// One propagation. Any time for an ellipse with P < 16 T (whole periods removed); otherwise
// |t| < 16 T, and a longer time returns out_of_range with *too_long set (kepler() chains).
template <class A>
KeplerResult<A> kepler_step(const Pos<A>& r0_in, const Vel<A>& v0_in, Time<A> t_in, Mu<A> mu,
                            bool* too_long = nullptr) {
  namespace fx = lgc::fixed;
  using dim::None;
  KeplerResult<A> out;
  detail::overflowed<A>();  // clear OVFIND
  const WorkUnits<A> u = work_units<A>(mu);
  const auto r0v = fx::rescale<3>(detail::times_pow2<-kLog2L, None>(r0_in));  // r^0, B3
  const auto v0v = detail::vdiv<2>(v0_in, u.v_unit);                           // v^0, B2
  const auto r0 = fx::abval(r0v);                                               // B3
  if (!(A::template q<3>(0.0) < r0)) return out;  // bad_input
  const auto sigma = fx::rescale<1>(fx::dot(r0v, v0v));                         // B5 -> B1
  const auto alpha =
      detail::div<2>(A::template q<3>(2.0), r0) - fx::rescale<2>(fx::vsq(v0v));  // B2
  if (detail::overflowed<A>()) {
    out.status = Status::out_of_range;
    return out;
  }

  // Normalised time tau = t/T at B4 (|tau| < 16, 21,900 s for the Moon). tau12, the same at B12,
  // holds any interface time (|t| < 2^28 cs < 2^12 T for every mu in B30) and serves only to
  // count periods.
  using Tau = typename A::template Q<4>;
  const auto tau12 = t_in * u.inv_t_unit;  // B12
  Tau tau{};
  bool have_tau = false;

  // Ellipse: remove whole periods (mean motion n^ = alpha^(3/2)), so that |mean anomaly| <= pi:
  // the same state, z = dE^2 stays near or below pi^2 where the flight Stumpff functions need at
  // most two quadruplings and are most precise, and a time of flight of any length (the whole
  // B28 interface range, 31 days) is one call. The count k = round(tau/P^) is an integer; the
  // remainder t/T - k P^ is formed in TP from the exact products t (1/T) and k P^ and rounded
  // once at B4, so the only error the reduction adds is k times the error of P^ (measured in
  // test_orbit_long: about 7e-8 of P per period). The root then lies in 0 <= chi < 2 pi/sqrt(alpha)
  // (or the mirror interval for tau < 0).
  using X = typename A::template Q<3>;
  const bool ellipse = A::template q<2>(0.0) < alpha;
  const X chi_cap = A::template q<3>(A::kFlight ? 7.99 : 8.0);  // flight: |chi| < 8 (B3)
  X chi_max = chi_cap;
  X chi{};
  typename A::template Q<1> sqrt_alpha{};
  if (ellipse) {
    sqrt_alpha = fx::sqrt(alpha);                             // B1
    const auto n15 = alpha * sqrt_alpha;                      // B3
    const auto mean_anomaly = detail::absval(tau12) * n15;    // B15
    if (A::template q<15>(3.141592653589793) < mean_anomaly) {
      // P^ = 2 pi / n^ at B4; it does not fit when P >= 16 T (a > 1.82 L), then no reduction.
      const auto period = detail::div<4>(A::template q<7>(6.283185307179586), n15);  // B4
      if (!detail::overflowed<A>()) {
        const auto k = detail::round_to_integer(detail::div<10>(tau12, period));  // B10
        tau = detail::tp_sum3<4>(t_in, u.inv_t_unit, -k, period, Tau{},
                                 typename A::template Q<0>{});
        have_tau = true;
      }
    }
  }
  if (!have_tau) {
    // Unreduced: tau must fit B4 (|t| < 16 T, 21,900 s for the Moon), the exact product t (1/T)
    // rounded once; kepler() chains longer times.
    tau = detail::tp_sum3<4>(t_in, u.inv_t_unit, Tau{}, typename A::template Q<0>{}, Tau{},
                             typename A::template Q<0>{});
    if (detail::overflowed<A>()) {
      if (too_long != nullptr) *too_long = true;
      out.status = Status::out_of_range;
      return out;
    }
  }

  if (ellipse) {
    // 2 pi / sqrt(alpha) at B3, if it fits (a < 1.62 L in flight); otherwise the scale's cap.
    if (A::template q<1>(6.283185307179586 / 7.99) < sqrt_alpha || !A::kFlight)
      chi_max = detail::div<3>(A::template q<3>(6.283185307179586), sqrt_alpha);
    chi = fx::rescale<3>(tau * alpha);  // first guess: chi = alpha tau (exact for a circle)
  } else {
    // Hyperbola: the flight Stumpff range z >= -4 bounds chi by 2/sqrt(-alpha).
    if constexpr (A::kFlight) {
      const auto minus_alpha = -alpha;
      if (A::template q<2>(4.0 / (7.99 * 7.99)) < minus_alpha)
        chi_max = detail::div<3>(A::template q<3>(2.0), fx::sqrt(minus_alpha));
    }
    chi = detail::div<3>(tau, r0);
  }
  if (detail::overflowed<A>()) {
    out.status = Status::out_of_range;
    return out;
  }
  // Bracket of the root: tau(chi) increases with chi (dtau/dchi = r > 0).
  const bool backwards = detail::negative(tau);
  X lo = backwards ? -chi_max : X{};
  X hi = backwards ? X{} : chi_max;
  if constexpr (!A::kFlight) {
    // The reference has no scale cap: widen an open (hyperbolic) bracket until it holds the root.
    for (int i = 0; i < 40; ++i) {
      const X end = backwards ? lo : hi;
      const detail::Universal<A> w = detail::universal<A>(end, alpha);
      const auto t_end = r0 * w.u1 + sigma * w.u2 + w.u3;
      if (ellipse || (backwards ? t_end < tau : tau < t_end)) break;
      (backwards ? lo : hi) = end * 2.0;
    }
  }
  if (!(lo < chi && chi < hi)) chi = lo + (hi - lo) * A::template q<0>(0.5);

  // Newton's method, kept inside the bracket (a step leaving it, or overflowing, bisects).
  // Flight: a few LSB of tau (B4) over r, the evaluation noise floor; the step is still applied.
  const auto tol = A::template q<3>(A::kFlight ? fx::pow2(-21) : 1e-13);
  const auto tol_bracket = A::template q<3>(A::kFlight ? fx::pow2(-19) : 1e-13);
  int it = 0;
  bool converged = false;
  for (; it < kKeplerMaxIter && !converged; ++it) {
    const detail::Universal<A> w = detail::universal<A>(chi, alpha);
    // tau(chi) = r0 U1 + sigma U2 + chi^2 (chi c3), summed in TP and rounded at B4.
    const auto tau_chi = detail::tp_sum3<4>(r0, w.u1, sigma, w.u2, w.chi2, w.chi_c3);
    const auto r = fx::rescale<3>(fx::rescale<6>(r0 * w.u0) + fx::rescale<6>(sigma * w.u1) +
                                  w.u2);  // B3
    const bool bad = detail::overflowed<A>();
    const auto d = tau - tau_chi;  // B4
    if (bad || detail::negative(d)) {
      hi = chi;  // tau(chi) above the target (or beyond the scales)
    } else {
      lo = chi;
    }
    X next = chi;
    if (!bad) next = chi + detail::div<3>(d, r);  // Newton step
    if (bad || detail::overflowed<A>() || next < lo || hi < next)
      next = lo + (hi - lo) * A::template q<0>(0.5);
    // Converged when the step is below tol, or when the bracket has closed to 4 tol: near a
    // full revolution (z -> 4 pi^2) the flight tau(chi) is noisy at ~16 LSB and Newton can
    // alternate between two neighbours.
    converged = detail::absval(next - chi) < tol || hi - lo < tol_bracket;
    chi = next;
  }
  out.iterations = it;
  const detail::Universal<A> w = detail::universal<A>(chi, alpha);
  if (detail::overflowed<A>()) {
    out.status = Status::out_of_range;
    return out;
  }
  // f and g series (normalised).
  const auto f = A::template q<3>(1.0) - detail::div<3>(w.u2, r0);          // B3
  // g = tau - U3 in TP at B4: a DP U3 at B7 would leave g (which multiplies v^0) 2^-21 coarse.
  const auto g = detail::tp_sum3<4>(tau, A::template q<3>(1.0), -w.chi2, w.chi_c3,
                                    typename A::template Q<6>{}, typename A::template Q<1>{});
  const auto rv = f * r0v + g * v0v;                                        // r^/..., B6
  const auto r = fx::rescale<3>(fx::abval(rv));                             // B3
  const auto fdot = -detail::div<1>(detail::div<1>(w.u1, r0), r);           // B1
  const auto gdot = A::template q<3>(1.0) - detail::div<3>(w.u2, r);        // B3
  const auto vv = fx::rescale<2>(fdot * r0v) + fx::rescale<2>(gdot * v0v);  // B2
  out.r = detail::times_pow2<kLog2L, dim::M>(rv);                           // B6 -> B27 m
  out.v = vv * u.v_unit;                                                    // B7 m/cs
  if (detail::overflowed<A>()) {
    out.status = Status::out_of_range;
  } else {
    out.status = converged ? Status::ok : Status::no_convergence;
  }
  return out;
}

}  // namespace detail

// r0 B27 m, v0 B7 m/cs, t B28 cs (either sign), mu B30 m^3/cs^2. An ellipse with P < 16 T
// (21,900 s for the Moon) takes any time in one step (whole periods removed). Otherwise a time
// of 16 T or more is flown as a chain of steps of 2^20 - 1 cs (2.9 h; at most 260 steps, the
// whole B28 range); `iterations` then counts all the Newton steps. Each chained step carries the
// previous step's velocity error, which drifts along track (test_orbit_long).
template <class A>
KeplerResult<A> kepler(const Pos<A>& r0, const Vel<A>& v0, Time<A> t, Mu<A> mu) {
  namespace fx = lgc::fixed;
  bool too_long = false;
  const KeplerResult<A> one = detail::kepler_step<A>(r0, v0, t, mu, &too_long);
  if (!too_long) return one;
  const Time<A> max_step = A::template q<28, dim::Cs>(fx::pow2(20) - 1.0);
  KeplerResult<A> out;
  out.r = r0;
  out.v = v0;
  Time<A> left = t;
  const bool back = detail::negative(t);
  int total = 0;
  for (int i = 0; i < 260; ++i) {
    const bool last = detail::absval(left) < max_step;
    const Time<A> step = last ? left : (back ? -max_step : max_step);
    const KeplerResult<A> k = detail::kepler_step<A>(out.r, out.v, step, mu);
    total += k.iterations;
    if (k.status != Status::ok) {
      out.status = k.status;
      out.iterations = total;
      return out;
    }
    out.r = k.r;
    out.v = k.v;
    if (last) break;
    left = left - step;
  }
  out.status = Status::ok;
  out.iterations = total;
  return out;
}

}  // namespace lgc::orbit
