#pragma once
// One pass of R-446 Fig. 5.6 for a trial aim point: Lambert from the injection point R'_LEM to the
// CSM's position R_CM(t_A) in t_A gives the injection velocity V1; Kepler carries the LEM with V1
// for t_A to the aim point, where Delta V2 = V_LEM(t_A) - V_CM(t_A); the trial is checked against
// the Delta V_T and perilune limits.
#include "lgc/targeting/aimpoint_geometry.hpp"

namespace lgc::targeting {

// The program's constants, scaled once at its start.
template <class A>
struct Constants {
  using S = Scaled<A>;
  typename A::template Q<30, fx::Dim<3, -2>> mu;  // m^3/cs^2 at the conic routines' B30
  typename A::template Q<22, dim::M> moon_radius;  // perilune altitudes are taken above it
  typename S::Spd dv_limit;
  typename A::template Q<22, dim::M> perilune_min;
};

template <class A>
struct Candidate {
  using S = Scaled<A>;
  typename S::Time t_a{};
  typename S::Pos r_aim{};            // R_CM(t_A)
  typename S::Vel v_csm_aim{};        // V_CM(t_A)
  typename S::Vel v1{};               // required injection velocity (= Delta V1 on the surface)
  typename S::Vel v_lem_aim{};        // V_LEM(t_A) from the Kepler step
  typename S::Spd dv1{}, dv2{}, dvt{};
  typename A::template Q<22, dim::M> perilune_alt{};
  typename S::Angle gamma1{};         // injection flight-path angle
  typename S::Angle phi{};            // central angle from R'_LEM to the aim point, [0, 1) rev
  typename S::Len aim_miss{};
  bool solved = false, dv_ok = false, perilune_ok = false;
  bool ok() const { return solved && dv_ok && perilune_ok; }
};

// Perilune altitude and flight-path angle of the coast from r with velocity v, from its a and e
// as R-446 Sec. 5.4 does ("computed from the semimajor axis a and eccentricity e"). Written in
// dimensionless form so that the fixed-point instance never cancels large numbers:
//   nu = r v^2 / mu,  p / r = nu cos^2(gamma),  e^2 = sin^2(gamma) + (nu - 1)^2 cos^2(gamma),
//   r_p = p / (1 + e).
template <class A>
void perilune_and_gamma(const Constants<A>& k, const typename Scaled<A>::Pos& r, const typename Scaled<A>::Vel& v,
                        Candidate<A>& c) {
  const auto ur = fx::unit(r);
  const auto uv = fx::unit(v);
  const auto r0 = fx::rescale<21>(fx::abval(r));  // 1.9e6 m is fraction 0.9 at B21
  const auto v2 = fx::vsq(fx::rescale<5>(v));     // 17 m/cs is fraction 0.53 at B5; v^2 at B10
  const auto nu = r0 * v2 / k.mu;                 // B31 / B30 = B1 (fractions 0.26 < 0.46)
  const auto sin_g = fx::rescale<1>(fx::dot(ur, uv));
  const auto cos2_g = fx::rescale<1>(fx::vsq(fx::cross(ur, uv)));  // B4 -> B1
  const auto s0 = fx::rescale<0>(sin_g);
  const auto nu_m1 = fx::rescale<0>(nu - A::template q<1>(1.0));
  const auto e2 = s0 * s0 + fx::rescale<0>(nu_m1 * nu_m1 * cos2_g);  // B0 (an ellipse: e < 1)
  const auto e = fx::sqrt(e2);                                         // B0
  const auto p_over_r = nu * cos2_g;                                   // B2
  const auto one_plus_e = fx::rescale<1>(e) + A::template q<1>(1.0);  // B1
  const auto rp_over_r = p_over_r / one_plus_e;                        // B1
  c.perilune_alt = r0 * rp_over_r - k.moon_radius;                     // B22 m
  c.gamma1 = fx::arcsin(sin_g);
}

// Fig. 5.6 for one trial: the CSM is already at the aim point (r_aim, v_csm_aim) at t_A after
// injection. long_way: the transfer covers more than 180 deg about n_csm.
// v_before: the LEM's velocity V'_LEM at the injection point before the burn, for an injection
// from orbit (Fig. 5.6 "is general in the sense that the procedure could be used ... when the LEM
// is in a parking orbit"; the coast aborts of R-446 8.2): then Delta V1 = |V1 - V'_LEM|. Null for
// the surface launch (V'_LEM = 0, Delta V1 = |V1|, Sec. 5.4).
template <class A>
Candidate<A> evaluate_candidate(const Constants<A>& k, const typename Scaled<A>::Pos& r_injection,
                                const typename Scaled<A>::Unit& n_csm, const typename Scaled<A>::Pos& r_aim,
                                const typename Scaled<A>::Vel& v_csm_aim, typename Scaled<A>::Time t_a,
                                const typename Scaled<A>::Vel* v_before = nullptr) {
  using O = OrbitCalls<A>;
  Candidate<A> c;
  c.t_a = t_a;
  c.r_aim = r_aim;
  c.v_csm_aim = v_csm_aim;
  c.phi = angle_about<A>(fx::unit(r_injection), fx::unit(r_aim), n_csm);
  const bool long_way = c.phi > A::template q<0, dim::Rev>(0.5);
  const auto transfer = O::lambert(r_injection, r_aim, t_a, n_csm, long_way, k.mu);
  if (!transfer.ok) return c;
  c.v1 = transfer.v1;
  // Fig. 5.6 carries the LEM to the aim point with Kepler ("already stored in the LGC").
  const auto arrive = O::kepler(r_injection, c.v1, t_a, k.mu);
  if (!arrive.ok) return c;
  c.solved = true;
  c.v_lem_aim = arrive.v;
  c.aim_miss = fx::abval(arrive.r - r_aim);
  // Surface launch: V'_LEM = 0, so Delta V1 = V1 (Sec. 5.4); from orbit Delta V1 = V1 - V'_LEM.
  c.dv1 = v_before == nullptr ? fx::abval(c.v1) : fx::abval(c.v1 - *v_before);
  c.dv2 = fx::abval(c.v_lem_aim - v_csm_aim);
  c.dvt = c.dv1 + c.dv2;
  perilune_and_gamma<A>(k, r_injection, c.v1, c);
  c.dv_ok = c.dvt <= k.dv_limit;
  c.perilune_ok = c.perilune_alt >= k.perilune_min;
  return c;
}

}  // namespace lgc::targeting
