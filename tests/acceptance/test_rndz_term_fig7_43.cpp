// R-446 Fig. 7.43 (7.6.2): the terminal phase of the Fig. 7.34 ascent (0.5 deg out of plane,
// Rdot -143 fps at 5 nm) on the fixed R-Rdot schedule (5 nm -100 fps, 1.5 nm -20, 0.25 nm -5),
// 2 RCS jets (+Z axis), 4480 lb, Isp 270 s.
//
// R-446's numbers (7.6.2): three thrust periods, the first 30 s long; "slightly more than 11
// minutes" from 5 nm to 500 ft, and 57 minutes from injection to docking initiation; "the aim
// point was shifted a total of 22.4 degrees ... and had the effect of lengthening the rendezvous
// by 459 seconds"; a terminal miss of 41 ft if the vehicles close at 5 fps after the last thrust
// period. 459 s is 22.4 deg of the CSM's 80 nm orbit (period 7371 s) and t_FF + 459 s = 57.0 min,
// so the three are one statement: the phase ends 459 s after the original time of arrival T_A.
// With T_A - t(5 nm) = 212 s in our construction, "slightly more than 11 minutes" is
// 212 + 459 = 671 s.
//
// Tolerances: 20 s on the phase (about 3%): R-446 states it only through the 459 s and
// "slightly more than 11 minutes"; the thrust points are found on 2 s guidance cycles (up to 2 s
// late each), and our t_FF is 6 s longer than R-446's (docs/lgc-ascent.md). 1 deg on the CSM's
// travel, the same 20 s of orbit. 1 s on the first burn, which R-446 prints as "30 second". The
// docking condition is R-446's own, -5 +/- 1 fps.
#include <gtest/gtest.h>

#include "test_rndz_term_support.hpp"
#include "tests/acceptance/r446_registry.hpp"

namespace {
using namespace term_test;

constexpr double kR446PhaseS = 212.2 + 459.0;  // see the header: T_A - t(5 nm) + 459 s

RunSetup fig743(const char* steering) {
  RunSetup su;
  su.kase = kFig743;
  su.weight_lb = 4480.0;
  cfg::parse_enum(steering, su.cfg.burn.steering);
  return su;
}

TEST(RndzTermFig743, StartStateFromTheFig734Ascent) {
  const Start s = make_start(kFig743);
  std::printf("wedge %.3f deg, injection %.1f fps at %.3f deg, 5 nm at T_A - %.1f s, Rdot %.2f fps\n", s.wedge_deg,
              s.v_inj_fps, s.gamma_inj_deg, s.t_arrival_s - s.t_5nm_s, s.rdot_5nm_fps);
  // The in-plane construction reproduces R-446's injection (Fig. 6.8 text: 5576 fps, 0.26 deg).
  EXPECT_NEAR(s.v_inj_fps, 5576.0, 1.0);
  EXPECT_NEAR(s.gamma_inj_deg, 0.26, 0.01);
  EXPECT_NEAR(s.rdot_5nm_fps, -143.0, 0.05);
  EXPECT_NEAR(s.t_arrival_s - s.t_5nm_s, 212.2, 0.5);  // the value kR446PhaseS uses
}

// Delta-V-hat applied as the IMU measures it (7.2.4.2): the mode R-446's Fig. 7.43 numbers
// follow (docs/lgc-rendezvous.md, "Terminal phase").
TEST(RndzTermFig743, FixedScheduleDeltaV) {
  const RunResult r = run(fig743("delta_v"));
  print(r, "Fig. 7.43, perfect navigation, delta_v");
  ASSERT_TRUE(r.ended);
  const auto c = corrections(r);
  ASSERT_EQ(c.size(), 3u);  // "the three thrusting maneuvers"
  for (const auto& p : r.periods) EXPECT_EQ(p.thruster, term::ThrusterKind::rcs_2z);  // within the RCS capability
  EXPECT_NEAR(c[0].t_cutoff_s - c[0].t_ignition_s, 30.0, 1.0);  // "the first 30 second thrust period"
  // The thrust points are the schedule's ranges, found within one 2 s guidance cycle.
  const double sched_nm[3] = {5.0, 1.5, 0.25};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(c[k].range_m, sched_nm[k] * kNmToM);
    EXPECT_GE(c[k].range_m, sched_nm[k] * kNmToM + 2.0 * c[k].rdot_mps);
  }
  EXPECT_NEAR(r.duration_s(), kR446PhaseS, 20.0);
  EXPECT_NEAR(r.t_500ft_s - r.start.t_arrival_s, 459.0, 20.0);
  EXPECT_NEAR(r.csm_travel_deg, 22.4, 1.0);
  EXPECT_NEAR(r.rdot_500ft_fps, -5.0, 1.0);  // 7.6.1: -5 +/- 1 fps at 500 ft
  // "a total time from ascent injection to initiation of docking of 57 minutes" (t = 0 at
  // injection here), printed to the minute.
  EXPECT_NEAR(r.t_500ft_s / 60.0, 57.0, 0.5);
}

// The thrust points found a cycle ahead (BurnConfig::thrust_point_ahead): each coast cycle tests
// the criterion on the range it predicts for the next PIPTIME and carries both states there by
// Average-G for the aim point; the thruster is lit at that PIPTIME. Second method: the truth
// (CVODE on both vehicles) at the ignition. With perfect navigation the predicted range is the
// truth's within 1 ft (the coast's range rate held over 2 s: the relative acceleration, about
// 1e-2 m/s^2 at 5 nm, moves the range by 2 cm), and every ignition is on its call's PIPTIME.
TEST(RndzTermFig743, ThrustPointsFoundACycleAhead) {
  const RunResult r = run(fig743("delta_v"));
  ASSERT_EQ(r.periods.size(), 3u);
  for (const auto& p : r.periods) {
    const Sample* at = nullptr;
    for (const Sample& s : r.profile)
      if (std::fabs(s.t_s - p.t_ignition_s) < 1e-6) at = &s;
    ASSERT_NE(at, nullptr) << "no truth sample at the ignition " << p.t_ignition_s;
    std::printf("thrust point %d: called for %.2f s, lit %.2f s; predicted range %.2f ft, truth %.2f ft\n", p.point,
                p.t_call_s, p.t_ignition_s, p.range_m / kFtToM, at->range_ft);
    EXPECT_NEAR(p.t_ignition_s, p.t_call_s, 1e-6);
    EXPECT_NEAR(p.range_m / kFtToM, at->range_ft, 1.0);
  }
}

// R-446's "aim point was shifted a total of 22.4 degrees" read literally, as the angle from
// R_CM(T_A) to the last R_CM(T'_A): that aim point is T_GO = 0.25 nm / 5 fps = 304 s beyond the
// last thrust point, about 100 s beyond the 500 ft point where the phase ends, so it lies about
// 5 deg further on than the CSM at the end of the phase (which is R-446's 22.4 deg, see above).
TEST(RndzTermFig743, LastAimPointShiftLiteralReading) {
  const RunResult r = run(fig743("delta_v"));
  ASSERT_FALSE(r.aims.empty());
  std::printf("last aim point %.2f deg from R_CM(T_A), T'_A - T_A %.1f s\n", r.aim_shift_deg,
              r.aims.back().t_arrive_s - r.start.t_arrival_s);
  r446::check("fig7_43.aim_shift_literal", r.aim_shift_deg, 22.4, 1.0);
}

// The explicit equations of 7.6.1 steer each thrust period through the aim point at T'_A. With a
// finite burn the vehicle then leaves the burn slower than Rdot_d (it covered more range while
// braking than R/Rdot_d allows for): -97 fps after the first, -15 fps after the second, and the
// phase lasts about 90 s longer than R-446's. R-446 7.2.4.2 expects the opposite ("the actual time
// to rendezvous will be shorter than the computed T_GO"), which is what Delta-V-hat applied as
// measured does; its Fig. 7.43 timeline matches that mode (above), not this one.
TEST(RndzTermFig743, FixedScheduleExplicitGuidance) {
  const RunResult r = run(fig743("explicit"));
  print(r, "Fig. 7.43, perfect navigation, explicit");
  ASSERT_TRUE(r.ended);
  EXPECT_EQ(corrections(r).size(), 3u);
  EXPECT_NEAR(r.rdot_500ft_fps, -5.0, 1.0);
  // What the explicit guidance is for: it meets the aim point (a collision course to 1 ft).
  EXPECT_LT(r.miss_ft, 2.0);
  r446::check("fig7_43.duration_explicit", r.duration_s(), kR446PhaseS, 20.0);
}

}  // namespace
