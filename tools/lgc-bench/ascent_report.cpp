#include "tools/lgc-bench/ascent_report.hpp"
#include "tools/lgc-bench/downlink_nav.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {
namespace {

using Eigen::Vector3d;
using sim::units::m_to_ft;
constexpr double kDeg = std::numbers::pi / 180.0;

Vector3d r_of(const lgcb::truth_state_t& m) { return {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]}; }
Vector3d v_of(const lgcb::truth_state_t& m) { return {m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]}; }

}  // namespace

void AscentReport::on_lem(const lgcb::truth_state_t& m) {
  if (!judge_.enabled) return;
  // A truth message is the state at the end of its frame; the engine state is the frame's
  // command. Ignition is at the start of the first frame that burns (the previous message's time),
  // cutoff at the end of the last (the Waitlist task's centisecond).
  if (m.ascent_engine_on) {
    if (!ignition_) {
      ignition_ = previous_ ? *previous_ : m;
      mass_ignition_kg_ = ignition_->mass_kg;
    }
    last_on_ = m;
  } else if (ignition_ && !injection_) {
    injection_ = m;  // the first truth after the engine went off
  }
  previous_ = m;
  TruthAt& p = past_[static_cast<std::size_t>(m.frame) % kPast];
  p.t_ns = m.t_ns;
  p.r = {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]};
  p.v = {m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]};
  if (judge_.t_arrival_s > 0 && !lem_arrival_ && m.t_ns >= sim::from_seconds(judge_.t_arrival_s)) lem_arrival_ = m;
}

void AscentReport::on_csm(const lgcb::truth_state_t& m) {
  if (judge_.enabled && judge_.t_arrival_s > 0 && !csm_arrival_ && m.t_ns >= sim::from_seconds(judge_.t_arrival_s))
    csm_arrival_ = m;
}

void AscentReport::on_downlink(const lgcb::lgc_downlink_t& d) {
  if (!judge_.enabled || !ignition_) return;
  if (injection_ && !nav_error_) navigation_error(d);
  if (injection_) return;
  duty_sum_ += d.duty_average;
  duty_max_ = std::max(duty_max_, d.duty_average);
  ++duty_n_;
}

void AscentReport::navigation_error(const lgcb::lgc_downlink_t& d) {
  const DownlinkNav nav = downlink_nav(d);
  const double piptime_s = nav.piptime_s;
  const auto& rn = nav.rn_m;
  const auto& vn = nav.vn_mps;
  if (!nav.complete || piptime_s * 1e9 <= static_cast<double>(injection_->t_ns)) return;  // a reading after cutoff
  const std::int64_t t_nav = sim::from_seconds(piptime_s);
  for (const TruthAt& p : past_) {
    if (p.t_ns != t_nav) continue;
    const Vector3d r(p.r[0], p.r[1], p.r[2]), v(p.v[0], p.v[1], p.v[2]);
    const Vector3d n(judge_.n_plane[0], judge_.n_plane[1], judge_.n_plane[2]);
    const Vector3d up = r.normalized(), track = n, range = n.cross(up).normalized();
    const Vector3d dr = Vector3d(rn[0], rn[1], rn[2]) - r, dv = Vector3d(vn[0], vn[1], vn[2]) - v;
    nav_error_ = std::array<double, 6>{dr.dot(range), dr.dot(up), dr.dot(track), dv.dot(range), dv.dot(up), dv.dot(track)};
    return;
  }
}

nlohmann::ordered_json AscentReport::json() const {
  nlohmann::ordered_json j;
  if (!ignition_) {
    j["ignited"] = false;
    return j;
  }
  j["ignited"] = true;
  j["ignition_t_s"] = sim::to_seconds(ignition_->t_ns);
  j["cut_off"] = injection_.has_value();
  if (duty_n_ > 0) {
    j["lgc_duty_mean_during_burn"] = duty_sum_ / duty_n_;
    j["lgc_duty_max_during_burn"] = duty_max_;
  }
  if (!injection_) return j;
  const lgcb::truth_state_t& s = *injection_;
  const double mu = moon_.mu_m3ps2;
  const Vector3d r = r_of(s), v = v_of(s);
  const Vector3d h = r.cross(v);
  const Vector3d e = v.cross(h) / mu - r.normalized();
  const double p = h.squaredNorm() / mu;
  const double r_peri = p / (1 + e.norm());
  const double a = 1.0 / (2.0 / r.norm() - v.squaredNorm() / mu);
  j["burn_s"] = sim::to_seconds(last_on_->t_ns - ignition_->t_ns);
  j["cutoff_t_s"] = sim::to_seconds(last_on_->t_ns);
  j["injection_velocity_fps"] = m_to_ft(v.norm());
  j["injection_flight_path_deg"] = std::asin(v.dot(r.normalized()) / v.norm()) / kDeg;
  j["injection_altitude_ft"] = m_to_ft(r.norm() - moon_.radius_m);
  j["perilune_altitude_ft"] = m_to_ft(r_peri - moon_.radius_m);
  j["apolune_altitude_ft"] = m_to_ft(2 * a - r_peri - moon_.radius_m);
  // Delta V spent and lost: the rocket equation's ideal velocity from the mass used (R-446 Fig. 6.15).
  j["mass_used_lb"] = sim::units::kg_to_lb(mass_ignition_kg_ - s.mass_kg);
  const Vector3d n(judge_.n_plane[0], judge_.n_plane[1], judge_.n_plane[2]);
  const Vector3d aim(judge_.r_aim_mci_m[0], judge_.r_aim_mci_m[1], judge_.r_aim_mci_m[2]);
  if (aim.norm() > 0) {
    // Perilune before the aim point if the conic passes true anomaly 360 deg within the transfer.
    double f = std::atan2(h.normalized().dot(e.cross(r)), e.dot(r)) / kDeg;
    if (f < 0) f += 360;
    double transfer = std::acos(std::clamp(r.normalized().dot(aim.normalized()), -1.0, 1.0)) / kDeg;
    if (r.cross(aim).dot(n) < 0) transfer = 360 - transfer;
    j["perilune_before_aim_point"] = (360.0 - f) < transfer;
  }
  if (nav_error_) {
    const auto& e = *nav_error_;
    j["nav_error_at_injection"] = {{"range_ft", m_to_ft(e[0])},      {"altitude_ft", m_to_ft(e[1])},
                                   {"track_ft", m_to_ft(e[2])},      {"range_rate_fps", m_to_ft(e[3])},
                                   {"altitude_rate_fps", m_to_ft(e[4])}, {"track_rate_fps", m_to_ft(e[5])}};
  }
  if (lem_arrival_ && csm_arrival_) {
    j["arrival_t_s"] = sim::to_seconds(lem_arrival_->t_ns);
    j["delta_v2_fps"] = m_to_ft((v_of(*csm_arrival_) - v_of(*lem_arrival_)).norm());
    j["miss_at_arrival_ft"] = m_to_ft((r_of(*csm_arrival_) - r_of(*lem_arrival_)).norm());
  }
  return j;
}

}  // namespace bench
