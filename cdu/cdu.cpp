#include "cdu/cdu.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace cdu {

namespace {
// Centre of count `c` as an angle: the commanded angle of a counter value.
double counts_to_rad(std::int64_t c) { return (static_cast<double>(c) + 0.5) * (kTwoPi / kCountsPerRev); }
}  // namespace

Cdu::Cdu(const CduConfig& cfg, std::uint64_t scenario_seed, std::string_view name)
    : cfg_(cfg), rng_(scenario_seed, name) {}

void Cdu::drive(const CduDrive& d) {
  if (d.attitude_enabled && !att_enabled_)
    for (int c = kCdux; c <= kCduz; ++c) cmd_counts_[c] = code_delta(0, codes_[c]);
  if (d.rr_enabled && !rr_enabled_)
    for (int c = kOptx; c <= kOpty; ++c) cmd_counts_[c] = code_delta(0, codes_[c]);
  att_enabled_ = d.attitude_enabled;
  rr_enabled_ = d.rr_enabled;
  for (int c = kCdux; c <= kCduz; ++c) pending_[c] = att_enabled_ ? pending_[c] + d.attitude_error_counts[c] : 0;
  for (int c = kOptx; c <= kOpty; ++c) pending_[c] = rr_enabled_ ? pending_[c] + d.rr_error_counts[c - kOptx] : 0;
}

void Cdu::drain(double dt_s) {
  for (int c = 0; c < kCounters; ++c) {
    if (pending_[c] == 0) {
      quota_[c] = 0.0;
      continue;
    }
    quota_[c] += cfg_.drive_rate_pps * dt_s;
    // +1e-9: rate * dt such as 3200 * 0.01 may round to 31.999...
    const auto allowed = static_cast<std::int64_t>(std::floor(quota_[c] + 1e-9));
    const std::int64_t n = std::min<std::int64_t>(allowed, std::llabs(pending_[c]));
    const std::int64_t s = pending_[c] > 0 ? n : -n;
    quota_[c] -= static_cast<double>(n);
    pending_[c] -= s;
    cmd_counts_[c] += s;
  }
}

// Flood pulse k (k = 0, 1, 2, ... since the fault first came on) is +1 for even k, -1 for odd k,
// on each RR counter; pulses up to time t: floor(rate * (t - t0)) after the fault comes on.
void Cdu::flood(sim::time_ns t) {
  const sim::time_ns start = sim::from_seconds(cfg_.rr_flood_start_s);
  const bool on = cfg_.rr_flood_fault && t > start;
  out_.rr_flood_active = on;
  if (!on) {
    flood_was_on_ = false;
    return;
  }
  if (!flood_was_on_) {
    flood_was_on_ = true;
    flood_t0_ = std::max(t_prev_, start);
    flood_base_ = flood_done_;
  }
  const auto n = flood_base_ + static_cast<std::int64_t>(
                                   std::floor(cfg_.rr_flood_rate_pps * sim::to_seconds(t - flood_t0_)));
  const std::int64_t plus = (n + 1) / 2 - (flood_done_ + 1) / 2;  // even indices in [done, n)
  const std::int64_t minus = n / 2 - flood_done_ / 2;             // odd indices
  flood_done_ = n;
  for (int c = kOptx; c <= kOpty; ++c) {
    out_.plus[c] += static_cast<std::int32_t>(plus);
    out_.minus[c] += static_cast<std::int32_t>(minus);
  }
}

const CduOutput& Cdu::update(const CduInput& in, sim::time_ns t) {
  const double dt_s = started_ ? sim::to_seconds(t - t_prev_) : 0.0;
  if (!started_) t_prev_ = t;
  started_ = true;

  const double angle[kCounters] = {in.gimbals.outer_rad, in.gimbals.inner_rad, in.gimbals.middle_rad, in.rr_shaft_rad,
                                   in.rr_trunnion_rad};
  constexpr double kArcsecToRad = 3.14159265358979323846 / (180.0 * 3600.0);
  for (int c = 0; c < kCounters; ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (cfg_.faults.stuck[k]) {  // frozen: the counter keeps its code and emits nothing
      out_.plus[c] = 0;
      out_.minus[c] = 0;
      continue;
    }
    const double noise = cfg_.faults.noise_arcsec[k] > 0.0 ? cfg_.faults.noise_arcsec[k] * kArcsecToRad * rng_.normal() : 0.0;
    // Maximum count rate: while a counter is held at the limit the fraction of a count left
    // over carries to the next frame (so 5,547/s is 5,547/s, not 55 per frame); a counter that
    // keeps up banks nothing.
    std::int64_t max_counts = -1;
    if (cfg_.max_count_rate_pps > 0.0) {
      track_quota_[k] += cfg_.max_count_rate_pps * dt_s;
      max_counts = static_cast<std::int64_t>(std::floor(track_quota_[k] + 1e-9));
    }
    const std::int32_t d = counters_[c].update(angle[c] + noise, max_counts);
    if (max_counts >= 0) {
      const std::int64_t n = std::abs(d);
      track_quota_[k] = n < max_counts ? 0.0 : std::max(0.0, track_quota_[k] - static_cast<double>(n));
    }
    codes_[c] = counters_[c].code();
    out_.plus[c] = d > 0 ? d : 0;
    out_.minus[c] = d < 0 ? -d : 0;
  }
  flood(t);

  drain(dt_s);
  out_.attitude_cmd_valid = att_enabled_;
  if (att_enabled_) {
    const std::array<std::int64_t, 3> counts{cmd_counts_[kCdux], cmd_counts_[kCduy], cmd_counts_[kCduz]};
    if (!q_cmd_valid_ || counts != q_cmd_counts_) {
      imu::GimbalAngles g;
      g.outer_rad = counts_to_rad(counts[0]);
      g.inner_rad = counts_to_rad(counts[1]);
      g.middle_rad = counts_to_rad(counts[2]);
      q_cmd_body_to_sm_ = imu::q_body_to_sm_from_gimbals(g);
      q_cmd_counts_ = counts;
      q_cmd_valid_ = true;
    }
    out_.q_cmd_body_to_mci = (in.q_sm_to_mci * q_cmd_body_to_sm_).normalized();
  }
  out_.rr_designate_valid = rr_enabled_;
  if (rr_enabled_) {
    out_.rr_shaft_cmd_rad = imu::wrap_pi(counts_to_rad(cmd_counts_[kOptx]));
    out_.rr_trunnion_cmd_rad = imu::wrap_pi(counts_to_rad(cmd_counts_[kOpty]));
  }
  t_prev_ = t;
  out_.t_ns = t;
  return out_;
}

}  // namespace cdu
