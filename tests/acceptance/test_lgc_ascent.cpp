// R-446 Figs. 6.8-6.13 flown end to end on the bench: the emulated LGC's SERVICER navigates from
// the IMU model's PIPA pulses and the CDU model's angles, P12 steers through the CDU error
// counters and cuts the ascent engine off from its Waitlist, and the truth simulation says where
// the LEM went (summary.json lem_ascent). Truth: R-446's figures, with the tolerances
// (burn +/-3 s, velocity +/-10 fps, flight-path angle +/-0.15 deg, perilune +/-3000 ft,
// Delta V2 +/-15 fps); the differences are printed for the notes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

nlohmann::ordered_json fly(const std::string& file, std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
  bench::RunOptions opt;  // no output directory: the summary comes back in memory
  const bench::RunResult r = bench::run_scenario(sc, opt);
  return r.summary;
}

struct Expect {
  double burn_s, v1_fps, gamma_deg, h_per_ft, dv2_fps;
  bool before;
};

void check(const char* name, const char* id, const nlohmann::ordered_json& s, const Expect& x) {
  const auto& a = s["lem_ascent"];
  ASSERT_TRUE(a["cut_off"].get<bool>()) << name << ": the engine was never cut off";
  const double burn = a["burn_s"], v1 = a["injection_velocity_fps"], g = a["injection_flight_path_deg"],
               hp = a["perilune_altitude_ft"], dv2 = a["delta_v2_fps"], miss = a["miss_at_arrival_ft"];
  std::printf("%s (LGC): burn %.2f s (%+.2f), V1 %.2f fps (%+.2f), gamma %+.3f deg (%+.3f), H_per %.0f ft (%+.0f), "
              "perilune %s, dV2 %.1f fps (%+.1f), miss at arrival %.0f ft, duty during burn mean %.1f%% max %.1f%%\n",
              name, burn, burn - x.burn_s, v1, v1 - x.v1_fps, g, g - x.gamma_deg, hp, hp - x.h_per_ft,
              a["perilune_before_aim_point"].get<bool>() ? "before" : "after", dv2, dv2 - x.dv2_fps, miss,
              100 * a["lgc_duty_mean_during_burn"].get<double>(), 100 * a["lgc_duty_max_during_burn"].get<double>());
  EXPECT_NEAR(burn, x.burn_s, 3.0);
  EXPECT_NEAR(v1, x.v1_fps, 10.0);
  EXPECT_NEAR(g, x.gamma_deg, 0.15);
  EXPECT_EQ(a["perilune_before_aim_point"].get<bool>(), x.before);
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
  r446::check(std::string(id) + ".h_perilune.lgc", hp, x.h_per_ft, 3000.0);
  r446::check(std::string(id) + ".dv2.lgc", dv2, x.dv2_fps, 15.0);
}

TEST(LgcAscent, Fig6_8) {
  check("Fig. 6.8", "fig6_8", fly("fig6_8.yaml"), {421.0, 5576.0, 0.26, 59433.0, 140.0, false});
}

TEST(LgcAscent, Fig6_10) {
  check("Fig. 6.10", "fig6_10", fly("fig6_10.yaml"), {421.0, 5580.0, -0.18, 59540.0, 148.0, true});
}

// The same ascent with P12 in the double instance of the same source (SERVICER stays fixed point).
// Two things differ: the arithmetic, and time: the double instance costs no cycles, so its
// attitude commands and its cutoff take effect when the PIPA reading is taken, while the flight
// instance's come a guidance step later (about 1.1 s at 56% duty). The arithmetic alone, on the
// same inputs with no latency, is tests/acceptance/test_ascent_fig6_8.cpp (0.008 fps, 1.5 ft).
// Bounds here: the cutoff is on the same centisecond grid (0.2 fps per cs), and a second of
// steering latency at the 0.2 deg/s pitch rate of the late ascent shifts the flight-path angle
// by hundredths of a degree.
TEST(LgcAscent, FixedPointAgainstDouble) {
  const auto f = fly("fig6_8.yaml")["lem_ascent"];
  const auto d = fly("fig6_8.yaml", {"lem.lgc.ascent.arithmetic=reference"})["lem_ascent"];
  const double dv = f["injection_velocity_fps"].get<double>() - d["injection_velocity_fps"].get<double>();
  const double dg = f["injection_flight_path_deg"].get<double>() - d["injection_flight_path_deg"].get<double>();
  const double dh = f["injection_altitude_ft"].get<double>() - d["injection_altitude_ft"].get<double>();
  const double dt = f["burn_s"].get<double>() - d["burn_s"].get<double>();
  const double dm = f["miss_at_arrival_ft"].get<double>() - d["miss_at_arrival_ft"].get<double>();
  std::printf("fixed - double: V1 %+.4f fps, gamma %+.5f deg, altitude %+.2f ft, burn %+.2f s, miss at arrival %+.0f ft\n",
              dv, dg, dh, dt, dm);
  // A centisecond of burn at cutoff is 0.2 fps: the cutoff's quantum bounds what can agree.
  EXPECT_LT(std::abs(dv), 0.25);
  EXPECT_LT(std::abs(dg), 0.03);
  EXPECT_LT(std::abs(dh), 30.0);
}

}  // namespace

namespace {

// R-446 Fig. 6.13: launch delays with the time of arrival held (Eqs. 6.70-6.71), flown by the LGC.
struct DelayRow {
  double delay_s, v1_fps, alpha1_deg, dv2_fps, h_per_ft;
  bool before;
};
constexpr DelayRow kDelayRows[] = {
    {0, 5576, 0.26, 140, 59400, false},  {20, 5579, -0.07, 155, 59800, true}, {40, 5584, -0.40, 176, 56200, true},
    {60, 5588, -0.74, 200, 48100, true}, {80, 5593, -1.08, 227, 36200, true}, {100, 5598, -1.42, 255, 21200, true},
};

class LgcAscentFig6_13 : public ::testing::TestWithParam<DelayRow> {};

TEST_P(LgcAscentFig6_13, LaunchDelayRow) {
  const DelayRow row = GetParam();
  const auto s = fly("fig6_8.yaml", {"ascent_case.launch_delay_s=" + std::to_string(row.delay_s)});
  const auto& a = s["lem_ascent"];
  ASSERT_TRUE(a["cut_off"].get<bool>());
  const double v1 = a["injection_velocity_fps"], g = a["injection_flight_path_deg"], dv2 = a["delta_v2_fps"],
               hp = a["perilune_altitude_ft"];
  const bool before = a["perilune_before_aim_point"];
  std::printf("Fig. 6.13 (LGC) delay %3.0f s: V1 %.1f (%+.1f) fps, alpha1 %+.2f (%+.2f) deg, dV2 %.1f (%+.1f) fps, "
              "H_per %.0f (%+.0f) ft, perilune %s (R-446 %s), miss at arrival %.0f ft\n",
              row.delay_s, v1, v1 - row.v1_fps, g, g - row.alpha1_deg, dv2, dv2 - row.dv2_fps, hp, hp - row.h_per_ft,
              before ? "before" : "after", row.before ? "before" : "after", a["miss_at_arrival_ft"].get<double>());
  EXPECT_NEAR(v1, row.v1_fps, 10.0);
  EXPECT_NEAR(g, row.alpha1_deg, 0.15);
  EXPECT_EQ(before, row.before);
  const std::string id = "fig6_13.delay_" + std::to_string(static_cast<int>(row.delay_s)) + "s.";
  r446::check(id + "dv2.lgc", dv2, row.dv2_fps, 15.0);
  r446::check(id + "h_perilune.lgc", hp, row.h_per_ft, 3000.0);
}

INSTANTIATE_TEST_SUITE_P(Rows, LgcAscentFig6_13, ::testing::ValuesIn(kDelayRows), [](const auto& info) {
  return "delay_" + std::to_string(static_cast<int>(info.param.delay_s)) + "s";
});

}  // namespace

namespace {

// GOJAMs before ignition, in mid-burn and between the cutoff's scheduling (T_go < 4 s, about
// 437.7 s) and the cutoff itself: P12's restart group re-lights the engine, re-schedules the
// cutoff and restarts the attitude drive. Truth: the same ascent without restarts; a GOJAM turns
// the engine off for the frame it happens in and the attitude drive for up to a guidance cycle,
// which the guidance absorbs: the injection stays within R-446's tolerances of the clean run.
TEST(LgcAscent, HardwareRestartsDuringTheAscent) {
  const auto clean = fly("fig6_8.yaml", {"duration_s=460"});
  const auto hit = fly("fig6_8.yaml", {"duration_s=460", "lem.lgc.gojam_at_s=[10.0, 200.0, 440.0]"});
  const auto& a = clean["lem_ascent"];
  const auto& b = hit["lem_ascent"];
  ASSERT_TRUE(b["cut_off"].get<bool>());
  const double dv = b["injection_velocity_fps"].get<double>() - a["injection_velocity_fps"].get<double>();
  const double dg = b["injection_flight_path_deg"].get<double>() - a["injection_flight_path_deg"].get<double>();
  const double db = b["burn_s"].get<double>() - a["burn_s"].get<double>();
  std::printf("three GOJAMs - clean: V1 %+.3f fps, gamma %+.4f deg, burn %+.2f s; restarts %d hardware\n", dv, dg, db,
              hit["lem_lgc"]["restarts_hardware"].get<int>());
  EXPECT_EQ(hit["lem_lgc"]["restarts_hardware"].get<int>(), 3);
  EXPECT_NEAR(dv, 0.0, 10.0);
  EXPECT_NEAR(dg, 0.0, 0.15);
  EXPECT_NEAR(db, 0.0, 3.0);
}

}  // namespace

namespace {

// The same program's other targets (R-446 6.2.1): a parking orbit (circular at the burnout
// radius) and the emergency launch (the burnout point made the perilune by an overspeed).
// Truth: the conic, analytically. A 0.1 fps burnout error moves the far apsis by about 200 ft;
// the bounds allow five times that.
TEST(LgcAscent, ParkingOrbitAndEmergencyLaunchTargets) {
  const double r_bo_m = 1741.6e3 + 60000 * 0.3048, mu = 4.904e12;
  const double v_circ_fps = std::sqrt(mu / r_bo_m) / 0.3048;
  const auto p = fly("fig6_8.yaml", {"duration_s=460", "lem.lgc.ascent.targeting=parking_orbit"})["lem_ascent"];
  const auto e = fly("fig6_8.yaml", {"duration_s=460", "lem.lgc.ascent.targeting=emergency",
                                     "lem.lgc.ascent.overspeed_fps=30"})["lem_ascent"];
  std::printf("parking orbit: %.0f x %.0f ft, V1 %.2f fps (circular %.2f), gamma %+.4f deg; emergency: perilune %.0f ft, "
              "apolune %.0f ft, V1 - circular %+.2f fps (overspeed 30)\n",
              p["perilune_altitude_ft"].get<double>(), p["apolune_altitude_ft"].get<double>(),
              p["injection_velocity_fps"].get<double>(), v_circ_fps, p["injection_flight_path_deg"].get<double>(),
              e["perilune_altitude_ft"].get<double>(), e["apolune_altitude_ft"].get<double>(),
              e["injection_velocity_fps"].get<double>() - v_circ_fps);
  ASSERT_TRUE(p["cut_off"].get<bool>() && e["cut_off"].get<bool>());
  EXPECT_NEAR(p["perilune_altitude_ft"].get<double>(), 60000.0, 1000.0);
  EXPECT_NEAR(p["apolune_altitude_ft"].get<double>(), 60000.0, 1000.0);
  EXPECT_NEAR(p["injection_velocity_fps"].get<double>(), v_circ_fps, 1.0);
  EXPECT_NEAR(e["perilune_altitude_ft"].get<double>(), 60000.0, 1000.0);
  EXPECT_NEAR(e["injection_velocity_fps"].get<double>() - v_circ_fps, 30.0, 1.0);
  EXPECT_NEAR(e["injection_flight_path_deg"].get<double>(), 0.0, 0.05);
}

}  // namespace

// A lift-off more than the Waitlist's 162.5 s after power-up: P12 arms its ignition by LONGCALL
// hops (lgc/programs/long_call.hpp). Before, the Waitlist clamped the delay and the engine lit at
// 162.49 s with SERVICER still on the surface. The burn is Fig. 6.8's (R-446: 421 s).
TEST(LgcAscent, LateLiftOffIsReachedByLongcall) {
  const auto s = fly("fig6_8.yaml", {"ascent_case.ignition_s=400", "duration_s=900"});
  const auto& a = s["lem_ascent"];
  EXPECT_NEAR(a["ignition_t_s"].get<double>(), 400.0, 0.011);
  EXPECT_NEAR(a["burn_s"].get<double>(), 421.0, 3.0);
}
