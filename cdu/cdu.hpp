#pragma once
// The LEM coupling data units: five counter channels
//   0 CDUX (IMU outer gimbal), 1 CDUY (inner), 2 CDUZ (middle), 3 OPTX (RR shaft),
//   4 OPTY (RR trunnion),
// each turning its angle into PCDU/MCDU pulses (angle_counter.hpp), plus the error counters
// through which the LGC drives vehicle attitude (IMU CDUs) and RR pointing (RR CDUs), and the
// switchable Apollo 11 RR flood fault (cdu_config.hpp).
//
// Drive: counts the LGC adds to an error counter are drained at drive_rate_pps per counter into
// the commanded angle. When a drive is enabled the commanded angles start at the CDUs' current
// readings. The commanded gimbal angles become a vehicle attitude command for the truth sim,
//   q_cmd_body_to_mci = q_sm_to_mci * q_body_to_sm(commanded gimbals),
// i.e. the attitude at which the gimbals would read the commanded angles; the commanded RR
// angles become the designated shaft/trunnion for the RR model, which slews at its own limit.
// No heap allocation after construction.
#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cdu/angle_counter.hpp"
#include "cdu/cdu_config.hpp"
#include "imu_model/gimbal.hpp"
#include "sim/core/random.hpp"
#include "sim/core/time.hpp"

namespace cdu {

enum Counter : int { kCdux = 0, kCduy = 1, kCduz = 2, kOptx = 3, kOpty = 4, kCounters = 5 };

struct CduInput {
  imu::GimbalAngles gimbals;                                         // IMU resolver angles
  Eigen::Quaterniond q_sm_to_mci = Eigen::Quaterniond::Identity();  // truth platform, for drive
  double rr_shaft_rad = 0.0;
  double rr_trunnion_rad = 0.0;
};

struct CduDrive {
  bool attitude_enabled = false;
  std::array<std::int32_t, 3> attitude_error_counts{};  // CDUX, CDUY, CDUZ
  bool rr_enabled = false;
  std::array<std::int32_t, 2> rr_error_counts{};        // OPTX (shaft), OPTY (trunnion)
};

struct CduOutput {
  sim::time_ns t_ns = 0;
  std::array<std::int32_t, kCounters> plus{};   // PCDU pulses this frame
  std::array<std::int32_t, kCounters> minus{};  // MCDU pulses this frame
  bool rr_flood_active = false;
  bool attitude_cmd_valid = false;
  Eigen::Quaterniond q_cmd_body_to_mci = Eigen::Quaterniond::Identity();
  bool rr_designate_valid = false;
  double rr_shaft_cmd_rad = 0.0;
  double rr_trunnion_cmd_rad = 0.0;

  std::int32_t net(int c) const { return plus[c] - minus[c]; }
  std::int32_t total_pulses() const {
    std::int32_t n = 0;
    for (int c = 0; c < kCounters; ++c) n += plus[c] + minus[c];
    return n;
  }
};

class Cdu {
 public:
  // `scenario_seed` and `name` seed the channel-noise fault's Rng (unused without noise).
  explicit Cdu(const CduConfig& cfg, std::uint64_t scenario_seed = 0, std::string_view name = "lem.cdu");

  void drive(const CduDrive& d);
  void set_rr_flood(bool on) { cfg_.rr_flood_fault = on; }
  void set_stuck(int c, bool stuck) { cfg_.faults.stuck[static_cast<std::size_t>(c)] = stuck; }
  void set_noise_arcsec(int c, double sigma) { cfg_.faults.noise_arcsec[static_cast<std::size_t>(c)] = sigma; }
  const CduOutput& update(const CduInput& in, sim::time_ns t);

  const CduOutput& output() const { return out_; }
  // The counter code (0 .. 2^15-1) the LGC's counter holds after the last update.
  std::int32_t code(int c) const { return codes_[c]; }
  // Commanded angle of counter c in counts (unwrapped), valid while its drive is enabled.
  std::int64_t commanded_counts(int c) const { return cmd_counts_[c]; }

 private:
  void drain(double dt_s);
  void flood(sim::time_ns t);

  CduConfig cfg_;
  sim::Rng rng_;
  CduOutput out_;
  std::array<AngleCounter, kCounters> counters_;
  std::array<std::int32_t, kCounters> codes_{};
  bool started_ = false;
  sim::time_ns t_prev_ = 0;
  bool att_enabled_ = false, rr_enabled_ = false;
  std::array<std::int64_t, kCounters> pending_{};
  std::array<double, kCounters> quota_{};        // drive
  std::array<double, kCounters> track_quota_{};  // maximum count rate
  std::array<std::int64_t, kCounters> cmd_counts_{};
  // q_body_to_sm of the commanded gimbal angles, a pure function of the three commanded counts,
  // which the drive changes only while it drains: recomputed only when one of them changed.
  std::array<std::int64_t, 3> q_cmd_counts_{};
  bool q_cmd_valid_ = false;
  Eigen::Quaterniond q_cmd_body_to_sm_ = Eigen::Quaterniond::Identity();
  std::int64_t flood_done_ = 0;     // flood pulses emitted per RR counter so far
  std::int64_t flood_base_ = 0;     // flood_done_ when the fault last came on
  bool flood_was_on_ = false;
  sim::time_ns flood_t0_ = 0;
};

}  // namespace cdu
