// The terminal-phase decisions (R-446 7.2.4.2, 7.6.2): the fixed and parabolic R-Rdot criteria,
// the engine choice of Fig. 7.45, and the navigation changes at 5 or 25 nm, each against R-446's
// statement of it worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "lgc/rendezvous/terminal_reference.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"
#include "test_rndz_case.hpp"
#include "sim/core/units.hpp"

namespace {

namespace tm = lgc::rendezvous::terminal;
using sim::units::kFtToM;
using sim::units::kNmToM;

TEST(RndzTermCriteria, FixedScheduleThrustsAtEachRangeToItsRate) {
  tm::Criteria c(tm::CriteriaConfig{});  // 5 nm -100, 1.5 nm -20, 0.25 nm -5 (7.2.4.2)
  EXPECT_FALSE(c.check(5.01 * kNmToM, -143 * kFtToM).thrust);
  auto call = c.check(4.99 * kNmToM, -143 * kFtToM);
  EXPECT_TRUE(call.thrust);
  EXPECT_EQ(call.point, 0);
  EXPECT_DOUBLE_EQ(call.rdot_d_mps, -100 * kFtToM);
  EXPECT_FALSE(call.final);
  EXPECT_FALSE(c.check(4.0 * kNmToM, -100 * kFtToM).thrust);  // the point is consumed
  call = c.check(1.49 * kNmToM, -98 * kFtToM);
  EXPECT_TRUE(call.thrust);
  EXPECT_DOUBLE_EQ(call.rdot_d_mps, -20 * kFtToM);
  call = c.check(0.249 * kNmToM, -19 * kFtToM);
  EXPECT_TRUE(call.thrust);
  EXPECT_TRUE(call.final);
  EXPECT_DOUBLE_EQ(call.rdot_d_mps, -5 * kFtToM);
  EXPECT_FALSE(c.at_docking_range(501 * kFtToM));
  EXPECT_TRUE(c.at_docking_range(500 * kFtToM));
}

// Fig. 8.18 text: closing slower than the desired 100 fps at 5 nm, "the first terminal rendezvous
// thrust maneuver would not be applied"; the two-thrust maneuver starts at 1.5 nm.
TEST(RndzTermCriteria, FixedSchedulePointSkippedWhenAlreadySlower) {
  tm::Criteria c(tm::CriteriaConfig{});
  EXPECT_FALSE(c.check(4.99 * kNmToM, -90 * kFtToM).thrust);
  EXPECT_FALSE(c.check(2.0 * kNmToM, -90 * kFtToM).thrust);
  EXPECT_TRUE(c.check(1.49 * kNmToM, -90 * kFtToM).thrust);
}

// 7.6.2: engine on at (Rdot + 5)^2 / 2 (R - 500) = 1/3 fps^2, off at 1/6.
TEST(RndzTermCriteria, ParabolicOnAtOneThirdAimedAtTheOneSixthParabola) {
  tm::CriteriaConfig cfg;
  cfg.kind = lgc::rendezvous::terminal::CriteriaKind::parabolic;
  tm::Criteria c(cfg);
  const double rdot = -143 * kFtToM;
  // The on-range for this rate: (138)^2 / 2 (R - 500) = 1/3  ->  R = 500 + 3 * 138^2 / 2 ft.
  const double r_on_ft = 500.0 + 3.0 * 138.0 * 138.0 / 2.0;
  EXPECT_FALSE(c.check((r_on_ft + 10) * kFtToM, rdot).thrust);
  const auto call = c.check((r_on_ft - 10) * kFtToM, rdot);
  ASSERT_TRUE(call.thrust);
  EXPECT_FALSE(call.final);
  const double x_ft = r_on_ft - 10 - 500.0;
  EXPECT_NEAR(call.rdot_d_mps / kFtToM, -5.0 - std::sqrt(x_ft / 3.0), 1e-9);  // (Rdot_d + 5)^2 / 2x = 1/6
  EXPECT_NEAR(c.braking_level((r_on_ft - 10) * kFtToM, call.rdot_d_mps) / kFtToM, 1.0 / 6.0, 1e-12);
}

// The final period (our rule, CriteriaConfig::min_coast_s): the coast at the engine-off rate from
// x to x/2 (the next engine-on) shorter than 15 s -> the period goes to -5 fps.
TEST(RndzTermCriteria, ParabolicFinalPeriodWhenTheNextCoastIsTooShort) {
  tm::CriteriaConfig cfg;
  cfg.kind = lgc::rendezvous::terminal::CriteriaKind::parabolic;
  auto coast_s = [](double x_ft) { return (x_ft / 2.0) / (5.0 + std::sqrt(x_ft / 3.0)); };
  for (double x_ft : {300.0, 800.0, 2000.0}) {
    tm::Criteria c(cfg);
    const double v = 5.0 + std::sqrt(2.0 * x_ft / 3.0) + 0.5;  // just past engine-on
    const auto call = c.check((500.0 + x_ft) * kFtToM, -v * kFtToM);
    ASSERT_TRUE(call.thrust) << x_ft;
    EXPECT_EQ(call.final, coast_s(x_ft) < 15.0) << x_ft;
    if (call.final) {
      EXPECT_DOUBLE_EQ(call.rdot_d_mps, -5 * kFtToM);
    }
  }
}

TEST(RndzTermEngine, ThrustersAsR446AndTheSim) {
  const tm::EngineChoiceConfig e;
  const auto z = tm::thruster_spec(tm::ThrusterKind::rcs_2z, e);
  EXPECT_NEAR(z.thrust_n, 2 * 100 * 4.4482216152605, 1e-9);
  EXPECT_NEAR(z.v_e_mps / kFtToM, 8700.0, 15.0);  // 7.6.2: "8700 fps (Isp = 270 seconds)"
  EXPECT_EQ(z.body_axis[2], -1.0);             // "+Z axis jets" fire along +Z, push -Z
  const auto x = tm::thruster_spec(tm::ThrusterKind::rcs_4x, e);
  EXPECT_NEAR(x.thrust_n, 4 * 100 * 4.4482216152605, 1e-9);
  EXPECT_EQ(x.body_axis[0], 1.0);  // the ascent engine's direction: no reorientation (case 2)
  const auto a = tm::thruster_spec(tm::ThrusterKind::ascent, e);
  EXPECT_NEAR(a.thrust_n, 3500 * 4.4482216152605, 1e-6);
  EXPECT_NEAR(a.v_e_mps, 306 * 9.80665, 1e-9);
}

// 7.2.4.2 / Fig. 7.45: within 200 fps the RCS; above it the ascent engine, whole (case 1) or to
// -200 fps with the -X jets (case 2) or the Z jets (case 3); case 1 without the propellant falls
// back.
TEST(RndzTermEngine, ChoiceFollowsFig745) {
  tm::EngineChoiceConfig e;
  const double m = 4480 * 0.45359237;
  auto p = tm::choose_engines(-143 * kFtToM, 43 * kFtToM, m, 1e9, e);
  EXPECT_EQ(p.first, tm::ThrusterKind::rcs_2z);
  EXPECT_FALSE(p.switch_engines);
  p = tm::choose_engines(-319 * kFtToM, 219 * kFtToM, m, 1e9, e);
  EXPECT_EQ(p.first, tm::ThrusterKind::ascent);
  EXPECT_FALSE(p.switch_engines);
  // Case 1 needs 4480 (1 - exp(-219 / 9845)) = 98.5 lb of ascent propellant.
  p = tm::choose_engines(-319 * kFtToM, 219 * kFtToM, m, 95 * 0.45359237, e);
  EXPECT_TRUE(p.switch_engines);
  EXPECT_EQ(p.second, tm::ThrusterKind::rcs_2z);
  EXPECT_DOUBLE_EQ(p.switch_rdot_mps, -200 * kFtToM);
  p = tm::choose_engines(-319 * kFtToM, 219 * kFtToM, m, 100 * 0.45359237, e);
  EXPECT_FALSE(p.switch_engines);
  e.high_rate_plan = lgc::rendezvous::terminal::EnginePlanChoice::ascent_rcs_x;
  p = tm::choose_engines(-319 * kFtToM, 219 * kFtToM, m, 1e9, e);
  EXPECT_TRUE(p.switch_engines);
  EXPECT_EQ(p.second, tm::ThrusterKind::rcs_4x);
}

// 7.2.4.2: E inflated at 25 nm (the option) or 5 nm, the biases frozen and range marks from 5 nm.
TEST(RndzTermNav, InflationAt25nmFreezeAt5nm) {
  using namespace rndz_case;
  const Geometry geo = make_geometry();
  rv::NavState<R> s0;
  s0.r_lem_m = {{geo.lem0[0], geo.lem0[1], geo.lem0[2]}};
  s0.v_lem_mps = {{geo.lem0[3], geo.lem0[4], geo.lem0[5]}};
  rv::Navigator<R> nav({rndz_truth::kMu, rv::CovForm::W, 10.0}, s0, fig727_e_lem0(), fig727_e_bias0());
  tm::TerminalNavConfig c;
  c.inflate_range_nm = 25.0;
  tm::TerminalNav tn(c);
  const double p0 = nav.covariance()(0, 0);
  EXPECT_FALSE(tn.update(nav, 30 * kNmToM));
  EXPECT_EQ(tn.marks()[0], rv::Meas::RangeRate);
  EXPECT_FALSE(tn.update(nav, 24 * kNmToM));
  EXPECT_TRUE(tn.inflated());
  EXPECT_NEAR(nav.covariance()(0, 0), 100 * p0, 1e-6 * p0);
  EXPECT_FALSE(nav.biases_frozen());
  EXPECT_TRUE(tn.update(nav, 4.9 * kNmToM));
  EXPECT_TRUE(nav.biases_frozen());
  EXPECT_NEAR(nav.covariance()(0, 0), 100 * p0, 1e-6 * p0);  // inflated once only
  EXPECT_EQ(tn.marks()[0], rv::Meas::Range);
  EXPECT_EQ(tm::TerminalNav::bias_slot(rv::Meas::Range), -1);
}

}  // namespace

namespace {

// The terminal phase's navigation changes on the flight words (P20 asks with |R_CM - R_LEM| at
// RN's B24 m): each change at its range's own word and not one LSB (1/16 m) before, and once.
TEST(RndzTermNav, FlightRangeWordsAtTheThresholds) {
  using F = lgc::fixed::FlightArith;
  using Range = tm::TerminalNavOn<F>::Range;
  struct Counting {
    int inflations = 0, freezes = 0;
    void inflate(double, double) { ++inflations; }
    void freeze_biases() { ++freezes; }
  } nav;
  tm::TerminalNavConfig c;
  c.inflate_range_nm = 25.0;
  c.start_range_nm = 5.0;
  tm::TerminalNavOn<F> tn(c);
  const Range lsb = Range::from_lsb(1);
  const Range at25 = F::q<24, lgc::fixed::dim::M>(25.0 * kNmToM), at5 = F::q<24, lgc::fixed::dim::M>(5.0 * kNmToM);
  EXPECT_NEAR(at25.to_double(), 25.0 * kNmToM, 1.0 / 16);
  EXPECT_FALSE(tn.update(nav, at25 + lsb));
  EXPECT_EQ(nav.inflations, 0);
  EXPECT_FALSE(tn.update(nav, at25));
  EXPECT_EQ(nav.inflations, 1);
  EXPECT_FALSE(tn.update(nav, at5 + lsb));
  EXPECT_EQ(nav.freezes, 0);
  EXPECT_TRUE(tn.update(nav, at5));
  EXPECT_FALSE(tn.update(nav, at5 - lsb));
  EXPECT_EQ(nav.inflations, 1);
  EXPECT_EQ(nav.freezes, 1);
  EXPECT_TRUE(tn.terminal());
}

}  // namespace
