// R-446 Fig. 7.45 case 1 on the bench (scenarios/r446/terminal_fig7_45.yaml): P20's terminal phase
// in the emulated LGC with a closing rate of 319 fps at 5 nm, above the RCS's 200 fps capability,
// so the first correction is made by the ascent engine (7.2.4.2, 7.6.2), the later ones by the two
// +Z axis jets. The start is the terminal harness's Fig. 7.28 collision course (the scenario's
// header); P20 navigates from injection with the RR (Fig. 7.27's errors), no midcourse corrections.
//
// Truths:
//  - the engines of Fig. 7.45 case 1: ascent engine, then rcs_2z, rcs_2z (three corrections);
//  - the ascent engine's burn: the rocket equation for the velocity the PIPAs measured, at the
//    scenario's 4480 lb, 3500 lbf and Isp 306 s (7.6.2's figures), within 0.2 s (one 10 ms frame
//    for the cutoff, the cutoff's own rounding, the PIPA counts). R-446 prints 8.9 s for its
//    correction (printed beside ours); its own numbers give 8.62 s for 219 fps (the harness's
//    known disagreement, docs/lgc-rendezvous.md);
//  - each period's end against the schedule (-100, -20, -5 fps) on the truth's range rate at its
//    cutoff, within 3 sigma of the LGC's velocity estimate before the phase plus 0.5 fps;
//  - the phase ends at 500 ft at -5 +/- 1 fps (7.6.1);
//  - the RR, out of coverage in the ascent engine's attitude, is reacquired before the second
//    thrust period (issue 6 item 1);
//  - no alarm, no restart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"
#include "sim/core/units.hpp"

namespace {

TEST(LgcTerminalFig745, AscentEngineBrakesFrom319fps) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/terminal_fig7_45.yaml", {});
  const bench::RunResult run = bench::run_scenario(sc, bench::RunOptions{});
  const auto& s = run.summary;
  ASSERT_TRUE(s.contains("lem_rendezvous") && s["lem_rendezvous"].contains("terminal"));
  const auto& r = s["lem_rendezvous"];
  const auto& t = r["terminal"];
  const auto& p = t["thrust_periods"];
  const auto& lgc = s["lem_lgc"];
  double sig_v = 0, sig_r = 0, err_r = 0;
  for (const auto& m : r["history"])
    if (m[0].get<double>() <= t["t_start_s"].get<double>()) err_r = m[1].get<double>(), sig_r = m[3].get<double>(), sig_v = m[4].get<double>();
  std::printf("Fig. 7.45 case 1 in the LGC: truth 5 nm at %.1f s, %.1f fps; the LGC's estimate before the phase %.0f ft off "
              "(sigma %.0f ft, %.2f fps)\n",
              t["truth_t_5nm_s"].get<double>(), t["truth_range_rate_at_5nm_fps"].get<double>(), err_r, sig_r, sig_v);
  for (std::size_t k = 0; k < p.size(); ++k)
    std::printf("  %zu %-7s ignition %.2f s burn %.2f s %.2f fps; truth %.0f ft %.1f -> %.1f fps\n", k + 1,
                p[k][2].get<std::string>().c_str(), p[k][0].get<double>(), p[k][1].get<double>() - p[k][0].get<double>(),
                p[k][3].get<double>(), p[k][4].get<double>(), p[k][5].get<double>(), p[k][7].get<double>());
  std::printf("  5 nm -> 500 ft %.1f s, range rate at 500 ft %.2f fps, Delta-V %.1f fps\n",
              t["truth_5nm_to_500ft_s"].get<double>(), t["truth_range_rate_at_500ft_fps"].get<double>(),
              t["total_dv_fps"].get<double>());

  ASSERT_TRUE(t["ended"].get<bool>());
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0][2].get<std::string>(), "ascent");
  EXPECT_EQ(p[1][2].get<std::string>(), "rcs_2z");
  EXPECT_EQ(p[2][2].get<std::string>(), "rcs_2z");
  // The ascent engine's burn against the rocket equation at 7.6.2's figures.
  using sim::units::kLbToKg;
  using sim::units::kFtToM;
  constexpr double kG0 = 9.80665;
  const double m0 = 4480.0 * kLbToKg, f = 3500.0 * kLbToKg * kG0, ve = 306.0 * kG0;
  const double dv = p[0][3].get<double>() * kFtToM;
  const double burn_rocket = m0 * ve / f * (1.0 - std::exp(-dv / ve));
  const double burn = p[0][1].get<double>() - p[0][0].get<double>();
  std::printf("  ascent burn %.2f s; rocket equation for %.1f fps %.2f s; R-446 8.9 s\n", burn, dv / kFtToM, burn_rocket);
  EXPECT_NEAR(burn, burn_rocket, 0.2);
  const double tol = 3.0 * sig_v + 0.5;
  const double schedule_fps[3] = {-100.0, -20.0, -5.0};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k][7].get<double>(), schedule_fps[k], tol) << k;
  EXPECT_NEAR(t["truth_range_rate_at_500ft_fps"].get<double>(), -5.0, 1.0);
  // The ascent engine's attitude (body +X away from the CSM, held from the program's start) takes
  // the CSM out of the RR's coverage; the radar is reacquired (rr_acquisition.hpp) after the burn
  // and before the second thrust period, so the terminal navigation has marks again.
  bool reacquired = false;
  for (const auto& ev : r["rr_events"]) {
    const double te = ev[0].get<double>();
    std::printf("  RR %s at %.1f s\n", ev[1].get<std::string>().c_str(), te);
    if (ev[1].get<std::string>() == "reacquired" && te > p[0][1].get<double>() && te < p[1][0].get<double>()) reacquired = true;
  }
  EXPECT_TRUE(reacquired) << "no RR reacquisition between the ascent burn and the second thrust period";
  EXPECT_EQ(lgc["alarms"].size(), 0u);
  EXPECT_EQ(lgc["restarts_software"].get<int>(), 0);
  EXPECT_EQ(lgc["restarts_hardware"].get<int>(), 0);
}

}  // namespace
