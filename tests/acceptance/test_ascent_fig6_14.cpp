// R-446 Fig. 6.14 / Sec. 6.4: launch delays on the Fig. 6.10 ascent (phi_FF = 213.5 deg, fixed time of
// arrival). The figure's rows are withheld from our copy; the text's statements are the truth:
// V1 and Delta V2 both decrease as the delay grows; the 35,000 ft perilune limit is reached "at a
// launch delay of about 90 seconds"; "a launch delay of 90 seconds involves a difference in total
// Delta V of only 31 ft/sec" (Delta V_T = V1 + Delta V2 + Delta V lost, Sec. 6.4).
#include <gtest/gtest.h>

#include "tests/acceptance/r446_registry.hpp"
#include "tests/acceptance/test_ascent_support.hpp"

namespace {

using namespace ascent_test;

TEST(AscentFig6_14, LaunchDelayTrends) {
  const double delays[] = {0, 20, 40, 60, 80, 90, 100};
  FlightResult r[7];
  for (int i = 0; i < 7; ++i) {
    FlightSetup fs;
    fs.spec.phi_ff_deg = 213.5;
    fs.launch_delay_s = delays[i];
    r[i] = fly<fx::RefArith>(fs);
    ASSERT_TRUE(r[i].cut_off);
    std::printf("Fig. 6.14 delay %3.0f s: V1 %.1f fps, alpha1 %+.2f deg, dV2 %.1f fps, H_per %.0f ft, dV_T %.1f fps\n",
                delays[i], r[i].v1_fps, r[i].gamma_deg, r[i].dv2_fps, r[i].h_perilune_ft,
                r[i].v1_fps + r[i].dv2_fps + r[i].dv_lost_fps);
  }
  for (int i = 1; i < 5; ++i) {  // through 80 s
    EXPECT_LT(r[i].v1_fps, r[i - 1].v1_fps) << delays[i];
    EXPECT_LT(r[i].dv2_fps, r[i - 1].dv2_fps) << delays[i];
  }
  // Delay at which the perilune falls through 35,000 ft (linear between the bracketing runs).
  double t35 = -1;
  for (int i = 1; i < 7; ++i)
    if (r[i - 1].h_perilune_ft >= 35000 && r[i].h_perilune_ft < 35000)
      t35 = delays[i - 1] + (delays[i] - delays[i - 1]) * (r[i - 1].h_perilune_ft - 35000) /
                                (r[i - 1].h_perilune_ft - r[i].h_perilune_ft);
  const auto dvt = [](const FlightResult& x) { return x.v1_fps + x.dv2_fps + x.dv_lost_fps; };
  const double ddvt = dvt(r[0]) - dvt(r[5]);
  std::printf("Fig. 6.14: 35,000 ft perilune at %.1f s delay (R-446 about 90); dV_T(0) - dV_T(90 s) = %.1f fps "
              "(R-446 31)\n", t35, ddvt);
  // "About 90 seconds": a delay R-446 rounds to tens of seconds, so 85 .. 95 s (was +/-10 s).
  r446::check("fig6_14.perilune_35000ft_delay", t35, 90.0, 5.0);
  // "Only 31 ft/sec": two figures, so +/-0.5 fps of rounding; the harness's cutoff falls on the
  // centisecond grid (0.2 fps of V1 per cs) in each of the two runs: 0.4 fps more. Hence 1 fps
  // (was +/-15 fps, 48 % of the value, which a sign error of Delta V2's trend would have passed).
  // dV_T at 90 s is flat in the delay (0.1 fps per 10 s), so "about 90" adds nothing.
  r446::check("fig6_14.dvt_difference_0_90s", ddvt, 31.0, 1.0);
}

}  // namespace
