#pragma once
// The IMU on the bus (library lgcb::imu_bus): each frame, on the vehicle's truth, it publishes
//   <V>_IMU         imu_pulses_t   PIPA pulses and discretes, for the LGC
//   <V>_IMU_GIMBAL  imu_gimbal_t   resolver angles and platform truth, for the CDU model
// and it applies the LGC's <V>_IMU_CMD (imu_cmd_t) messages: the latest mode and coarse-align
// angles, and the sum of the gyro torque pulses of every command since the last frame.
#include <cstdint>
#include <string>

#include "imu_model/imu.hpp"
#include "lgcb/imu_cmd_t.hpp"
#include "lgcb/imu_gimbal_t.hpp"
#include "lgcb/imu_pulses_t.hpp"
#include "sim/core/lockstep.hpp"

namespace imu {

class ImuComponent final : public sim::Component {
 public:
  ImuComponent(bus::Bus& b, const ImuConfig& cfg, std::uint64_t scenario_seed, const std::string& vehicle = "LEM");
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t frame) const override { return truth_.has(frame); }
  void step(std::int64_t frame) override;
  const Imu& model() const { return imu_; }

 private:
  bus::Bus& bus_;
  std::string name_;
  bus::Channel ch_imu_, ch_gimbal_;
  Imu imu_;
  sim::Latest<lgcb::truth_state_t> truth_;
  bool cmd_pending_ = false;
  ImuCommand cmd_;
  lgcb::imu_pulses_t pulses_{};
  lgcb::imu_gimbal_t gimbal_{};
};

}  // namespace imu
