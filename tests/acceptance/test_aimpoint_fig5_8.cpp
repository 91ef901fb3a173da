// R-446 Fig. 5.8 (lunar launch window, I_0 = 2.0 deg) from scenarios/r446/fig5_8.yaml, with "the
// same Delta V and perilune criteria" as Fig. 5.7. As for Fig. 5.7, the numbers are from the prose
// of Sec. 5.4 (the figure is not in the text rendering).
//
// A registered disagreement (tests/acceptance/disagreements.yaml, docs/lgc-aimpoint.md "Fig. 5.8"):
// with the geometry that reproduces Fig. 5.7 and Fig. 6.13, the optimum-Delta V windows come out
// near 70 s and 29 s, not R-446's 140 s and 60 s. The check of R-446's numbers runs and guards
// our measured windows; the shape of the zone, which the code does reproduce, is asserted too.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/acceptance/r446_registry.hpp"
#include "tests/acceptance/test_aimpoint_support.hpp"

namespace {

using namespace aimpoint_acceptance;

const AimRun& fig58() {
  static const AimRun r = run_scenario("fig5_8.yaml");
  return r;
}

// "The launch window for the greater than 180 degree case for Delta V optimum condition in Fig. 5.8
// is 140 seconds as opposed to 60 seconds for the less than 180 degree case."
TEST(AimpointFig5_8, OptimumDvWindows140And60s) {
  const AimRun& r = fig58();
  const WindowMap above = map_family(r, Family::above), below = map_family(r, Family::below);
  ASSERT_TRUE(above.optimum_dv.exists && below.optimum_dv.exists);
  r446::check("fig5_8.optimum_dv_window.above", above.optimum_dv.window_s, 140.0, 20.0);
  r446::check("fig5_8.optimum_dv_window.below", below.optimum_dv.window_s, 60.0, 20.0);
}

// The measured windows, printed beside R-446's, with the zone's shape as Sec. 5.4 describes it:
// "the aim point zones are bounded by the perilune conditions on one side only, and the others by
// the Delta V limit criterion"; above 180 "the initial launch time ... would require the full Delta V
// allotment of 5900 fps if the launch were achieved on time, and ... this Delta V requirement would
// decrease as launch time was delayed until the perilune limit was reached"; below 180 "the lowest
// Delta V requirement would be achieved if the launch was made on time and delayed launches would
// progressively require more Delta V until the 5900 fps limit was reached".
TEST(AimpointFig5_8, ZoneShapeAndMeasuredWindows) {
  const AimRun& r = fig58();
  const WindowMap above = map_family(r, Family::above), below = map_family(r, Family::below);
  print_map(above);
  print_map(below);
  std::printf("optimum-dV windows: above %.1f s (R-446 140, %+.1f), below %.1f s (R-446 60, %+.1f)\n",
              above.optimum_dv.window_s, above.optimum_dv.window_s - 140.0, below.optimum_dv.window_s,
              below.optimum_dv.window_s - 60.0);
  ASSERT_TRUE(above.optimum_dv.exists && below.optimum_dv.exists);
  const WindowMapRow& a0 = row_at(above, above.optimum_dv.theta0_min_deg);
  const WindowMapRow& a1 = row_at(above, above.optimum_dv.theta0_max_deg);
  const WindowMapRow& b0 = row_at(below, below.optimum_dv.theta0_min_deg);
  const WindowMapRow& b1 = row_at(below, below.optimum_dv.theta0_max_deg);
  std::printf("above: on time dVT %.1f fps, last %.1f fps (perilune %.0f ft); below: on time %.1f, last %.1f fps\n",
              a0.optimum.dvt_fps, a1.optimum.dvt_fps, a1.optimum.perilune_ft, b0.optimum.dvt_fps, b1.optimum.dvt_fps);
  // Above 180: starts at the Delta V limit (the next earlier theta_0 fails on Delta V), falls.
  const WindowMapRow& a_before = row_at(above, above.optimum_dv.theta0_min_deg - 0.1);
  EXPECT_FALSE(a_before.optimum.dv_ok);
  EXPECT_GT(a0.optimum.dvt_fps, a1.optimum.dvt_fps);
  const WindowMapRow& a_after = row_at(above, above.optimum_dv.theta0_max_deg + 0.1);
  EXPECT_TRUE(a_after.optimum.dv_ok && !a_after.optimum.perilune_ok);
  // Below 180: rises with delay until the Delta V limit.
  EXPECT_LT(b0.optimum.dvt_fps, b1.optimum.dvt_fps);
  const WindowMapRow& b_after = row_at(below, below.optimum_dv.theta0_max_deg + 0.1);
  EXPECT_FALSE(b_after.optimum.dv_ok);
  // "The Delta V limit boundaries are much less for the 2 degree noncoplanar case": both windows
  // shorter than Fig. 5.7's (163 s and 100 s).
  EXPECT_LT(above.optimum_dv.window_s, 163.0);
  EXPECT_LT(below.optimum_dv.window_s, 100.0);
}

TEST(AimpointFig5_8, FlightMatchesReference) {
  const AimRun& r = fig58();
  for (int k = 0; k < 2; ++k) {
    const FamilyResult& ref = k == 0 ? r.ref.above : r.ref.below;
    const FamilyResult& fl = k == 0 ? r.flight.above : r.flight.below;
    ASSERT_TRUE(ref.found && fl.found) << fl.reason;
    print_family("reference", ref);
    print_family("flight   ", fl);
    EXPECT_NEAR(fl.aim.phi_deg, ref.aim.phi_deg, 1.0);  // a flat minimum: see the Fig. 5.7 test
    EXPECT_NEAR(fl.aim.dvt_fps, ref.aim.dvt_fps, 0.1);
    EXPECT_NEAR(fl.window_s, ref.window_s, 3.0);
  }
}

}  // namespace
