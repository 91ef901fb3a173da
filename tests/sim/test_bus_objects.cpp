// memq's object delivery (sim/core/bus.hpp, Bus::publish): a fixed-size message is queued as its
// object, a subscriber of its type gets a copy, and the bytes are made at delivery for whoever
// reads bytes. The independent truth is LCM's own encoding and decoding: what a typed subscriber
// gets must be what decoding the encoded message gives, a raw subscriber must get exactly
// msg.encode()'s bytes, in publication order, and liblcm's own memq (lcm-memq://, which always
// goes through the bytes) must deliver the same. Also the channel-id cache: a name's string
// changed in place (same address, other text) must still reach its own channel; a named-once
// channel (bus::Channel) must deliver what publishing by its name delivers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "lgcb/frame_clock_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/core/bus.hpp"

namespace {

constexpr std::int64_t kFrameNs = 10'000'000;

// A truth message with the values a careless copy or conversion would spoil: signed zeros, a
// subnormal, infinities, a NaN with a payload, extreme integers, every flag set.
lgcb::truth_state_t awkward(std::int64_t frame) {
  lgcb::truth_state_t m{};
  m.t_ns = frame * kFrameNs;
  m.frame = frame;
  m.r_mci_m[0] = -0.0;
  m.r_mci_m[1] = std::numeric_limits<double>::denorm_min();
  m.r_mci_m[2] = 1.7e6 + frame;
  m.v_mci_mps[0] = std::numeric_limits<double>::infinity();
  m.v_mci_mps[1] = -std::numeric_limits<double>::infinity();
  std::uint64_t nan_bits = 0x7ff8'0000'dead'beefull;
  std::memcpy(&m.v_mci_mps[2], &nan_bits, 8);
  m.mass_kg = 1.0 / 3.0;
  for (int i = 0; i < 4; ++i) m.q_body_to_mci[i] = 0.5 * (i + 1);
  for (int i = 0; i < 3; ++i) m.omega_body_radps[i] = -1e-300 * (i + 1);
  for (int i = 0; i < 3; ++i) m.dv_sensed_mci_mps[i] = std::nextafter(1.0, 2.0) * (i + 1);
  m.thrust_n = std::numeric_limits<double>::max();
  m.rcs_jets_on = std::numeric_limits<std::int32_t>::min();
  m.phase = 2;
  m.ascent_engine_on = m.descent_engine_on = m.sps_on = m.staged = 1;
  return m;
}

std::vector<std::uint8_t> encoded(const lgcb::truth_state_t& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// What each kind of subscriber saw on one bus.
struct Seen {
  std::vector<std::vector<std::uint8_t>> typed;  // the typed copies, re-encoded
  std::vector<std::vector<std::uint8_t>> raw;    // the raw bytes as delivered
  std::vector<std::vector<std::uint8_t>> decoded;  // the raw bytes decoded, re-encoded
};

Seen run_on(const std::string& url) {
  bus::Bus b(url);
  Seen s;
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) { s.typed.push_back(encoded(m)); });
  b.subscribe_raw("LEM_.*", [&](const std::string&, const std::uint8_t* d, int n) {
    s.raw.emplace_back(d, d + n);
    lgcb::truth_state_t m{};
    if (m.decode(d, 0, n) == n) s.decoded.push_back(encoded(m));
  });
  for (std::int64_t f = 0; f < 3; ++f) {
    b.set_frame(f, kFrameNs);
    b.publish("LEM_TRUTH", awkward(f));
    b.deliver();
  }
  return s;
}

TEST(BusObjects, TypedCopyIsWhatDecodingTheBytesGives) {
  const Seen s = run_on("memq://");
  ASSERT_EQ(s.typed.size(), 3u);
  ASSERT_EQ(s.decoded.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.raw[i], encoded(awkward(static_cast<std::int64_t>(i)))) << "raw bytes are msg.encode()'s, frame " << i;
    EXPECT_EQ(s.typed[i], s.decoded[i]) << "typed copy against the decoded bytes, frame " << i;
  }
}

TEST(BusObjects, SameAsLiblcmsOwnMemq) {
  const Seen ours = run_on("memq://");
  const Seen lcm = run_on("lcm-memq://");
  EXPECT_EQ(ours.typed, lcm.typed);
  EXPECT_EQ(ours.raw, lcm.raw);
}

// Raw and object publications on one channel reach a raw subscriber in publication order, each
// with its own bytes.
TEST(BusObjects, OrderIsPublicationOrderAcrossRawAndObjects) {
  bus::Bus b("memq://");
  std::vector<std::vector<std::uint8_t>> got;
  b.subscribe_raw("LEM_TRUTH", [&](const std::string&, const std::uint8_t* d, int n) { got.emplace_back(d, d + n); });
  const std::vector<std::uint8_t> junk = {9, 8, 7};
  const auto m0 = awkward(0), m1 = awkward(1);
  b.publish("LEM_TRUTH", m0);
  b.publish_raw("LEM_TRUTH", junk.data(), static_cast<int>(junk.size()));
  b.publish("LEM_TRUTH", m1);
  EXPECT_EQ(b.deliver(), 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], encoded(m0));
  EXPECT_EQ(got[1], junk);
  EXPECT_EQ(got[2], encoded(m1));
}

// A subscriber of another type on the channel reads the (made) bytes and counts them
// undecodable, as it did when every message was bytes; the right type still gets its copy.
TEST(BusObjects, AnotherTypesSubscriberCountsUndecodable) {
  bus::Bus b("memq://");
  int clocks = 0, truths = 0;
  b.subscribe<lgcb::frame_clock_t>("SHARED", [&](const lgcb::frame_clock_t&) { ++clocks; });
  b.subscribe<lgcb::truth_state_t>("SHARED", [&](const lgcb::truth_state_t&) { ++truths; });
  b.publish("SHARED", awkward(0));
  b.deliver();
  EXPECT_EQ(truths, 1);
  EXPECT_EQ(clocks, 0);
  EXPECT_EQ(b.faults().count("SHARED", bus::Fault::undecodable), 1);
}

// The frame's range check reads an object's t_ns as it read the bytes' first field.
TEST(BusObjects, RangeCheckAppliesToObjects) {
  bus::Bus b("memq://");
  int truths = 0;
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t&) { ++truths; });
  b.set_frame(4, kFrameNs);
  b.publish("LEM_TRUTH", awkward(5));  // t_ns at frame 5's start: past frame 4's end
  auto before = awkward(4);
  before.t_ns = -1;  // no negative time
  b.publish("LEM_TRUTH", before);
  b.publish("LEM_TRUTH", awkward(4));
  b.deliver();
  EXPECT_EQ(truths, 1);
  EXPECT_EQ(b.faults().count("LEM_TRUTH", bus::Fault::out_of_range), 2);
}

// The channel-id cache knows a name by where its string is, but checks the text: a string
// rewritten in place (same buffer, another name; a shorter one) reaches the channel it now names.
TEST(BusObjects, ChannelNameRewrittenInPlaceReachesItsChannel) {
  bus::Bus b("memq://");
  std::vector<std::string> got;
  for (const char* ch : {"CHANNEL_A1", "CHANNEL_A2", "CHAN_A", "CHANNEL_A1_LONGER_THAN_SSO"})
    b.subscribe<lgcb::frame_clock_t>(ch, [&got, ch](const lgcb::frame_clock_t&) { got.emplace_back(ch); });
  std::string name;
  name.reserve(64);  // one buffer throughout
  lgcb::frame_clock_t c{};
  for (const char* ch : {"CHANNEL_A1", "CHANNEL_A2", "CHAN_A", "CHANNEL_A1", "CHANNEL_A1_LONGER_THAN_SSO", "CHANNEL_A2"}) {
    name.assign(ch);
    b.publish(name, c);
  }
  b.deliver();
  EXPECT_EQ(got, (std::vector<std::string>{"CHANNEL_A1", "CHANNEL_A2", "CHAN_A", "CHANNEL_A1",
                                           "CHANNEL_A1_LONGER_THAN_SSO", "CHANNEL_A2"}));
}

// A named-once channel (bus::Channel) delivers what publishing by its name delivers: the same
// bytes, in publication order among publications by name, raw and by other Channels; a Channel
// made before its bus's subscribers, and one used on a second bus, still reach their channel.
TEST(BusObjects, NamedOnceChannelIsItsName) {
  auto run = [](bool named_once, const std::string& url) {
    bus::Bus b(url);
    const bus::Channel truth("LEM_TRUTH"), other("LEM_OTHER");
    std::vector<std::vector<std::uint8_t>> raw;
    std::vector<std::vector<std::uint8_t>> typed;
    b.subscribe_raw("LEM_.*", [&](const std::string& ch, const std::uint8_t* d, int n) {
      raw.emplace_back(ch.begin(), ch.end());
      raw.emplace_back(d, d + n);
    });
    b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) { typed.push_back(encoded(m)); });
    const std::vector<std::uint8_t> junk = {1, 2, 3};
    for (std::int64_t f = 0; f < 3; ++f) {
      b.set_frame(f, kFrameNs);
      if (named_once) b.publish(truth, awkward(f)); else b.publish("LEM_TRUTH", awkward(f));
      b.publish_raw("LEM_TRUTH", junk.data(), static_cast<int>(junk.size()));
      if (named_once) b.publish(other, awkward(f)); else b.publish("LEM_OTHER", awkward(f));
      auto second = awkward(f);
      second.mass_kg = 2.0;
      b.publish("LEM_TRUTH", second);
      b.deliver();
    }
    return std::pair{raw, typed};
  };
  for (const std::string url : {"memq://", "lcm-memq://"}) {
    const auto by_name = run(false, url), named = run(true, url);
    EXPECT_EQ(named.first.size(), 24u) << url;
    EXPECT_EQ(named.second.size(), 6u) << url;
    EXPECT_EQ(named, by_name) << url;
  }
  // One Channel on two buses in turn (its cache belongs to the first): each gets its message.
  const bus::Channel clock("CLOCK");
  int on_a = 0, on_b = 0;
  bus::Bus a("memq://"), b("memq://");
  a.subscribe<lgcb::frame_clock_t>("CLOCK", [&](const lgcb::frame_clock_t&) { ++on_a; });
  b.subscribe<lgcb::frame_clock_t>("CLOCK", [&](const lgcb::frame_clock_t&) { ++on_b; });
  lgcb::frame_clock_t c{};
  a.publish(clock, c);
  b.publish(clock, c);
  a.publish(clock, c);
  a.deliver();
  b.deliver();
  EXPECT_EQ(on_a, 2);
  EXPECT_EQ(on_b, 1);
}

}  // namespace
