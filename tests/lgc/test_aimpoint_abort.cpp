// The abort aim point (lgc/targeting/abort_aimpoint.hpp, R-446 8.2) against closed forms, in both
// arithmetics: a LEM riding with the CSM needs no Delta V; a LEM coasting on an ellipse that crosses
// the CSM's circle, with the CSM phased to meet it at the crossing, needs Delta V1 = 0 on that trial
// and closes at the vis-viva velocity difference there.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/units.hpp"

namespace {

namespace lt = lgc::targeting;
using sim::units::kFtToM;
constexpr double kPi = std::numbers::pi;
constexpr double kMu = 4.904e12, kRadius = 1741.6e3;
const double kRc = kRadius + 80.0 * 1852.0;  // the CSM's 80 nm circle (R-446 8.2)

lt::AbortAimInputs co_orbiting() {
  const double v = std::sqrt(kMu / kRc);
  lt::AbortAimInputs in;
  in.r_csm_mci_m = in.r_lem_mci_m = {kRc, 0.0, 0.0};
  in.v_csm_mci_mps = in.v_lem_mci_mps = {0.0, v, 0.0};
  in.t1_s = in.t_csm_s = 100.0;
  in.moon_radius_m = kRadius;
  in.mu_m3ps2 = kMu;
  return in;
}

// Staying on the CSM's orbit meets the CSM at every t_A: Delta V1 = Delta V2 = 0, theta_0 = 0, the
// perilune is the orbit's altitude. Every trial's Delta V_T is fixed-point noise, so the search
// returns the quietest trial it met (flight: up to 0.17 fps of Delta V2 noise at 340 deg, where the
// long-way Lambert degrades, docs/lgc-orbit.md; a few hundredths below 330 deg). Bounds: Delta V1
// 0.02 fps and Delta V2 0.1 fps (test_abort_fig8_2's FlightMatchesReference, up to 330 deg);
// perilune of a circle: r e / (1 + e) for an e of a few 1e-7 from the velocity's LSB, 50 ft.
TEST(AbortAimpoint, CoOrbitingLemNeedsNoDeltaV) {
  for (const auto arith : {lt::Arithmetic::reference, lt::Arithmetic::flight}) {
    const bool fl = arith == lt::Arithmetic::flight;
    lgc::mct_t mct = 0;
    const lt::AbortAimResult r = lt::abort_aimpoint(co_orbiting(), lt::AbortAimConfig{}, arith, &mct);
    ASSERT_TRUE(r.found) << r.status;
    std::printf("%s: %s at phi2 %.2f deg, theta0 %+.2e deg, dV1 %.2e dV2 %.2e fps, perilune %+.1f ft from 80 nm, "
                "%d trials, %lld MCT\n", r.arithmetic.c_str(), r.status.c_str(), r.phi2_deg, r.theta0_deg, r.dv1_fps,
                r.dv2_fps, r.perilune_ft - 80.0 * 1852.0 / kFtToM, r.trials, static_cast<long long>(mct));
    EXPECT_NEAR(r.theta0_deg, 0.0, fl ? 1e-4 : 1e-9);
    EXPECT_NEAR(r.dv1_fps, 0.0, fl ? 0.02 : 1e-6);
    EXPECT_NEAR(r.dv2_fps, 0.0, fl ? 0.1 : 1e-6);
    EXPECT_NEAR(r.perilune_ft, 80.0 * 1852.0 / kFtToM, fl ? 50.0 : 1e-3);
    EXPECT_GT(r.phi2_deg, 185.0);
    EXPECT_LT(r.phi2_deg, 340.0 + 1e-6);
    if (fl) {
      EXPECT_GT(mct, 0);
    }
  }
}

// An ellipse of perilune 50,000 ft and apolune 100 nm crosses the 80 nm circle at true anomaly
// nu_c with cos nu_c = (p / r_c - 1) / e. The LEM starts at perilune (t1 = 0); the CSM is placed
// so that it reaches the outbound crossing's position at the LEM's time of flight there. The trial
// at that t_A is the LEM's own coast: Delta V1 = 0, and Delta V2 = |V_LEM - V_CM| there, with
// V_LEM's radial part sqrt(mu/p) e sin nu_c and horizontal sqrt(mu/p)(1 + e cos nu_c) against the
// CSM's circular speed. The crossing at nu_c (about 145 deg) is taken as the short-way arc, the
// second crossing (360 - nu_c) as the long way.
TEST(AbortAimpoint, TrialOnTheLemsOwnCoastMatchesTheConic) {
  const double rp = kRadius + 50000.0 * kFtToM, ra = kRadius + 100.0 * 1852.0;
  const double a = 0.5 * (rp + ra), e = (ra - rp) / (ra + rp), p = a * (1 - e * e);
  const double n = std::sqrt(kMu / (a * a * a)), nc = std::sqrt(kMu / (kRc * kRc * kRc));
  for (const double sign : {1.0, -1.0}) {
    const double nu_c = sign > 0 ? std::acos((p / kRc - 1.0) / e) : 2 * kPi - std::acos((p / kRc - 1.0) / e);
    const double big_e = 2.0 * std::atan2(std::sqrt(1 - e) * std::sin(nu_c / 2), std::sqrt(1 + e) * std::cos(nu_c / 2));
    double m = big_e - e * std::sin(big_e);
    if (m < 0) m += 2 * kPi;
    const double tof = m / n;
    const double vr = std::sqrt(kMu / p) * e * std::sin(nu_c), vt = std::sqrt(kMu / p) * (1 + e * std::cos(nu_c));
    const double dv2_exact = std::hypot(vr, vt - std::sqrt(kMu / kRc)) / kFtToM;
    // The CSM at t = 0: at the crossing's angle less its travel over the time of flight.
    const double th0 = nu_c - nc * tof, vc = std::sqrt(kMu / kRc);
    lt::AbortAimInputs in;
    in.r_lem_mci_m = {rp, 0.0, 0.0};
    in.v_lem_mci_mps = {0.0, std::sqrt(kMu / p) * (1 + e), 0.0};
    in.r_csm_mci_m = {kRc * std::cos(th0), kRc * std::sin(th0), 0.0};
    in.v_csm_mci_mps = {-vc * std::sin(th0), vc * std::cos(th0), 0.0};
    in.moon_radius_m = kRadius;
    in.mu_m3ps2 = kMu;
    auto check = [&](auto arith_tag, double dv1_bound, double dv2_bound) {
      using A = decltype(arith_tag);
      const lt::AbortAimProblem<A> pr = lt::scale_abort_problem<A>(in, lt::AbortAimConfig{});
      const auto csm = lt::OrbitCalls<A>::kepler(pr.r_csm, pr.v_csm, lt::scale_time<A>(tof), pr.k.mu);
      ASSERT_TRUE(csm.ok);
      const auto nrm = lt::orbit_normal<A>(pr.r_csm, pr.v_csm);
      const lt::Candidate<A> c =
          lt::evaluate_candidate<A>(pr.k, pr.r1, nrm, csm.r, csm.v, lt::scale_time<A>(tof), &pr.v_before);
      ASSERT_TRUE(c.solved);
      const double dv1 = A::value(c.dv1) * 100.0 / kFtToM, dv2 = A::value(c.dv2) * 100.0 / kFtToM;
      const double phi = A::value(c.phi) * 360.0;
      std::printf("%s, crossing at %.3f deg (t_A %.1f s): phi %+.2e deg, dV1 %.2e fps, dV2 %.4f (exact %.4f) fps, "
                  "perilune %+.2f m\n", A::kFlight ? "flight" : "reference", nu_c * 180.0 / kPi, tof,
                  phi - nu_c * 180.0 / kPi, dv1, dv2, dv2_exact, A::value(c.perilune_alt) - 50000.0 * kFtToM);
      EXPECT_NEAR(phi, nu_c * 180.0 / kPi, A::kFlight ? 1e-3 : 1e-7);
      EXPECT_NEAR(dv1, 0.0, dv1_bound);
      EXPECT_NEAR(dv2, dv2_exact, dv2_bound);
      EXPECT_NEAR(A::value(c.perilune_alt), 50000.0 * kFtToM, A::kFlight ? 15.0 : 1e-4);
    };
    // Flight: 0.02 / 0.1 fps, the trial's noise as above; the perilune within 15 m (8 m from the
    // Lambert's velocity, test_abort_fig8_2's derivation, and the perilune formula's B21 r).
    check(lgc::fixed::RefArith{}, 1e-6, 1e-6);
    check(lgc::fixed::FlightArith{}, 0.02, 0.1);
  }
}

// The LEM 30 deg ahead of the CSM on its circle: Point 1 (phi 340 deg from the LEM) is 370 deg of
// CSM travel away, more than a revolution (formed in time, not as an angle, which would wrap). Both
// arithmetics find the same aim point: Delta V_T within 0.1 fps, as on Fig. 8.2. Delta V_T rises
// from phi_start here, so the minimum may lie beyond the range: constrained.
TEST(AbortAimpoint, LemFarAheadNeedsMoreThanOneRevolutionOfCsmTravel) {
  lt::AbortAimInputs in = co_orbiting();
  const double lead = 30.0 * kPi / 180.0, v = std::sqrt(kMu / kRc);
  in.r_lem_mci_m = {kRc * std::cos(lead), kRc * std::sin(lead), 0.0};
  in.v_lem_mci_mps = {-v * std::sin(lead), v * std::cos(lead), 0.0};
  const lt::AbortAimResult ref = lt::abort_aimpoint(in, lt::AbortAimConfig{}, lt::Arithmetic::reference);
  const lt::AbortAimResult fl = lt::abort_aimpoint(in, lt::AbortAimConfig{}, lt::Arithmetic::flight);
  std::printf("LEM 30 deg ahead: reference %s phi2 %.2f t_A %.1f s dVT %.3f; flight %s phi2 %.2f t_A %.1f s dVT %.3f\n",
              ref.status.c_str(), ref.phi2_deg, ref.t_a_s, ref.dvt_fps, fl.status.c_str(), fl.phi2_deg, fl.t_a_s,
              fl.dvt_fps);
  ASSERT_TRUE(ref.found && fl.found);
  EXPECT_NEAR(ref.theta0_deg, -30.0, 1e-9);
  EXPECT_EQ(ref.status, "constrained");
  EXPECT_EQ(fl.status, ref.status);
  EXPECT_NEAR(fl.dvt_fps, ref.dvt_fps, 0.1);
  // The CSM's travel to the aim point is phi_2 + 30 deg (the circle: travel = n t_A).
  EXPECT_NEAR(ref.t_a_s * std::sqrt(kMu / (kRc * kRc * kRc)) * 180.0 / kPi, ref.phi2_deg + 30.0, 1e-6);
}

}  // namespace
