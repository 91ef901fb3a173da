// The terminal-phase computations against a two-body RK4 written in the test (test_rndz_truth.hpp):
// the Fig. 7.14/7.15 aim point and Lambert velocity (both arithmetics), and the thrust guidance of
// a thrust period (7.6.1) flown on a constant-thrust integrator with its own mass flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lgc/rendezvous/terminal_reference.hpp"
#include "test_rndz_truth.hpp"
#include "sim/core/units.hpp"

namespace {

namespace tm = lgc::rendezvous::terminal;
namespace lo = lgc::orbit;
using R = lgc::fixed::RefArith;
using F = lgc::fixed::FlightArith;
using rndz_truth::S6;
using sim::units::kFtToM;
using sim::units::kNmToM;
constexpr double kMu = rndz_truth::kMu;

// CSM in an 80 nm circular orbit, the LEM `range_m` behind and below it on a near-collision
// course closing at `rdot_fps` (the terminal geometry of 7.6).
struct Pair {
  S6 lem, csm;
};
Pair terminal_pair(double range_m, double rdot_fps) {
  const double rc = rndz_truth::kRMoon + 80 * kNmToM, vc = std::sqrt(kMu / rc);
  Pair p;
  p.csm = {rc, 0, 0, 0, vc, 0};
  const double u[3] = {0.2, 0.978, 0.06};  // line of sight LEM -> CSM: mostly along track, rising
  const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int c = 0; c < 3; ++c) {
    p.lem[c] = p.csm[c] - range_m * u[c] / n;
    p.lem[3 + c] = p.csm[3 + c] - rdot_fps * kFtToM * u[c] / n;
  }
  return p;
}
tm::V3 pos(const S6& s) { return {{s[0], s[1], s[2]}}; }
tm::V3 vel(const S6& s) { return {{s[3], s[4], s[5]}}; }
double dist(const S6& s, const tm::V3& r) { return std::hypot(s[0] - r[0], s[1] - r[1], s[2] - r[2]); }

struct Case {
  double range_nm, rdot_fps, rdot_d_fps;
};
constexpr Case kCases[] = {{5.0, -143, -100}, {1.5, -100, -20}, {0.25, -20, -5}, {5.0, -319, -100}};
// Each case with the thruster that brakes it (the three RCS points of Fig. 7.43, the ascent
// engine of Fig. 7.45 case 1).
struct BurnRun {
  Case k;
  tm::ThrusterKind th;
};
constexpr BurnRun kBurnRuns[] = {{kCases[0], tm::ThrusterKind::rcs_2z}, {kCases[1], tm::ThrusterKind::rcs_2z},
                                 {kCases[2], tm::ThrusterKind::rcs_2z}, {kCases[3], tm::ThrusterKind::ascent}};

// Fig. 7.14: T_GO = R / Rdot_d, R_CM(T'_A) the CM T_GO ahead; Fig. 7.15: V_C reaches it at T'_A.
TEST(RndzTermAimPoint, ReferenceMeetsTheCmAtTheNewTimeOfArrival) {
  for (const Case& k : kCases) {
    const Pair p = terminal_pair(k.range_nm * kNmToM, k.rdot_fps);
    const auto ap = tm::terminal_aim_point<R>(pos(p.lem), vel(p.lem) * 0.01, pos(p.csm), vel(p.csm) * 0.01,
                                              k.rdot_d_fps * kFtToM * 0.01, lo::mu_m3ps2<R>(kMu));
    ASSERT_EQ(ap.status, lo::Status::ok);
    const double t_go = ap.t_go * 0.01;
    EXPECT_NEAR(t_go, k.range_nm * kNmToM / (-k.rdot_d_fps * kFtToM), 1e-9 * t_go);
    const S6 csm = rndz_truth::propagate(p.csm, t_go, kMu, 2000);
    EXPECT_LT(dist(csm, ap.r_aim), 0.01);
    S6 lem = p.lem;
    for (int c = 0; c < 3; ++c) lem[3 + c] = ap.v_c[c] * 100.0;
    EXPECT_LT(dist(rndz_truth::propagate(lem, t_go, kMu, 2000), ap.r_aim), 0.01);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ap.dv[c], ap.v_c[c] - p.lem[3 + c] * 0.01, 1e-15);
    std::printf("R %.2f nm, Rdot %.0f -> %.0f fps: T_GO %.1f s, |dV| %.2f fps\n", k.range_nm, k.rdot_fps, k.rdot_d_fps,
                t_go, lgc::fixed::abval(ap.dv) * 100.0 / kFtToM);
  }
}

// The flight instance on the LGC's scaled double precision, against the reference on the same
// rounded inputs. Tolerance on Delta-V-hat: lgc/orbit's documented flight Lambert error (0.011 m/s
// worst, on 4 deg arcs; these are 15-25 deg) plus the B27 position LSB (0.5 m) over T_GO
// (>= 300 s): 0.015 m/s.
TEST(RndzTermAimPoint, FlightAgreesWithReference) {
  double worst = 0;
  for (const Case& k : kCases) {
    const Pair p = terminal_pair(k.range_nm * kNmToM, k.rdot_fps);
    const auto rf = lo::pos_m<F>(p.lem[0], p.lem[1], p.lem[2]);
    const auto vf = lo::vel_mps<F>(p.lem[3], p.lem[4], p.lem[5]);
    const auto rcf = lo::pos_m<F>(p.csm[0], p.csm[1], p.csm[2]);
    const auto vcf = lo::vel_mps<F>(p.csm[3], p.csm[4], p.csm[5]);
    const auto af = tm::terminal_aim_point<F>(rf, vf, rcf, vcf, F::q<7, lgc::fixed::dim::MPerCs>(k.rdot_d_fps * kFtToM * 0.01),
                                              lo::mu_m3ps2<F>(kMu));
    ASSERT_EQ(af.status, lo::Status::ok);
    // The reference from the flight instance's rounded inputs.
    auto d = [](auto v) { return tm::V3{{v[0].to_double(), v[1].to_double(), v[2].to_double()}}; };
    const auto ar = tm::terminal_aim_point<R>(d(rf), d(vf), d(rcf), d(vcf), k.rdot_d_fps * kFtToM * 0.01,
                                              lo::mu_m3ps2<R>(kMu));
    ASSERT_EQ(ar.status, lo::Status::ok);
    const tm::V3 dvf = d(af.dv);
    const double ddv = lgc::fixed::abval(dvf - ar.dv) * 100.0;  // m/s
    const double daim = lgc::fixed::abval(d(af.r_aim) - ar.r_aim);
    std::printf("R %.2f nm: T_GO flight %.2f s ref %.2f s, aim point %.2f m apart, dV %.4f m/s apart\n", k.range_nm,
                af.t_go.to_double() * 0.01, ar.t_go * 0.01, daim, ddv);
    EXPECT_NEAR(af.t_go.to_double(), ar.t_go, 0.5);  // rounded to the B28 LSB, 1 cs
    // The CM moves 16 m in that LSB: half of it, plus a metre for Kepler (docs/lgc-orbit.md).
    EXPECT_LT(daim, 9.0);
    worst = std::max(worst, ddv);
  }
  EXPECT_LT(worst, 0.015);
}

// A thrust period on a test-side integrator: constant thrust along the commanded direction over
// each 2 s cycle (the attitude is taken as perfect), mass falling at F / v_e, the cutoff at the
// scheduled time; RK4 of gravity plus thrust. Returns the state after the cutoff and the sensed dv.
struct Flown {
  S6 s;
  double t_end, dv_sensed[3];
  int cycles;
};
// on_cycle(t, state, sensed dv of the last cycle) is called before each guidance cycle (the
// flight twin below steps there).
template <class OnCycle>
Flown fly(tm::TerminalBurn& burn, S6 s, double t0, double m0, const tm::ThrusterSpec& th, OnCycle&& on_cycle) {
  Flown f{s, t0, {0, 0, 0}, 0};
  double m = m0, t = t0, dv_last[3] = {0, 0, 0};
  for (int k = 0; k < 200; ++k) {
    on_cycle(t, f.s, dv_last);
    const tm::BurnStep st = burn.step(t, pos(f.s), vel(f.s), tm::V3{{dv_last[0], dv_last[1], dv_last[2]}});
    const double t_stop = st.cutoff ? st.t_cutoff_s : t + 2.0;
    const int n = 40;
    const double h = (t_stop - t) / n;
    for (int c = 0; c < 3; ++c) dv_last[c] = 0;
    for (int i = 0; i < n; ++i) {
      auto rate = [&](const S6& y, double mass) {
        S6 d = rndz_truth::two_body_rate(y, kMu);
        for (int c = 0; c < 3; ++c) d[3 + c] += th.thrust_n / mass * st.u_thrust[c];
        return d;
      };
      auto add = [](const S6& a, const S6& b, double x) {
        S6 r;
        for (int c = 0; c < 6; ++c) r[c] = a[c] + x * b[c];
        return r;
      };
      const double mdot = th.thrust_n / th.v_e_mps;
      const S6 k1 = rate(f.s, m), k2 = rate(add(f.s, k1, h / 2), m - mdot * h / 2);
      const S6 k3 = rate(add(f.s, k2, h / 2), m - mdot * h / 2), k4 = rate(add(f.s, k3, h), m - mdot * h);
      for (int c = 0; c < 6; ++c) f.s[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
      const double dvm = th.v_e_mps * std::log(m / (m - mdot * h));  // exact for the step
      for (int c = 0; c < 3; ++c) {
        dv_last[c] += dvm * st.u_thrust[c];
        f.dv_sensed[c] += dvm * st.u_thrust[c];
      }
      m -= mdot * h;
    }
    t = t_stop;
    ++f.cycles;
    if (st.cutoff) break;
  }
  f.t_end = t;
  return f;
}
Flown fly(tm::TerminalBurn& burn, S6 s, double t0, double m0, const tm::ThrusterSpec& th) {
  return fly(burn, s, t0, m0, th, [](double, const S6&, const double*) {});
}

// 7.6.1: the explicit equations steer the thrust period so that the LEM "will pass through the aim
// point at the correct time". Tolerance 1 m (3 ft): small against the navigation-limited miss
// R-446 reports (41 ft), so the guidance itself adds nothing visible.
TEST(RndzTermBurn, ExplicitPassesThroughTheAimPointAtTheTimeOfArrival) {
  const tm::EngineChoiceConfig e;
  const auto& runs = kBurnRuns;
  for (const auto& run : runs) {
    const Pair p = terminal_pair(run.k.range_nm * kNmToM, run.k.rdot_fps);
    const auto ap = tm::terminal_aim_point<R>(pos(p.lem), vel(p.lem) * 0.01, pos(p.csm), vel(p.csm) * 0.01,
                                              run.k.rdot_d_fps * kFtToM * 0.01, lo::mu_m3ps2<R>(kMu));
    ASSERT_EQ(ap.status, lo::Status::ok);
    const double t_arrive = ap.t_go * 0.01;
    tm::BurnConfig bc;
    bc.steering = lgc::rendezvous::terminal::Steering::explicit_guidance;
    tm::TerminalBurn burn(bc, kMu);
    const auto th = tm::thruster_spec(run.th, e);
    const double m0 = 4480 * 0.45359237;
    burn.start({ap.r_aim, t_arrive}, th, m0, 0.0, ap.dv * 100.0, ap.v_c * 100.0);
    const Flown f = fly(burn, p.lem, 0.0, m0, th);
    const S6 at = rndz_truth::propagate(f.s, t_arrive - f.t_end, kMu, 2000);
    const double miss = dist(at, ap.r_aim);
    std::printf("%s, R %.2f nm %.0f -> %.0f fps: %.1f s of thrust in %d cycles, miss at T'_A %.3f m\n",
                tm::to_string(run.th), run.k.range_nm, run.k.rdot_fps, run.k.rdot_d_fps, f.t_end, f.cycles, miss);
    EXPECT_LT(miss, 1.0);
  }
}

// 7.2.4.2: Delta-V-hat "as an attitude command, an engine-on signal, followed by an engine-off
// signal after the desired velocity correction had been achieved as measured by the IMU".
TEST(RndzTermBurn, DeltaVDeliversTheCommandedCorrection) {
  const tm::EngineChoiceConfig e;
  const Pair p = terminal_pair(5 * kNmToM, -143);
  const auto ap = tm::terminal_aim_point<R>(pos(p.lem), vel(p.lem) * 0.01, pos(p.csm), vel(p.csm) * 0.01,
                                            -100 * kFtToM * 0.01, lo::mu_m3ps2<R>(kMu));
  tm::BurnConfig bc;
  bc.steering = lgc::rendezvous::terminal::Steering::delta_v;
  tm::TerminalBurn burn(bc, kMu);
  const auto th = tm::thruster_spec(tm::ThrusterKind::rcs_2z, e);
  const tm::V3 dv = ap.dv * 100.0;
  burn.start({ap.r_aim, ap.t_go * 0.01}, th, 2032.0, 0.0, dv, ap.v_c * 100.0);
  const Flown f = fly(burn, p.lem, 0.0, 2032.0, th);
  const tm::V3 got{{f.dv_sensed[0], f.dv_sensed[1], f.dv_sensed[2]}};
  EXPECT_NEAR(lgc::fixed::abval(got - dv) / kFtToM, 0.0, 0.01);
  // Burn time: the rocket equation for |dV|.
  EXPECT_NEAR(f.t_end, 2032.0 * th.v_e_mps / th.thrust_n * (1 - std::exp(-lgc::fixed::abval(dv) / th.v_e_mps)), 0.01);
}

// The thrust period on the flight words against the reference, open loop on the same states: the
// reference burn flies the test integrator; before each cycle the flight burn (TerminalBurnOn<F>)
// gets the same state rounded to SERVICER's words (B24 m, B7 m/cs) and the same sensed velocity at
// B7, its target rounded to B27 m and its B28 cs time. Allowance for the cutoff: the flight
// Delta-V-hat / Lambert error (0.015 m/s, RndzTermAimPoint.FlightAgreesWithReference) over a_T,
// plus the B28 cs time word's 1 cs; for the steering, the same velocity error over the velocity
// still to be gained, plus 0.005 deg (UNIT's rounding, 2^-27 rad, and the 2^-21 m/cs of V_g).
TEST(RndzTermBurn, FlightCutoffAgainstReference) {
  namespace dim = lgc::fixed::dim;
  const tm::EngineChoiceConfig e;
  const auto& runs = kBurnRuns;
  double worst_cut_over_allow = 0;
  for (const tm::Steering mode : {tm::Steering::explicit_guidance, tm::Steering::delta_v}) {
    for (const auto& run : runs) {
      const Pair p = terminal_pair(run.k.range_nm * kNmToM, run.k.rdot_fps);
      const auto ap = tm::terminal_aim_point<R>(pos(p.lem), vel(p.lem) * 0.01, pos(p.csm), vel(p.csm) * 0.01,
                                                run.k.rdot_d_fps * kFtToM * 0.01, lo::mu_m3ps2<R>(kMu));
      ASSERT_EQ(ap.status, lo::Status::ok);
      tm::BurnConfig bc;
      bc.steering = mode;
      const auto th = tm::thruster_spec(run.th, e);
      const double m0 = 4480 * 0.45359237;
      // Both on the time word's T'_A (whole cs): R_CM(T'_A) with a T'_A moved by the rounding
      // would be another target (the CM moves 16 m/cs).
      const double t_arrive_cs = std::round(ap.t_go);
      tm::TerminalBurn burn(bc, kMu);
      burn.start({ap.r_aim, t_arrive_cs * 0.01}, th, m0, 0.0, ap.dv * 100.0, ap.v_c * 100.0);
      tm::TerminalBurnOn<F> fb(bc, lo::mu_m3ps2<F>(kMu));
      const auto vf = [](const tm::V3& v_mpcs) { return F::v<7, dim::MPerCs>(v_mpcs[0], v_mpcs[1], v_mpcs[2]); };
      fb.start({F::v<27, dim::M>(ap.r_aim[0], ap.r_aim[1], ap.r_aim[2]), F::q<28, dim::Cs>(t_arrive_cs)},
               tm::thruster_on<F>(run.th, e), F::q<16, dim::Kg>(m0), F::q<28, dim::Cs>(0.0), vf(ap.dv), vf(ap.v_c));
      double t_cut_f = -1, worst_deg = 0;
      bool first = true;
      const Flown f = fly(burn, p.lem, 0.0, m0, th, [&](double t, const S6& st, const double* dv) {
        const bool was_first = first;
        first = false;
        const auto dvs = was_first ? F::v<7, dim::MPerCs>(0, 0, 0) : F::v<7, dim::MPerCs>(dv[0] * 0.01, dv[1] * 0.01, dv[2] * 0.01);
        const auto s = fb.step(F::q<28, dim::Cs>(std::round(t * 100.0)), F::v<24, dim::M>(st[0], st[1], st[2]),
                               F::v<7, dim::MPerCs>(st[3] * 0.01, st[4] * 0.01, st[5] * 0.01), dvs);
        if (s.cutoff && t_cut_f < 0) t_cut_f = s.t_cutoff.to_double() * 0.01;
        // The reference's direction at this cycle, from its own step on a copy.
        tm::TerminalBurn copy = burn;
        const auto r = copy.step(t, pos(st), vel(st), was_first ? tm::V3{} : tm::V3{{dv[0], dv[1], dv[2]}});
        const tm::V3 uf{{s.u_thrust[0].to_double(), s.u_thrust[1].to_double(), s.u_thrust[2].to_double()}};
        // Over the velocity still to be gained (a_T T_go): the same velocity error turns the
        // direction more as the correction nears its end.
        const double vg_mps = std::max(th.thrust_n / r.mass_kg * r.t_go_s, 0.1);
        const double allow = std::atan(0.015 / vg_mps) * 180 / M_PI + 0.005;
        worst_deg = std::max(worst_deg, std::acos(std::min(1.0, lgc::fixed::dot(uf, r.u_thrust))) * 180 / M_PI / allow);
      });
      ASSERT_GT(t_cut_f, 0.0);
      const double a_t = th.thrust_n / m0;
      const double allow_s = 0.015 / a_t + 0.01;
      std::printf("%s %s R %.2f nm: cutoff flight %.3f s ref %.3f s (%.4f s, allowance %.4f s); steering worst %.2f of "
                  "its allowance\n",
                  mode == tm::Steering::delta_v ? "delta_v " : "explicit", tm::to_string(run.th), run.k.range_nm, t_cut_f,
                  f.t_end, t_cut_f - f.t_end, allow_s, worst_deg);
      EXPECT_LE(std::fabs(t_cut_f - f.t_end), allow_s);
      EXPECT_LE(worst_deg, 1.0);
      worst_cut_over_allow = std::max(worst_cut_over_allow, std::fabs(t_cut_f - f.t_end) / allow_s);
    }
  }
  std::printf("worst cutoff difference: %.2f of its allowance\n", worst_cut_over_allow);
}

}  // namespace
