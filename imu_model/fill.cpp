#include "imu_model/fill.hpp"

#include <stdexcept>
#include <string>

#include "sim/core/bad_value.hpp"

namespace imu {

void fill(lgcb::imu_pulses_t& m, const ImuOutput& o, std::int64_t frame) {
  m.t_ns = o.t_ns;
  m.frame = frame;
  for (int i = 0; i < 3; ++i) m.pipa_pulses[i] = o.pipa_pulses[i];
  m.mode = static_cast<std::int8_t>(o.mode);
  m.gimbal_lock_warning = o.gimbal_lock_warning;
  m.gimbal_lock = o.gimbal_lock;
}

void fill(lgcb::imu_gimbal_t& m, const ImuOutput& o, std::int64_t frame) {
  m.t_ns = o.t_ns;
  m.frame = frame;
  m.outer_rad = o.gimbals.outer_rad;
  m.inner_rad = o.gimbals.inner_rad;
  m.middle_rad = o.gimbals.middle_rad;
  m.q_sm_to_mci[0] = o.q_sm_to_mci.w();
  m.q_sm_to_mci[1] = o.q_sm_to_mci.x();
  m.q_sm_to_mci[2] = o.q_sm_to_mci.y();
  m.q_sm_to_mci[3] = o.q_sm_to_mci.z();
  m.mode = static_cast<std::int8_t>(o.mode);
}

void fill(lgcb::aot_mark_t& m, const AotMark& mark, std::int64_t frame) {
  m.t_ns = mark.t_ns;
  m.frame = frame;
  m.star_id = static_cast<std::int16_t>(mark.star_id);
  m.detent = static_cast<std::int8_t>(mark.detent);
  m.reticle_x_rad = mark.reticle_x_rad;
  m.reticle_y_rad = mark.reticle_y_rad;
}

ImuCommand from_msg(const lgcb::imu_cmd_t& m) {
  if (m.mode < 0 || m.mode > 3) throw bus::BadValue("imu_cmd_t: mode " + std::to_string(m.mode) + " is not 0..3");
  ImuCommand c;
  c.mode = static_cast<Mode>(m.mode);
  for (int i = 0; i < 3; ++i) {
    c.coarse_align_counts[i] = m.coarse_align_counts[i];
    c.gyro_torque_pulses[i] = m.gyro_torque_pulses[i];
  }
  return c;
}

}  // namespace imu
