// The DSKY's wiring in the bus adapter: LEM_DSKY_KEYS in (channel 15 + KEYRUPT1, one key a frame;
// PRO on channel 32 bit 14), LEM_DSKY_DISPLAY out (relay rows, channel 11, the decoded display),
// garbage refused and counted. Truth: the keys the test sent and the display PINBALL formed in
// DSPTAB (its erasable), compared with what the adapter published.
#include <gtest/gtest.h>

#include <lgcb/dsky_display_t.hpp>
#include <lgcb/dsky_keys_t.hpp>
#include <lgcb/frame_clock_t.hpp>

#include "dsky_support.hpp"
#include "exec_support.hpp"
#include "lgc/io/bus_adapter.hpp"

namespace lgc {
namespace {

namespace ds = io::dsky;

struct Wired {
  bus::Bus b{"memq://"};
  Computer c{test::hand_config()};
  std::unique_ptr<programs::Pinball> pin;
  std::unique_ptr<io::BusAdapter> adapter;
  std::vector<lgcb::dsky_display_t> shown;
  std::int64_t k = 0, seq = 0;

  Wired() {
    c.registry().allocate("MODREG", 1, 14, "");
    pin = std::make_unique<programs::Pinball>(c, programs::DskyConfig{});
    pin->start();
    io::BusAdapterConfig cfg;
    cfg.require_cdu = false;
    cfg.dsky = true;
    adapter = std::make_unique<io::BusAdapter>(b, c, cfg);
    b.subscribe<lgcb::dsky_display_t>("LEM_DSKY_DISPLAY", [this](const lgcb::dsky_display_t& m) { shown.push_back(m); });
  }
  void frame() {
    lgcb::frame_clock_t clk{};
    clk.t_ns = k * test::kFrame;
    clk.frame = k;
    clk.frame_ns = static_cast<std::int32_t>(test::kFrame);
    b.publish("FRAME_CLOCK", clk);
    b.deliver();
    adapter->step(k);
    b.deliver();
    ++k;
  }
  void run_s(double s) {
    for (int i = 0; i < static_cast<int>(s * 100 + 0.5); ++i) frame();
  }
  void send(const std::string& keys, bool pro = false, std::int64_t seq_override = -1) {
    lgcb::dsky_keys_t m{};
    m.t_ns = k * test::kFrame;
    m.frame = k;
    m.seq = seq_override >= 0 ? seq_override : ++seq;
    for (char ch : keys) m.key.push_back(static_cast<std::int8_t>(test::key_code(ch)));
    m.n_keys = static_cast<std::int16_t>(m.key.size());
    m.pro = pro;
    b.publish("LEM_DSKY_KEYS", m);
    b.deliver();
  }
};

TEST(PinballBus, KeysInOneMessageAreKeyedOneAFrameAndTheDisplayComesOut) {
  Wired w;
  w.run_s(0.5);
  w.send("V06N36E");
  w.frame();
  EXPECT_EQ(w.adapter->dsky_keys_delivered(), 1) << "one key a frame";
  w.run_s(1.0);
  EXPECT_EQ(w.adapter->dsky_keys_delivered(), 7);
  ASSERT_FALSE(w.shown.empty());
  const auto& d = w.shown.back();
  EXPECT_EQ(d.verb, "06");
  EXPECT_EQ(d.noun, "36");
  EXPECT_EQ(d.r1, "+00000");
  EXPECT_FALSE(d.opr_err);
  // The published relay words are DSPTAB's rows (the computer's own record of its display).
  for (int r = 1; r <= 11; ++r) EXPECT_EQ(d.relay[r - 1] & 03777, w.pin->dsptab(r) & 03777) << "row " << r;
  for (int r = 1; r <= 11; ++r) EXPECT_EQ(d.relay[r - 1] >> 11, r);
}

TEST(PinballBus, DisplayIsPublishedOnAChangeAndOnceASecond) {
  Wired w;
  w.run_s(1.0);
  const std::size_t n0 = w.shown.size();
  w.run_s(3.0);  // nothing changes (COMP ACTY aside: no job runs)
  const std::size_t quiet = w.shown.size() - n0;
  EXPECT_GE(quiet, 3u);
  EXPECT_LE(quiet, 4u);
}

TEST(PinballBus, GarbageOnTheKeyChannelIsRefusedAndCounted) {
  Wired w;
  w.run_s(0.3);
  // A code no DSKY key sends (0, 19, 99): the whole message is refused, its good keys too.
  lgcb::dsky_keys_t m{};
  m.t_ns = w.k * test::kFrame;
  m.frame = w.k;
  m.seq = ++w.seq;
  m.key = {17, 99, 6};
  m.n_keys = 3;
  w.b.publish("LEM_DSKY_KEYS", m);
  // More strokes than the contract's 16 a message.
  m.seq = ++w.seq;
  m.key.assign(17, 17);
  m.n_keys = 17;
  w.b.publish("LEM_DSKY_KEYS", m);
  // Bytes that are no message at all: the bus's own count (undecodable).
  const char junk[7] = {1, 2, 3, 4, 5, 6, 7};
  w.b.publish_raw("LEM_DSKY_KEYS", junk, sizeof junk);
  w.b.deliver();
  w.run_s(0.3);
  EXPECT_EQ(w.adapter->dsky_rejected(), 2);
  EXPECT_EQ(w.adapter->dsky_keys_delivered(), 0);
  EXPECT_GE(w.b.faults().count("LEM_DSKY_KEYS", bus::Fault::undecodable), 1);
  // A repeat and a gap in the sequence are counted; the repeat's keys are not keyed twice.
  w.send("V", false, 3);
  w.send("V", false, 3);
  w.send("0", false, 6);
  w.run_s(0.3);
  EXPECT_EQ(w.adapter->dsky_seq_faults(), 3) << "seq 1-2 refused, then 3 skips past 0, repeats, jumps to 6";
  EXPECT_EQ(w.adapter->dsky_keys_delivered(), 2);
}

TEST(PinballBus, ProOnChannel32AnswersAFlashingRequest) {
  Wired w;
  w.run_s(0.3);
  programs::Response got{};
  bool answered = false;
  w.c.start_job({"ASK", 10, false, [&](Context& ctx) {
                   w.pin->request(ctx, 99, 33, [&](Context&, programs::Response r) {
                     got = r;
                     answered = true;
                   });
                   return Step::done();
                 }});
  w.run_s(0.5);
  ASSERT_FALSE(w.shown.empty());
  EXPECT_TRUE(w.shown.back().flash);
  EXPECT_EQ(w.shown.back().verb, "99");
  w.send("", true);  // PRO down
  w.run_s(0.3);
  w.send("", false);
  w.run_s(0.3);
  EXPECT_TRUE(answered);
  EXPECT_EQ(got, programs::Response::proceed);
  EXPECT_FALSE(w.shown.back().flash);
}

}  // namespace
}  // namespace lgc
