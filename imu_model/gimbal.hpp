#pragma once
// LEM IMU gimbal geometry: the rotation between the navigation base (body) and the stable
// member (SM) expressed as the three gimbal angles, and the gimbal-lock test.
//
// Gimbal order, from the navigation base inwards: outer gimbal about body X, middle gimbal about
// the middle-gimbal Z, inner gimbal about stable-member Y (the LEM IMU order; CDUX reads the
// outer, CDUY the inner, CDUZ the middle gimbal). Equivalently, starting from body aligned with
// the SM, the body frame is reached by rotating +inner about Y, then +middle about the new Z, then
// +outer about the newest X:
//
//   C_body_to_sm = Ry(inner) * Rz(middle) * Rx(outer)      (columns: body axes in SM coordinates)
//
// with R_a(theta) the right-handed rotation matrix about axis a. At middle = +/-90 deg body X
// (outer axis) lies along SM Y (inner axis): the outer and inner axes are parallel and one
// degree of freedom is lost (gimbal lock); outer and inner are then individually undefined and
// only their sum or difference is.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/core/angles.hpp"

namespace imu {

struct GimbalAngles {
  double outer_rad = 0.0;   // (-pi, pi]
  double inner_rad = 0.0;   // (-pi, pi]
  double middle_rad = 0.0;  // [-pi/2, pi/2]
};

// C_body_to_sm from gimbal angles.
Eigen::Matrix3d body_to_sm_from_gimbals(const GimbalAngles& g);
Eigen::Quaterniond q_body_to_sm_from_gimbals(const GimbalAngles& g);

// Gimbal angles from C_body_to_sm (inverse of the above; middle in [-pi/2, pi/2]).
GimbalAngles gimbals_from_body_to_sm(const Eigen::Matrix3d& c_body_to_sm);
// The same from a unit quaternion body -> SM (only the five matrix elements needed).
GimbalAngles gimbals_from_q_body_to_sm(const Eigen::Quaterniond& q_body_to_sm);

using sim::wrap_pi;  // (-pi, pi], sim/core/angles.hpp

}  // namespace imu
