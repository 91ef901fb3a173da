#include "radar_model/landing_radar.hpp"

#include <cmath>

#include "radar_model/radar_words.hpp"
#include "radar_model/rr_geometry.hpp"

namespace radar {

namespace {
double quadrature(double frac, double value, double floor) {
  return std::sqrt(frac * frac * value * value + floor * floor);
}
FaultChannel channel_of(LrQuantity q) {
  switch (q) {
    case LrQuantity::kVx: return FaultChannel::vx;
    case LrQuantity::kVy: return FaultChannel::vy;
    case LrQuantity::kVz: return FaultChannel::vz;
    default: return FaultChannel::altitude;
  }
}
}  // namespace

LandingRadar::LandingRadar(const LrConfig& config, std::uint64_t seed, std::string_view name)
    : LandingRadar(config, Terrain::load_shared(config.terrain_file, config.site.radius_m), seed, name) {}

LandingRadar::LandingRadar(const LrConfig& config, std::shared_ptr<const Terrain> terrain, std::uint64_t seed,
                           std::string_view name)
    : cfg_(config),
      terrain_(std::move(terrain)),
      site_(config.site, config.moon),
      body_from_nb_(body_from_navbase(config.mount_euler_deg)),
      geom_{lr_beam_geometry(1, config.velocity_beam_cone_deg), lr_beam_geometry(2, config.velocity_beam_cone_deg)},
      rng_(seed, name) {}

void LandingRadar::command(const LrCommand& cmd, sim::time_ns t) {
  if (cmd.read_seq != cmd_.read_seq && cmd.read_quantity != LrQuantity::kNone) {
    pending_ = cmd.read_quantity;
    pending_seq_ = cmd.read_seq;
    pending_due_ns_ = t + sim::from_seconds(cfg_.sample_time_ms * 1e-3);
  }
  cmd_ = cmd;
}

LrBeams LandingRadar::beams(const VehicleState& own) const {
  LrBeams b;
  const LrBeamGeometry& g = geometry();
  const sim::time_ns t = own.t_ns;
  const Eigen::Matrix3d enu_from_nb = site_.enu_from_mci(t) * own.q_body_to_mci.toRotationMatrix() * body_from_nb_;
  b.origin_enu = site_.point_to_enu(own.r_mci_m, t);
  const Eigen::Vector3d v_enu = site_.surface_relative_velocity_enu(own.r_mci_m, own.v_mci_mps, t);
  const double alt_max = cfg_.altitude_max_range_ft * kFtToM;
  const double vel_max = cfg_.velocity_max_range_ft * kFtToM;
  b.velocity_in_range = true;
  Eigen::Vector3d doppler;
  for (int i = 0; i < 4; ++i) {
    b.beams_enu[i] = (enu_from_nb * g.beams_nb[i]).normalized();
    b.hits[i] = terrain_->cast(b.origin_enu, b.beams_enu[i], i == 3 ? alt_max : vel_max);
    if (i < 3) {
      doppler[i] = v_enu.dot(b.beams_enu[i]);
      b.doppler_mps[i] = doppler[i];
      b.velocity_in_range = b.velocity_in_range && b.hits[i].hit;
    }
  }
  b.altitude_in_range = b.hits[3].hit;
  b.v_antenna_mps = g.velocity_from_doppler * doppler;
  return b;
}

LrOutput LandingRadar::update(const VehicleState& own) {
  LrOutput out;
  if (pending_ && own.t_ns >= pending_due_ns_) {
    out.reading = read(beams(own), own.t_ns);
    pending_.reset();
  }
  return out;
}

LrReading LandingRadar::read(const LrBeams& b, sim::time_ns t) {
  const LrNoiseConfig& e = cfg_.noise;
  LrReading r;
  r.t_ns = r.t_sample_ns = t;
  r.read_seq = pending_seq_;
  r.quantity = *pending_;
  r.antenna_position = cmd_.antenna_position;
  const ChannelFaults f = faults_at(cfg_.faults, channel_of(r.quantity), t);
  const bool lock_fault = faults_at(cfg_.faults, FaultChannel::all, t).loss_of_lock;

  // Fixed draw pattern per reading: altitude, three beams, dropout.
  const double w_alt = rng_.normal();
  const double w_b[3] = {rng_.normal(), rng_.normal(), rng_.normal()};
  const double u_drop = rng_.uniform();
  const bool drop = u_drop < cfg_.dropout_probability || f.dropout || lock_fault || !cmd_.power_on;
  r.range_data_good = b.altitude_in_range && !drop;
  r.velocity_data_good = b.velocity_in_range && !drop;

  const int q = static_cast<int>(r.quantity);
  if (r.quantity == LrQuantity::kAltitude) {
    const double slant_ft = b.hits[3].range_m * kFtPerM;
    const double sigma_ft = quadrature(e.altitude_noise_frac, slant_ft, e.altitude_noise_floor_ft) * f.noise_factor;
    r.value = (slant_ft + sigma_ft * w_alt) * kFtToM;
    r.altitude_scale_high = r.value * kFtPerM > cfg_.altitude_scale_switch_ft;
    r.word = r.range_data_good ? lr_altitude_word(r.value, r.altitude_scale_high) : 0;
  } else {
    Eigen::Vector3d d;
    for (int i = 0; i < 3; ++i) {
      const double sigma_fps =
          quadrature(e.velocity_noise_frac, b.doppler_mps[i] * kFtPerM, e.velocity_noise_floor_fps) * f.noise_factor;
      d[i] = b.doppler_mps[i] + sigma_fps * w_b[i] * kFtToM;
    }
    const int axis = q - static_cast<int>(LrQuantity::kVx);
    r.value = (geometry().velocity_from_doppler * d)[axis];
    r.word = r.velocity_data_good ? lr_velocity_word(r.value, axis) : 0;
  }
  std::optional<LrReading>& last = last_[static_cast<std::size_t>(q)];
  if (f.stuck && last) {
    LrReading s = *last;
    s.t_ns = r.t_ns;
    s.t_sample_ns = r.t_sample_ns;
    s.read_seq = r.read_seq;
    return s;
  }
  last = r;
  return r;
}

}  // namespace radar
