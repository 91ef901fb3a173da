// The LGC bus adapter over memq://: CDU pulses become counter increments that steal cycles in the
// frame they are delivered; a task's engine-off bit is on LEM_EFFECTORS in the frame it fired.
#include <gtest/gtest.h>

#include <lgcb/cdu_drive_t.hpp>
#include <lgcb/effector_cmd_t.hpp>
#include <lgcb/lr_cmd_t.hpp>
#include <lgcb/rr_cmd_t.hpp>
#include <lgcb/rr_data_t.hpp>

#include "exec_support.hpp"
#include "lgc/io/bus_adapter.hpp"

namespace lgc {
namespace {

using test::kFrame;

struct Bench {
  bus::Bus b{"memq://"};
  Computer c{test::hand_config()};
  io::BusAdapter adapter{b, c, [] {
                           io::BusAdapterConfig cfg;
                           cfg.publish_effectors = true;
                           return cfg;
                         }()};
  std::vector<lgcb::effector_cmd_t> effectors;
  Bench() {
    b.subscribe<lgcb::effector_cmd_t>("LEM_EFFECTORS", [this](const lgcb::effector_cmd_t& m) { effectors.push_back(m); });
  }
  void frame(std::int64_t k, int optx_plus, int optx_minus) {
    lgcb::frame_clock_t clk{};
    clk.t_ns = k * kFrame;
    clk.frame = k;
    clk.frame_ns = static_cast<std::int32_t>(kFrame);
    b.publish("FRAME_CLOCK", clk);
    lgcb::cdu_pulses_t p{};
    p.t_ns = clk.t_ns;
    p.frame = k;
    p.plus_pulses[3] = optx_plus;
    p.minus_pulses[3] = optx_minus;
    b.publish("LEM_CDU", p);
    b.deliver();
    ASSERT_TRUE(adapter.ready(k));
    adapter.step(k);
    b.deliver();
  }
};

TEST(ExecBusAdapter, CduPulsesStealOneCycleEach) {
  Bench s;
  s.frame(0, 70, 30);
  EXPECT_EQ(io::cdu_count(s.c.erasable().read(addr::kOptX)), 40);  // net plus - minus
  EXPECT_EQ(s.c.duty().last_frame().stolen, 4 + 100);               // cost plus + minus
  EXPECT_FALSE(s.adapter.ready(1));  // frame 1's clock and pulses have not arrived
}

TEST(ExecBusAdapter, EngineCutoffTaskReachesTheBusInItsFrame) {
  Bench s;
  s.c.channels().write(011, io::chan::kEngineOn.mask(), 0);  // engine burning before the run
  s.c.schedule_task_at(55'000'000, "ENGINOFF", [](Context& ctx) {
    ctx.set_channel(io::chan::kEngineOn, false);
    ctx.set_channel(io::chan::kEngineOff, true);
  });
  for (int k = 0; k < 8; ++k) s.frame(k, 0, 0);
  ASSERT_EQ(s.effectors.size(), 8u);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(s.effectors[k].descent_engine_on) << k;
  EXPECT_FALSE(s.effectors[5].descent_engine_on);  // the frame containing 55 ms
  EXPECT_EQ(s.effectors[5].frame, 5);
}

TEST(ExecBusAdapter, RadarWordGoesToRnradWithRadaruptAndChannel33) {
  Bench s;
  std::int32_t got = -1;
  s.c.set_interrupt_handler(Interrupt::kRadarRupt,
                            [&](Context& ctx) { got = sp_value(ctx.erasable().get_sp(addr::kRnrad)); });
  s.frame(0, 0, 0);
  lgcb::rr_data_t m{};
  m.t_ns = kFrame;
  m.quantity = 1;
  m.word = 1234;
  m.data_good = true;
  m.range_scale_high = false;
  s.b.publish("LEM_RR_DATA", m);
  s.frame(1, 0, 0);
  EXPECT_EQ(got, 1234);
  EXPECT_TRUE(s.c.channels().test(io::chan::kRrDataGood));
  EXPECT_TRUE(s.c.channels().test(io::chan::kRrRangeLowScale));
  EXPECT_EQ(s.c.duty().last_frame().stolen, 4 + 15);  // timers + the word's shift-in
}

// publish_rr_cmd: the RR command each frame from channels 12 and 13 and the CDU's RR designation
// only (docs in lgc/io/bus_adapter.hpp).
TEST(ExecBusAdapter, RrCommandFromChannelsAndTheCduDesignation) {
  bus::Bus b{"memq://"};
  Computer c{test::hand_config()};
  io::BusAdapterConfig cfg;
  cfg.publish_rr_cmd = true;
  io::BusAdapter adapter{b, c, cfg};
  std::vector<lgcb::rr_cmd_t> cmds;
  b.subscribe<lgcb::rr_cmd_t>("LEM_RR_CMD", [&](const lgcb::rr_cmd_t& m) { cmds.push_back(m); });
  const auto frame = [&](std::int64_t k, bool designate_valid) {
    lgcb::frame_clock_t clk{};
    clk.t_ns = k * kFrame;
    clk.frame = k;
    clk.frame_ns = static_cast<std::int32_t>(kFrame);
    b.publish("FRAME_CLOCK", clk);
    lgcb::cdu_pulses_t p{};
    p.t_ns = clk.t_ns;
    p.frame = k;
    b.publish("LEM_CDU", p);
    lgcb::cdu_actuation_t a{};
    a.t_ns = clk.t_ns;
    a.frame = k;
    a.rr_designate_valid = designate_valid;
    a.rr_shaft_cmd_rad = designate_valid ? 0.1 : 9.0;
    a.rr_trunnion_cmd_rad = designate_valid ? -0.2 : 9.0;
    b.publish("LEM_CDU_ACTUATION", a);
    b.deliver();
    adapter.step(k);
    b.deliver();
  };
  const auto set12 = [&](io::ChannelBit bit, bool on) { c.channels().write_masked(012, bit.mask(), on ? bit.mask() : 0, 0); };
  const auto set13 = [&](int select, bool activity) {
    c.channels().write_masked(013, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                       static_cast<std::uint16_t>(select | (activity ? io::chan::kRadarActivity.mask() : 0)), 0);
  };
  frame(0, false);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].mode, 0);
  EXPECT_EQ(cmds[0].read_seq, 0);
  EXPECT_EQ(cmds[0].antenna_mode, 1);
  set12(io::chan::kEnableRrErrorCounters, true);
  frame(1, true);
  EXPECT_EQ(cmds[1].mode, 1);  // designate
  EXPECT_DOUBLE_EQ(cmds[1].shaft_cmd_rad, 0.1);
  EXPECT_DOUBLE_EQ(cmds[1].trunnion_cmd_rad, -0.2);
  set12(io::chan::kRrAutotrackEnable, true);
  frame(2, true);
  EXPECT_EQ(cmds[2].mode, 3);  // search about the designation
  set12(io::chan::kEnableRrErrorCounters, false);
  frame(3, false);
  EXPECT_EQ(cmds[3].mode, 2);                       // auto-track
  EXPECT_DOUBLE_EQ(cmds[3].shaft_cmd_rad, 0.1);     // designation held while not valid
  set13(io::chan::kRadarSelectRrRangeRate, true);
  frame(4, false);
  frame(5, false);  // the bit still up: the same reading
  EXPECT_EQ(cmds[4].read_seq, 1);
  EXPECT_EQ(cmds[4].read_quantity, 2);
  EXPECT_EQ(cmds[5].read_seq, 1);
  set13(io::chan::kRadarSelectRrRange, false);
  frame(6, false);
  set13(io::chan::kRadarSelectRrRange, true);
  frame(7, false);
  EXPECT_EQ(cmds[7].read_seq, 2);
  EXPECT_EQ(cmds[7].read_quantity, 1);
  set13(0, false);
  frame(8, false);
  set13(4, true);  // an LR select: no RR reading
  frame(9, false);
  EXPECT_EQ(cmds[9].read_seq, 2);
}

// publish_lr_cmd: the LR command each frame from channel 12 bit 13 (antenna position) and channel
// 13's LR select codes with the radar-activity rising edge (docs in lgc/io/bus_adapter.hpp).
TEST(ExecBusAdapter, LrCommandFromChannels) {
  bus::Bus b{"memq://"};
  Computer c{test::hand_config()};
  io::BusAdapterConfig cfg;
  cfg.publish_lr_cmd = true;
  io::BusAdapter adapter{b, c, cfg};
  std::vector<lgcb::lr_cmd_t> cmds;
  int rr = 0;
  b.subscribe<lgcb::lr_cmd_t>("LEM_LR_CMD", [&](const lgcb::lr_cmd_t& m) { cmds.push_back(m); });
  b.subscribe<lgcb::rr_cmd_t>("LEM_RR_CMD", [&](const lgcb::rr_cmd_t&) { ++rr; });
  const auto frame = [&](std::int64_t k) {
    lgcb::frame_clock_t clk{};
    clk.t_ns = k * kFrame;
    clk.frame = k;
    clk.frame_ns = static_cast<std::int32_t>(kFrame);
    b.publish("FRAME_CLOCK", clk);
    lgcb::cdu_pulses_t p{};
    p.t_ns = clk.t_ns;
    p.frame = k;
    b.publish("LEM_CDU", p);
    b.deliver();
    adapter.step(k);
    b.deliver();
  };
  const auto set13 = [&](int select, bool activity) {
    c.channels().write_masked(013, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                              static_cast<std::uint16_t>(select | (activity ? io::chan::kRadarActivity.mask() : 0)), 0);
  };
  frame(0);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_TRUE(cmds[0].power_on);
  EXPECT_EQ(cmds[0].antenna_position, 1);
  EXPECT_EQ(cmds[0].read_seq, 0);
  EXPECT_EQ(cmds[0].t_ns, 0);
  EXPECT_TRUE(c.channels().test(io::chan::kLrPosition1));  // the position discretes follow
  EXPECT_FALSE(c.channels().test(io::chan::kLrPosition2));
  set13(io::chan::kRadarSelectLrAltitude, true);
  frame(1);
  frame(2);  // the bit still up: the same reading
  EXPECT_EQ(cmds[1].read_seq, 1);
  EXPECT_EQ(cmds[1].read_quantity, 1);
  EXPECT_EQ(cmds[2].read_seq, 1);
  EXPECT_EQ(cmds[1].t_ns, kFrame);
  const int codes[3] = {io::chan::kRadarSelectLrVx, io::chan::kRadarSelectLrVy, io::chan::kRadarSelectLrVz};
  for (int i = 0; i < 3; ++i) {
    set13(codes[i], false);
    frame(3 + 2 * i);
    set13(codes[i], true);
    frame(4 + 2 * i);
    EXPECT_EQ(cmds.back().read_seq, 2 + i);
    EXPECT_EQ(cmds.back().read_quantity, 2 + i);  // VX 2, VY 3, VZ 4
  }
  set13(0, false);
  frame(9);
  set13(io::chan::kRadarSelectRrRange, true);  // an RR select: no LR reading
  frame(10);
  EXPECT_EQ(cmds.back().read_seq, 4);
  c.channels().write_masked(012, io::chan::kLrPosition2Command.mask(), io::chan::kLrPosition2Command.mask(), 0);
  frame(11);
  EXPECT_EQ(cmds.back().antenna_position, 2);
  EXPECT_TRUE(c.channels().test(io::chan::kLrPosition2));
  EXPECT_FALSE(c.channels().test(io::chan::kLrPosition1));
  EXPECT_EQ(rr, 0);  // publish_rr_cmd is off
}

TEST(ExecBusAdapter, NoRrCommandUnlessAsked) {
  Bench s;
  int n = 0;
  s.b.subscribe<lgcb::rr_cmd_t>("LEM_RR_CMD", [&](const lgcb::rr_cmd_t&) { ++n; });
  s.b.subscribe<lgcb::lr_cmd_t>("LEM_LR_CMD", [&](const lgcb::lr_cmd_t&) { ++n; });
  s.frame(0, 0, 0);
  s.frame(1, 0, 0);
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace lgc
