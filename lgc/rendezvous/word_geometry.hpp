#pragma once
// P20's mark geometry on the LGC's words (R-446 Figs. 7.6, 7.8, 7.9), written once over the
// arithmetic policy: the measurement axes, the line of sight the RR and IMU CDU counters give,
// its angles beta and theta, and the estimated measurement q-hat with the b-vector, from the
// estimated LEM and CSM states at the mark. FlightArith runs it on the flight trig/SQRT/UNIT
// and charges their MCTs; RefArith is its double twin (number for number the same meaning).
//
// Scales (docs/lgc-rendezvous.md, "P20's navigation on the words"):
//   positions B24 m (RN's), velocities B7 m/cs (VN's), unit vectors B1 (UNIT's), angles B0 rev,
//   range rate B7 m/cs (u . V_CL rounded back to VN's scale).
// The b-vector is carried as blocks (position, velocity, bias): each a B1 mantissa with its own
// exponent, because its size runs over six orders: an angle's position part is 1 / (2 pi R) rev
// per metre, from 2.3e-7 at 700 km to 1e-3 at 150 m. The navigator scales each block to its state
// group and picks the mark's measurement scale from the result (NORM), word_navigator.hpp.
//
// The b-vectors are Fig. 7.8's in the cancelled form measurement.hpp derives (finite at
// beta = 0), taken to the unit line of sight u = R_CL / R_CL:
//   range rate  d/dR_CL = (V_CL - u (u . V_CL)) / R,   d/dV_CL = u                   (Fig. 7.8)
//   beta        d/dR_CL = (j - u (u . j)) / (2 pi R A_u)          [rev/m]           (Fig. 7.8)
//   theta       d/dR_CL = ((u . k) i - (u . i) k) / (2 pi R A_u^2) [rev/m]           (Fig. 7.8)
//   range       d/dR_CL = u                                        (Ref. 7.4, not in Fig. 7.8)
// with A_u = sqrt((u . i)^2 + (u . k)^2) the line of sight's part in the i-k plane, and minus
// each for the LEM state (R_CL = R_CM - R_LEM).
#include <cstdint>

#include "lgc/fixed/arith.hpp"
#include "lgc/guidance/scaled_ops.hpp"
#include "lgc/rendezvous/nav_types.hpp"
#include "lgc/rendezvous/word_ops.hpp"

namespace lgc::rendezvous::word {

namespace dim = fx::dim;

template <class A>
using Pos = typename A::template V<24, dim::M>;  // B24 m
template <class A>
using Vel = typename A::template V<7, dim::MPerCs>;  // B7 m/cs
template <class A>
using Unit = typename A::template V<1>;  // B1
template <class A>
using Ang = typename A::template Q<0, dim::Rev>;  // B0 rev
template <class A>
using Range = typename A::template Q<24, dim::M>;  // B24 m
template <class A>
using RangeRate = typename A::template Q<7, dim::MPerCs>;  // B7 m/cs (VN's)

// R-446 Fig. 7.6's axes as P20 takes them: i along the estimated line of sight, j toward the CSM
// orbit normal (its part across i), k = i x j.
template <class A>
struct Frame {
  Unit<A> i, j, k;
};

template <class A>
Frame<A> mark_frame(const Pos<A>& r_cl, const Pos<A>& r_cm, const Vel<A>& v_cm) {
  using fx::rescale;
  Frame<A> f;
  f.i = fx::unit(r_cl);
  const Unit<A> n = fx::unit(fx::cross(r_cm, v_cm));
  const auto ni = rescale<1>(fx::dot(n, f.i));
  f.j = fx::unit(n - rescale<1>(f.i * ni));
  f.k = rescale<1>(fx::cross(f.i, f.j));
  return f;
}

namespace detail {
// The three rotations of C_body_to_sm = Ry(inner) Rz(middle) Rx(outer) (imu_model/gimbal.hpp),
// applied to a vector one gimbal at a time (4 DMPR and 2 DAD each, no matrix formed).
template <class A>
Unit<A> rotate(const Unit<A>& v, Ang<A> angle, int axis) {
  using fx::rescale;
  const auto s = fx::sin(angle), c = fx::cos(angle);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Unit<A> r = v;
  r[a] = rescale<1>(c * v[a] - s * v[b]);
  r[b] = rescale<1>(s * v[a] + c * v[b]);
  return r;
}
}  // namespace detail

// The measured line of sight in reference axes from the mark's counters (MARKCDU: OPTX shaft,
// OPTY trunnion, CDUX outer, CDUY inner, CDUZ middle): the RR boresight on the navigation base
// (sin S cos T, -sin T, cos S cos T) (docs/sensors-radar.md), the IMU gimbals to the stable
// member, REFSMMAT transposed to the reference.
template <class A>
Unit<A> measured_los(const std::int32_t (&cdu)[5], const typename A::template M<1>& refsmmat) {
  using fx::rescale;
  const auto ss = fx::sin(cdu_angle<A>(cdu[0])), cs = fx::cos(cdu_angle<A>(cdu[0]));
  const auto st = fx::sin(cdu_angle<A>(cdu[1])), ct = fx::cos(cdu_angle<A>(cdu[1]));
  Unit<A> l{{rescale<1>(ss * ct), -st, rescale<1>(cs * ct)}};
  l = detail::rotate<A>(l, cdu_angle<A>(cdu[2]), 0);  // Rx(outer)
  l = detail::rotate<A>(l, cdu_angle<A>(cdu[4]), 2);  // Rz(middle)
  l = detail::rotate<A>(l, cdu_angle<A>(cdu[3]), 1);  // Ry(inner)
  return rescale<1>(fx::vxm(l, refsmmat));            // REFSMMAT^T l
}

// beta and theta of a unit vector on the axes (R-446 Fig. 7.9): beta = asin(l . j),
// theta = asin(-(l . k) / A) with A = |l| projected on the i-k plane. Fig. 7.9's asin branch
// holds for l . i > 0, which the axes (i along the estimated line of sight) give.
template <class A>
struct Angles {
  Ang<A> beta{}, theta{};
  typename A::template Q<1> a{};  // A_u
};
template <class A>
Angles<A> angles(const Unit<A>& l, const Frame<A>& f) {
  using fx::rescale;
  const auto x = rescale<1>(fx::dot(l, f.i)), y = rescale<1>(fx::dot(l, f.j)), z = rescale<1>(fx::dot(l, f.k));
  Angles<A> g;
  g.a = fx::sqrt(x * x + z * z);  // B2 -> B1
  g.beta = fx::arcsin(y);
  g.theta = fx::arcsin(guidance::div<1>(-z, g.a));
  return g;
}

// One block of b (d q / d state, the LEM-state sign applied): value = m * 2^exp, m at B1 with
// its largest component in [1/2, 1).
template <class A>
struct Block {
  Unit<A> m{};
  int exp = 0;
};
template <class A, class V>
Block<A> block(const V& v, int exp) {
  const int l = order(v);
  Block<A> b;
  if (l == -127) return b;
  for (int c = 0; c < 3; ++c) b.m[c] = shifted<1>(v[c], -l);
  b.exp = exp + l;
  return b;
}

template <class A>
struct Geometry {
  Range<A> range{};          // R, the estimated range
  RangeRate<A> rdot_hat{};   // u . V_CL
  Ang<A> beta_hat{}, theta_hat{};
  Block<A> pos, vel;         // d q / d R_LEM, d q / d V_LEM
  bool has_vel = false;
};

// q-hat and b for one measurement type from the estimated LEM and CSM states at the mark.
template <class A>
Geometry<A> geometry(Meas type, const Pos<A>& r_lem, const Vel<A>& v_lem, const Pos<A>& r_cm, const Vel<A>& v_cm,
                     const Frame<A>& f) {
  using fx::rescale;
  const Pos<A> r = r_cm - r_lem;  // R_CL
  const Vel<A> v = v_cm - v_lem;  // V_CL
  // The estimated line of sight now: the axes' i was it before the cycle's first mark, which moved
  // the estimate.
  const Unit<A> u = fx::unit(r);
  Geometry<A> g;
  g.range = fx::abval(r);
  // R = Rn 2^LR, Rn in [1/2, 1): the divisor of the position parts, from R_CL normalised first
  // (VNORM, then ABVAL): ABVAL's B24 result would keep only R / 6 cm of R's bits, 3e-5 of it at
  // 1 km.
  const int lc = order(r) + 1;
  typename A::template V<0> rs;
  for (int c = 0; c < 3; ++c) rs[c] = shifted<0>(r[c], -lc);  // |rs| in [1/4, 0.87)
  const auto rs_abs = fx::abval(rs);
  const int l2r = order(rs_abs);
  const auto rn = shifted<0>(rs_abs, -l2r);
  const int lr = lc + l2r;
  const auto inv_two_pi = A::template q<0>(0.15915494309189535);
  switch (type) {
    case Meas::Range:
      g.pos = block<A>(-u, 0);
      break;
    case Meas::RangeRate: {
      g.rdot_hat = rescale<7>(fx::dot(u, v));
      const auto v_perp = v - rescale<7>(u * g.rdot_hat);  // B7 m/cs
      Vel<A> q;
      for (int c = 0; c < 3; ++c) q[c] = -v_perp[c] / rn;  // -V_perp / Rn, B7 (|V_perp| < 2^7 Rn)
      g.pos = block<A>(q, -lr);
      g.vel = block<A>(-u, 0);
      g.has_vel = true;
      break;
    }
    case Meas::Beta:
    case Meas::Theta: {
      const Angles<A> e = angles<A>(u, f);
      g.beta_hat = e.beta;
      g.theta_hat = e.theta;
      const auto xu = rescale<1>(fx::dot(u, f.i)), yu = rescale<1>(fx::dot(u, f.j)), zu = rescale<1>(fx::dot(u, f.k));
      if (type == Meas::Beta) {
        // -(j - u (u . j)) / (2 pi R A_u)
        const auto ra = shifted<0>(rn * e.a, 0);  // Rn A_u, in (1/4, 1)
        const int l2 = order(ra);
        const auto c = inv_two_pi / shifted<0>(ra, -l2);  // in (0.159, 0.32]
        const Unit<A> vb = f.j - rescale<1>(u * yu);
        Unit<A> q;
        for (int k = 0; k < 3; ++k) q[k] = -rescale<1>(vb[k] * c);
        g.pos = block<A>(q, -lr - l2);
      } else {
        // -((u . k) i - (u . i) k) / (2 pi R A_u^2)
        const auto ra2 = shifted<0>(rescale<1>(rn * e.a) * e.a, 0);
        const int l2 = order(ra2);
        const auto c = inv_two_pi / shifted<0>(ra2, -l2);
        const Unit<A> vt = rescale<1>(f.i * zu - f.k * xu);
        Unit<A> q;
        for (int k = 0; k < 3; ++k) q[k] = -rescale<1>(vt[k] * c);
        g.pos = block<A>(q, -lr - l2);
      }
      break;
    }
    default:
      break;  // the angle rates: not marks of P20
  }
  return g;
}

}  // namespace lgc::rendezvous::word
