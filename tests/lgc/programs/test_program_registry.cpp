// The program registry (lgc/programs/program_registry.hpp): a program list is refused at load with
// "FILE: key.path: reason" when it names an unknown program, lists a program before the one it
// runs in, or needs hardware the computer is not wired to or the vehicle lacks; an empty list
// (P00) is valid and the computer then runs its cycle, counts its duty and downlinks with no
// hardware but the frame clock, on any vehicle's channels.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <lgcb/frame_clock_t.hpp>
#include <lgcb/lgc_downlink_t.hpp>

#include "lgc/lgc_component.hpp"
#include "lgc/mct.hpp"
#include "lgc/programs/ascent_program.hpp"
#include "sim/core/config.hpp"
#include "sim/core/lockstep.hpp"

namespace {

using lgc::programs::Hw;

// The loader's error for `yaml` at key lem.lgc, or "" if it loads.
std::string load_error(const std::string& yaml) {
  lgc::LgcConfig c;
  try {
    cfg::Loader l(YAML::Load(yaml), "scenario.yaml", "lem.lgc");
    c.visit(l);
    l.finish();
  } catch (const cfg::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ProgramRegistry, EveryEntryIsFoundByItsNameAndConfiguredByAChildOfTheLoad) {
  lgc::LgcConfig c;
  const std::string dump = cfg::dump(c);
  for (const auto& e : lgc::programs::program_table()) {
    EXPECT_EQ(lgc::programs::find_program(e.name), &e);
    ASSERT_NE(e.start, nullptr) << e.name;
    if (!e.config_key.empty()) {
      EXPECT_NE(dump.find("\n" + std::string(e.config_key) + ":"), std::string::npos) << e.name;
    }
  }
  EXPECT_EQ(lgc::programs::find_program("p70"), nullptr);
}

TEST(ProgramRegistry, AnUnknownProgramIsRefusedWithTheKnownOnes) {
  EXPECT_EQ(load_error("programs: [servicer, p70]\n"),
            "scenario.yaml: lem.lgc.programs: unknown program 'p70' (known: servicer, p12, doi, p20, aimpoint, p63, r12, abort, pinball, uplink, uplink_send, "
            "cmc_monitor, cmc_backup_targeting, cmc_retrieval)");
}

TEST(ProgramRegistry, TheLandingNeedsTheThrottleOnTheThrustCounter) {
  EXPECT_EQ(load_error("programs: [servicer, p63]\nbus: {publish_effectors: true}\n"),
            "scenario.yaml: lem.lgc.bus: p63 needs the descent engine's throttle on the THRUST counter: set bus.auto_throttle");
}

TEST(ProgramRegistry, AProgramListedBeforeTheOneItRunsInOrTwiceIsRefused) {
  EXPECT_EQ(load_error("programs: [p12, servicer]\n"),
            "scenario.yaml: lem.lgc.programs: p12 runs in servicer: list servicer before p12");
  EXPECT_EQ(load_error("programs: [aimpoint]\n"),
            "scenario.yaml: lem.lgc.programs: aimpoint runs in servicer: list servicer before aimpoint");
  EXPECT_EQ(load_error("programs: [servicer, servicer]\n"),
            "scenario.yaml: lem.lgc.programs: program 'servicer' is listed twice");
}

TEST(ProgramRegistry, AProgramWhoseHardwareIsNotWiredIsRefused) {
  // P12 fires the ascent engine: the effector channel and the ascent stage must be wired.
  EXPECT_EQ(load_error("programs: [servicer, p12]\n"),
            "scenario.yaml: lem.lgc.bus: p12 needs the engine and jet commands: set bus.publish_effectors");
  EXPECT_EQ(load_error("programs: [servicer, p12]\nbus: {publish_effectors: true}\n"),
            "scenario.yaml: lem.lgc.bus: p12 needs the ascent engine: set bus.ascent_stage");
  EXPECT_EQ(load_error("programs: [servicer, p20]\nbus: {publish_effectors: true}\n"),
            "scenario.yaml: lem.lgc.bus: p20 needs the rendezvous radar: set bus.publish_rr_cmd");
  EXPECT_EQ(load_error("programs: [servicer, r12]\n"),
            "scenario.yaml: lem.lgc.bus: r12 needs the landing radar: set bus.publish_lr_cmd");
  EXPECT_EQ(load_error("programs: [servicer, r12]\nbus: {publish_lr_cmd: true}\n"), "");
  EXPECT_EQ(load_error("programs: [servicer]\nbus: {require_imu: false}\n"),
            "scenario.yaml: lem.lgc.bus: servicer needs the IMU's PIPA pulses: set bus.require_imu");
  EXPECT_EQ(load_error("programs: [servicer, p12]\nbus: {publish_effectors: true, ascent_stage: true}\n"), "");
}

TEST(ProgramRegistry, AProgramWhoseUnitTheVehicleLacksIsNamed) {
  lgc::io::BusAdapterConfig bus = lgc::navigating_bus();
  bus.publish_effectors = bus.publish_rr_cmd = true;
  const Hw lem = Hw::imu | Hw::cdu | Hw::effectors | Hw::ascent_engine;
  EXPECT_EQ(lgc::programs::check_fitted({"servicer", "p20"}, bus, lem, "lem"),
            "p20 needs the rendezvous radar: enable lem.rr");
  EXPECT_EQ(lgc::programs::check_fitted({"servicer", "p20"}, bus, lem | Hw::rr, "lem"), "");
  EXPECT_EQ(lgc::programs::check_fitted({"servicer"}, bus, Hw::cdu, "lem"),
            "servicer needs the IMU's PIPA pulses: enable lem.imu");
  // No program, but the adapter still waits for the IMU each frame: refused, it would never step.
  EXPECT_EQ(lgc::programs::check_fitted({}, bus, Hw::none, "csm"),
            "bus.require_imu waits each frame for the IMU: enable csm.imu or set bus.require_imu false");
  lgc::io::BusAdapterConfig bare;
  bare.require_imu = bare.require_cdu = false;
  EXPECT_EQ(lgc::programs::check_fitted({}, bare, Hw::none, "csm"), "");
}

TEST(ProgramRegistry, AnEmptyListIsP00) {
  EXPECT_EQ(load_error("programs: []\n"), "");
  EXPECT_EQ(load_error("programs: []\nbus: {require_imu: false, require_cdu: false}\n"), "");
}

// Only FRAME_CLOCK: what a computer with no sensors on its bus adapter sees.
class Clock final : public sim::Component {
 public:
  explicit Clock(bus::Bus& b) : bus_(b) {}
  std::string_view name() const override { return "clock"; }
  bool ready(std::int64_t) const override { return true; }
  void step(std::int64_t frame) override {
    lgcb::frame_clock_t c{};
    c.t_ns = frame * sim::kDefaultFrameNs;
    c.frame = frame;
    c.frame_ns = static_cast<std::int32_t>(sim::kDefaultFrameNs);
    bus_.publish("FRAME_CLOCK", c);
  }

 private:
  bus::Bus& bus_;
};

// P00 on a CSM computer wired to nothing: it steps on the frame clock alone, starts no program,
// downlinks MODREG 0 on CSM_DOWNLINK, and its duty is the timer increments alone: TIME1, TIME3,
// TIME4 and TIME5 each steal one MCT every 10 ms (the AGC's counter cells), 4 MCT of the
// 10 ms / 11.71875 us = 853.33 in a frame, 0.46875 %.
TEST(ProgramRegistry, P00RunsItsCycleCountsDutyAndDownlinks) {
  lgc::LgcConfig c;
  c.programs.clear();
  c.bus.vehicle = "CSM";
  c.bus.require_imu = c.bus.require_cdu = false;
  bus::Bus b("memq://");
  lgc::LgcComponent lgc_c(b, c);
  EXPECT_EQ(lgc_c.servicer(), nullptr);
  EXPECT_EQ(lgc_c.program<lgc::programs::AscentProgram>(), nullptr);
  EXPECT_EQ(lgc_c.downlink_channel(), "CSM_DOWNLINK");
  Clock clock(b);
  std::vector<lgcb::lgc_downlink_t> got;
  b.subscribe<lgcb::lgc_downlink_t>("CSM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) { got.push_back(m); });
  sim::LockstepOptions opt;
  opt.frames = 301;  // 0 .. 3.00 s: downlinks at 0, 1, 2, 3 s
  sim::run_lockstep(b, {&clock, &lgc_c}, opt);
  b.deliver();
  ASSERT_EQ(got.size(), 4u);
  const double timers_only = 4.0 / (0.01 / lgc::kMctSeconds);
  for (const auto& m : got) {
    EXPECT_EQ(m.program, 0);
    ASSERT_EQ(m.n_values, 1);
    EXPECT_EQ(m.names[0], "MODREG");
    EXPECT_EQ(m.values[0], 0.0);
    EXPECT_EQ(m.alarm_count, 0);
    EXPECT_EQ(m.waitlist_tasks, 0);
  }
  // One frame's budget is 853 or 854 slots (10 ms of 11.71875 us): the last frame used 4 of them;
  // over the run the budgets average 853.33, within 3e-6 of the ratio.
  EXPECT_TRUE(got.back().duty_last == 4.0 / 853.0 || got.back().duty_last == 4.0 / 854.0) << got.back().duty_last;
  EXPECT_NEAR(got.back().duty_mean, timers_only, 3e-6);
  EXPECT_NEAR(got.back().stolen_mean, timers_only, 3e-6);
  EXPECT_EQ(got[2].t_ns, 2'000'000'000);
}

// A program list the configuration checks never saw (built in code) is still refused whole.
TEST(ProgramRegistry, TheComponentRefusesABadListBuiltInCode) {
  lgc::LgcConfig c;
  c.programs = {"p20"};
  bus::Bus b("memq://");
  EXPECT_THROW(lgc::LgcComponent(b, c), std::invalid_argument);
}

}  // namespace
