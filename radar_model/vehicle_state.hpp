#pragma once
// The truth of one vehicle as the radar models take it (converted from lgcb::truth_state_t by
// radar/messages.hpp). Pure value type so the models stay free of the bus.
#include <Eigen/Dense>

#include "sim/core/time.hpp"

namespace radar {

struct VehicleState {
  sim::time_ns t_ns = 0;                                      // [ns] sim time of this state
  Eigen::Vector3d r_mci_m = Eigen::Vector3d::Zero();          // [m] position, MCI
  Eigen::Vector3d v_mci_mps = Eigen::Vector3d::Zero();        // [m/s] velocity, MCI
  Eigen::Quaterniond q_body_to_mci = Eigen::Quaterniond::Identity();  // body -> MCI
  Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero(); // [rad/s] body rate, body axes
  int phase = 1;                                              // [-] 0 surface, 1 flight
};

}  // namespace radar
