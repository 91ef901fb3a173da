#include "radar_model/messages.hpp"

#include <string>

#include "sim/core/bad_value.hpp"

namespace radar {

namespace {

// A command field that selects one of the radar's n settings: any other value is not a setting
// the radar has, so the command is refused as a bad value (the bus drops and counts it).
int setting(int value, int n, const char* what) {
  if (value < 0 || value >= n)
    throw bus::BadValue(std::string(what) + " " + std::to_string(value) + " is not 0.." + std::to_string(n - 1));
  return value;
}

}  // namespace

VehicleState from_truth(const lgcb::truth_state_t& m) {
  VehicleState s;
  s.t_ns = m.t_ns;
  s.r_mci_m = {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]};
  s.v_mci_mps = {m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]};
  s.q_body_to_mci = Eigen::Quaterniond(m.q_body_to_mci[0], m.q_body_to_mci[1],
                                       m.q_body_to_mci[2], m.q_body_to_mci[3]).normalized();
  s.omega_body_radps = {m.omega_body_radps[0], m.omega_body_radps[1], m.omega_body_radps[2]};
  s.phase = m.phase;
  return s;
}

VehicleState from_truth_translation(const lgcb::truth_state_t& m) {
  VehicleState s;
  s.t_ns = m.t_ns;
  s.r_mci_m = {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]};
  s.v_mci_mps = {m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]};
  s.phase = m.phase;
  return s;
}

RrCommand from_msg(const lgcb::rr_cmd_t& m) {
  RrCommand c;
  c.mode = static_cast<RrMode>(setting(m.mode, 4, "rr_cmd_t: mode"));
  c.antenna_mode = m.antenna_mode == 2 ? 2 : 1;
  c.designate = {m.shaft_cmd_rad, m.trunnion_cmd_rad};
  c.range_scale = static_cast<RangeScale>(setting(m.range_scale, 3, "rr_cmd_t: range_scale"));
  c.read_quantity = static_cast<RrQuantity>(setting(m.read_quantity, 3, "rr_cmd_t: read_quantity"));
  c.read_seq = m.read_seq;
  return c;
}

lgcb::rr_cmd_t to_msg(const RrCommand& c, sim::time_ns t) {
  lgcb::rr_cmd_t m{};
  m.t_ns = t;
  m.mode = static_cast<int8_t>(c.mode);
  m.antenna_mode = static_cast<int8_t>(c.antenna_mode);
  m.shaft_cmd_rad = c.designate.shaft_rad;
  m.trunnion_cmd_rad = c.designate.trunnion_rad;
  m.range_scale = static_cast<int8_t>(c.range_scale);
  m.read_quantity = static_cast<int8_t>(c.read_quantity);
  m.read_seq = c.read_seq;
  return m;
}

lgcb::rr_data_t to_msg(const RrReading& r) {
  lgcb::rr_data_t m{};
  m.t_ns = r.t_ns;
  m.t_sample_ns = r.t_sample_ns;
  m.read_seq = r.read_seq;
  m.quantity = static_cast<int8_t>(r.quantity);
  m.word = r.word;
  m.range_scale_high = r.range_scale_high;
  m.data_good = r.data_good;
  m.range_m = r.range_m;
  m.range_rate_mps = r.range_rate_mps;
  return m;
}

lgcb::rr_antenna_t to_msg(const RrAntennaState& s) {
  lgcb::rr_antenna_t m{};
  m.t_ns = s.t_ns;
  m.shaft_rad = s.angles.shaft_rad;
  m.trunnion_rad = s.angles.trunnion_rad;
  m.mode = static_cast<int8_t>(s.mode);
  m.antenna_mode = static_cast<int8_t>(s.antenna_mode);
  m.locked = s.locked;
  m.data_good = s.data_good;
  m.in_coverage = s.in_coverage;
  m.masked = s.masked;
  m.true_shaft_rad = s.true_los.shaft_rad;
  m.true_trunnion_rad = s.true_los.trunnion_rad;
  m.true_range_m = s.true_range_m;
  m.true_range_rate_mps = s.true_range_rate_mps;
  m.off_boresight_rad = s.off_boresight_rad;
  return m;
}

LrCommand from_msg(const lgcb::lr_cmd_t& m) {
  LrCommand c;
  c.power_on = m.power_on;
  c.antenna_position = m.antenna_position == 1 ? 1 : 2;
  c.read_quantity = static_cast<LrQuantity>(setting(m.read_quantity, 5, "lr_cmd_t: read_quantity"));
  c.read_seq = m.read_seq;
  return c;
}

lgcb::lr_cmd_t to_msg(const LrCommand& c, sim::time_ns t) {
  lgcb::lr_cmd_t m{};
  m.t_ns = t;
  m.power_on = c.power_on;
  m.antenna_position = static_cast<int8_t>(c.antenna_position);
  m.read_quantity = static_cast<int8_t>(c.read_quantity);
  m.read_seq = c.read_seq;
  return m;
}

lgcb::lr_data_t to_msg(const LrReading& r) {
  lgcb::lr_data_t m{};
  m.t_ns = r.t_ns;
  m.t_sample_ns = r.t_sample_ns;
  m.read_seq = r.read_seq;
  m.quantity = static_cast<int8_t>(r.quantity);
  m.word = r.word;
  m.altitude_scale_high = r.altitude_scale_high;
  m.range_data_good = r.range_data_good;
  m.velocity_data_good = r.velocity_data_good;
  m.antenna_position = static_cast<int8_t>(r.antenna_position);
  m.value = r.value;
  return m;
}

}  // namespace radar
