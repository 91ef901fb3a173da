#pragma once
// The CDUs on the bus (library lgcb::cdu_bus). Each frame, once the IMU's <V>_IMU_GIMBAL (and,
// if require_rr, the radar's <V>_RR_ANTENNA) for that frame has arrived, it publishes
//   <V>_CDU            cdu_pulses_t     counter pulses for the LGC adapter
//   <V>_CDU_ACTUATION  cdu_actuation_t  attitude command and RR designation from the drive
// and it applies every <V>_CDU_DRIVE (cdu_drive_t) from the LGC as it arrives. Without an RR
// message the RR angles stay at their last value (zero at start).
#include <cstdint>
#include <memory>
#include <string>

#include "cdu/cdu.hpp"
#include "lgcb/cdu_actuation_t.hpp"
#include "lgcb/cdu_pulses_t.hpp"
#include "lgcb/imu_gimbal_t.hpp"
#include "lgcb/rr_antenna_t.hpp"
#include "sim/core/lockstep.hpp"

namespace cdu {

class CduComponent final : public sim::Component {
 public:
  CduComponent(bus::Bus& b, const CduConfig& cfg, const std::string& vehicle = "LEM", bool require_rr = false,
               std::uint64_t scenario_seed = 0);
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t frame) const override;
  void step(std::int64_t frame) override;
  const Cdu& model() const { return cdu_; }

 private:
  bus::Bus& bus_;
  std::string name_;
  bus::Channel ch_cdu_, ch_act_;
  bool require_rr_;
  Cdu cdu_;
  sim::Latest<lgcb::imu_gimbal_t> gimbal_;
  double rr_shaft_rad_ = 0.0, rr_trunnion_rad_ = 0.0;
  std::int64_t rr_t_ns_ = -1;  // sim time of the last RR antenna message
  lgcb::cdu_pulses_t pulses_{};
  lgcb::cdu_actuation_t act_{};
};

}  // namespace cdu
