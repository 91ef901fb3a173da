#pragma once
// Landing radar: three Doppler velocity beams and one altimeter beam, ray cast against the
// terrain at the landing site (radar_model/terrain.hpp), read by the LGC one quantity at a time.
// The beams are cast only when a reading is due (or when beams() is called), so an idle radar
// costs nothing per frame. The antenna sits at the vehicle's centre of mass; switching antenna
// position is immediate (our simplification). Doppler speeds are the LM's velocity relative to
// the rotating Moon along each beam; the terrain is fixed to the Moon.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "radar_model/lr_config.hpp"
#include "radar_model/lr_geometry.hpp"
#include "radar_model/terrain.hpp"
#include "radar_model/vehicle_state.hpp"
#include "sim/core/random.hpp"

namespace radar {

enum class LrQuantity : std::int8_t { kNone = 0, kAltitude = 1, kVx = 2, kVy = 3, kVz = 4 };

struct LrCommand {
  bool power_on = true;
  int antenna_position = 1;  // 1 descent, 2 hover
  LrQuantity read_quantity = LrQuantity::kAltitude;
  std::int32_t read_seq = 0;
};

// Truth along the four beams at one instant.
struct LrBeams {
  std::array<TerrainHit, 4> hits;               // 0..2 velocity beams, 3 altimeter
  std::array<Eigen::Vector3d, 4> beams_enu;     // unit directions, site ENU
  Eigen::Vector3d origin_enu = Eigen::Vector3d::Zero();
  std::array<double, 3> doppler_mps{};          // velocity along each velocity beam
  Eigen::Vector3d v_antenna_mps = Eigen::Vector3d::Zero();  // VX, VY, VZ truth
  bool altitude_in_range = false;
  bool velocity_in_range = false;
};

struct LrReading {
  sim::time_ns t_ns = 0;
  sim::time_ns t_sample_ns = 0;
  std::int32_t read_seq = 0;
  LrQuantity quantity = LrQuantity::kAltitude;
  std::int32_t word = 0;
  bool altitude_scale_high = false;
  bool range_data_good = false;
  bool velocity_data_good = false;
  int antenna_position = 1;
  double value = 0.0;  // measured slant range [m] or velocity [m/s], before quantization
};

struct LrOutput {
  std::optional<LrReading> reading;
};

class LandingRadar {
 public:
  // Loads config.terrain_file (MeshError on a bad file).
  LandingRadar(const LrConfig& config, std::uint64_t scenario_seed, std::string_view name = "lem.lr");
  LandingRadar(const LrConfig& config, std::shared_ptr<const Terrain> terrain, std::uint64_t scenario_seed,
               std::string_view name = "lem.lr");

  void command(const LrCommand& cmd, sim::time_ns t);
  LrOutput update(const VehicleState& own);
  // Casts the four beams for this state (the per-reading cost measured by the benchmark).
  LrBeams beams(const VehicleState& own) const;

  const LrConfig& config() const { return cfg_; }
  const SiteFrame& site() const { return site_; }
  const Terrain& terrain() const { return *terrain_; }
  const LrBeamGeometry& geometry() const { return geom_[cmd_.antenna_position == 1 ? 0 : 1]; }

 private:
  LrReading read(const LrBeams& b, sim::time_ns t);

  LrConfig cfg_;
  std::shared_ptr<const Terrain> terrain_;
  SiteFrame site_;
  Eigen::Matrix3d body_from_nb_;
  std::array<LrBeamGeometry, 2> geom_;
  sim::Rng rng_;
  LrCommand cmd_;
  std::optional<LrQuantity> pending_;
  std::int32_t pending_seq_ = 0;
  sim::time_ns pending_due_ns_ = 0;
  std::array<std::optional<LrReading>, 5> last_;  // by quantity, for stuck channels
};

}  // namespace radar
