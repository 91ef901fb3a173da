// sim/core/checked_decode.hpp: the array counts a message announces are read where LCM writes
// them (checked against lcm-gen's own encode), a count its bytes cannot hold is refused before
// any allocation, and what lcm-gen's decode throws on is a failed decode.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lgcb/dsky_keys_t.hpp"
#include "lgcb/frame_ack_t.hpp"
#include "lgcb/lgc_downlink_t.hpp"
#include "sim/core/bus.hpp"
#include "sim/core/checked_decode.hpp"

namespace {

template <class M>
std::vector<std::uint8_t> encoded(const M& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

lgcb::lgc_downlink_t downlink(int n_alarms, int n_values) {
  lgcb::lgc_downlink_t d{};
  d.t_ns = 123;
  d.program = 20;
  d.n_new_alarms = n_alarms;
  for (int i = 0; i < n_alarms; ++i) {
    d.new_alarm_codes.push_back(1200 + i);
    d.new_alarm_t_ns.push_back(i);
  }
  d.n_values = n_values;
  for (int i = 0; i < n_values; ++i) {
    d.names.push_back("VALUE." + std::string(static_cast<std::size_t>(i), 'x'));
    d.values.push_back(i);
    d.units.push_back(i % 2 ? "ft" : "fps");
  }
  return d;
}

void write_int32(std::vector<std::uint8_t>& b, std::size_t at, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int k = 0; k < 4; ++k) b[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(u >> (24 - 8 * k));
}

long max_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// The walk reads the counts lcm-gen's encode wrote, whatever the lengths of the strings around
// them: if a field of lgc_downlink_t.lcm or frame_ack_t.lcm is added or moved, this fails.
TEST(CheckedDecode, CountsAreReadWhereLcmWritesThem) {
  for (int n_alarms : {0, 1, 3}) {
    for (int n_values : {0, 1, 4, 40}) {
      const auto bytes = encoded(downlink(n_alarms, n_values));
      const auto c = bus::announced_counts(static_cast<const lgcb::lgc_downlink_t*>(nullptr), bytes.data(), static_cast<int>(bytes.size()));
      ASSERT_EQ(c.n_read, 2);
      EXPECT_EQ(c.counts[0], n_alarms);
      EXPECT_EQ(c.counts[1], n_values);
      EXPECT_TRUE(c.fit);
    }
  }
  for (const char* node : {"", "lgc", "a-longer-process-name"}) {
    lgcb::frame_ack_t a{};
    a.node = node;
    a.kind = 0;
    a.n_messages = 3;
    a.channels = {"LEM_IMU", "LEM_CDU", "X"};
    const auto bytes = encoded(a);
    const auto c = bus::announced_counts(&a, bytes.data(), static_cast<int>(bytes.size()));
    ASSERT_EQ(c.n_read, 1);
    EXPECT_EQ(c.counts[0], 3);
    EXPECT_TRUE(c.fit);
  }
}

// n_values' elements take at least 18 bytes each (a string of 5, a double, a string of 5): the
// largest count the bytes after it could hold passes the check (lcm-gen's decode then finds the
// message short and fails), one more is refused.
TEST(CheckedDecode, ACountItsBytesCannotHoldIsRefusedBeforeDecoding) {
  auto bytes = encoded(downlink(2, 0));
  // n_values is the last field: an empty list ends with it.
  const std::size_t at = bytes.size() - 4;
  bytes.resize(bytes.size() + 180);  // room for 10 minimal elements
  const int size = static_cast<int>(bytes.size());
  const auto* tag = static_cast<const lgcb::lgc_downlink_t*>(nullptr);
  for (const auto& [count, fits] : std::vector<std::pair<std::int32_t, bool>>{{10, true}, {11, false}, {-1, false}, {0x7fffffff, false}}) {
    write_int32(bytes, at, count);
    const auto c = bus::announced_counts(tag, bytes.data(), size);
    EXPECT_EQ(c.counts[1], count);
    EXPECT_EQ(c.fit, fits) << "n_values " << count;
  }
  // A message cut before a count is not one.
  EXPECT_FALSE(bus::announced_counts(tag, bytes.data(), static_cast<int>(at) + 3).fit);
  EXPECT_FALSE(bus::announced_counts(tag, bytes.data(), 0).fit);
}

// A negative int16 count is a resize past max_size() in lcm-gen's decode (std::length_error): a
// failed decode, not an exception out of the reader (the browser DSKY's keys, crew.cpp).
TEST(CheckedDecode, WhatLcmDecodeThrowsOnIsAFailedDecode) {
  lgcb::dsky_keys_t k{};
  k.seq = 1;
  k.n_keys = 2;
  k.key = {1, 2};
  auto bytes = encoded(k);
  lgcb::dsky_keys_t out{};
  ASSERT_TRUE(bus::checked_decode(out, bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(out.key, (std::vector<std::int8_t>{1, 2}));
  // n_keys follows the hash and t_ns, frame, seq.
  bytes[8 + 24] = 0xff;
  bytes[8 + 25] = 0xfe;
  EXPECT_NO_THROW(EXPECT_FALSE(bus::checked_decode(out, bytes.data(), static_cast<int>(bytes.size()))));
}

// fuzz_decode's finding (2026-12-24, docs/reliability.md): one LEM_DOWNLINK message of 1,384
// bytes whose n_values made the decode allocate 1.86 GB. Now dropped and counted before any of
// it is allocated.
TEST(CheckedDecode, TheFuzzFoundDownlinkCountCostsNoMemory) {
  std::ifstream f(std::string(LGCB_SOURCE_DIR) + "/tests/fuzz/corpus/decode/regress-downlink-count-oom", std::ios::binary);
  ASSERT_TRUE(f);
  const std::vector<std::uint8_t> record{std::istreambuf_iterator<char>(f), {}};
  // A fuzz_decode record: frame u8, channel u8, length u16 little-endian, the bytes (as many as
  // there are: fuzz_decode cuts the length to the input's end).
  ASSERT_GT(record.size(), 4u);
  ASSERT_EQ(record[1] % 24, 22);  // fuzz_decode's kChannels[22], LEM_DOWNLINK
  const std::size_t length = std::min<std::size_t>(record[2] | (std::size_t{record[3]} << 8), record.size() - 4);
  const std::uint8_t* message = record.data() + 4;
  const auto c = bus::announced_counts(static_cast<const lgcb::lgc_downlink_t*>(nullptr), message, static_cast<int>(length));
  ASSERT_EQ(c.n_read, 2);
  EXPECT_GT(c.counts[1], 1'000'000);  // what made the decode take gigabytes
  EXPECT_FALSE(c.fit);

  bus::Bus m("memq://");
  int seen = 0;
  m.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t&) { ++seen; });
  const long rss_before_kb = max_rss_kb();
  m.publish_raw("LEM_DOWNLINK", message, static_cast<int>(length));
  m.deliver();
  EXPECT_EQ(seen, 0);
  EXPECT_EQ(m.faults().count("LEM_DOWNLINK", bus::Fault::undecodable), 1);
  EXPECT_LT(max_rss_kb() - rss_before_kb, 16 * 1024);  // peak growth under 16 MB (it was 1.86 GB)
}

}  // namespace
