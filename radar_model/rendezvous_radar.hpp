#pragma once
// Rendezvous radar and transponder: range, range rate and the gimbal angles of the line of
// sight from the radar's vehicle ("own") to the other vehicle's transponder ("target"), with
// R-446's error levels, beam-limited lock-on, designate / auto-track / spiral search, gimbal
// coverage, lunar masking and the LGC's radar words delivered on request.
//
// One instance per radar: the LM radar tracking the CSM, and (R-446 5.3.1, 9.2.3) the CSM radar
// tracking the LEM, which is this same class with RrConfig::csm_default()'s mount and errors.
// The antenna is modelled at the vehicle's centre of mass and light time is ignored (at 400 nm
// the transponder moves ~4 m in the 2.5 ms signal time, far below the 0.33% range error).
#include <cstdint>
#include <optional>
#include <string_view>

#include "radar_model/gauss_markov.hpp"
#include "radar_model/rr_config.hpp"
#include "radar_model/rr_geometry.hpp"
#include "radar_model/rr_spiral.hpp"
#include "radar_model/vehicle_state.hpp"
#include "sim/core/random.hpp"

namespace radar {

enum class RrMode : std::int8_t { kOff = 0, kDesignate = 1, kAutoTrack = 2, kSearch = 3 };
enum class RrQuantity : std::int8_t { kNone = 0, kRange = 1, kRangeRate = 2 };
enum class RangeScale : std::int8_t { kAuto = 0, kLow = 1, kHigh = 2 };

struct RrCommand {
  RrMode mode = RrMode::kOff;
  int antenna_mode = 1;  // 1 or 2 (rr_config.hpp)
  GimbalAngles designate;
  RangeScale range_scale = RangeScale::kAuto;
  RrQuantity read_quantity = RrQuantity::kRange;
  std::int32_t read_seq = 0;  // a new value requests one reading
};

struct RrAntennaState {
  sim::time_ns t_ns = 0;
  GimbalAngles angles;       // what the gimbal resolvers read (bias + tracking error when locked)
  RrMode mode = RrMode::kOff;
  int antenna_mode = 1;
  bool locked = false;
  bool data_good = false;
  bool in_coverage = false;  // the line of sight is inside this mode's gimbal limits
  bool masked = false;
  GimbalAngles true_los;     // truth: line-of-sight angles in antenna_mode
  double true_range_m = 0.0;
  double true_range_rate_mps = 0.0;
  double off_boresight_rad = 0.0;  // truth: mechanical boresight to line of sight
};

struct RrReading {
  sim::time_ns t_ns = 0;         // delivery time
  sim::time_ns t_sample_ns = 0;  // truth time of the measurement
  std::int32_t read_seq = 0;
  RrQuantity quantity = RrQuantity::kRange;
  std::int32_t word = 0;
  bool range_scale_high = false;
  bool data_good = false;
  double range_m = 0.0;          // measured (with errors), before quantization
  double range_rate_mps = 0.0;   // measured (with errors), before quantization
};

struct RrOutput {
  RrAntennaState antenna;
  std::optional<RrReading> reading;
};

class RendezvousRadar {
 public:
  RendezvousRadar(const RrConfig& config, std::uint64_t scenario_seed,
                  std::string_view model_name = "lem.rr");

  // Latches a command. A read_seq different from the last one requests a reading at t.
  void command(const RrCommand& cmd, sim::time_ns t);
  // Advances the radar to own.t_ns (both states belong to that instant). Of `target` only the
  // position and velocity are used (the transponder's attitude does not matter).
  RrOutput update(const VehicleState& own, const VehicleState& target);

  const RrConfig& config() const { return cfg_; }
  const GimbalAngles& pointing() const { return pointing_; }  // mechanical, no errors
  GimbalAngles bias() const { return bias_; }                  // this run's fixed bias [rad]
  bool locked() const { return locked_; }
  // Sets the mechanical pointing (test and initial-condition hook; e.g. already tracking at
  // launch, R-446 7.4).
  void set_pointing(const GimbalAngles& g) { pointing_ = g; }

 private:
  struct Geometry {
    Eigen::Vector3d los_nb;
    double range_m, range_rate_mps;
    GimbalAngles los;
    bool masked, in_coverage, in_range;
  };
  Geometry geometry(const VehicleState& own, const VehicleState& target) const;
  const GimbalLimits& limits() const { return cmd_.antenna_mode == 2 ? cfg_.mode2 : cfg_.mode1; }
  void slew_toward(const GimbalAngles& target, double dt_s);
  const Eigen::Vector3d& boresight();
  RrReading read(const Geometry& g, sim::time_ns t);

  RrConfig cfg_;
  Eigen::Matrix3d navbase_from_body_;
  sim::Rng rng_;
  RrCommand cmd_;
  GimbalAngles pointing_;
  // boresight_navbase(pointing_) for the pointing it was last taken at: an antenna that holds
  // its position (off, or auto-track waiting for lock) costs no sin/cos per frame.
  GimbalAngles boresight_pointing_;
  Eigen::Vector3d boresight_nb_ = Eigen::Vector3d::Zero();
  bool boresight_valid_ = false;
  GimbalAngles bias_;
  GaussMarkov noise_shaft_, noise_trunnion_;
  SpiralSearch spiral_;
  bool locked_ = false;
  double in_beam_s_ = 0.0;
  sim::time_ns last_t_ = 0;
  bool have_last_t_ = false;
  std::optional<RrQuantity> pending_quantity_;
  std::int32_t pending_seq_ = 0;
  sim::time_ns pending_due_ns_ = 0;
  std::optional<RrReading> last_range_, last_rate_;  // for stuck channels
};

}  // namespace radar
