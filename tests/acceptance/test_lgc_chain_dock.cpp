// The whole chain on the bench to the docking range (issue 6; scenarios/r446/chain_fig7_34.yaml as
// written): one run from lift-off to 500 ft, flown entirely by the emulated LGC. P12 flies the
// powered ascent of R-446 Fig. 7.34, P20 the rendezvous navigation and the midcourse corrections
// to 25 nm (both judged by test_lgc_chain.cpp on the same scenario stopped at 2520 s), then, once
// the midcourse phase is over and its estimated range is inside 5 nm, P20's terminal phase
// (lgc/programs/terminal_phase.hpp): the fixed R-Rdot schedule (5 nm -> -100, 1.5 nm -> -20,
// 0.25 nm -> -5 fps), each thrust period by Delta-V-hat with the two +Z axis jets, the biases
// frozen, E inflated and range marks replacing range rate.
//
// Truths (R-446 7.6.1-7.6.2 and Fig. 7.43, the Fig. 7.34 trajectory):
//  - "three thrusting maneuvers", all within the RCS capability (the closing rate at 5 nm is
//    about 143 fps, below 200 fps): the +Z axis jets;
//  - "slightly over 11 minutes" from 5 nm to 500 ft at R-446's 4480 lb. This chain carries
//    5652 lb at 5 nm (below), so the second method is the double terminal harness
//    (test_rndz_term_support.hpp, perfect navigation; it gives 659.9 s at 4480 lb, 11.0 min, in
//    test_rndz_term_fig7_43) flown at the chain's own mass from the same Fig. 7.34 trajectory:
//    the phase duration within 10 s (two guidance cycles for the thrust points, plus what the
//    chain's navigation error of a few hundred feet moves them at 20-100 fps) once two things
//    the harness does not have are allowed for from the chain's own record: the LGC's orientation
//    time at each thrust point (TRMTCALL to TRMTIG; 3.3 s at 0.25 nm brings the end 10 s
//    earlier) and the last coast's range rate (-4.8 fps for the harness's -5.0 over 800 ft: 8 s
//    later);
//  - the phase ends at 500 ft at -5 +/- 1 fps (7.6.1), judged on the truth's range rate at its
//    500 ft crossing;
//  - "a total time from ascent injection to initiation of docking of 57 minutes": the truth's
//    500 ft crossing less P12's cutoff, within 1 minute (R-446 gives whole minutes);
//  - the first thrust point is on the LGC's estimated range: its ignition within two guidance
//    cycles (4 s, 570 ft at 143 fps) plus 3 sigma of the filter's position at its last mark of
//    the truth's 5 nm crossing;
//  - no alarm, no restart.
// R-446 flew Fig. 7.43 at 4480 lb; this chain carries 5676 lb after the ascent (P12 burned
// 4824 lb of the 10,500 lb stage), so its thrust periods are about 27 % longer at the same
// Delta-V, the second one (80 fps) 14 s longer, which brings the 0.25 nm point and so the end of
// the phase about 40 s earlier. Printed (not asserted): the thrust periods, the total Delta-V from lift-off, the
// LGC's duty over the terminal phase and the whole run, and the bench's speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/acceptance/test_rndz_term_support.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"
#include "sim/core/units.hpp"

namespace {

using sim::units::kFtToM;
const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/chain_fig7_34.yaml";

struct Flown {
  nlohmann::ordered_json summary;
  double sim_s = 0, wall_s = 0;
};

const Flown& flown() {
  static const Flown f = [] {
    Flown x;
    bench::Scenario sc = bench::load_scenario(kScenario, {});
    const bench::RunResult r = bench::run_scenario(sc, bench::RunOptions{});
    x.summary = r.summary;
    x.sim_s = r.stats.sim_s;
    x.wall_s = r.stats.wall_s;
    return x;
  }();
  return f;
}

// Each thrust period against the schedule (R-446 7.2.4.2: 5 nm -> -100, 1.5 nm -> -20,
// 0.25 nm -> -5 fps): the truth's range rate at its cutoff within 3 sigma of the LGC's own
// velocity estimate at the last mark before the phase (the Delta-V-hat mode applies the
// estimate's error) plus 0.5 fps (cutoff timing and PIPA quantization). And the second method,
// the double terminal harness at the chain's mass from a perfect collision course with perfect
// navigation (run once): the ignitions and the phase duration within 10 s (two guidance cycles
// for the thrust points, plus what a navigation error of a few hundred feet moves them at
// 20-100 fps), the duration once the LGC's orientation time at each thrust point, which the
// harness does not have, is allowed for (below). The Delta-V of each period is not compared with the harness's: the chain arrives
// at 5 nm with its midcourse miss (about 800 ft), which the first period also takes out.
const term_test::RunResult& harness_at(double mass_lb) {
  static const term_test::RunResult h = [mass_lb] {
    term_test::RunSetup su;
    su.kase = term_test::kFig743;
    su.weight_lb = mass_lb;
    su.cfg.burn.steering = lgc::rendezvous::terminal::Steering::delta_v;
    const term_test::RunResult r = term_test::run(su);
    term_test::print(r, "the double harness at the chain's mass, perfect navigation");
    return r;
  }();
  return h;
}

void expect_like_the_harness(const nlohmann::ordered_json& s) {
  const auto& r = s["lem_rendezvous"];
  const auto& t = r["terminal"];
  const auto& p = t["thrust_periods"];
  const term_test::RunResult& h = harness_at(t["mass_at_start_lb"].get<double>());
  double sigma_v_fps = 0;
  for (const auto& m : r["history"])
    if (m[0].get<double>() <= t["t_start_s"].get<double>()) sigma_v_fps = m[4].get<double>();
  const double rdot_tol = 3.0 * sigma_v_fps + 0.5;
  std::printf("  range rate at each cutoff within %.2f fps of the schedule's (3 x %.2f + 0.5)\n", rdot_tol, sigma_v_fps);
  ASSERT_EQ(h.periods.size(), p.size());
  // The harness turns instantly; the LGC orients to each thrust direction between the thrust
  // point (TRMTCALL) and the ignition, while the vehicles still close at the range rate before
  // the period. A delay d at a point whose period takes the range rate from Rdot_b to Rdot_a
  // moves the next range-triggered event, and so the end of the phase, by d (1 - Rdot_b / Rdot_a):
  // d is spent, and the range covered in it, |Rdot_b| d, is then not flown at |Rdot_a|. At
  // 0.25 nm (-20 -> -5 fps) each second of orientation brings the 500 ft crossing 3 s earlier.
  double orientation_shift_s = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d_s = (p[k][0].get<double>() - p[k][8].get<double>()) -
                       (h.periods[k].t_ignition_s - h.periods[k].t_call_s);
    orientation_shift_s += d_s * (1.0 - p[k][5].get<double>() / p[k][7].get<double>());
    std::printf("  thrust point %zu: oriented %.2f s (harness %.2f s), moves the end %.1f s\n", k + 1,
                p[k][0].get<double>() - p[k][8].get<double>(), h.periods[k].t_ignition_s - h.periods[k].t_call_s,
                d_s * (1.0 - p[k][5].get<double>() / p[k][7].get<double>()));
  }
  // And the last coast, from the last cutoff to 500 ft, is flown at the range rate the cutoff left
  // (within the schedule's allowance above), the harness's at -5.0 fps: the difference of the two
  // coast times over the same range.
  const auto& last = p[p.size() - 1];
  const double coast_ft = last[6].get<double>() - 500.0;
  const double coast_shift_s =
      coast_ft * (1.0 / std::fabs(last[7].get<double>()) - 1.0 / std::fabs(h.rdot_500ft_fps));
  std::printf("  last coast %.0f ft at %.2f fps (harness %.2f): moves the end %.1f s; expected %.1f s\n", coast_ft,
              last[7].get<double>(), h.rdot_500ft_fps, coast_shift_s, h.duration_s() + orientation_shift_s + coast_shift_s);
  EXPECT_NEAR(t["truth_5nm_to_500ft_s"].get<double>(), h.duration_s() + orientation_shift_s + coast_shift_s, 10.0);
  const double schedule_fps[3] = {-100.0, -20.0, -5.0};
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (k < 3) {
      EXPECT_NEAR(p[k][7].get<double>(), schedule_fps[k], rdot_tol) << k;
    }
    EXPECT_NEAR(p[k][0].get<double>() - t["truth_t_5nm_s"].get<double>(), h.periods[k].t_ignition_s - h.t_5nm_s, 10.0) << k;
  }
}

TEST(LgcChainDock, LiftOffTo500ft) {
  const Flown& f = flown();
  const auto& s = f.summary;
  ASSERT_TRUE(s.contains("lem_rendezvous") && s["lem_rendezvous"].contains("terminal")) << "no terminal phase on the downlink";
  const auto& a = s["lem_ascent"];
  const auto& r = s["lem_rendezvous"];
  const auto& t = r["terminal"];
  const auto& lgc = s["lem_lgc"];
  const double t_cut = a["cutoff_t_s"];
  ASSERT_TRUE(t["started"].get<bool>()) << "the terminal phase never started";

  double midcourse = 0;
  for (const auto& c : r["corrections"]) midcourse += c[4].get<double>();
  std::printf("chain to docking range (R-446 Fig. 7.34 ascent, I0 0.428 deg, planes 0.960 deg apart):\n");
  std::printf("  P12 cutoff %.2f s, V1 %.2f fps; %zu midcourse corrections, %.2f fps\n", t_cut,
              a["injection_velocity_fps"].get<double>(), r["corrections"].size(), midcourse);
  std::printf("  terminal phase from %.1f s (truth 5 nm at %.1f s, %.1f fps), mass %.0f lb (the LGC's)\n",
              t["t_start_s"].get<double>(), t["truth_t_5nm_s"].get<double>(),
              t["truth_range_rate_at_5nm_fps"].get<double>(), t["mass_at_start_lb"].get<double>());
  const auto& p = t["thrust_periods"];
  for (std::size_t k = 0; k < p.size(); ++k)
    std::printf("    %zu  %-7s ignition %.1f s (5 nm + %.1f s)  burn %.1f s  %.2f fps; truth %.0f ft %.1f -> %.1f fps\n",
                k + 1, p[k][2].get<std::string>().c_str(), p[k][0].get<double>(),
                p[k][0].get<double>() - t["truth_t_5nm_s"].get<double>(), p[k][1].get<double>() - p[k][0].get<double>(),
                p[k][3].get<double>(), p[k][4].get<double>(), p[k][5].get<double>(), p[k][7].get<double>());
  const double phase_s = t["truth_5nm_to_500ft_s"];
  const double t500 = t["truth_t_500ft_s"];
  std::printf("  truth: 5 nm -> 500 ft %.1f s (%.2f min; R-446 'slightly over 11 min'), range rate at 500 ft %.2f fps "
              "(-5 +/- 1), injection -> 500 ft %.2f min (57)\n",
              phase_s, phase_s / 60, t["truth_range_rate_at_500ft_fps"].get<double>(), (t500 - t_cut) / 60);
  std::printf("  phase end (LGC) at %.1f s: truth range %.0f ft, range rate %.2f fps; closest approach %.0f ft at %.1f s\n",
              t["t_end_s"].get<double>(), t["truth_range_at_end_ft"].get<double>(),
              t["truth_range_rate_at_end_fps"].get<double>(), t["truth_closest_ft"].get<double>(),
              t["truth_t_closest_s"].get<double>());
  std::printf("  Delta-V: terminal %.2f fps, midcourse %.2f fps; LGC duty over the run mean %.1f%% max %.1f%%; "
              "bench %.0f s in %.2f s wall, %.0fx real time\n",
              t["total_dv_fps"].get<double>(), midcourse, 100 * lgc["duty_mean"].get<double>(),
              100 * lgc["duty_max"].get<double>(), f.sim_s, f.wall_s, f.wall_s > 0 ? f.sim_s / f.wall_s : 0.0);

  ASSERT_TRUE(t["ended"].get<bool>()) << "the phase never reached the docking range";
  ASSERT_EQ(p.size(), 3u);  // "the three thrusting maneuvers"
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p[k][2].get<std::string>(), "rcs_2z") << k;
  double sig_ft = 0;  // the filter's position sigma at its last mark before the phase
  for (const auto& m : r["history"])
    if (m[0].get<double>() <= t["t_start_s"].get<double>()) sig_ft = m[3].get<double>();
  // The first thrust point is the first guidance cycle inside the estimated 5 nm, the attitude
  // already held (the program starts lead_s = 30 s before): its ignition within two cycles plus
  // what 3 sigma of the position estimate moves it at 143 fps of the truth's 5 nm crossing.
  EXPECT_NEAR(p[0][0].get<double>(), t["truth_t_5nm_s"].get<double>(), 4.0 + 3.0 * sig_ft / 143.0);
  EXPECT_LT(t["t_start_s"].get<double>(), p[0][0].get<double>() - 20.0);
  expect_like_the_harness(s);
  EXPECT_NEAR(t["truth_range_rate_at_500ft_fps"].get<double>(), -5.0, 1.0);
  EXPECT_NEAR((t500 - t_cut) / 60.0, 57.0, 1.0);
  EXPECT_EQ(lgc["alarms"].size(), 0u);
  EXPECT_EQ(lgc["restarts_software"].get<int>(), 0);
  EXPECT_EQ(lgc["restarts_hardware"].get<int>(), 0);
}

}  // namespace

namespace {

// Restart protection (P20's restart groups 5, 6 and 3, lgc/programs/rendezvous_program.hpp): the same chain with seven
// GOJAMs, each where a restart loses something P20 must re-establish (the Waitlist and the
// Executive are cleared, channels 11-14 reset): during P12's burn before P20 starts (its
// engine-off poll), in a midcourse burn whose cutoff task was already set, in a mark cycle
// (the mark job and the radar reading), while the second correction orients (the correction job),
// between the second terminal thrust point's step and its ignition at the next PIPTIME (the
// ignition task P20TIG already set), in the last 2 s of the second terminal thrust period (its
// cutoff task already set) and in the coast a few seconds before the third thrust point. The run must come out as the run without restarts does against the double harness and
// R-446's end conditions; each restart may delay what it interrupted by a few seconds.
TEST(LgcChainDock, HardwareRestartsDuringTheRendezvous) {
  // (Times re-chosen with P20's pointing, burn and decision on the words and the integrations
  // paying for their own columns: this run's own, the base run's up to each GOJAM. The first
  // correction ignites at 1069.33 s and burns 2.1 s, its cutoff task set by the guidance step of
  // 1070.0 s; the mark of 1582.45 s is in its mark job at 1582.6 s; the second correction is
  // decided by the job dispatched at 2006.33 s (complete within 6 s) and orients until its
  // ignition, at 2019.91 s after the restart; the second thrust point's step, at PIPTIME
  // 3403.5 s, completes about 3404.9 s and sets its ignition for 3405.5 s; the second period's
  // cutoff task is set in the step of PIPTIME 3473.5 s for 3475.71 s; the third thrust point is
  // called at 3648.5 s without the last restart.)
  bench::Scenario sc = bench::load_scenario(kScenario, {"lem.lgc.gojam_at_s=[300.0, 1070.3, 1582.6, 2015.5, 3405.1, 3474.5, 3645.5]"});
  const bench::RunResult rr = bench::run_scenario(sc, bench::RunOptions{});
  const auto& s = rr.summary;
  const auto& base = flown().summary;
  const auto& lgc = s["lem_lgc"];
  ASSERT_TRUE(s["lem_rendezvous"].contains("terminal"));
  const auto& t = s["lem_rendezvous"]["terminal"];
  const auto& bt = base["lem_rendezvous"]["terminal"];
  const auto& c = s["lem_rendezvous"]["corrections"];
  const auto& bc = base["lem_rendezvous"]["corrections"];
  std::printf("with 7 GOJAMs: %d hardware restarts; %zu corrections (base %zu); marks %d (base %d), missed %d\n",
              lgc["restarts_hardware"].get<int>(), c.size(), bc.size(), s["lem_rendezvous"]["marks_taken"].get<int>(),
              base["lem_rendezvous"]["marks_taken"].get<int>(), s["lem_rendezvous"]["mark_cycles_missed"].get<int>());
  for (std::size_t k = 0; k < c.size() && k < bc.size(); ++k)
    std::printf("  correction %zu: ignition %.1f s (base %.1f), %.2f fps (base %.2f)\n", k + 1, c[k][1].get<double>(),
                bc[k][1].get<double>(), c[k][4].get<double>(), bc[k][4].get<double>());
  const auto& p = t["thrust_periods"];
  for (std::size_t k = 0; k < p.size(); ++k)
    std::printf("  thrust period %zu: ignition %.1f s, cutoff %.1f s, %.2f fps\n", k + 1, p[k][0].get<double>(),
                p[k][1].get<double>(), p[k][3].get<double>());
  std::printf("  5 nm -> 500 ft %.1f s (base %.1f), range rate at 500 ft %.2f fps (base %.2f)\n",
              t["truth_5nm_to_500ft_s"].get<double>(), bt["truth_5nm_to_500ft_s"].get<double>(),
              t["truth_range_rate_at_500ft_fps"].get<double>(), bt["truth_range_rate_at_500ft_fps"].get<double>());

  EXPECT_EQ(lgc["restarts_hardware"].get<int>(), 7);
  // The restarts fell where the header says (this run's own timeline, which is the base run's up
  // to the first GOJAM and deterministic after): in the first correction's burn, while the second
  // orients, between the second thrust period's cutoff being set (the guidance cycle before it)
  // and the cutoff, and in the coast before the third thrust point. The second period is lit
  // where it was set for, 3405.5 s, by the ignition task the restart set again.
  EXPECT_LT(c[0][1].get<double>(), 1070.3);
  EXPECT_GT(c[0][1].get<double>() + c[0][4].get<double>() / 2.3 * 1.0, 1070.3);  // still burning (2.3 fps^2)
  EXPECT_LT(c[1][0].get<double>() + 6.0, 2015.5);  // the decision job complete
  EXPECT_GT(c[1][1].get<double>(), 2015.5);
  ASSERT_GE(t["thrust_periods"].size(), 3u);
  EXPECT_NEAR(t["thrust_periods"][1][0].get<double>(), 3405.5, 0.005);
  EXPECT_LT(t["thrust_periods"][1][1].get<double>() - 3474.5, 2.0);
  EXPECT_GT(t["thrust_periods"][1][1].get<double>(), 3474.5);
  EXPECT_GT(t["thrust_periods"][2][0].get<double>(), 3645.5);
  EXPECT_LT(t["thrust_periods"][2][0].get<double>() - 3645.5, 10.0);
  // The restarts move the mark times and so the radar's noise draws: the corrections answer a
  // different navigation error (their sizes are not comparable one to one with the base run's),
  // but each is still flown: measured within 0.1 fps of commanded, its cutoff re-established.
  ASSERT_EQ(c.size(), bc.size());
  for (std::size_t k = 0; k < c.size(); ++k) EXPECT_NEAR(c[k][4].get<double>(), c[k][3].get<double>(), 0.1) << k;
  // No mark cycle lost beyond one per restart.
  EXPECT_GE(s["lem_rendezvous"]["marks_taken"].get<int>(), base["lem_rendezvous"]["marks_taken"].get<int>() - 6);
  ASSERT_TRUE(t["ended"].get<bool>());
  ASSERT_EQ(p.size(), 3u);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_GT(p[k][1].get<double>(), p[k][0].get<double>()) << k;  // cut off
  expect_like_the_harness(s);
  EXPECT_NEAR(t["truth_range_rate_at_500ft_fps"].get<double>(), -5.0, 1.0);
}

}  // namespace
