#pragma once
// The LEM inertial measurement unit: a stable member (SM) on three gimbals (gimbal.hpp), three
// PIPAs along the SM axes, three gyros holding the SM inertially, and the error model of R-446
// Vol. II Fig. 6.17 (imu_errors.hpp).
//
// Modes:
//   caged         the gimbal servos drive all gimbals to zero at the slew rate and hold them:
//                 the SM turns with the vehicle.
//   coarse align  as caged, toward the commanded gimbal angles (imu_cmd_t coarse_align_counts).
//   fine align    the SM is gyro-stabilised (inertially fixed apart from drift) and the LGC's
//                 gyro torquing pulses (2^-21 rev each, at most gyro_torque_rate_pps) rotate it.
//   operate       as fine align; torquing pulses are still accepted (drift compensation).
// The PIPAs count in every mode.
//
// Each frame: velocity increment from differencing truth dv_sensed (never a*dt), rotated into SM
// axes (at mid-frame while the SM is slaved to the turning vehicle, else at the start of the
// frame), then the accelerometer error stages and the carried-remainder quantizer; the platform
// moves (drift and torquing, or the slaved gimbals) and the gimbal angles are read at the frame's
// truth attitude.
// No heap allocation after construction.
#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imu_model/gimbal.hpp"
#include "imu_model/imu_config.hpp"
#include "imu_model/imu_errors.hpp"
#include "imu_model/pipa.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/core/random.hpp"
#include "sim/core/time.hpp"

namespace imu {

// One revolution in CDU counts and in gyro torquing pulses.
inline constexpr double kCountsPerRev = 32768.0;           // 2^15
inline constexpr double kGyroPulsesPerRev = 2097152.0;     // 2^21: 0.618 arcsec per pulse
inline constexpr double kTwoPi = 6.283185307179586476925;

struct ImuCommand {
  Mode mode = Mode::operate;
  std::array<std::int32_t, 3> coarse_align_counts{};  // outer, inner, middle (CDUX, CDUY, CDUZ)
  std::array<std::int32_t, 3> gyro_torque_pulses{};   // SM X, Y, Z
};

struct ImuOutput {
  sim::time_ns t_ns = 0;
  std::array<std::int32_t, 3> pipa_pulses{};  // this frame, SM X, Y, Z
  Mode mode = Mode::operate;
  GimbalAngles gimbals;                       // resolver angles now
  bool gimbal_lock_warning = false;
  bool gimbal_lock = false;
  Eigen::Quaterniond q_sm_to_mci = Eigen::Quaterniond::Identity();  // truth
};

class Imu {
 public:
  Imu(const ImuConfig& cfg, std::uint64_t scenario_seed, std::string_view name = "lem.imu");

  // Applies an LGC command: mode change, coarse-align target, gyro torque pulses to queue.
  void command(const ImuCommand& cmd);
  // Advances to truth time `t` (normally truth.t_ns) and returns this frame's output.
  const ImuOutput& update(const lgcb::truth_state_t& truth, sim::time_ns t);

  const ImuOutput& output() const { return out_; }
  const ImuErrors& errors() const { return errors_; }
  const ImuConfig& config() const { return cfg_; }
  // Faults switched at run time (a scenario event); the configured values apply from the start.
  void set_pipa_stuck(int axis, bool stuck) { cfg_.faults.pipa_stuck[static_cast<std::size_t>(axis)] = stuck; }
  void set_pipa_noise_cmps(double sigma) { cfg_.faults.pipa_noise_cmps = sigma; }
  // Torquing pulses commanded but not yet applied, SM X, Y, Z.
  const std::array<std::int64_t, 3>& pending_torque_pulses() const { return pending_torque_; }

 private:
  void slave_gimbals(const Eigen::Quaterniond& q_body_to_mci, double dt_s);
  void stabilise(const Eigen::Vector3d& a_sm_mps2, double dt_s);

  ImuConfig cfg_;
  sim::Rng rng_;        // error draws at construction
  sim::Rng noise_rng_;  // per-frame fault noise: its own stream, so faults never shift the draws
  ImuErrors errors_;
  ImuOutput out_;
  Mode mode_ = Mode::operate;
  bool started_ = false;
  sim::time_ns t_prev_ = 0;
  Eigen::Vector3d dv_prev_mci_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_sm_to_mci_ = Eigen::Quaterniond::Identity();
  GimbalAngles slaved_;   // gimbal angles held by the servos in caged / coarse align
  GimbalAngles target_;   // caged: zeros; coarse align: commanded
  bool target_commanded_ = false;
  std::array<PulseQuantizer, 3> pipa_;
  std::array<std::int64_t, 3> pending_torque_{};
  std::array<double, 3> torque_quota_{};
  double lock_warning_rad_ = 0.0;
  double lock_rad_ = 0.0;
};

}  // namespace imu
