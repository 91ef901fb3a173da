// The bench's LCM event log writer (tools/lgc-bench/lcm_log_writer.hpp) against liblcm's own:
// the same events written by lcm::LogFile give the same file, byte for byte, and lcm::LogFile
// reads ours back event for event (the independent truth is liblcm, which lcm-logplayer and
// lcm-spy use). Also the cases around the buffer: an event larger than it, many events across
// its edge, an empty payload; and an unwritable path refused with its name.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/core/bus.hpp"
#include "tools/lgc-bench/lcm_log_writer.hpp"

namespace fs = std::filesystem;

namespace {

struct Event {
  std::int64_t t_us;
  std::string channel;
  std::vector<std::uint8_t> data;
};

std::vector<Event> sample_events() {
  std::vector<Event> ev;
  std::uint32_t x = 12345;  // a fixed LCG: the same events every run
  auto next = [&x] { return x = x * 1103515245u + 12345u; };
  for (int i = 0; i < 3000; ++i) {
    Event e;
    e.t_us = 10'000LL * i + (i % 7);
    e.channel = i % 3 == 0 ? "LEM_IMU" : (i % 3 == 1 ? "CSM_TRUTH" : "LEM_DOWNLINK_WORDS_LONG_NAME");
    e.data.resize(static_cast<std::size_t>(next() % 300));
    for (auto& b : e.data) b = static_cast<std::uint8_t>(next() >> 24);
    ev.push_back(std::move(e));
  }
  ev.push_back({-1, "EMPTY", {}});  // a negative timestamp and no payload
  ev.push_back({42, "BIG", std::vector<std::uint8_t>(3 * bench::LcmLogWriter::kBuffer + 17, 0xA5)});
  ev.push_back({43, "AFTER_BIG", {1, 2, 3}});
  return ev;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("lgcb_lcm_log_writer_" + name); }

TEST(LcmLogWriter, SameBytesAsLiblcmsWriter) {
  const std::vector<Event> ev = sample_events();
  const fs::path ours = temp("ours.lcmlog"), theirs = temp("theirs.lcmlog");
  {
    bench::LcmLogWriter w(ours.string());
    for (const Event& e : ev) w.write(e.t_us, e.channel, e.data.data(), static_cast<int>(e.data.size()));
    EXPECT_EQ(w.events(), static_cast<std::int64_t>(ev.size()));
    w.close();
  }
  {
    lcm::LogFile lf(theirs.string(), "w");
    ASSERT_TRUE(lf.good());
    for (const Event& e : ev) {
      lcm::LogEvent le;
      le.timestamp = e.t_us;
      le.channel = e.channel;
      le.datalen = static_cast<std::int32_t>(e.data.size());
      le.data = const_cast<std::uint8_t*>(e.data.data());
      ASSERT_EQ(lf.writeEvent(&le), 0);
    }
  }
  const std::string a = read_bytes(ours), b = read_bytes(theirs);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the logs differ";
  fs::remove(ours);
  fs::remove(theirs);
}

TEST(LcmLogWriter, LiblcmReadsItBack) {
  const std::vector<Event> ev = sample_events();
  const fs::path p = temp("read.lcmlog");
  {
    bench::LcmLogWriter w(p.string());
    for (const Event& e : ev) w.write(e.t_us, e.channel, e.data.data(), static_cast<int>(e.data.size()));
  }  // the destructor closes
  lcm::LogFile lf(p.string(), "r");
  ASSERT_TRUE(lf.good());
  for (std::size_t i = 0; i < ev.size(); ++i) {
    const lcm::LogEvent* le = lf.readNextEvent();
    ASSERT_NE(le, nullptr) << "event " << i;
    EXPECT_EQ(le->eventnum, static_cast<std::int64_t>(i));
    EXPECT_EQ(le->timestamp, ev[i].t_us);
    EXPECT_EQ(le->channel, ev[i].channel);
    ASSERT_EQ(le->datalen, static_cast<std::int32_t>(ev[i].data.size()));
    EXPECT_TRUE(std::equal(ev[i].data.begin(), ev[i].data.end(), static_cast<const std::uint8_t*>(le->data))) << "event " << i;
  }
  EXPECT_EQ(lf.readNextEvent(), nullptr);
  fs::remove(p);
}

TEST(LcmLogWriter, AnUnwritablePathIsRefusedByName) {
  const std::string path = "/nonexistent_dir_lgcb/run.lcmlog";
  try {
    bench::LcmLogWriter w(path);
    ADD_FAILURE() << "opened " << path;
  } catch (const bus::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(LcmLogWriter, AWriteAfterCloseIsRefused) {
  const fs::path p = temp("closed.lcmlog");
  bench::LcmLogWriter w(p.string());
  w.close();
  const std::uint8_t b = 1;
  EXPECT_THROW(w.write(0, "X", &b, 1), bus::Error);
  fs::remove(p);
}

}  // namespace
