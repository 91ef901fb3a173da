// The whole chain on the bench (issue 6; scenarios/r446/chain_fig7_34.yaml), its first part: one
// run from lift-off to just after the final midcourse correction at 25 nm (2520 s, the terminal
// phase off), flown entirely by the emulated LGC. P12 flies the
// powered ascent of R-446 Fig. 7.34 (the Fig. 6.8 ascent, phi_FF 153.5 deg, theta_0 8.5 deg; the
// I0 0.428 deg, the planes 0.960 deg apart, that gives Fig. 7.43's -143 fps at 5 nm), P20 starts at the first cycle after
// the cutoff, tracks the CSM with the RR and flies the midcourse corrections (SVC, final at 25 nm)
// with the RCS jets; all of P20's targets come from the same case (T_A = P12's arrival, the aim
// point from the CSM ephemeris, C*'s reference the LGC's own injection state).
//
// Truths and bounds:
//  - the ascent: R-446 Fig. 6.8's burn 421 s, V1 5576 fps, gamma +0.26 deg, with the issue's
//    tolerances (+/-3 s, +/-10 fps, +/-0.15 deg), as tests/acceptance/test_lgc_ascent.cpp holds
//    P12 alone; the wedge moves the ascent out of plane only, not the in-plane injection;
//  - P20 after the cutoff (its first mark cycle 60 s after the first 2 s cycle with the engine
//    off, the mark after the slew and the lock), RR marks every 60 s with none missed (each needs
//    RR lock: channel 33 data good);
//  - corrections: at least the final one at the 25 nm crossing (R-446 7.2.4.1 always makes it),
//    each measured within 0.1 fps of commanded (the Waitlist cutoff's 1 cs x 2.3 fps^2 plus the
//    PIPAs' 1 cm/s per axis, as in test_lgc_rendezvous_midcourse);
//  - the miss: the truth states at the end flown on by the harness's own two-body RK4
//    (test_rndz_mid_support.hpp) to the closest approach. Bound: what the final correction can
//    leave, navigation-limited, 3 sigma of the LGC's own filter at its last mark (position plus
//    velocity x the time to go), plus the Fig. 7.27 10 mr pointing error at 3 sigma on the final
//    correction's size x the time to go. The filter's sigma is checked against the double harness
//    within 1 % by test_lgc_rendezvous.cpp, so the bound is not the code's output pasted back;
//  - no alarm, no restart.
// Printed for the notes (not asserted): the corrections, the total Delta-V, the truth range and
// range rate at the end, the LGC duty over the whole run, and the bench's speed (sim s / wall s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/acceptance/test_rndz_mid_support.hpp"
#include "tests/acceptance/test_summary_state.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace rndz_mid;

const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/chain_fig7_34.yaml";
constexpr double kMuR446 = 4.904e12;  // profile r446
constexpr double kMidcoursePointingMr = 10.0;  // Fig. 7.27

struct Flown {
  nlohmann::ordered_json summary;
  double sim_s = 0, wall_s = 0;
  double t_arrival_s = 0;
};

const Flown& flown() {
  static const Flown f = [] {
    Flown x;
    // The midcourse part alone: the scenario's own run goes on through the terminal phase to
    // 500 ft (tests/acceptance/test_lgc_chain_dock.cpp).
    bench::Scenario sc = bench::load_scenario(kScenario, {"duration_s=2520", "lem.lgc.rendezvous.terminal.enabled=false"});
    x.t_arrival_s = sc.lem.lgc.ascent.t_arrival_s;
    const bench::RunResult r = bench::run_scenario(sc, bench::RunOptions{});
    x.summary = r.summary;
    x.sim_s = r.stats.sim_s;
    x.wall_s = r.stats.wall_s;
    return x;
  }();
  return f;
}

TEST(LgcChain, TargetsFromTheSameCase) {
  const bench::Scenario sc = bench::load_scenario(kScenario, {});
  const auto& tg = sc.lem.lgc.rendezvous.midcourse.target;
  EXPECT_EQ(tg.t_arrival_s, sc.lem.lgc.ascent.t_arrival_s);  // P20 aims at P12's arrival
  EXPECT_EQ(tg.reference, lgc::programs::ReferenceSource::at_start);
  EXPECT_EQ(tg.aim_point, lgc::programs::AimPointSource::csm_ephemeris);
  // The ascent case's CSM orbit puts the CSM on P12's aim point at T_A: a circular orbit flown by
  // the test's own RK4 from the scenario's CSM state is checked through the run's closest approach
  // below; here the time of arrival is the case's (t_FF 2968.8 s after a 421 s ascent from 20 s,
  // docs/lgc-ascent.md).
  EXPECT_NEAR(tg.t_arrival_s, 20.0 + 421.0 + 2968.8, 1.0);
}

TEST(LgcChain, LiftOffTo25nm) {
  const Flown& f = flown();
  const auto& s = f.summary;
  const auto& a = s["lem_ascent"];
  const auto& r = s["lem_rendezvous"];
  const auto& lgc = s["lem_lgc"];
  ASSERT_TRUE(a["cut_off"].get<bool>()) << "P12 never cut the engine off";
  const double burn = a["burn_s"], v1 = a["injection_velocity_fps"], g = a["injection_flight_path_deg"];
  const double t_cut = a["cutoff_t_s"];
  std::printf("chain (R-446 Fig. 7.34 ascent, I0 0.428 deg, planes 0.960 deg apart):\n");
  std::printf("  P12: burn %.2f s (R-446 421), V1 %.2f fps (5576), gamma %+.3f deg (+0.26), injection altitude %.0f ft, "
              "perilune %.0f ft, cutoff at %.2f s, duty during burn mean %.1f%% max %.1f%%\n",
              burn, v1, g, a["injection_altitude_ft"].get<double>(), a["perilune_altitude_ft"].get<double>(), t_cut,
              100 * a["lgc_duty_mean_during_burn"].get<double>(), 100 * a["lgc_duty_max_during_burn"].get<double>());
  EXPECT_NEAR(burn, 421.0, 3.0);
  EXPECT_NEAR(v1, 5576.0, 10.0);
  EXPECT_NEAR(g, 0.26, 0.15);

  // P20: started after the cutoff, marks every 60 s (each a lock: RR data good), none missed.
  ASSERT_TRUE(r.contains("history") && !r["history"].empty()) << "P20 never marked";
  const auto& h = r["history"];
  const double t_first = h[0][0].get<double>();
  const int marks = r["marks_taken"].get<int>();
  const double t_last = r["last_mark_t_s"].get<double>();
  std::printf("  P20: first mark %.1f s (cutoff + %.1f s), %d marks to %.1f s, %d mark cycles missed, %d skipped for a "
              "correction\n",
              t_first, t_first - t_cut, marks, t_last, r["mark_cycles_missed"].get<int>(),
              r["midcourse_marks_skipped"].get<int>());
  std::printf("       estimate error at the last mark %.0f ft, %.2f fps (filter sigma %.0f ft, %.2f fps)\n",
              r["position_error_ft"].get<double>(), r["velocity_error_fps"].get<double>(),
              r["sigma_position_ft"].get<double>(), r["sigma_velocity_fps"].get<double>());
  EXPECT_GT(t_first, t_cut + 60.0);
  // The 2 s poll for the engine-off bit, the first slew to the line of sight (at most 180 deg at
  // the truth's 10 deg/s: 18 s) and the designate/track looks 2 s apart.
  EXPECT_LT(t_first, t_cut + 60.0 + 2.0 + 18.0 + 6.0);
  EXPECT_EQ(r["mark_cycles_missed"].get<int>(), 0);
  // Every mark cycle from the first to the last took its marks, except those a correction held.
  const int cycles = static_cast<int>(std::lround((t_last - t_first) / 60.0)) + 1;
  EXPECT_EQ(marks + r["midcourse_marks_skipped"].get<int>(), cycles);

  // The corrections.
  const auto& cs = r["corrections"];
  ASSERT_GE(cs.size(), 1u);
  double total = 0;
  std::printf("  corrections (R-446 7.4.3: 3 for this trajectory with Fig. 7.26's injection errors):\n");
  std::printf("    #  decision_s  ignition_s  kind          commanded_fps  measured_fps  pointing_mr\n");
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const auto& c = cs[k];
    total += c[4].get<double>();
    std::printf("    %zu  %9.1f   %9.1f   %-12s  %10.2f   %10.2f   %8.1f\n", k + 1, c[0].get<double>(),
                c[1].get<double>(), c[2].get<std::string>().c_str(), c[3].get<double>(), c[4].get<double>(),
                c[5].get<double>());
    EXPECT_NEAR(c[4].get<double>(), c[3].get<double>(), 0.1) << k;
    EXPECT_GT(c[0].get<double>(), t_cut) << k;
  }
  EXPECT_EQ(cs[cs.size() - 1][2].get<std::string>(), "final_range");
  std::printf("  total midcourse Delta-V %.2f fps\n", total);

  // The end: truth range and range rate, and the closest approach flown on two-body.
  const S6 lem = final_state(s, "lem"), csm = final_state(s, "csm");
  const double t_end = s["vehicles"]["lem"]["final"]["t_s"].get<double>();
  const V3 d = sub(csm.r, lem.r), w = sub(csm.v, lem.v);
  const double range_m = norm(d), rdot_mps = dot(d, w) / range_m;
  const Approach ca = closest_approach(lem, csm, kMuR446, 1500.0, 2.0);
  const double miss_ft = ca.miss_m / kFtToM;
  std::printf("  end at %.1f s: truth range %.2f nm, range rate %.1f fps; closest approach %.0f ft at %.1f s "
              "(T_A %.1f s)\n",
              t_end, range_m / kNmToM, rdot_mps / kFtToM, miss_ft, t_end + ca.t_s, f.t_arrival_s);

  // Where the coast reaches the terminal phase's 5 nm (R-446 7.4.3/7.6: -143 fps for Fig. 7.43).
  {
    S6 l = lem, c = csm;
    double t = 0;
    while (t < 1500.0 && norm(sub(c.r, l.r)) > 5 * kNmToM) fly(l, 1.0, kMuR446), fly(c, 1.0, kMuR446), t += 1.0;
    const V3 d5 = sub(c.r, l.r);
    std::printf("  coasting on: 5 nm at %.0f s (T_A - %.0f s), range rate there %.1f fps (R-446 Fig. 7.43: -143)\n",
                t_end + t, f.t_arrival_s - t_end - t, dot(d5, sub(c.v, l.v)) / norm(d5) / kFtToM);
  }

  // The navigation-limited bound (header): 3 sigma of the filter at its last mark and 3 x 10 mr
  // on the final correction, over the time to go from the final correction to the closest approach.
  const auto& last = cs[cs.size() - 1];
  const double t_go_s = t_end + ca.t_s - last[1].get<double>();
  const double sig_r = r["sigma_position_ft"].get<double>(), sig_v = r["sigma_velocity_fps"].get<double>();
  const double bound_ft =
      3.0 * std::hypot(sig_r, sig_v * t_go_s) + 3.0 * kMidcoursePointingMr * 1e-3 * last[4].get<double>() * t_go_s;
  std::printf("  miss bound %.0f ft (3 x hypot(%.0f ft, %.2f fps x %.0f s) + 3 x 10 mr x %.2f fps x %.0f s)\n", bound_ft,
              sig_r, sig_v, t_go_s, last[4].get<double>(), t_go_s);
  EXPECT_GT(ca.t_s, 0.0);  // the closest approach is ahead of the run's end
  EXPECT_LT(miss_ft, bound_ft);

  // The LGC over the whole run, and the bench's speed.
  std::printf("  LGC duty over the whole run: mean %.1f%%, max %.1f%%; alarms %zu, restarts %d software %d hardware\n",
              100 * lgc["duty_mean"].get<double>(), 100 * lgc["duty_max"].get<double>(), lgc["alarms"].size(),
              lgc["restarts_software"].get<int>(), lgc["restarts_hardware"].get<int>());
  std::printf("  bench: %.0f s of flight in %.1f s wall, %.0fx real time\n", f.sim_s, f.wall_s,
              f.wall_s > 0 ? f.sim_s / f.wall_s : 0.0);
  EXPECT_EQ(lgc["alarms"].size(), 0u);
  EXPECT_EQ(lgc["restarts_software"].get<int>(), 0);
  EXPECT_EQ(lgc["restarts_hardware"].get<int>(), 0);
}

}  // namespace
