// R-446 Fig. 7.45 (7.6.2): the terminal phase of the Fig. 7.28 ascent (2.2 deg out of plane), whose
// closing rate at 5 nm, -319 fps, exceeds the RCS capability of 200 fps (7.2.4.2). 4480 lb, the
// fixed R-Rdot schedule, three ways of making the first correction:
//   Case 1: "the ascent engine (3500 pounds thrust, Isp = 306 seconds) reduced the closing velocity
//           to the desired -100 fps level in a 8.9 second maneuver ... The following two velocity
//           corrections were then achieved by 2 RCS jets (+Z axis) after the vehicle was reoriented
//           during the first 194 second coast interval";
//   Case 2: the ascent engine to -200 fps, then "the four -X axis RCS jets" in the same orientation
//           to -100 fps;
//   Case 3: the ascent engine to -200 fps, "reoriented 90 degrees during the 15 seconds coast
//           interval", the two Z axis jets to -100 fps.
// "In all cases, the final two velocity corrections would be controlled by the +Z axis RCS jets."
// "Case 1 resulted in an over-all maneuver that was 47 seconds longer than Case 3."
//
// Tolerances: 5 s on the 194 s coast (two 2 s guidance cycles, at its two ends); 2 fps on the
// range rates the engines stop at (the range-rate change over one 2 s cycle of coasting and the
// cutoff prediction's neglect of gravity differences); 2 s on the 15 s coast (one cycle); the burn
// against the rocket equation for its own sensed velocity to 0.05 s; R-446's 8.9 s to 0.15 s
// (its print resolution and one 0.1 s of ignition transient); 10 s on the 47 s difference (the
// cases share the schedule, so most of the 20 s uncertainty of a whole phase cancels).
#include <gtest/gtest.h>

#include "test_rndz_term_support.hpp"
#include "tests/acceptance/r446_registry.hpp"

namespace {
using namespace term_test;

RunResult run_case(const char* plan, double weight_lb) {
  RunSetup su;
  su.kase = kFig745;
  su.weight_lb = weight_lb;
  su.cfg.burn.steering = lgc::rendezvous::terminal::Steering::delta_v;  // the mode of R-446's timelines (test_rndz_term_fig7_43)
  cfg::parse_enum(plan, su.cfg.engines.high_rate_plan);
  return run(su);
}

// Burn time of the ascent engine for a sensed velocity change dv from mass m0 (rocket equation).
double ascent_burn_s(double m0_lb, double dv_fps) {
  const double ve_fps = 306.0 * 9.80665 / kFtToM;
  return m0_lb * 306.0 / 3500.0 * (1.0 - std::exp(-dv_fps / ve_fps));
}

double angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b) / kDeg; }

TEST(RndzTermFig745, StartStateFromTheFig728Ascent) {
  const Start s = make_start(kFig745);
  std::printf("wedge %.3f deg, injection %.1f fps at %.3f deg, 5 nm at T_A - %.1f s, Rdot %.2f fps\n", s.wedge_deg,
              s.v_inj_fps, s.gamma_inj_deg, s.t_arrival_s - s.t_5nm_s, s.rdot_5nm_fps);
  EXPECT_NEAR(s.v_inj_fps, 5594.0, 1.0);     // Fig. 7.26: V_co = 5594 fps
  EXPECT_NEAR(s.gamma_inj_deg, 0.26, 0.02);  // alpha_co = 0.26 deg
  EXPECT_NEAR(s.rdot_5nm_fps, -319.0, 0.05);
}

TEST(RndzTermFig745, Case1AscentEngine) {
  const RunResult r = run_case("ascent", 4480.0);
  print(r, "Fig. 7.45 case 1");
  ASSERT_TRUE(r.ended);
  const auto c = corrections(r);
  ASSERT_EQ(c.size(), 3u);
  ASSERT_EQ(r.periods.size(), 3u);  // no engine switch
  EXPECT_EQ(c[0].thruster, term::ThrusterKind::ascent);
  EXPECT_EQ(c[1].thruster, term::ThrusterKind::rcs_2z);
  EXPECT_EQ(c[2].thruster, term::ThrusterKind::rcs_2z);
  const double burn = c[0].t_cutoff_s - c[0].t_ignition_s;
  EXPECT_NEAR(burn, ascent_burn_s(4480.0, c[0].dv_sensed_mps / kFtToM), 0.05);
  EXPECT_NEAR(sample_at(r, c[0].t_cutoff_s).rdot_fps, -100.0, 2.0);  // "to the desired -100 fps level"
  EXPECT_NEAR(c[0].dv_sensed_mps / kFtToM, 219.0, 3.0);                 // "the 219 fps maneuver"
  EXPECT_NEAR(coast_after(r, 0), 194.0, 5.0);                        // C to G
  EXPECT_NEAR(r.rdot_500ft_fps, -5.0, 1.0);
  // "The total time from injection to initiation of docking for the ascent trajectory of Fig. 7.28,
  // and the Case 1 terminal phase profile of Fig. 7.45 was 51.4 minutes." 20 s, as the phase in
  // test_rndz_term_fig7_43 (our t_FF is built, not R-446's).
  std::printf("injection to 500 ft %.2f min\n", r.t_500ft_s / 60.0);
  EXPECT_NEAR(r.t_500ft_s, 51.4 * 60.0, 20.0);
}

// R-446's 8.9 s is not the rocket equation for its own 4480 lb, 3500 lbf, Isp 306 s and 219 fps,
// which gives 8.62 s; ours is that (Case1AscentEngine).
TEST(RndzTermFig745, Case1BurnTimeAgainstR446) {
  const RunResult r = run_case("ascent", 4480.0);
  const auto c = corrections(r);
  ASSERT_FALSE(c.empty());
  const double burn = c[0].t_cutoff_s - c[0].t_ignition_s;
  std::printf("case 1 ascent burn %.2f s; rocket equation for R-446's numbers %.2f s\n", burn,
              ascent_burn_s(4480.0, 219.0));
  r446::check("fig7_45.case1_burn", burn, 8.9, 0.15);
}

TEST(RndzTermFig745, Case2AscentThenFourXJets) {
  const RunResult r = run_case("ascent_rcs_x", 4480.0);
  print(r, "Fig. 7.45 case 2");
  ASSERT_TRUE(r.ended);
  ASSERT_EQ(r.periods.size(), 4u);
  const auto& a = r.periods[0];
  const auto& x = r.periods[1];
  EXPECT_EQ(a.thruster, term::ThrusterKind::ascent);
  EXPECT_EQ(x.thruster, term::ThrusterKind::rcs_4x);
  EXPECT_TRUE(x.continuation);
  EXPECT_NEAR(sample_at(r, a.t_cutoff_s).rdot_fps, -200.0, 2.0);  // Point B
  EXPECT_LE(x.t_ignition_s - a.t_cutoff_s, 2.0);                  // no reorientation: the next cycle
  EXPECT_LT(angle_deg(sample_at(r, a.t_cutoff_s).q_body, sample_at(r, x.t_ignition_s).q_body), 2.0);
  EXPECT_NEAR(sample_at(r, x.t_cutoff_s).rdot_fps, -100.0, 2.0);  // Point D
  EXPECT_EQ(r.periods[2].thruster, term::ThrusterKind::rcs_2z);
  EXPECT_EQ(r.periods[3].thruster, term::ThrusterKind::rcs_2z);
  EXPECT_EQ(corrections(r).size(), 3u);
  EXPECT_NEAR(r.rdot_500ft_fps, -5.0, 1.0);
}

TEST(RndzTermFig745, Case3AscentThenReorientAndZJets) {
  const RunResult r = run_case("ascent_rcs_z", 4480.0);
  print(r, "Fig. 7.45 case 3");
  ASSERT_TRUE(r.ended);
  ASSERT_EQ(r.periods.size(), 4u);
  const auto& a = r.periods[0];
  const auto& z = r.periods[1];
  EXPECT_EQ(a.thruster, term::ThrusterKind::ascent);
  EXPECT_EQ(z.thruster, term::ThrusterKind::rcs_2z);
  EXPECT_TRUE(z.continuation);
  EXPECT_NEAR(sample_at(r, a.t_cutoff_s).rdot_fps, -200.0, 2.0);  // Point B
  const double turn = angle_deg(sample_at(r, a.t_cutoff_s).q_body, sample_at(r, z.t_ignition_s).q_body);
  EXPECT_NEAR(turn, 90.0, 3.0);                                   // "reoriented 90 degrees"
  EXPECT_NEAR(sample_at(r, z.t_cutoff_s).rdot_fps, -100.0, 2.0);  // Point F
  EXPECT_EQ(r.periods[2].thruster, term::ThrusterKind::rcs_2z);
  EXPECT_EQ(r.periods[3].thruster, term::ThrusterKind::rcs_2z);
  EXPECT_NEAR(r.rdot_500ft_fps, -5.0, 1.0);
  std::printf("case 3: %.1f deg turned in the %.1f s coast B to E\n", turn, z.t_ignition_s - a.t_cutoff_s);
}

// The 15 s coast B to E: ours is the 90 deg slew at the 10 deg/s rate limit of the truth
// simulation's kinematic attitude (docs/sim.md) plus the wait for the next guidance cycle.
TEST(RndzTermFig745, Case3ReorientationCoastAgainstR446) {
  const RunResult r = run_case("ascent_rcs_z", 4480.0);
  ASSERT_GE(r.periods.size(), 2u);
  r446::check("fig7_45.case3_coast", r.periods[1].t_ignition_s - r.periods[0].t_cutoff_s, 15.0, 2.0);
}

// R-446's own numbers put nearly all of the 47 s before the 1.5 nm thrust point (8.9 + 194 s
// against ~4.8 + 15 + 70 + 65 s: ~48 s); the later corrections are "the same as in the previous
// cases".
TEST(RndzTermFig745, Case1LongerThanCase3) {
  const RunResult r1 = run_case("ascent", 4480.0);
  const RunResult r3 = run_case("ascent_rcs_z", 4480.0);
  const double d = r1.duration_s() - r3.duration_s();
  const double leg1 = corrections(r1)[1].t_ignition_s - corrections(r3)[1].t_ignition_s;
  std::printf("case 1 %.1f s, case 3 %.1f s: case 1 longer by %.1f s (to the 1.5 nm thrust point: %.1f s)\n",
              r1.duration_s(), r3.duration_s(), d, leg1);
  EXPECT_NEAR(d, 47.0, 10.0);
}

}  // namespace
