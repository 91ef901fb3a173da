#pragma once
// RR gimbal geometry: boresight <-> shaft/trunnion, coverage, and lunar masking.
#include <Eigen/Dense>
#include <vector>

#include "radar_model/rr_config.hpp"
#include "sim/core/angles.hpp"

namespace radar {

struct GimbalAngles {
  double shaft_rad = 0.0;
  double trunnion_rad = 0.0;
};

// Boresight in nav-base axes: (sin S cos T, -sin T, cos S cos T).
Eigen::Vector3d boresight_navbase(const GimbalAngles& g);
// Gimbal angles that point the boresight along `los_nb` (need not be unit). Every direction has
// two solutions, (S, T) with |T| <= 90 deg (mode 1) and (S + 180, 180 - T) (mode 2); angles are
// wrapped to (-180, 180] deg.
GimbalAngles angles_for(const Eigen::Vector3d& los_nb, int antenna_mode);
bool in_coverage(const GimbalAngles& g, const GimbalLimits& limits);
// Rotation body <- nav base from z-y-x Euler angles [deg].
Eigen::Matrix3d body_from_navbase(const std::vector<double>& euler_zyx_deg);
// Angle between two directions, accurate near 0 [rad].
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
// True if the sphere of radius `radius_m` about the origin cuts the open segment p0 -> p1.
// The radius is capped at the smaller endpoint radius, so a vehicle resting on (or below) the
// sphere sees exactly its geometric horizon: a target below it is masked.
bool moon_masks(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius_m);
using sim::wrap_pi;  // (-pi, pi], sim/core/angles.hpp

}  // namespace radar
