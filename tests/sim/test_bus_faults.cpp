// The bus's fault handling (sim/core/bus_faults.hpp): every bad message is dropped and counted
// on its channel, never fatal; a framed (udpm) bus delivers a group in publication order, once,
// whatever the arrival order. Two framed buses in one process stand for two processes of a run
// (their own multicast port, so other tests' runs do not meet them). ctest runs each test in a
// process of its own, two at a time: each process takes a port and a run id from its pid, so two
// of these tests running at once do not take each other's datagrams for their own.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <string>
#include <vector>

#include "lgcb/frame_clock_t.hpp"
#include "lgcb/lgc_downlink_t.hpp"
#include "sim/core/bus.hpp"
#include "sim/core/bus_stamp.hpp"
#include "sim/core/lockstep.hpp"

namespace {

const std::string kUrl = "udpm://239.255.76.67:" + std::to_string(7900 + getpid() % 100) + "?ttl=0";
const std::uint64_t kRun = 0x12340000ull + static_cast<std::uint64_t>(getpid());
constexpr std::int64_t kFrameNs = 10'000'000;

lgcb::frame_clock_t clock_msg(std::int64_t frame) {
  lgcb::frame_clock_t m{};
  m.frame = frame;
  m.t_ns = frame * kFrameNs;
  m.frame_ns = static_cast<std::int32_t>(kFrameNs);
  return m;
}

// Publisher 0 on bus `a` (process 0), the receiver on bus `b` (process 1), one run.
struct Pair {
  bus::Bus a{kUrl}, b{kUrl};
  std::vector<std::int64_t> got;  // frames of the FRAME_CLOCK messages b delivered
  explicit Pair(std::uint64_t run = kRun) {
    a.set_identity({run, 0}, 2, 1000);
    b.set_identity({run, 1}, 2, 1000);
    b.subscribe<lgcb::frame_clock_t>("CLOCK.*", [this](const lgcb::frame_clock_t& m) { got.push_back(m.frame); });
  }
  void step(std::int64_t frame, int n = 1) {
    a.set_frame(frame, kFrameNs);
    a.begin_step(frame, 0);
    for (int i = 0; i < n; ++i) a.publish("CLOCK" + std::to_string(i), clock_msg(frame));
    a.end_step();
    a.deliver();
    a.flush();
  }
  // Waits (up to 2 s) for the group, then delivers it in frame `frame`.
  bool take(std::int64_t frame) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!b.group_ready(frame, 0) && std::chrono::steady_clock::now() < until) b.receive(20);
    if (!b.group_ready(frame, 0)) return false;
    b.set_frame(frame, kFrameNs);
    b.deliver_group(frame, 0);
    return true;
  }
  void drain() {
    for (int i = 0; i < 5; ++i) b.receive(10);
  }
};

TEST(BusFaults, UndecodableIsCountedNotThrown) {
  bus::Bus m("memq://");
  int seen = 0;
  m.subscribe<lgcb::frame_clock_t>("FRAME_CLOCK", [&](const lgcb::frame_clock_t&) { ++seen; });
  const std::uint8_t junk[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  m.publish_raw("FRAME_CLOCK", junk, sizeof junk);
  EXPECT_NO_THROW(m.deliver());
  EXPECT_EQ(seen, 0);
  EXPECT_EQ(m.faults().count("FRAME_CLOCK", bus::Fault::undecodable), 1);
}

// fuzz_decode (2026-12-25, tests/fuzz/corpus/decode/regress-imu-cmd-mode-out-of-range): an
// imu_cmd_t of mode 44 decoded well, and the IMU's conversion threw std::invalid_argument out of
// the bus: the run ended. A value a reader cannot take is its BadValue: that handler drops the
// message, the others still get it, and it counts once as bad_value. On the object path (memq's
// publish) and the bytes path (publish_raw, as a message from another process arrives) alike.
// Any other exception out of a handler is a bench error and still ends the run.
TEST(BusFaults, AValueItsReaderRefusesIsCountedNotThrown) {
  bus::Bus m("memq://");
  int refused_by_first = 0, seen_by_second = 0;
  m.subscribe<lgcb::frame_clock_t>("FRAME_CLOCK", [&](const lgcb::frame_clock_t& c) {
    if (c.frame_ns <= 0) {
      ++refused_by_first;
      throw bus::BadValue("frame_clock_t: frame_ns must be positive");
    }
  });
  m.subscribe<lgcb::frame_clock_t>("FRAME_CLOCK", [&](const lgcb::frame_clock_t&) { ++seen_by_second; });
  lgcb::frame_clock_t bad{};
  bad.frame_ns = -1;
  m.publish("FRAME_CLOCK", bad);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(bad.getEncodedSize()));
  bad.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  m.publish_raw("FRAME_CLOCK", bytes.data(), static_cast<int>(bytes.size()));
  lgcb::frame_clock_t good{};
  good.frame_ns = 10'000'000;
  m.publish("FRAME_CLOCK", good);
  EXPECT_NO_THROW(m.deliver());
  EXPECT_EQ(refused_by_first, 2);
  EXPECT_EQ(seen_by_second, 3);
  EXPECT_EQ(m.faults().count("FRAME_CLOCK", bus::Fault::bad_value), 2);
  EXPECT_EQ(m.faults().count("FRAME_CLOCK", bus::Fault::undecodable), 0);

  bus::Bus n("memq://");
  n.subscribe<lgcb::frame_clock_t>("FRAME_CLOCK", [](const lgcb::frame_clock_t&) { throw std::logic_error("a bench error"); });
  n.publish("FRAME_CLOCK", good);
  EXPECT_THROW(n.deliver(), std::logic_error);
}

// fuzz_decode (tools/fuzz.sh, 2026-12-24): lcm-gen's C++ decode throws on some malformed
// messages where it should return -1. A string of length 0 (LCM writes strlen + 1, so 0 is never
// sent) is assign(p, -1): std::length_error out of the bus, and the run ended. A negative array
// count is a resize past max_size(): std::length_error too. Both are undecodable, dropped and
// counted; a good message after them decodes as sent.
TEST(BusFaults, LcmDecodeThatThrowsIsUndecodableNotFatal) {
  lgcb::lgc_downlink_t good{};
  good.program = 12;
  good.n_values = 1;
  good.names = {"RN.x"};
  good.values = {1.5};
  good.units = {"ft"};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(good.getEncodedSize()));
  ASSERT_EQ(good.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  // The first name as LCM writes it: a big-endian int32 length 5, then "RN.x" and its NUL.
  const std::uint8_t name[] = {0, 0, 0, 5, 'R', 'N', '.', 'x', 0};
  const auto at = static_cast<std::size_t>(std::search(bytes.begin(), bytes.end(), std::begin(name), std::end(name)) - bytes.begin());
  ASSERT_LT(at, bytes.size());
  ASSERT_GE(at, 4u);
  std::vector<std::uint8_t> empty_length = bytes;
  empty_length[at + 3] = 0;  // the name's length 0
  std::vector<std::uint8_t> negative_count = bytes;
  for (std::size_t i = at - 4; i < at; ++i) negative_count[i] = 0xff;  // n_values -1

  bus::Bus m("memq://");
  std::vector<lgcb::lgc_downlink_t> seen;
  m.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t& d) { seen.push_back(d); });
  m.publish_raw("LEM_DOWNLINK", empty_length.data(), static_cast<int>(empty_length.size()));
  m.publish_raw("LEM_DOWNLINK", negative_count.data(), static_cast<int>(negative_count.size()));
  EXPECT_NO_THROW(m.deliver());
  EXPECT_TRUE(seen.empty());
  EXPECT_EQ(m.faults().count("LEM_DOWNLINK", bus::Fault::undecodable), 2);
  m.publish_raw("LEM_DOWNLINK", bytes.data(), static_cast<int>(bytes.size()));
  m.deliver();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].program, 12);
  ASSERT_EQ(seen[0].n_values, 1);
  EXPECT_EQ(seen[0].names, std::vector<std::string>{"RN.x"});
  EXPECT_EQ(seen[0].values, std::vector<double>{1.5});
  EXPECT_EQ(seen[0].units, std::vector<std::string>{"ft"});
  EXPECT_EQ(m.faults().count("LEM_DOWNLINK", bus::Fault::undecodable), 2);
}

// A per-frame message (sim::Latest) is taken only in the frame it was published for.
TEST(BusFaults, LatestDropsStaleAndOutOfRangeFrames) {
  bus::Bus m("memq://");
  sim::Latest<lgcb::frame_clock_t> clock(m, "FRAME_CLOCK");
  m.set_frame(5, kFrameNs);
  m.publish("FRAME_CLOCK", clock_msg(5));
  m.deliver();
  EXPECT_EQ(clock.frame(), 5);
  m.set_frame(6, kFrameNs);
  m.publish("FRAME_CLOCK", clock_msg(4));  // an old, well-formed message: stale
  auto future = clock_msg(1'000'000'000'000);
  future.t_ns = 6 * kFrameNs;  // a frame of 10^12 with a plausible time: out of range
  m.publish("FRAME_CLOCK", future);
  m.deliver();
  EXPECT_EQ(clock.frame(), 5);
  EXPECT_FALSE(clock.has(6));
  EXPECT_EQ(m.faults().count("FRAME_CLOCK", bus::Fault::stale), 1);
  EXPECT_EQ(m.faults().count("FRAME_CLOCK", bus::Fault::out_of_range), 1);
  // A t_ns beyond the frame's end is out of range for any subscriber.
  m.publish("FRAME_CLOCK", clock_msg(7));
  m.deliver();
  EXPECT_EQ(m.faults().count("FRAME_CLOCK", bus::Fault::out_of_range), 2);
  m.publish("FRAME_CLOCK", clock_msg(6));
  m.deliver();
  EXPECT_EQ(clock.frame(), 6);
}

TEST(BusFaults, GroupsAreDeliveredInOrderOnceComplete) {
  Pair p;
  p.step(0, 3);
  ASSERT_TRUE(p.take(0));
  EXPECT_EQ(p.got, (std::vector<std::int64_t>{0, 0, 0}));
  p.step(1, 1);
  ASSERT_TRUE(p.take(1));
  EXPECT_EQ(p.b.faults().total(), 0);
}

TEST(BusFaults, ForeignRunIsDropped) {
  Pair p;
  bus::Bus other(kUrl);
  other.set_identity({0x9999, 0}, 2, 1000);
  other.begin_step(0, 0);
  other.publish("CLOCK0", clock_msg(0));
  other.end_step();
  other.flush();
  p.step(0, 1);
  ASSERT_TRUE(p.take(0));
  EXPECT_EQ(p.got.size(), 1u);
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::foreign), 1);
  EXPECT_GE(p.b.foreign_runs_seen(), 1);
}

TEST(BusFaults, StaleAndOutOfRangeGroupsAreDropped) {
  Pair p;
  p.step(0, 1);
  ASSERT_TRUE(p.take(0));
  p.step(0, 1);    // frame 0 again, after it was delivered: stale (message and marker)
  p.step(500, 1);  // far ahead of the receiver: out of range
  p.drain();
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::stale), 1);
  EXPECT_EQ(p.b.faults().count("FRAME_ACK", bus::Fault::stale), 1);
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::out_of_range), 1);
  EXPECT_FALSE(p.b.group_ready(500, 0));
  EXPECT_EQ(p.got.size(), 1u);
}

TEST(BusFaults, InjectedDropIsCountedLost) {
  Pair p;
  p.a.set_injections({{"CLOCK1", bus::InjectedFault::drop, 1}});
  p.step(0, 2);
  p.step(1, 2);
  ASSERT_TRUE(p.take(0));
  ASSERT_TRUE(p.take(1));
  EXPECT_EQ(p.got.size(), 3u);
  EXPECT_EQ(p.b.faults().count("CLOCK1", bus::Fault::lost), 1);
  EXPECT_EQ(p.a.injected().at("CLOCK1").at("drop"), 1);
}

TEST(BusFaults, InjectedDuplicateIsDeliveredOnce) {
  Pair p;
  p.a.set_injections({{"CLOCK0", bus::InjectedFault::duplicate, 0}});
  p.step(0, 2);
  ASSERT_TRUE(p.take(0));
  EXPECT_EQ(p.got.size(), 2u);
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::duplicate), 1);
}

TEST(BusFaults, InjectedCorruptionIsDetectedByTheCrc) {
  Pair p;
  p.a.set_injections({{"CLOCK0", bus::InjectedFault::corrupt, 0}});
  p.step(0, 2);
  ASSERT_TRUE(p.take(0));
  EXPECT_EQ(p.got.size(), 1u);
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::corrupt), 1);
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::lost), 0);  // counted once, as corrupt
}

TEST(BusFaults, InjectedReorderIsPutBackInOrder) {
  Pair p;
  std::vector<std::string> order;
  p.b.subscribe_raw("CLOCK.*", [&](const std::string& ch, const std::uint8_t*, int) { order.push_back(ch); });
  p.a.set_injections({{"CLOCK0", bus::InjectedFault::reorder, 0}});
  p.step(0, 3);
  ASSERT_TRUE(p.take(0));
  EXPECT_EQ(order, (std::vector<std::string>{"CLOCK0", "CLOCK1", "CLOCK2"}));
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::reordered), 1);
}

TEST(BusFaults, InjectedDelayIsLostThenStale) {
  Pair p;
  bus::FaultInjection d{"CLOCK0", bus::InjectedFault::delay, 0};
  d.delay_frames = 1;
  p.a.set_injections({d});
  p.step(0, 1);
  ASSERT_TRUE(p.take(0));
  p.step(1, 1);  // the held frame-0 message goes out after frame 1's marker
  ASSERT_TRUE(p.take(1));
  p.drain();
  EXPECT_EQ(p.got, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::lost), 1);
  EXPECT_EQ(p.b.faults().count("CLOCK0", bus::Fault::stale), 1);
}

TEST(BusFaults, StampRoundTripsAndCrcMatchesZlib) {
  // CRC-32 check value of "123456789" (the IEEE 802.3 polynomial): 0xCBF43926.
  const std::uint8_t digits[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(bus::crc32(digits, 9), 0xCBF43926u);
  std::uint8_t buf[bus::kStampSize];
  bus::Stamp s{0xABCDEF0123456789ull, 1234567, 3, 7, 42, 0xDEADBEEF};
  bus::write_stamp(buf, s);
  bus::Stamp r;
  ASSERT_TRUE(bus::read_stamp(buf, sizeof buf, r));
  EXPECT_EQ(r.run_id, s.run_id);
  EXPECT_EQ(r.frame, s.frame);
  EXPECT_EQ(r.node, s.node);
  EXPECT_EQ(r.publisher, s.publisher);
  EXPECT_EQ(r.seq, s.seq);
  EXPECT_EQ(r.crc, s.crc);
  buf[bus::kStampSize - 1] ^= 1;
  EXPECT_FALSE(bus::read_stamp(buf, sizeof buf, r));
}

}  // namespace
