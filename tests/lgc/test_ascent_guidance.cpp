// Unit checks of the powered ascent guidance (lgc/guidance) against independent truths: the
// exponential, the E matrix solving R-446 Eqs. 6.21-6.22, the 1/a_T filter against the rocket
// equation (App. B), the pass-and-a-half T_go (Eq. 6.58), and the R-446 case geometry, which must be
// the prelaunch targeting's reading of I0 (one geometry for both, issue 18).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include <Eigen/Dense>

#include "tools/ground/ascent_case.hpp"
#include "lgc/guidance/e_guidance.hpp"
#include "lgc/targeting/aimpoint_candidate.hpp"
#include "lgc/targeting/aimpoint_setup.hpp"

namespace {

namespace fx = lgc::fixed;
namespace lg = lgc::guidance;
using F = fx::FlightArith;
using R = fx::RefArith;

TEST(AscentExp, MatchesLibmInBothArithmetics) {
  double worst = 0;
  for (double x = -0.5; x < 0.99; x += 0.01) {
    const double f = lg::exp_neg<F>(F::q<0>(x)).to_double();
    const double r = lg::exp_neg<R>(x);
    // Series truncated after y^5 (y = x/8): relative error y^6 e^|y| / 720, times 8 after the squarings.
    const double y = x / 8;
    EXPECT_NEAR(r, std::exp(-x), 1.01 * 8 * std::exp(-x) * std::pow(y, 6) * std::exp(std::fabs(y)) / 720 + 1e-15);
    worst = std::max(worst, std::fabs(f - std::exp(-x)));
  }
  std::printf("exp_neg flight worst error %.2e\n", worst);
  // Bound: six roundings of one B1 LSB (3.7e-9) in the series, amplified 8 times by the squarings.
  EXPECT_LT(worst, 8 * 6 * 3.73e-9);
}

// A rocket of constant thrust: 3500 lbf, Isp 306 s, 10,500 lb at t = 0 (R-446 Sec. 6.3).
struct Rocket {
  double ve = 306 * 9.80665, m0 = 10500 * 0.45359237, f = 3500 * 4.4482216152605;
  double mdot() const { return f / ve; }
  double dv(double t0, double t1) const { return ve * std::log((m0 - mdot() * t0) / (m0 - mdot() * t1)); }
  double a(double t) const { return f / (m0 - mdot() * t); }
};

template <class A>
typename lg::EGuidance<A>::Output cycle(lg::EGuidance<A>& g, double t, double r_m, double rdot, double vth,
                                        double dv, const typename lg::EGuidance<A>::Targets& tg) {
  typename lg::EGuidance<A>::Nav nav;
  nav.t = A::template q<19, fx::dim::Cs>(t * 100);
  nav.r = A::template v<24, fx::dim::M>(r_m, 0, 0);
  nav.v = A::template v<7, fx::dim::MPerCs>(rdot / 100, vth / 100, 0);
  nav.dv = A::template v<1, fx::dim::MPerCs>(0, dv / 100, 0);
  nav.dt = A::template q<17, fx::dim::Cs>(200);
  nav.thrusting_whole_cycle = true;
  return g.step(nav, tg);
}

template <class A>
typename lg::EGuidance<A>::Targets targets() {
  typename lg::EGuidance<A>::Targets tg;
  tg.r_d = A::template q<24, fx::dim::M>(1741.6e3 + 18288.0);
  tg.rdot_d = A::template q<7, fx::dim::MPerCs>(0.06);
  tg.vtheta_d = A::template q<7, fx::dim::MPerCs>(17.0);
  tg.n_plane = A::template v<1>(0, 0, 1);
  return tg;
}

template <class A>
void check_e_matrix() {
  Rocket rk;
  lg::EGuidance<A> g;
  const auto tg = targets<A>();
  const double r0 = 1741.6e3 + 2000, rdot0 = 15.0, vth0 = 300.0;
  cycle<A>(g, 20, r0, rdot0, vth0, rk.dv(18, 20), tg);
  const auto o = cycle<A>(g, 22, r0, rdot0, vth0, rk.dv(20, 22), tg);
  const double t = A::value(o.t_go);  // cs
  const double c1 = A::value(o.c1), c2 = A::value(o.c2);
  const double rd = A::value(tg.r_d), rdd = A::value(tg.rdot_d);
  // Eqs. 6.21, 6.22 (p1 = 1, p2 = T - t), in m and cs.
  const double lhs1 = rdd - rdot0 / 100, rhs1 = t * c1 + t * t / 2 * c2;
  const double lhs2 = rd - r0 - rdot0 / 100 * t, rhs2 = t * t / 2 * c1 + t * t * t / 3 * c2;
  std::printf("E matrix (%s): T_go %.2f s, r' residual %.2e m/cs, r residual %.3f m\n",
              A::kFlight ? "flight" : "ref", t / 100, rhs1 - lhs1, rhs2 - lhs2);
  EXPECT_NEAR(rhs1, lhs1, A::kFlight ? 2e-4 : 1e-12);
  EXPECT_NEAR(rhs2, lhs2, A::kFlight ? 2.0 : 1e-6);
}
TEST(AscentEMatrix, SolvesRadiusAndRadialRateConditionsRef) { check_e_matrix<R>(); }
TEST(AscentEMatrix, SolvesRadiusAndRadialRateConditionsFlight) { check_e_matrix<F>(); }

template <class A>
void check_filter() {
  Rocket rk;
  lg::EGuidance<A> g(lg::EGuidanceParams{.ve_nominal_mps = 2800.0});  // a wrong prior
  const auto tg = targets<A>();
  typename lg::EGuidance<A>::Output o;
  for (int k = 1; k <= 10; ++k)
    o = cycle<A>(g, 2.0 * k, 1741.6e3 + 100 * k, 10, 10 * k, rk.dv(2.0 * (k - 1), 2.0 * k), tg);
  const double ve = A::value(o.v_e) * 100, a = A::value(o.a_t) * 1e4, tau = A::value(o.tau) / 100;
  std::printf("1/a_T filter (%s): v_e %.3f (true %.3f) m/s, a_T %.5f (true %.5f) m/s^2, tau %.2f (true %.2f) s\n",
              A::kFlight ? "flight" : "ref", ve, rk.ve, a, rk.a(20), tau, rk.ve / rk.a(20));
  EXPECT_NEAR(ve, rk.ve, A::kFlight ? 0.1 : 1e-6 * rk.ve);
  // dt/|dv| is the reciprocal of the cycle's mean acceleration, read at the mid-point: exact
  // for 1/a_T linear in t up to (dt/tau)^2/12 relative (the log's second-order term).
  const double bias = std::pow(2.0 / (rk.ve / rk.a(20)), 2) / 12;
  EXPECT_NEAR(a, rk.a(20), A::kFlight ? 1e-5 : 2 * bias * rk.a(20));
  EXPECT_NEAR(tau, rk.ve / rk.a(20), A::kFlight ? 0.1 : 3 * bias * rk.ve / rk.a(20));
}
TEST(AscentFilter, RecoversExhaustVelocityFromRocketEquationRef) { check_filter<R>(); }
TEST(AscentFilter, RecoversExhaustVelocityFromRocketEquationFlight) { check_filter<F>(); }

// Eq. 6.58: after the first cycle's full iteration, one decremented pass keeps T_go consistent:
// with the state unchanged but 2 s later, T_go drops by about 2 s (the time elapsed).
TEST(AscentTgo, PassAndAHalfTracksElapsedTime) {
  Rocket rk;
  lg::EGuidance<R> g;
  const auto tg = targets<R>();
  cycle<R>(g, 2, 1741.6e3 + 30, 10, 5, rk.dv(0, 2), tg);
  const auto o1 = cycle<R>(g, 4, 1741.6e3 + 60, 15, 10, rk.dv(2, 4), tg);
  std::printf("T_go at 4 s: %.2f s (full ascent R-446: 421)\n", o1.t_go / 100);
  EXPECT_NEAR(o1.t_go / 100, 417, 6);  // about 421 s from ignition
}

TEST(AscentCase, FreeFallTimesAgainstFig6_8And6_10) {
  ground::AscentCaseSpec s;
  const auto c8 = ground::make_ascent_case(s);
  s.phi_ff_deg = 213.5;
  const auto c10 = ground::make_ascent_case(s);
  std::printf("t_FF %.1f s (R-446 Fig. 6.8: 2963), TOF %.1f (3384); t_FF %.1f (Fig. 6.10: 4611 - 421 = 4190), TOF %.1f (4611)\n",
              c8.t_ff_s, c8.tof_s, c10.t_ff_s, c10.tof_s);
  EXPECT_NEAR(c8.t_ff_s, 2963, 10);
  EXPECT_NEAR(c10.tof_s, 4611, 10);
  // The CSM's circular orbit from its elements reaches the aim point at TOF.
  const double r = s.moon_radius_m + 80 * 1852.0;
  const double u = c8.csm.phase_deg * M_PI / 180 + c8.csm_rate_radps * c8.tof_s;
  const double node = c8.csm.node_deg * M_PI / 180, inc = c8.csm.inclination_deg * M_PI / 180;
  const double x = r * (std::cos(node) * std::cos(u) - std::sin(node) * std::cos(inc) * std::sin(u));
  const double y = r * (std::sin(node) * std::cos(u) + std::cos(node) * std::cos(inc) * std::sin(u));
  const double z = r * std::sin(inc) * std::sin(u);
  EXPECT_NEAR(x, c8.r_aim_mci_m[0], 1e-3);
  EXPECT_NEAR(y, c8.r_aim_mci_m[1], 1e-3);
  EXPECT_NEAR(z, c8.r_aim_mci_m[2], 1e-3);
}

// One reading of I0 for the ascent and the prelaunch targeting (R-446 5.3-5.4): the ground's
// ascent case, handed to lgc/targeting as its prelaunch load (the CSM and the site at the nominal
// ignition), must give back the case's own R'_LEM, I0, phi_FF and theta_0. Truth: the case's
// parameters; the construction on each side is written separately (ascent_case.cpp analytic,
// aimpoint_geometry.hpp by rotation about the CSM orbit normal). Both families, and I0 = 2.2 deg.
TEST(AscentCase, OneI0GeometryWithThePrelaunchTargeting) {
  namespace tg = lgc::targeting;
  constexpr double kD = M_PI / 180;
  for (const auto& [phi_ff, i0] : {std::pair{153.5, 0.5}, {213.5, 0.5}, {132.5, 2.2}}) {
    ground::AscentCaseSpec s;
    s.phi_ff_deg = phi_ff;
    s.i0_deg = i0;
    s.ignition_s = 0.0;  // the Moon-fixed frame is MCI at t = 0: the site vector is its lat/lon
    const auto c = ground::make_ascent_case(s);
    const double r_csm = s.moon_radius_m + s.csm_altitude_nm * 1852.0, vc = std::sqrt(s.mu_m3ps2 / r_csm);
    const double u0 = c.csm.phase_deg * kD;  // equatorial CSM orbit (node 0, inclination 0)
    ASSERT_NEAR(c.csm.inclination_deg, 0.0, 0.0);
    tg::AimpointInputs in;
    in.moon_radius_m = s.moon_radius_m;
    in.mu_m3ps2 = s.mu_m3ps2;
    in.r_csm_mci_m = {r_csm * std::cos(u0), r_csm * std::sin(u0), 0.0};
    in.v_csm_mci_mps = {-vc * std::sin(u0), vc * std::cos(u0), 0.0};
    const double la = c.site.latitude_deg * kD, lo = c.site.longitude_deg * kD;
    in.r_site_mci_m = {s.moon_radius_m * std::cos(la) * std::cos(lo), s.moon_radius_m * std::cos(la) * std::sin(lo),
                       s.moon_radius_m * std::sin(la)};
    tg::AimpointConfig cfg;
    cfg.ascent_arc_deg = s.powered_range_deg;
    cfg.injection_altitude_ft = s.burnout_altitude_ft;
    const auto st = tg::make_setup<R>(in, cfg);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(R::value(st.r_injection[k]), c.r_injection_mci_m[k], 1e-3) << k;
    EXPECT_NEAR(R::value(st.site_out_of_plane) * 360, i0, 1e-9);
    // phi_FF: the targeting's central angle from R'_LEM to the aim point.
    const auto r_aim = tg::scale_position<R>(c.r_aim_mci_m);
    EXPECT_NEAR(R::value(tg::angle_about<R>(fx::unit(st.r_injection), fx::unit(r_aim), st.n)) * 360, phi_ff, 1e-9);
    // theta_0: the targeting's separation angle of the CSM at the nominal injection time.
    const double u1 = u0 + c.csm_rate_radps * s.powered_time_s;
    const auto r_csm1 = tg::scale_position<R>({r_csm * std::cos(u1), r_csm * std::sin(u1), 0.0});
    EXPECT_NEAR(R::value(tg::separation_angle<R>(st.u_injection_plane, r_csm1, st.n)) * 360, s.theta0_deg, 1e-9);
    // The target plane is the plane of R'_LEM and the aim point, in the sense of the motion.
    const Eigen::Vector3d ri(c.r_injection_mci_m.data()), ra(c.r_aim_mci_m.data()), n(c.n_plane.data());
    EXPECT_NEAR(n.dot(ri), 0.0, 1e-6 * ri.norm());
    EXPECT_NEAR(n.dot(ra), 0.0, 1e-6 * ra.norm());
    std::printf("phi_FF %.1f, I0 %.1f: R'_LEM %.1f deg out of the CSM plane, planes %.3f deg apart, t_FF %.1f s\n",
                phi_ff, i0, std::asin(ri.normalized()[2]) / kD, c.wedge_deg, c.t_ff_s);
  }
}

}  // namespace
