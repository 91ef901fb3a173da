#include "tools/lgc-bench/logger.hpp"

#include "tools/lgc-bench/scenario.hpp"

namespace bench {

BusLogger::BusLogger(bus::Bus& b, const std::string& path, const LogConfig& cfg, sim::time_ns frame_ns)
    : every_n_(cfg.periodic_every_n_frames), frame_ns_(frame_ns) {
  log_ = std::make_unique<LcmLogWriter>(path);
  // Room for a channel's name in every slot now, so that a channel first seen mid-run allocates
  // nothing in the frames (tests/tools/test_runner_no_alloc.cpp).
  for (Periodic& slot : periodic_cache_) slot.name.reserve(64);
  for (const auto& p : cfg.event_channels) events_re_.emplace_back(p);
  b.subscribe_raw(".*", [this](const std::string& ch, const std::uint8_t* data, int size) { on_message(ch, data, size); });
}

BusLogger::~BusLogger() = default;

void BusLogger::close() {
  if (!log_) return;
  std::unique_ptr<LcmLogWriter> log = std::move(log_);
  log->close();
}

bool BusLogger::is_periodic(const std::string& channel) {
  const auto at = reinterpret_cast<std::uintptr_t>(&channel);
  Periodic& slot = periodic_cache_[((at >> 3) * 0x9E3779B97F4A7C15ull) >> 56];  // 8 bits: 256 slots
  if (slot.where == &channel && slot.name == channel) return slot.periodic;
  bool periodic = true;
  for (const auto& re : events_re_)
    if (std::regex_match(channel, re)) periodic = false;
  slot.where = &channel;
  slot.name = channel;
  slot.periodic = periodic;
  return periodic;
}

void BusLogger::on_message(const std::string& channel, const std::uint8_t* data, int size) {
  if (!log_) return;
  const std::int64_t t_ns = bus::message_time_ns(data, size);
  if (every_n_ > 1 && is_periodic(channel) && t_ns >= 0 && (t_ns / frame_ns_) % every_n_ != 0) return;
  log_->write(sim::to_log_us(t_ns < 0 ? 0 : t_ns), channel, data, size);
  ++events_;
}

}  // namespace bench
