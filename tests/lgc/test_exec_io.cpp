// Counters and channels: increments and their overflows, drive counters, TIME6/T6RUPT, RNRAD and
// RADARUPT, KEYRUPT1, periodic T5RUPT. Timings worked by hand from exec_support.hpp's costs.
#include <gtest/gtest.h>

#include "exec_support.hpp"

namespace lgc {
namespace {

using test::hand_config;
using test::kFrame;
using test::run_frames;

TEST(ExecCounters, PincMincOverflowAndZeros) {
  Erasable e;
  e.write(040, 037777);
  EXPECT_TRUE(io::pinc(e, 040));   // 37777 + 1 overflows to +0
  EXPECT_EQ(e.read(040), 0);
  e.write(040, 040000);
  EXPECT_TRUE(io::minc(e, 040));   // -16383 - 1 overflows to -0
  EXPECT_EQ(e.read(040), 077777);
  e.write(040, sp_raw(-1));
  EXPECT_FALSE(io::pinc(e, 040));  // -1 + 1 = -0, as the ones' complement adder gives
  EXPECT_EQ(e.read(040), 077777);
  EXPECT_FALSE(io::pinc(e, 040));  // -0 + 1 = +1
  EXPECT_EQ(sp_value(e.read(040)), 1);
  EXPECT_FALSE(io::minc(e, 040));  // +1 - 1 = -0
  EXPECT_EQ(e.read(040), 077777);
}

TEST(ExecCounters, ManyCountsAtOnceAreTheSequenceOfSingleIncrements) {
  // count_ones_complement against its definition, n single PINCs or MINCs: from every one of the
  // 32768 words (both zeros, both ends, the overflows) every n up to 64 either way (a frame's
  // PIPA pulses); counts across up to a whole half range from every 61st word and the ends.
  const auto check = [](word_t start, int n) {
    Erasable seq, once;
    seq.write(041, start);
    once.write(041, start);
    for (int i = 0; i < (n < 0 ? -n : n); ++i) n > 0 ? io::pinc(seq, 041) : io::minc(seq, 041);
    io::count_ones_complement(once, 041, n);
    return once.read(041) == seq.read(041);
  };
  for (std::uint32_t w = 0; w <= kWordMask; ++w) {
    const word_t start = static_cast<word_t>(w);
    for (int n = -64; n <= 64; ++n) ASSERT_TRUE(check(start, n)) << "from " << std::oct << w << std::dec << ", n " << n;
    const bool end = w <= 2 || (w >= 037775 && w <= 040002) || w >= 077775;
    if (w % 61 != 0 && !end) continue;
    for (int n : {100, -100, 1000, -1000, 8191, -8191, 16383, -16383})
      ASSERT_TRUE(check(start, n)) << "from " << std::oct << w << std::dec << ", n " << n;
  }
}

TEST(ExecCounters, DincCountsTowardZeroAndReportsThePulse) {
  Erasable e;
  e.write(050, sp_raw(2));
  EXPECT_EQ(io::dinc(e, 050), 1);
  EXPECT_EQ(io::dinc(e, 050), 1);
  EXPECT_EQ(e.read(050), 0);
  EXPECT_EQ(io::dinc(e, 050), 0);  // ZOUT
  e.write(050, sp_raw(-1));
  EXPECT_EQ(io::dinc(e, 050), -1);
  EXPECT_EQ(e.read(050), 077777);  // -0
}

TEST(ExecCounters, CduCountersWrapInTwosComplement) {
  Computer c(hand_config());
  c.erasable().write(addr::kCduX, 077777);  // -1 count
  c.pulse(io::Counter::kCduX, 3);
  EXPECT_EQ(io::cdu_count(c.erasable().read(addr::kCduX)), 2);
  c.pulse(io::Counter::kCduX, -5);
  EXPECT_EQ(io::cdu_count(c.erasable().read(addr::kCduX)), -3);
  run_frames(c, 0, 1);
  EXPECT_EQ(c.duty().last_frame().stolen, 4 + 8);
}

TEST(ExecCounters, Time1CarriesIntoTime2) {
  Computer c(hand_config());
  c.erasable().write(addr::kTime1, 037776);
  run_frames(c, 0, 3);  // 37777, then overflow to 0 with TIME2 = 1, then 1
  EXPECT_EQ(sp_value(c.erasable().read(addr::kTime1)), 1);
  EXPECT_EQ(sp_value(c.erasable().read(addr::kTime2)), 1);
}

TEST(ExecChannels, DriveCounterSendsPulsesAtTheDriveRateAndStealsForEach) {
  Computer c(hand_config());
  c.start_job({"DRIVE", 10, false, [](Context& ctx) {
                 ctx.erasable().set_sp(addr::kCduXCmd, sp_raw(100));
                 ctx.erasable().set_sp(addr::kCduYCmd, sp_raw(-5));
                 ctx.set_channel(io::chan::kDriveCduX, true);
                 ctx.set_channel(io::chan::kDriveCduY, true);
                 return Step::done();
               }});
  run_frames(c, 0, 1);  // the job's writes are out by the end of frame 0; driving starts in frame 1
  EXPECT_EQ(c.take_drive_pulses(io::Counter::kCduXCmd), 0);
  // 3200 pulses/s x 10 ms = 32 per frame: X sends 32, 32, 32, 4; Y sends 5 in frame 1.
  run_frames(c, 1, 1);
  EXPECT_EQ(c.duty().last_frame().stolen, 4 + 32 + 5);
  run_frames(c, 2, 3);
  EXPECT_EQ(c.duty().last_frame().stolen, 4 + 4);
  EXPECT_EQ(c.take_drive_pulses(io::Counter::kCduXCmd), 100);
  EXPECT_EQ(c.take_drive_pulses(io::Counter::kCduYCmd), -5);
  EXPECT_EQ(c.take_drive_pulses(io::Counter::kCduXCmd), 0);
  EXPECT_EQ(sp_value(c.erasable().read(addr::kCduXCmd)), 0);
}

TEST(ExecChannels, Time6CountsDownAt1600PerSecondThenT6Rupt) {
  Computer c(hand_config());
  sim::time_ns dispatched = -1, released = -1;
  c.set_interrupt_handler(Interrupt::kT6Rupt, [&](Context& ctx) {
    dispatched = ctx.time();
    ctx.at_completion([&](sim::time_ns t) { released = t; });
  });
  c.start_job({"JETS", 10, false, [](Context& ctx) {
                 ctx.erasable().set_sp(addr::kTime6, sp_raw(40));  // 40 / 1600 s = 25 ms
                 ctx.set_channel(io::chan::kEnableT6Rupt, true);
                 return Step::done();
               }});
  // Enabled from frame 1: 16 DINCs per frame (625 us each): 40 -> 24 -> 8, and in frame 3 the
  // 8th DINC, at tick 55 = 34.375 ms, reaches zero: T6RUPT pending from slot
  // ceil(34.375 ms / 11.71875 us) = ceil(2933.33) = 2934. Frame 3 starts at slot 2560 with
  // 4 + 8 stolen; the CPU idles until 2934; entry 3 + 10 -> released at slot 2947:
  // 2947 x 11718.75 = 34,535,156.25 -> ...157 ns.
  run_frames(c, 0, 4);
  EXPECT_EQ(dispatched, slot_time(2934));
  EXPECT_EQ(released, 34'535'157);
  EXPECT_FALSE(c.channels().test(io::chan::kEnableT6Rupt));
}

TEST(ExecChannels, RadarWordShiftsInThenRadarupt) {
  Computer c(hand_config());
  const auto& range = c.registry().allocate("RRRANGE", 1, 14, "bit");
  sim::time_ns released = -1;
  c.set_interrupt_handler(Interrupt::kRadarRupt, [&](Context& ctx) {
    mct::charge(20);
    ctx.erasable().set_sp(range.address, ctx.erasable().get_sp(addr::kRnrad));
    ctx.at_completion([&](sim::time_ns t) { released = t; });
  });
  run_frames(c, 0, 1);
  c.radar_word(1234);
  // Frame 1 [854, 1707): 15 shift-in steals + 4 timer steals -> 854..872; RADARUPT at 873:
  // 3 + 10 + 20 = 33 -> released at slot 906: 906 x 11718.75 = 10,617,187.5 -> ...188 ns.
  run_frames(c, 1, 1);
  EXPECT_EQ(sp_value(c.erasable().get_sp(range.address)), 1234);
  EXPECT_EQ(released, 10'617'188);
}

TEST(ExecChannels, KeystrokeRaisesKeyrupt1WithTheCodeInChannel15) {
  Computer c(hand_config());
  int code = -1;
  c.set_interrupt_handler(Interrupt::kKeyRupt1, [&](Context& ctx) { code = ctx.channels().read(io::chan::kKeyboard); });
  c.key_code(021);  // VERB
  run_frames(c, 0, 1);
  EXPECT_EQ(code, 021);
}

TEST(ExecChannels, PeriodicT5RuptReloadsTime5) {
  Computer c(hand_config());
  std::vector<std::int64_t> ticks;
  c.set_interrupt_handler(Interrupt::kT5Rupt, [&](Context& ctx) { ticks.push_back(ctx.time3_tick()); }, 10);
  // TIME5 = 16384 - 10 before tick 0: the 10th increment (tick 9) overflows; then every 10.
  run_frames(c, 0, 30);
  EXPECT_EQ(ticks, (std::vector<std::int64_t>{9, 19, 29}));
}

TEST(ExecChannels, ActiveLowInputsReadLogically) {
  io::Channels ch;
  ch.set_input(io::chan::kImuOperate, true);
  EXPECT_EQ(ch.read(030) & (1u << 8), 0u);  // bit 9 low = IMU operate
  EXPECT_TRUE(ch.test(io::chan::kImuOperate));
  ch.set_input(io::chan::kImuOperate, false);
  EXPECT_FALSE(ch.test(io::chan::kImuOperate));
}

}  // namespace
}  // namespace lgc
