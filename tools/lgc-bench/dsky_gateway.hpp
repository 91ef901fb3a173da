#pragma once
// Key presses from outside the run (the browser DSKY, tools/lgc-dsky) into a live udpm run: the
// bus holds what an outside process sends on <V>_DSKY_KEYS stamped with the run's id
// (Bus::accept_external), and this component, at its step of frame k, publishes each held
// message as its own message of frame k, with its own t_ns, frame and seq. The computer reads it
// at frame k+1, as every discrete, and the log records it: a run keyed from outside replays
// exactly from its log (not from its scenario and seed). Placed after the computers, as the
// crew is. Only in a paced (--realtime) udpm run: a person at the keys.
#include <cstdint>
#include <string>

#include "lgcb/dsky_keys_t.hpp"
#include "lgcb/frame_clock_t.hpp"
#include "sim/core/lockstep.hpp"

namespace bench {

class DskyGateway final : public sim::Component {
 public:
  DskyGateway(bus::Bus& b, const std::string& vehicle_prefix);
  std::string_view name() const override { return "dsky_gateway"; }
  bool ready(std::int64_t frame) const override { return clock_.has(frame); }
  void step(std::int64_t frame) override;
  std::int64_t taken() const { return taken_; }

 private:
  bus::Bus& bus_;
  std::string channel_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  lgcb::dsky_keys_t msg_{};
  std::int64_t seq_ = 0;
  std::int64_t taken_ = 0;
};

}  // namespace bench
