#pragma once
// The radars on the bus (library lgcb::radar_bus). Channels, <V> = LEM or CSM:
//   RR: subscribes <V>_TRUTH, <T>_TRUTH (the transponder's vehicle) and <V>_RR_CMD (rr_cmd_t);
//       publishes <V>_RR_ANTENNA (rr_antenna_t) every frame and <V>_RR_DATA (rr_data_t) when a
//       requested reading is due.
//   LR: subscribes LEM_TRUTH and LEM_LR_CMD (lr_cmd_t); publishes LEM_LR_DATA (lr_data_t) when
//       a requested reading is due.
// Commands latch: the latest one received before a frame's step applies from that frame on, with
// its own t_ns as the request time.
#include <cstdint>
#include <optional>
#include <string>

#include "radar_model/landing_radar.hpp"
#include "radar_model/messages.hpp"
#include "radar_model/rendezvous_radar.hpp"
#include "sim/core/lockstep.hpp"

namespace radar {

class RrComponent final : public sim::Component {
 public:
  RrComponent(bus::Bus& b, const RrConfig& cfg, std::uint64_t scenario_seed, const std::string& vehicle = "LEM",
              const std::string& target = "CSM");
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t frame) const override { return own_.has(frame) && target_.has(frame); }
  void step(std::int64_t frame) override;
  const RendezvousRadar& model() const { return rr_; }
  RendezvousRadar& model() { return rr_; }

 private:
  bus::Bus& bus_;
  std::string name_;
  bus::Channel ch_antenna_, ch_data_;
  RendezvousRadar rr_;
  sim::Latest<lgcb::truth_state_t> own_, target_;
  // The last command of the frame, converted where it arrives: a value the radar cannot take is
  // refused there, as a bad value the bus counts (sim/core/bad_value.hpp).
  std::optional<RrCommand> cmd_;
  sim::time_ns cmd_t_ns_ = 0;
};

class LrComponent final : public sim::Component {
 public:
  LrComponent(bus::Bus& b, const LrConfig& cfg, std::uint64_t scenario_seed, const std::string& vehicle = "LEM");
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t frame) const override { return own_.has(frame); }
  void step(std::int64_t frame) override;
  const LandingRadar& model() const { return lr_; }

 private:
  bus::Bus& bus_;
  std::string name_;
  bus::Channel ch_data_;
  LandingRadar lr_;
  sim::Latest<lgcb::truth_state_t> own_;
  std::optional<LrCommand> cmd_;  // as the RR's
  sim::time_ns cmd_t_ns_ = 0;
};

}  // namespace radar
