#pragma once
// Records every message on the bus to an LCM log whose event timestamps are sim time (us), so
// the same seed gives the same bytes and lcm-logplayer replays the run in sim time.
#include <array>
#include <cstdint>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "sim/core/bus.hpp"
#include "sim/core/time.hpp"
#include "tools/lgc-bench/lcm_log_writer.hpp"

namespace bench {

struct LogConfig;

class BusLogger {
 public:
  BusLogger(bus::Bus& b, const std::string& path, const LogConfig& cfg, sim::time_ns frame_ns);
  ~BusLogger();
  std::int64_t events() const { return events_; }
  void close();

 private:
  void on_message(const std::string& channel, const std::uint8_t* data, int size);
  bool is_periodic(const std::string& channel);

  std::unique_ptr<LcmLogWriter> log_;
  std::vector<std::regex> events_re_;
  // Channel -> decimated, remembered by where the bus keeps the channel's name (the same string
  // for every message of a channel) in a direct-mapped table, the name compared on each hit: no
  // hash of the name a message. A miss (a new channel, or a name the bus built for one message)
  // matches the patterns again; only speed depends on what is remembered.
  struct Periodic {
    const std::string* where = nullptr;
    std::string name;
    bool periodic = true;
  };
  static constexpr std::size_t kPeriodicSlots = 256;
  std::array<Periodic, kPeriodicSlots> periodic_cache_{};
  int every_n_ = 1;
  sim::time_ns frame_ns_;
  std::int64_t events_ = 0;
};

}  // namespace bench
