// The DSKY on the bench (issue 17): a scenario flown through the keys. R-446 Fig. 6.8's ascent
// (scenarios/r446/fig6_8.yaml) with P12 started by the crew keying V37 E 12 E at 5 s, against the
// same scenario with P12 started at power-up: the second run is the truth. PINBALL's jobs are
// over before the lift-off at 20 s; from then on it costs T4RUPT's few MCTs, which can move a
// guidance step's release by at most those cycles, so the injections agree to the guidance's own
// resolution. And the display the crew saw, from LEM_DSKY_DISPLAY.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include <lgcb/dsky_display_t.hpp>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

struct Flown {
  nlohmann::ordered_json summary;
  std::vector<lgcb::dsky_display_t> display;
};

Flown fly(std::vector<std::string> sets) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/fig6_8.yaml", sets);
  bench::RunOptions opt;
  Flown f;
  opt.on_bus = [&f](bus::Bus& b) {
    b.subscribe<lgcb::dsky_display_t>("LEM_DSKY_DISPLAY", [&f](const lgcb::dsky_display_t& m) { f.display.push_back(m); });
  };
  f.summary = bench::run_scenario(sc, opt).summary;
  return f;
}

const std::vector<std::string> kByKeys = {
    "lem.lgc.programs=[servicer, pinball, p12]", "lem.lgc.bus.dsky=true", "lem.lgc.dsky.v37=[p12]",
    "crew=[{button: keys, cue: time, at_s: 5.0, keys: V37E12E}, {button: keys, cue: time, at_s: 30.0, keys: V16N77E}]"};

TEST(LgcDsky, AscentStartedByV37FliesAsAtPowerUp) {
  const Flown base = fly({"duration_s=600"});
  const Flown keyed = fly([] {
    auto s = kByKeys;
    s.push_back("duration_s=600");
    return s;
  }());
  const auto& a = base.summary["lem_ascent"];
  const auto& b = keyed.summary["lem_ascent"];
  ASSERT_TRUE(b["cut_off"].get<bool>()) << "P12 keyed by V37 never cut off";
  const double dv = b["injection_velocity_fps"].get<double>() - a["injection_velocity_fps"].get<double>();
  const double dg = b["injection_flight_path_deg"].get<double>() - a["injection_flight_path_deg"].get<double>();
  const double dh = b["injection_altitude_ft"].get<double>() - a["injection_altitude_ft"].get<double>();
  const double dt = b["burn_s"].get<double>() - a["burn_s"].get<double>();
  std::printf("keyed - power-up: burn %+.4f s, V %+.4f fps, gamma %+.5f deg, h %+.2f ft; keyed duty mean %.2f%% "
              "(power-up %.2f%%)\n",
              dt, dv, dg, dh, 100 * keyed.summary["lem_lgc"]["duty_mean"].get<double>(),
              100 * base.summary["lem_lgc"]["duty_mean"].get<double>());
  // The resolution of the cutoff: the Waitlist's 10 ms tick. Near burnout the LEM (3500 lbf on
  // about 5,700 lb) gains 19.8 ft/s^2, 0.2 fps a tick; a guidance cycle released a few MCTs later
  // may move the cutoff by a tick or two. Bound: 3 ticks (0.03 s, 0.6 fps), the altitude that
  // 3 ticks of the climb give (under 20 ft), the flight path to 0.01 deg.
  EXPECT_LE(std::abs(dt), 0.03 + 1e-9);
  EXPECT_LT(std::abs(dv), 0.6);
  EXPECT_LT(std::abs(dg), 0.01);
  EXPECT_LT(std::abs(dh), 20.0);
  EXPECT_EQ(keyed.summary["lem_lgc"]["alarms"].size(), 0u);
  // The display: PROG 00 before the keys, 12 after; V16 N77 monitoring with TGO counting down.
  ASSERT_FALSE(keyed.display.empty());
  bool p00 = false, p12 = false;
  int monitor_updates = 0;
  std::string last_r1;
  for (const auto& d : keyed.display) {
    const double t = d.t_ns * 1e-9;
    if (t < 5.0 && d.prog == "00") p00 = true;
    if (t > 6.0 && d.prog == "12") p12 = true;
    if (t > 40.0 && t < 400.0 && d.verb == "16" && d.noun == "77" && d.r1 != last_r1) {
      ++monitor_updates;
      last_r1 = d.r1;
    }
  }
  EXPECT_TRUE(p00);
  EXPECT_TRUE(p12);
  std::printf("V16 N77: %d changes of TGO between 40 and 400 s\n", monitor_updates);
  // TGO is P12's, new each 2 s guidance cycle; the monitor (each second) shows every one.
  // (A change reaches the relays row by row, so one new TGO can be seen as more than one change.)
  EXPECT_GE(monitor_updates, 170);
}

// P12's go before ignition: a flashing V99 N33 (TIG) 5 s before the lift-off; the crew, reading
// it, presses PRO a second later and the engine lights at TIG as without the question; V34 keeps
// it off.
TEST(LgcDsky, GoNoGoBeforeIgnitionIsAnsweredByProOrV34) {
  const Flown base = fly({"duration_s=600"});
  auto sets = kByKeys;
  sets.push_back("duration_s=600");
  sets.push_back("lem.lgc.dsky.p12_go_no_go=true");
  auto go = sets;
  go[3] = "crew=[{button: keys, cue: time, at_s: 5.0, keys: V37E12E}, "
          "{button: pro, cue: display, verb: 99, noun: 33, delay_s: 1.0}]";
  const Flown yes = fly(go);
  const auto& a = base.summary["lem_ascent"];
  const auto& b = yes.summary["lem_ascent"];
  std::printf("go by PRO: lem_ascent %s\n", b.dump().substr(0, 300).c_str());
  ASSERT_TRUE(b["cut_off"].get<bool>()) << "PRO on V99 did not light the engine";
  const double dv = b["injection_velocity_fps"].get<double>() - a["injection_velocity_fps"].get<double>();
  const double dt = b["burn_s"].get<double>() - a["burn_s"].get<double>();
  std::printf("go by PRO - power-up: burn %+.4f s, V %+.4f fps\n", dt, dv);
  EXPECT_LE(std::abs(dt), 0.03 + 1e-9);  // the bound of AscentStartedByV37FliesAsAtPowerUp
  EXPECT_LT(std::abs(dv), 0.6);
  bool asked = false;
  for (const auto& d : yes.display)
    if (d.verb == "99" && d.noun == "33" && d.flash && d.t_ns * 1e-9 > 14.9 && d.t_ns * 1e-9 < 16.0) asked = true;
  EXPECT_TRUE(asked) << "V99 N33 flashing 5 s before the lift-off at 20 s";
  auto no = sets;
  no[3] = "crew=[{button: keys, cue: time, at_s: 5.0, keys: V37E12E}, "
          "{button: keys, cue: display, verb: 99, noun: 33, delay_s: 1.0, keys: V34E}]";
  const Flown refused = fly(no);
  const auto& r = refused.summary["lem_ascent"];
  std::printf("V34 on V99: lem_ascent %s\n", r.dump().c_str());
  ASSERT_TRUE(r.is_object());
  EXPECT_FALSE(r.contains("ignited") && r["ignited"].is_boolean() && r["ignited"].get<bool>()) << "V34 lit the engine";
}

// The Apollo 11 flood during R-446 Fig. 8.4's landing (scenarios/r446/landing_hohmann.yaml) at the
// rate that overloads the bench's LGC: the RR CDU counters at 38,000 pulses/s each, 89 % of the
// cycles (the bench's landing costs less than the flown one's, docs/lgc-landing.md, so it takes
// more than Apollo 11's 6,400 to overload; at 35,000 the duty is 97 % and nothing alarms, and the
// starved guidance loses the landing either way). Truth: the Executive's own alarm list in the summary. Each alarm must
// light the PROG lamp on LEM_DSKY_DISPLAY within a T4RUPT (120 ms) and a DSPOUT (20 ms), rounded
// to the 10 ms frame; the crew watches N68, reads V05 N09 after the first alarm and puts the lamp
// out with RSET, so each later alarm lights it again.
TEST(LgcDsky, Apollo11FloodShowsTheAlarmsOnTheProgLampAndInV05N09) {
  bench::Scenario sc = bench::load_scenario(
      std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/landing_hohmann.yaml",
      {"lem.cdu.rr_flood_fault=true", "lem.cdu.rr_flood_rate_pps=38000", "lem.lgc.programs=[servicer, pinball, p63]",
       "lem.lgc.bus.dsky=true",
       "crew=[{button: keys, cue: time, at_s: 2.0, keys: V16N68E}, {button: keys, cue: time, at_s: 40.0, keys: V05N09E},"
       " {button: keys, cue: time, at_s: 50.0, keys: R}, {button: keys, cue: time, at_s: 100.0, keys: R},"
       " {button: keys, cue: time, at_s: 150.0, keys: R}, {button: keys, cue: time, at_s: 200.0, keys: R}]"});
  bench::RunOptions opt;
  std::vector<lgcb::dsky_display_t> shown;
  opt.on_bus = [&shown](bus::Bus& b) {
    b.subscribe<lgcb::dsky_display_t>("LEM_DSKY_DISPLAY", [&shown](const lgcb::dsky_display_t& m) { shown.push_back(m); });
  };
  const auto s = bench::run_scenario(sc, opt).summary;
  const auto& alarms = s["lem_lgc"]["alarms"];
  ASSERT_GE(alarms.size(), 2u) << "the flood must overload the LGC";
  // PROG lamp rises.
  std::vector<double> rises;
  bool lamp = false;
  for (const auto& d : shown) {
    if (d.prog_lamp && !lamp) rises.push_back(d.t_ns * 1e-9);
    lamp = d.prog_lamp;
  }
  int matched = 0;
  for (const auto& a : alarms) {
    const double t = a["t_s"].get<double>();
    for (double r : rises)
      if (r >= t - 0.01 && r <= t + 0.15) {
        ++matched;
        std::printf("alarm %d at %.3f s: PROG lamp on the display channel at %.2f s (+%.3f s)\n", a["code"].get<int>(), t, r,
                    r - t);
        break;
      }
  }
  // Every alarm after a RSET relights it; alarms that come while it is lit are in FAILREG only.
  EXPECT_GE(matched, 3);
  EXPECT_EQ(matched, static_cast<int>(rises.size())) << "a PROG lamp with no alarm";
  // V05 N09 at 40 s: the first alarm's code in R1 (octal digits, as the DSKY shows 01201).
  char want[8];
  std::snprintf(want, sizeof want, " %05d", alarms[0]["code"].get<int>());
  bool read = false;
  for (const auto& d : shown)
    if (d.t_ns * 1e-9 > 40.5 && d.t_ns * 1e-9 < 49.0 && d.verb == "05" && d.noun == "09" && d.r1 == want) read = true;
  EXPECT_TRUE(read) << "V05 N09 did not show " << want;
}

TEST(LgcDsky, BadKeyNamesAreRefusedNamingTheKey) {
  try {
    fly({"lem.lgc.programs=[servicer, pinball, p12]", "lem.lgc.bus.dsky=true",
         "crew=[{button: keys, cue: time, at_s: 5.0, keys: V37X12E}]"});
    FAIL() << "a bad key string was accepted";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("keys"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'X' is not a DSKY key"), std::string::npos) << msg;
  }
  try {
    fly({"lem.lgc.programs=[servicer, p12]", "lem.lgc.dsky.v37=[p12]"});
    FAIL() << "v37 without pinball was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("need pinball"), std::string::npos) << e.what();
  }
}

}  // namespace
