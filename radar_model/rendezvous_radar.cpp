#include "radar_model/rendezvous_radar.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "radar_model/radar_words.hpp"

namespace radar {

namespace {
constexpr double kMr = 1e-3;
constexpr double kDeg = kPi / 180.0;

double quadrature(double frac, double value, double floor) {
  return std::sqrt(frac * frac * value * value + floor * floor);
}

// Bit-for-bit equality (0.0 and -0.0 differ: their sines do).
bool same_bits(const GimbalAngles& a, const GimbalAngles& b) {
  return std::bit_cast<std::uint64_t>(a.shaft_rad) == std::bit_cast<std::uint64_t>(b.shaft_rad) &&
         std::bit_cast<std::uint64_t>(a.trunnion_rad) == std::bit_cast<std::uint64_t>(b.trunnion_rad);
}
}  // namespace

RendezvousRadar::RendezvousRadar(const RrConfig& config, std::uint64_t seed,
                                 std::string_view name)
    : cfg_(config),
      navbase_from_body_(body_from_navbase(config.mount_euler_deg).transpose()),
      rng_(seed, name) {
  // This run's fixed biases (the configured value plus an optional seeded random part); both
  // draws are always taken so the stream does not depend on the configuration.
  const double ws = rng_.normal(), wt = rng_.normal();
  const RrErrorConfig& e = cfg_.errors;
  bias_.shaft_rad = (e.shaft_bias_mr + e.bias_sigma_mr * ws) * kMr;
  bias_.trunnion_rad = (e.trunnion_bias_mr + e.bias_sigma_mr * wt) * kMr;
}

void RendezvousRadar::command(const RrCommand& cmd, sim::time_ns t) {
  if (cmd.mode == RrMode::kSearch && cmd_.mode != RrMode::kSearch) spiral_.reset();
  if (cmd.read_seq != cmd_.read_seq && cmd.read_quantity != RrQuantity::kNone) {
    pending_quantity_ = cmd.read_quantity;
    pending_seq_ = cmd.read_seq;
    pending_due_ns_ = t + sim::from_seconds(cfg_.sample_time_ms * 1e-3);
  }
  if (cmd.antenna_mode != cmd_.antenna_mode) locked_ = false;  // a remode breaks track
  cmd_ = cmd;
}

RendezvousRadar::Geometry RendezvousRadar::geometry(const VehicleState& own,
                                                    const VehicleState& target) const {
  Geometry g;
  const Eigen::Vector3d d = target.r_mci_m - own.r_mci_m;
  g.range_m = d.norm();
  g.range_rate_mps = g.range_m > 0.0 ? d.dot(target.v_mci_mps - own.v_mci_mps) / g.range_m : 0.0;
  g.los_nb = navbase_from_body_ * (own.q_body_to_mci.conjugate() * d);
  g.los = angles_for(g.los_nb, cmd_.antenna_mode);
  g.masked = moon_masks(own.r_mci_m, target.r_mci_m, cfg_.moon_radius_m);
  g.in_coverage = in_coverage(g.los, limits());
  g.in_range = g.range_m <= cfg_.max_range_nm * kNmToM && g.range_m >= cfg_.min_range_ft * kFtToM;
  return g;
}

void RendezvousRadar::slew_toward(const GimbalAngles& target, double dt_s) {
  const double max_step = cfg_.slew_rate_dps * kDeg * dt_s;
  auto step = [&](double from, double to) {
    const double diff = wrap_pi(to - from);
    return wrap_pi(from + std::clamp(diff, -max_step, max_step));
  };
  pointing_.shaft_rad = step(pointing_.shaft_rad, target.shaft_rad);
  pointing_.trunnion_rad = step(pointing_.trunnion_rad, target.trunnion_rad);
}

const Eigen::Vector3d& RendezvousRadar::boresight() {
  if (!boresight_valid_ || !same_bits(pointing_, boresight_pointing_)) {
    boresight_nb_ = boresight_navbase(pointing_);
    boresight_pointing_ = pointing_;
    boresight_valid_ = true;
  }
  return boresight_nb_;
}

RrOutput RendezvousRadar::update(const VehicleState& own, const VehicleState& target) {
  const sim::time_ns t = own.t_ns;
  const double dt = have_last_t_ ? std::max(0.0, sim::to_seconds(t - last_t_)) : 0.0;
  last_t_ = t;
  have_last_t_ = true;

  const Geometry g = geometry(own, target);
  const ChannelFaults angle_faults = faults_at(cfg_.faults, FaultChannel::angles, t);
  const ChannelFaults all_faults = faults_at(cfg_.faults, FaultChannel::all, t);
  const bool lock_fault = all_faults.loss_of_lock;
  const bool trackable = g.in_range && !g.masked && g.in_coverage && !lock_fault;

  // Tracking error runs all the time so its statistics do not depend on the lock history.
  const double sig = cfg_.errors.angle_noise_mr * kMr * angle_faults.noise_factor;
  const double ns = noise_shaft_.step(rng_, sig, cfg_.errors.angle_noise_tau_s, dt);
  const double nt = noise_trunnion_.step(rng_, sig, cfg_.errors.angle_noise_tau_s, dt);

  const bool tracker_on = cmd_.mode == RrMode::kAutoTrack || cmd_.mode == RrMode::kSearch;
  if (!tracker_on) locked_ = false;
  if (locked_ && !trackable) locked_ = false;

  if (locked_) {
    pointing_ = g.los;  // the tracking loop keeps the beam on the transponder
  } else {
    switch (cmd_.mode) {
      case RrMode::kDesignate: slew_toward(cmd_.designate, dt); break;
      case RrMode::kSearch: {
        // The pattern waits for the antenna: it advances only while the antenna is on its point
        // (within a tenth of the beam). Otherwise, after a restart at the centre the antenna
        // slewed back from the 12 deg edge while the spiral ran on, and reached it ~3 deg out:
        // the centre (where a good designation puts the target) was never covered again.
        const double pitch = cfg_.spiral_pitch_deg * kDeg;
        GimbalAngles p = spiral_.at(cmd_.designate, pitch);
        const double tol = 0.1 * cfg_.beam_width_deg * kDeg;
        if (std::abs(wrap_pi(p.shaft_rad - pointing_.shaft_rad)) <= tol &&
            std::abs(wrap_pi(p.trunnion_rad - pointing_.trunnion_rad)) <= tol)
          p = spiral_.advance(cmd_.designate, dt, pitch, cfg_.spiral_sweep_dps * kDeg, cfg_.spiral_max_radius_deg * kDeg);
        slew_toward(p, dt);
        break;
      }
      case RrMode::kOff:
      case RrMode::kAutoTrack: break;  // antenna holds where it is
    }
  }
  // While locked the beam is on the target by construction: no need for the trigonometry.
  const double off_boresight = locked_ ? 0.0 : angle_between(boresight(), g.los_nb);

  if (tracker_on && !locked_) {
    const bool in_beam = off_boresight <= 0.5 * cfg_.beam_width_deg * kDeg;
    if (in_beam && trackable) {
      in_beam_s_ += dt;
      if (in_beam_s_ + 1e-12 >= cfg_.acquisition_time_s) {
        locked_ = true;
        pointing_ = g.los;
      }
    } else {
      in_beam_s_ = 0.0;
    }
  }
  if (!tracker_on || locked_) in_beam_s_ = 0.0;

  RrOutput out;
  RrAntennaState& a = out.antenna;
  a.t_ns = t;
  a.mode = cmd_.mode;
  a.antenna_mode = cmd_.antenna_mode;
  a.locked = locked_;
  a.data_good = locked_ && !all_faults.dropout;
  a.in_coverage = g.in_coverage;
  a.masked = g.masked;
  a.true_los = g.los;
  a.true_range_m = g.range_m;
  a.true_range_rate_mps = g.range_rate_mps;
  a.off_boresight_rad = locked_ ? 0.0 : off_boresight;
  a.angles = pointing_;
  if (locked_) {
    // line_of_sight: the shaft part of a boresight deflection reads 1/cos(trunnion) larger on the
    // shaft angle (the boresight moves cos(trunnion) per radian of shaft).
    const double shaft_gain = cfg_.errors.angle_error_axes == AngleErrorAxes::line_of_sight ? 1.0 / std::cos(pointing_.trunnion_rad) : 1.0;
    a.angles.shaft_rad = wrap_pi(pointing_.shaft_rad + shaft_gain * (bias_.shaft_rad + ns));
    a.angles.trunnion_rad = wrap_pi(pointing_.trunnion_rad + bias_.trunnion_rad + nt);
  }
  if (pending_quantity_ && t >= pending_due_ns_) {
    out.reading = read(g, t);
    pending_quantity_.reset();
  }
  return out;
}

RrReading RendezvousRadar::read(const Geometry& g, sim::time_ns t) {
  const RrErrorConfig& e = cfg_.errors;
  RrReading r;
  r.t_ns = t;
  r.t_sample_ns = t;
  r.read_seq = pending_seq_;
  r.quantity = *pending_quantity_;
  const bool is_range = r.quantity == RrQuantity::kRange;
  const FaultChannel channel = is_range ? FaultChannel::range : FaultChannel::range_rate;
  const ChannelFaults f = faults_at(cfg_.faults, channel, t);

  // Draws are taken for every reading, used or not, to keep the stream configuration-free.
  const double w_range = rng_.normal(), w_rate = rng_.normal(), u_drop = rng_.uniform();
  const double sr_ft = quadrature(e.range_noise_frac, g.range_m * kFtPerM, e.range_noise_floor_ft);
  const double sv_fps = quadrature(e.range_rate_noise_frac, g.range_rate_mps * kFtPerM,
                                   e.range_rate_noise_floor_fps);
  r.range_m = g.range_m + (e.range_bias_ft + sr_ft * f.noise_factor * w_range) * kFtToM;
  r.range_rate_mps = g.range_rate_mps + (e.range_rate_bias_fps + sv_fps * f.noise_factor * w_rate) * kFtToM;

  const bool random_drop = u_drop < cfg_.dropout_probability;
  r.data_good = locked_ && !f.dropout && !random_drop;
  switch (cmd_.range_scale) {
    case RangeScale::kAuto: r.range_scale_high = r.range_m > cfg_.range_switch_nm * kNmToM; break;
    case RangeScale::kLow: r.range_scale_high = false; break;
    case RangeScale::kHigh: r.range_scale_high = true; break;
  }
  if (!r.data_good) {
    r.word = 0;
  } else if (is_range) {
    r.word = rr_range_word(r.range_m, r.range_scale_high);
  } else {
    r.word = rr_range_rate_word(r.range_rate_mps);
  }

  std::optional<RrReading>& last = is_range ? last_range_ : last_rate_;
  if (f.stuck && last) {
    // A stuck channel repeats its last word (and still claims data good).
    RrReading s = *last;
    s.t_ns = r.t_ns;
    s.t_sample_ns = r.t_sample_ns;
    s.read_seq = r.read_seq;
    return s;
  }
  last = r;  // (stuck from the first reading on: this one is what repeats)
  return r;
}

}  // namespace radar
