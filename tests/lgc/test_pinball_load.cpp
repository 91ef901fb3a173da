// PINBALL under load and in the Apollo 11 overload. The load is test_exec_apollo11's: READACCS
// every 20 cs FINDVACs a 15,000 MCT SERVICER (priority 20): duty about 0.89 by the hand budget
// there; with 111 RR CDU increments a frame it goes over, and 1201 follows at about 36 s.
// Truths: the Executive's own alarm log (codes and times), the keys the test pressed.
#include <gtest/gtest.h>

#include <cstdio>

#include "dsky_support.hpp"
#include "exec_support.hpp"
#include "lgc/erasable/registry.hpp"

namespace lgc {
namespace {

using test::Dsky;
namespace ds = io::dsky;

void install_servicer_load(Computer& c) {
  static TaskFn readaccs;
  readaccs = [](Context& ctx) {
    ctx.findvac("SERVICER", 20, [](Context&) {
      mct::charge(15000);
      return Step::done();
    });
    ctx.waitlist(20, "READACCS", readaccs);
  };
  c.restart_table().define_task(1, 1, 20, "READACCS", readaccs);
  c.phase_change(1, 1);
  c.schedule_task(1, "READACCS", readaccs);
}

// Rapid keystrokes, one a frame (the keyboard's fastest), while the Executive runs at ~90 %: every
// one reaches CHARIN (priority 30 over SERVICER's 20) and the displays come out right.
TEST(PinballLoad, RapidKeysAtNinetyPercentDutyAreNotLost) {
  Dsky d(test::hand_config());
  install_servicer_load(d.c);
  d.run_s(2.0);
  std::string script;
  for (int i = 0; i < 12; ++i) script += (i % 2 == 0) ? "V06N36E" : "V05N09E";
  const int before = d.pin->counts().keys;
  d.keys(script);
  d.run_s(1.0);
  const double duty = d.c.duty().cumulative();
  std::printf("duty %.3f, keys sent %zu, processed %d, OPR ERR %d\n", duty, script.size(),
              d.pin->counts().keys - before, d.pin->counts().opr_errors);
  EXPECT_GT(duty, 0.85);
  EXPECT_EQ(d.pin->counts().keys - before, static_cast<int>(script.size()));
  EXPECT_EQ(d.pin->counts().opr_errors, 0);
  EXPECT_EQ(d.shown().verb, "05");
  EXPECT_EQ(d.shown().noun, "09");
  EXPECT_EQ(d.c.alarms().size(), 0u);
}

// Channel 15 holds one code: two strokes inside one frame leave only the second for KEYRUPT1.
// The lost VERB makes the digit after it a stray, and OPR ERR says so.
TEST(PinballLoad, TwoStrokesInOneFrameLoseTheFirstAsKeyruptWould) {
  Dsky d(test::hand_config());
  d.run_s(0.5);
  d.c.key_code(ds::key::kVerb);
  d.c.key_code(0 + 5);  // overwrites channel 15 before KEYRUPT1 is taken
  d.step();
  d.run_s(0.3);
  EXPECT_EQ(d.pin->counts().keys, 1);
  EXPECT_TRUE(d.pin->opr_err());
}

// The Apollo 11 mechanism: the alarms the Executive raises reach FAILREG and the PROG lamp's relay
// within one T4RUPT (120 ms) and a DSPOUT (20 ms) of their time; V05 N09 shows them.
TEST(PinballFlood, Apollo11AlarmsShowOnTheProgLampAndInV05N09) {
  Dsky d(test::hand_config());
  install_servicer_load(d.c);
  const int frames = 60 * 100;
  std::vector<sim::time_ns> lamp_on;  // rises of row 12's PROG bit
  bool lamp = false;
  for (int k = 0; k < frames; ++k) {
    d.c.pulse(io::Counter::kOptX, 56);
    d.c.pulse(io::Counter::kOptY, 55);
    const std::size_t n0 = d.relay_log.size();
    d.step();
    for (std::size_t i = n0; i < d.relay_log.size(); ++i) {
      const auto& ev = d.relay_log[i];
      if (ds::select_of(ev.new_value) != ds::kLampRow) continue;
      const bool on = ev.new_value & ds::lamp::mask(ds::lamp::kProg);
      if (on && !lamp) lamp_on.push_back(ev.t_ns);
      lamp = on;
    }
    if (lamp && k % 500 == 0) d.keys("R");  // the crew puts it out to see the next one
  }
  const auto& alarms = d.c.alarms();
  ASSERT_GE(alarms.size(), 1u) << "the overload must alarm";
  std::printf("alarms %zu, first %d at %.2f s; PROG lamp rises %zu, first at %.2f s\n", alarms.size(), alarms[0].code,
              sim::to_seconds(alarms[0].t_ns), lamp_on.size(), lamp_on.empty() ? -1.0 : sim::to_seconds(lamp_on[0]));
  ASSERT_FALSE(lamp_on.empty());
  EXPECT_GE(lamp_on[0], alarms[0].t_ns);
  EXPECT_LE(lamp_on[0] - alarms[0].t_ns, sim::from_seconds(0.16));
  const auto s = [&] {
    d.keys("V05N09E");
    d.run_s(0.5);
    return d.shown();
  }();
  char want[8];
  std::snprintf(want, sizeof want, " %05d", alarms[0].code);  // 1201 shows as octal 01201
  EXPECT_EQ(s.r1, want);
  if (alarms.size() >= 3) {
    std::snprintf(want, sizeof want, " %05d", alarms.back().code);
    EXPECT_EQ(s.r3, want) << "the third word keeps the last";
  }
}

}  // namespace
}  // namespace lgc
