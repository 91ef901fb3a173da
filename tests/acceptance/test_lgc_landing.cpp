// R-446 Figs. 8.4 and 8.12 flown on the bench: the emulated LGC's SERVICER navigates from the IMU
// model's PIPA pulses, P63-P66 (lgc/programs/landing_program.cpp) steer through the CDU error
// counters and throttle the descent engine through the THRUST counter, and the truth says where the
// LEM went (summary.json lem_landing). Truth: R-446's timeline points, with issue 14's tolerances
// (hover +/-10 s; altitude at 150 s and 300 s +/-2,000 ft; range +/-5 nm; the hover altitude
// +/-50 ft, since the approach's target is the 200 ft hover point itself), and the touchdown
// criteria (within 1,000 ft of the site, under 5 fps vertical and 2 fps horizontal).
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
  bench::RunOptions opt;
  return bench::run_scenario(sc, opt).summary;
}

struct Timeline {
  double hover_s, h150_ft, r150_nm, h300_ft, r300_nm, h_hover_ft, r_hover_nm;
};

const nlohmann::ordered_json& at(const nlohmann::ordered_json& landing, double t_s) {
  for (const auto& row : landing["timeline"])
    if (std::abs(row["t_from_ignition_s"].get<double>() - t_s) < 0.006) return row;
  throw std::runtime_error("no timeline row at " + std::to_string(t_s) + " s");
}

// The touchdown: the truth's contact (summary lem_touchdown: the LEM lands within the gear's
// limits, the crew stops the engine, the LEM rests on the surface).
void touchdown(const char* name, const nlohmann::ordered_json& s) {
  ASSERT_TRUE(s.contains("lem_touchdown")) << name << ": no touchdown (end: " << s.value("end_reason", "") << ")";
  const auto& td = s["lem_touchdown"];
  const auto& l = s["lem_landing"];
  const double vz = td["vertical_fps"], vh = td["horizontal_fps"], miss = td["distance_ft"];
  std::printf("%s touchdown: %.2f s from TIG, vertical %.2f fps, horizontal %.2f fps, %.0f ft from the site, "
              "%.0f lb, %.0f lb of descent propellant left; LGC duty mean %.1f%% max %.1f%%, low-gate altitude "
              "error %+.1f ft\n",
              name, td["t_s"].get<double>() - l["t_ignition_s"].get<double>(), vz, vh, miss, td["mass_lb"].get<double>(),
              td["descent_propellant_lb"].get<double>(), 100 * l["lgc_duty_mean"].get<double>(),
              100 * l["lgc_duty_max"].get<double>(), l["low_gate_altitude_error_ft"].get<double>());
  EXPECT_GT(vz, -5.0) << name;
  EXPECT_LT(vh, 2.0) << name;
  EXPECT_LT(miss, 1000.0) << name;
}

void check_timeline(const char* name, const std::string& id, const nlohmann::ordered_json& s, const Timeline& x) {
  const auto& l = s["lem_landing"];
  ASSERT_TRUE(l.contains("hover_reached")) << name << ": no hover";
  const auto& hv = l["hover_reached"];
  const double hover = hv["t_from_ignition_s"];
  const auto& a150 = at(l, 150.0);
  const auto& a300 = at(l, 300.0);
  std::printf("%s (LGC): hover at %.1f s (%+.1f), h150 %.0f ft (%+.0f), range150 %.2f nm (%+.2f), "
              "h300 %.0f ft (%+.0f), range300 %.2f nm (%+.2f), hover at %.0f ft (%+.0f), %.2f nm (%+.2f)\n",
              name, hover, hover - x.hover_s, a150["altitude_ft"].get<double>(),
              a150["altitude_ft"].get<double>() - x.h150_ft, a150["range_nm"].get<double>(),
              a150["range_nm"].get<double>() - x.r150_nm, a300["altitude_ft"].get<double>(),
              a300["altitude_ft"].get<double>() - x.h300_ft, a300["range_nm"].get<double>(),
              a300["range_nm"].get<double>() - x.r300_nm, hv["altitude_ft"].get<double>(),
              hv["altitude_ft"].get<double>() - x.h_hover_ft, hv["range_nm"].get<double>(),
              hv["range_nm"].get<double>() - x.r_hover_nm);
  r446::check(id + ".hover_s.lgc", hover, x.hover_s, 10.0);
  r446::check(id + ".altitude_150s.lgc", a150["altitude_ft"], x.h150_ft, 2000.0);
  r446::check(id + ".range_150s.lgc", a150["range_nm"], x.r150_nm, 5.0);
  r446::check(id + ".altitude_300s.lgc", a300["altitude_ft"], x.h300_ft, 2000.0);
  r446::check(id + ".range_300s.lgc", a300["range_nm"], x.r300_nm, 5.0);
  r446::check(id + ".altitude_hover.lgc", hv["altitude_ft"], x.h_hover_ft, 50.0);
  r446::check(id + ".range_hover.lgc", hv["range_nm"], x.r_hover_nm, 5.0);
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u) << name;
  touchdown(name, s);
}

// R-446 Fig. 8.4: 150 s at 43,200 ft and 132 nm; 300 s at 19,880 ft and 205 nm; the hover at
// 200 ft, 226 nm, 459 s.
TEST(LgcLanding, HohmannFig8_4) {
  check_timeline("Fig. 8.4", "fig8_4", fly("landing_hohmann.yaml"), {459.0, 43200.0, 132.0, 19880.0, 205.0, 200.0, 226.0});
}

// R-446 Fig. 8.12: 150 s at 42,174 ft and 116 nm; 300 s at 17,537 ft and 180 nm; the hover at
// 200 ft, 193 nm, 447 s.
TEST(LgcLanding, EqualPeriodFig8_12) {
  check_timeline("Fig. 8.12", "fig8_12", fly("landing_equal_period.yaml"),
                 {447.0, 42174.0, 116.0, 17537.0, 180.0, 200.0, 193.0});
}

// The same landings with P63 in the double instance of the same source (SERVICER stays fixed
// point): the touchdown difference is what the flight words cost. Both must land; the
// differences are printed for the notes.
TEST(LgcLanding, FixedPointAgainstDoubleTouchdown) {
  for (const char* file : {"landing_hohmann.yaml", "landing_equal_period.yaml"}) {
    const auto fs = fly(file);
    const auto rs = fly(file, {"lem.lgc.landing.arithmetic=reference"});
    touchdown((std::string(file) + " flight").c_str(), fs);
    touchdown((std::string(file) + " reference").c_str(), rs);
    const auto &f = fs["lem_touchdown"], &r = rs["lem_touchdown"];
    std::printf("%s: flight - double: hover %+.2f s, touchdown %+.2f s, %+.1f ft from the site, vertical %+.3f fps\n",
                file,
                fs["lem_landing"]["hover_reached"]["t_from_ignition_s"].get<double>() -
                    rs["lem_landing"]["hover_reached"]["t_from_ignition_s"].get<double>(),
                f["t_s"].get<double>() - r["t_s"].get<double>(),
                f["distance_ft"].get<double>() - r["distance_ft"].get<double>(),
                f["vertical_fps"].get<double>() - r["vertical_fps"].get<double>());
  }
}

// Restart protection: GOJAMs in the zoom, the braking phase, the approach and the hover. The
// restart group re-lights the engine, re-enables the throttle and CDU drives, and the guidance
// resumes from its last completed pass: the landing still meets Fig. 8.4 and touches down.
TEST(LgcLanding, HohmannSurvivesRestarts) {
  const auto s = fly("landing_hohmann.yaml", {"lem.lgc.gojam_at_s=[70.3, 250.7, 430.1, 530.9]"});
  EXPECT_EQ(s["lem_lgc"]["restarts_hardware"].get<int>(), 4);
  const auto& l = s["lem_landing"];
  ASSERT_TRUE(l.contains("hover_reached"));
  const double hover = l["hover_reached"]["t_from_ignition_s"];
  std::printf("with 4 GOJAMs: hover at %.1f s (R-446 459)\n", hover);
  EXPECT_NEAR(hover, 459.0, 10.0);
  touchdown("Fig. 8.4 with GOJAMs", s);
}

}  // namespace

namespace {

// Apollo 11's CDU flood (lem.cdu.rr_flood_fault: the RR CDUs counting at their maximum rate, the
// cycles stolen by the counter increments) during the landing. Reported, not faked: the bench's
// landing costs the MCTs its jobs count, and whether 1201/1202 appear follows from them. In 1969
// the LGC ran the DAP, the displays and the LR reads besides the guidance; the bench's landing
// charges the guidance, SERVICER and the counters only (docs/lgc-landing.md).
TEST(LgcLanding, HohmannUnderTheApollo11CduFlood) {
  const auto base = fly("landing_hohmann.yaml");
  const auto s = fly("landing_hohmann.yaml", {"lem.cdu.rr_flood_fault=true"});
  const auto& l = s["lem_landing"];
  std::printf("CDU flood: stolen %.1f%% (without: %.1f%%), duty from TIG mean %.1f%% max %.1f%% (without: %.1f%%, "
              "%.1f%%), alarms %zu, restarts %d\n",
              100 * s["lem_lgc"]["stolen_mean"].get<double>(), 100 * base["lem_lgc"]["stolen_mean"].get<double>(),
              100 * l["lgc_duty_mean"].get<double>(), 100 * l["lgc_duty_max"].get<double>(),
              100 * base["lem_landing"]["lgc_duty_mean"].get<double>(),
              100 * base["lem_landing"]["lgc_duty_max"].get<double>(), s["lem_lgc"]["alarms"].size(),
              s["lem_lgc"]["restarts_software"].get<int>());
  EXPECT_GT(s["lem_lgc"]["stolen_mean"].get<double>(), base["lem_lgc"]["stolen_mean"].get<double>() + 0.05);
  touchdown("Fig. 8.4 under the CDU flood", s);
}

}  // namespace

namespace {

std::string load_or_run_error(const std::vector<std::string>& sets) {
  try {
    fly("landing_hohmann.yaml", sets);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// Bad input: a site out of reach and a throttle range out of order are refused before the run,
// naming the key.
TEST(LgcLanding, UnreachableSiteAndThrottleRangeOutOfOrderAreRefused) {
  const std::string site = load_or_run_error({"lem.lgc.load.site_fixed_m=[1691170.7, 316067.4, 116067.4]"});
  EXPECT_NE(site.find("lgc.load.site_fixed_m: the landing site is 3.8"), std::string::npos) << site;
  const std::string thr = load_or_run_error({"lem.lgc.landing.thrust_min_lbf=12000"});
  EXPECT_NE(thr.find("lem.lgc.landing.thrust_min_lbf"), std::string::npos) << thr;
  EXPECT_NE(thr.find("a throttle range in order"), std::string::npos) << thr;
  const std::string deca = load_or_run_error({"lem.lgc.bus.throttle_manual_lbf=11000"});
  EXPECT_NE(deca.find("lem.lgc.bus.throttle_full_lbf: must satisfy 0 < throttle_manual_lbf"), std::string::npos) << deca;
  const std::string truth = load_or_run_error({"sim.lem.descent.thrust_min_lbf=11000"});
  EXPECT_NE(truth.find("sim.lem.descent.thrust_min_lbf"), std::string::npos) << truth;
}

}  // namespace

namespace {

// The whole descent (scenarios/r446/descent_*.yaml): separation in the CSM's orbit, the DOI flown
// by the LGC (program doi), the coast with SERVICER navigating, then P63-P66 with R12 reading the
// landing radar over the flat terrain. The same Fig. 8.4 / 8.12 points, from the LGC's own TIG.
TEST(LgcLanding, HohmannFromTheDoiFig8_4) {
  check_timeline("Fig. 8.4 from the DOI", "fig8_4.from_doi", fly("descent_hohmann.yaml"),
                 {459.0, 43200.0, 132.0, 19880.0, 205.0, 200.0, 226.0});
}
TEST(LgcLanding, EqualPeriodFromTheDoiFig8_12) {
  check_timeline("Fig. 8.12 from the DOI", "fig8_12.from_doi", fly("descent_equal_period.yaml"),
                 {447.0, 42174.0, 116.0, 17537.0, 180.0, 200.0, 193.0});
}

// The landing radar must matter: from perilune with R-446 Fig. 6.17's IMU errors, the LGC's
// altitude error at the low gate with R12 incorporating the LR, and with the LR read but not
// incorporated. Bound with the LR: the altimeter's own error there (0.5 % + 2 ft at ~220 ft of
// slant range: 2.3 ft, 1 sigma) times a few; without it the IMU's error stands.
TEST(LgcLanding, TheLandingRadarMattersAtTheLowGate) {
  const std::string lon = "lem.lr.site.longitude_deg=13.821599834";  // landing_hohmann.yaml's site
  double err[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    const auto s = fly("landing_hohmann.yaml",
                       {"lem.imu.preset=r446_fig6_17", "lem.lgc.programs=[servicer, r12, p63]",
                        "lem.lgc.bus.publish_lr_cmd=true", "lem.lr.enabled=true", lon,
                        std::string("lem.lgc.lr_update.enabled=") + (on ? "true" : "false")});
    err[on] = s["lem_landing"]["low_gate_altitude_error_ft"].get<double>();
  }
  std::printf("low-gate altitude error (IMU Fig. 6.17): LR incorporated %+.1f ft, LR off %+.1f ft\n", err[1], err[0]);
  EXPECT_LT(std::abs(err[1]), 10.0);
  EXPECT_GT(std::abs(err[0]), 10.0 * std::abs(err[1]));
}

}  // namespace
