#pragma once
// Records every message on the bus to an LCM log whose event timestamps are sim time (us), so
// the same seed gives the same bytes and lcm-logplayer replays the run in sim time.
#include <cstdint>
#include <memory>
#include <regex>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/core/bus.hpp"
#include "sim/core/time.hpp"

namespace lcm {
class LogFile;
struct LogEvent;
}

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

  std::unique_ptr<lcm::LogFile> log_;
  std::unique_ptr<lcm::LogEvent> ev_;
  std::vector<std::regex> events_re_;
  std::unordered_map<std::string, bool> periodic_cache_;  // channel -> decimated
  int every_n_ = 1;
  sim::time_ns frame_ns_;
  std::int64_t events_ = 0;
};

}  // namespace bench
