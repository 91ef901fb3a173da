#pragma once
// Converters from the IMU and AOT models' outputs to their bus messages.
#include <cstdint>

#include "imu_model/aot.hpp"
#include "imu_model/imu.hpp"
#include "lgcb/aot_mark_t.hpp"
#include "lgcb/imu_cmd_t.hpp"
#include "lgcb/imu_gimbal_t.hpp"
#include "lgcb/imu_pulses_t.hpp"

namespace imu {

void fill(lgcb::imu_pulses_t& m, const ImuOutput& o, std::int64_t frame);
void fill(lgcb::imu_gimbal_t& m, const ImuOutput& o, std::int64_t frame);
void fill(lgcb::aot_mark_t& m, const AotMark& mark, std::int64_t frame);
// Bus command -> model command. A mode outside 0..3 is refused (bus::BadValue: the bus drops the
// message and counts it on its channel, sim/core/bad_value.hpp).
ImuCommand from_msg(const lgcb::imu_cmd_t& m);

}  // namespace imu
