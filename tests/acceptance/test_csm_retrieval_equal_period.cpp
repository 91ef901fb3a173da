// R-446 Sec. 9.3.3.1, Fig. 9.6 retrieval case 1a: the LEM aborts on the equal-period descent orbit
// with its propulsion failed; "In the case of equiperiod descent orbits, the CSM merely waits one
// period, and then performs a terminal rendezvous maneuver." Flown on the bench:
// scenarios/r446/retrieval_equal_period.yaml (the LEM injected at t = 0 beside the CSM on the
// bench's equal-period orbit, no burn after; the CMC tracks it, its midcourse logic holds every
// call below the SPS's 10 fps, and the Fig. 9.8 terminal phase on the SPS to 500 ft).
//
// The truths, the test's own (R-446 prints no figure for this case but the wait and the 500 ft):
//   - the period: 2 pi sqrt(a^3 / mu) of the LEM's initial state (the scenario's), and the two
//     orbits' periods equal (their semi-major axes are);
//   - the approach: both initial states coasting by the test's two-body RK4 (no burn is made
//     before the terminal phase): the time the range closes through 5 nm, and the relative speed
//     there, which the two thrust periods of Fig. 9.8 take to -5 fps: the terminal Delta V's
//     independent estimate is that speed less 5 fps.
// Each r446::check names its tolerance and why; the ids are in tests/acceptance/disagreements.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/core/config.hpp"
#include "tests/acceptance/csm_retrieval_truths.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace retrieval_truths;

std::string scenario_file() { return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/retrieval_equal_period.yaml"; }

Json fly(const std::vector<std::string>& sets = {}) { return fly_file(scenario_file(), sets); }

template <class S>
V6 state6(const S& st) {
  return {st.r_mci_m[0], st.r_mci_m[1], st.r_mci_m[2], st.v_mci_mps[0], st.v_mci_mps[1], st.v_mci_mps[2]};
}
double period_s(const V6& s) {
  const double a = 1.0 / (2.0 / norm(pos(s)) - dot(vel(s), vel(s)) / kMu);
  return 2.0 * kPi * std::sqrt(a * a * a / kMu);
}

// The two initial states coasting: the first time after `t_min_s` the range closes through
// `range_nm`, and the relative speed there.
struct Approach {
  double t_s = -1, rel_speed_fps = 0;
};
Approach approach(V6 lem, V6 csm, double range_nm, double t_min_s, double t_end_s) {
  Approach out;
  const double h = 0.5;
  for (double t = 0; t < t_end_s; t += h) {
    const double d = norm(sub(pos(lem), pos(csm))) / kNm;
    if (t > t_min_s && d <= range_nm) {
      out.t_s = t;
      out.rel_speed_fps = norm(sub(vel(lem), vel(csm))) / kFt;
      return out;
    }
    lem = rk4(lem, h);
    csm = rk4(csm, h);
  }
  return out;
}

TEST(CsmRetrievalEqualPeriod, WaitOnePeriodThenTerminal) {
  bench::Scenario sc = bench::load_scenario(scenario_file(), {});
  const Json s = bench::run_scenario(sc, bench::RunOptions{}).summary;
  ASSERT_TRUE(s.contains("csm_retrieval")) << s.dump();
  const Json& j = s["csm_retrieval"];
  std::printf("csm_retrieval: %s\n", j.dump(1).c_str());
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  EXPECT_EQ(num(s["csm_cmc"], "restarts_software"), 0.0);

  // The case: the LEM beside the CSM at the abort (t = 0), on an orbit of the CSM's period.
  const V6 lem0 = state6(sc.sim.lem.state), csm0 = state6(sc.sim.csm.state);
  const double period = period_s(lem0);
  std::printf("period: LEM %.2f s, CSM %.2f s\n", period, period_s(csm0));
  EXPECT_NEAR(period, period_s(csm0), 0.5);
  EXPECT_LT(norm(sub(pos(lem0), pos(csm0))), 1.0);

  // "the CSM merely waits": no aim-point burn, no midcourse correction (every call the midcourse
  // logic made held below the SPS's 10 fps), the only burns the terminal phase's.
  EXPECT_FALSE(j.contains("aim_point"));
  EXPECT_EQ(num(j, "corrections_made"), 0.0);
  EXPECT_EQ(j["midcourse"].size(), 0u) << j.dump();
  r446::check("sec9_3_3_1_fig9_6_case1a.midcourse_corrections", static_cast<double>(j["midcourse"].size()), 0.0, 0.0);
  // The final (25 nm) correction's call is on the approach, not as the vehicles separate: armed
  // once the range has been seen above 25 nm (the vehicles start together).
  ASSERT_FALSE(j["corrections_called"].empty()) << j.dump();
  const Json& last_call = j["corrections_called"].back();
  EXPECT_GT(num(last_call, "t_decision_s"), 0.5 * period_s(state6(sc.sim.lem.state))) << last_call.dump();
  EXPECT_LT(num(last_call, "dv_fps"), 10.0);

  // "waits one period, and then performs a terminal rendezvous maneuver": the terminal phase starts
  // within the last 200 s of the period (the 5 nm point is 82 s before the return at 372 fps; the
  // braking attitude 30 s before that; a 60 s mark cycle), and its first thrust period at the
  // test's own 5 nm crossing (within 5 s: the phase's 2 s SERVICER period at 372 fps is 745 ft).
  const Json& t = j["terminal"];
  const double t_start = num(t, "start_t_s");
  std::printf("terminal phase from %.1f s (period %.1f s)\n", t_start, period);
  EXPECT_GT(t_start, period - 200.0);
  EXPECT_LT(t_start, period);
  const Approach ap = approach(lem0, csm0, 5.0, 0.5 * period, period + 600.0);
  ASSERT_GT(ap.t_s, 0.0);
  ASSERT_EQ(t["thrust_periods"].size(), 2u) << t.dump();
  std::printf("two-body 5 nm: %.1f s, relative %.1f fps; first thrust period %.1f s\n", ap.t_s, ap.rel_speed_fps,
              num(t["thrust_periods"][0], "t_ignition_s"));
  EXPECT_NEAR(num(t["thrust_periods"][0], "t_ignition_s"), ap.t_s, 5.0);
  EXPECT_NEAR(num(t, "rdot_5nm_fps"), -ap.rel_speed_fps, 3.0);  // the range rate is nearly the whole speed there

  // To 500 ft at -5 fps (+/- 1 fps, 7.6.1; R-446: "performs a terminal rendezvous maneuver").
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  r446::check("sec9_3_3_1_fig9_6_case1a.rdot_500ft_fps", num(t, "rdot_500ft_fps"), -5.0, 1.0);

  // The terminal Delta V against the independent estimate, the relative speed at 5 nm less the
  // last -5 fps (+/- 10 fps: the coast between the periods changes the closing by ~6 fps and the
  // line of sight turns; Fig. 9.11's terminal band).
  std::printf("terminal Delta V %.1f fps against %.1f fps\n", num(t, "dv_fps"), ap.rel_speed_fps - 5.0);
  EXPECT_NEAR(num(t, "dv_fps"), ap.rel_speed_fps - 5.0, 10.0);
  EXPECT_NEAR(num(j, "total_dv_fps"), num(t, "dv_fps"), 1e-9);
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
}

// Same scenario and seed, same bytes out (through the midcourse calls).
TEST(CsmRetrievalEqualPeriod, Deterministic) {
  const std::vector<std::string> sets{"duration_s=900"};
  EXPECT_EQ(fly(sets).dump(), fly(sets).dump());
}

}  // namespace
