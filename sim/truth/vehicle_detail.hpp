#pragma once
// Private to VehicleTruth's sources (vehicle_truth.cpp, vehicle_commands.cpp,
// vehicle_attitude_steps.cpp): the slacks and bounds its segments are built on, and small helpers.
#include <limits>

#include <Eigen/Geometry>

#include "sim/core/units.hpp"
#include "sim/truth/cvode_integrator.hpp"

namespace sim::vehicle_detail {

using Eigen::Quaterniond;
using Eigen::Vector3d;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// Event times computed in closed form are compared with this slack (far below 1 ns).
inline constexpr double kTimeSlack_s = 1e-9;
// Relative slack on a time that is the same instant up to rounding (CVODE refuses a step below
// 2 ulp of t).
inline constexpr double kRoundSlack = 16.0 * std::numeric_limits<double>::epsilon();
// Lift-off: the exact impact test is armed this far above the site; below it, an impact is a
// sink this deep (sim/truth/vehicle_truth.cpp, root_functions).
inline constexpr double kArmHeight_m = 1.0;
inline constexpr double kHopSink_m = 0.1;
// With no event ahead, CVODE's stop time is put this far out (it then never binds).
inline constexpr double kFarStop_s = 1e12;
// A thrusting segment expected shorter than this runs on the one-step integrator: about where
// an Adams restart (~10 steps) costs as much as the Verner's dearer frames (bench_sim_ascent).
inline constexpr double kShortSegment_s = 0.05;
// Small attitude steps are carried in closed form for at most this long before a restart folds
// them into the integrated state (bounds the neglected gravity-gradient term).
inline constexpr double kDeferMax_s = 1.0;

inline Quaterniond from_wxyz(const double* q) { return Quaterniond(q[0], q[1], q[2], q[3]); }

inline double exhaust_velocity_mps(double isp_s) { return isp_s * units::kG0Mps2; }

inline Vector3d vec(const StateVector& y, int i) { return Vector3d(y[i], y[i + 1], y[i + 2]); }
inline void set_vec(StateVector& y, int i, const Vector3d& v) {
  y[i] = v.x();
  y[i + 1] = v.y();
  y[i + 2] = v.z();
}

}  // namespace sim::vehicle_detail
