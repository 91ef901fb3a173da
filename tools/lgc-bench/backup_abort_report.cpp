#include "tools/lgc-bench/backup_abort_report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "sim/backup_gn/backup_gn.hpp"
#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {

namespace {

using Eigen::Vector3d;
using sim::units::m_to_ft;

constexpr double kPi = std::numbers::pi;
Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
double m_to_nm(double m) { return m / sim::units::kNmToM; }
double deg(double rad) { return rad * 180.0 / kPi; }

// Perilune and apolune radii of the two-body conic through (r, v).
std::array<double, 2> apsides_m(const Vector3d& r, const Vector3d& v, double mu) {
  const double rm = r.norm(), v2 = v.squaredNorm();
  const double a = 1.0 / (2.0 / rm - v2 / mu);
  const double e = (((v2 - mu / rm) * r - r.dot(v) * v) / mu).norm();
  return {a * (1.0 - e), a * (1.0 + e)};
}

// The central angle from a to b about n, in the sense of the motion, in [0, 2 pi).
double prograde_angle(const Vector3d& a, const Vector3d& b, const Vector3d& n) {
  const double th = std::atan2(a.cross(b).dot(n), a.dot(b));
  return th < 0.0 ? th + 2.0 * kPi : th;
}

double value_of(const lgcb::lgc_downlink_t& m, const std::string& name) {
  for (int i = 0; i < m.n_values; ++i)
    if (m.names[static_cast<std::size_t>(i)] == name) return m.values[static_cast<std::size_t>(i)];
  return NAN;
}

}  // namespace

BackupAbortReport::State BackupAbortReport::state_of(const lgcb::truth_state_t& m) {
  State s;
  s.t_s = sim::to_seconds(m.t_ns);
  for (std::size_t i = 0; i < 3; ++i) {
    s.r_m[i] = m.r_mci_m[i];
    s.v_mps[i] = m.v_mci_mps[i];
    s.dv_sensed_mps[i] = m.dv_sensed_mci_mps[i];
  }
  return s;
}

// Between two frames (10 ms): the chord, linear in r and v (1e-5 m off the arc).
BackupAbortReport::State BackupAbortReport::between(const State& a, const State& b, double t_s) {
  State s = a;
  const double span = b.t_s - a.t_s, w = span > 0.0 ? (t_s - a.t_s) / span : 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    s.r_m[i] += w * (b.r_m[i] - a.r_m[i]);
    s.v_mps[i] += w * (b.v_mps[i] - a.v_mps[i]);
  }
  s.t_s = t_s;
  return s;
}

double BackupAbortReport::t1_s() const { return pad_list_ ? value_of(*pad_list_, "BGTIG") : NAN; }
double BackupAbortReport::t_arrival_s() const { return pad_list_ ? value_of(*pad_list_, "BGTARR") : NAN; }

void BackupAbortReport::on_cmc_downlink(const lgcb::lgc_downlink_t& m) {
  if (!judge_.enabled) return;
  const double flag = value_of(m, "BGFLAG");
  if (std::isfinite(flag)) cmc_flag_ = flag;
  if (pad_list_ || !std::isfinite(flag) || (static_cast<int>(flag) & 4) == 0) return;
  pad_list_ = m;
  pad_shown_s_ = sim::to_seconds(m.t_ns);
}

void BackupAbortReport::on_voice_pad(const lgcb::voice_pad_t& m) {
  if (!judge_.enabled) return;
  // The back-up G&N's own check, on the same pad at the same time (sim/backup_gn refuse_pad).
  const std::string why = sim::backup_gn::refuse_pad(m, sim::to_seconds(m.t_ns), judge_.pad, last_seq_, burn_started_);
  if (!why.empty()) {
    ++refused_count_;
    refused_ = why;
    return;
  }
  last_seq_ = m.seq;
  voice_ = m;
}

void BackupAbortReport::on_lem(const lgcb::truth_state_t& m) {
  if (!judge_.enabled || m.phase != 1) return;
  const State s = state_of(m);
  if (!injection_) injection_ = s;
  lem_prev_ = lem_now_;
  lem_now_ = s;
  const double t1 = t1_s();
  if (!lem_t1_ && std::isfinite(t1) && s.t_s >= t1) lem_t1_ = between(lem_prev_.value_or(s), s, t1);
  const bool on = m.ascent_engine_on || m.thrust_n > 0.0;
  if (on && !burning_ && !after_burn_) {
    burning_ = burn_started_ = true;
    before_burn_ = lem_prev_.value_or(s);
  } else if (!on && burning_) {
    burning_ = false;
    after_burn_ = s;
  }
}

// The CSM's truth comes after the LEM's in each frame: the two are compared here.
void BackupAbortReport::on_csm(const lgcb::truth_state_t& m) {
  if (!judge_.enabled) return;
  const State c = state_of(m);
  const std::optional<State> c_prev = csm_prev_;
  csm_prev_ = c;
  if (!lem_now_ || std::abs(lem_now_->t_s - c.t_s) > 1e-9 || !after_burn_) return;
  const double ta = t_arrival_s();
  if (!std::isfinite(ta)) return;
  const double d = (vec(lem_now_->r_m) - vec(c.r_m)).norm();
  if (closest_m_ < 0.0 || d < closest_m_) {
    closest_m_ = d;
    t_closest_s_ = c.t_s;
  }
  if (!lem_ta_ && c.t_s >= ta && lem_prev_ && c_prev) {
    lem_ta_ = between(*lem_prev_, *lem_now_, ta);
    csm_ta_ = between(*c_prev, c, ta);
  }
  if (c.t_s >= ta + judge_.stop_after_arrival_s) done_ = true;
}

nlohmann::ordered_json BackupAbortReport::json() const {
  nlohmann::ordered_json j;
  const double mu = moon_.mu_m3ps2, R = moon_.radius_m;
  const Vector3d r0 = vec(injection_->r_m), v0 = vec(injection_->v_mps);
  const auto a1 = apsides_m(r0, v0, mu);
  j["H_P1_nm"] = m_to_nm(a1[0] - R);
  j["H_A1_nm"] = m_to_nm(a1[1] - R);
  // The CMC's pad, as its downlink showed it (its words in R-446 units).
  j["cmc_flag"] = cmc_flag_;
  if (!pad_list_) {
    j["pad_ready"] = false;
    return j;
  }
  const auto& p = *pad_list_;
  j["pad_ready"] = true;
  j["cmc_pad_shown_s"] = pad_shown_s_;
  j["cmc_t_nav_s"] = value_of(p, "BGTNAV");
  j["cmc_trials"] = value_of(p, "BGTRIAL");
  j["cmc_sigma_pos_ft"] = value_of(p, "BGSIGP");
  j["cmc_sigma_vel_fps"] = value_of(p, "BGSIGV");
  j["cmc_r1_mci_ft"] = {value_of(p, "BGR1.x"), value_of(p, "BGR1.y"), value_of(p, "BGR1.z")};
  j["cmc_v1_mci_fps"] = {value_of(p, "BGV1.x"), value_of(p, "BGV1.y"), value_of(p, "BGV1.z")};
  j["cmc_t1_s"] = value_of(p, "BGTIG");
  j["cmc_dv1_mci_fps"] = {value_of(p, "BGDELV.x"), value_of(p, "BGDELV.y"), value_of(p, "BGDELV.z")};
  j["cmc_dv1_fps"] = value_of(p, "BGDV1");
  j["cmc_t_arrival_s"] = value_of(p, "BGTARR");
  j["cmc_t_a_s"] = value_of(p, "BGTARR") - value_of(p, "BGTIG");
  j["cmc_phi_2_deg"] = value_of(p, "BGPHI2");
  j["cmc_dv2_fps"] = value_of(p, "BGDV2");
  j["cmc_dvt_fps"] = value_of(p, "BGDVT");
  j["pads_refused"] = refused_count_;
  if (!refused_.empty()) j["pad_refused_reason"] = refused_;
  if (voice_) {
    j["pad_read_s"] = sim::to_seconds(voice_->t_ns);
    j["pad_seq"] = voice_->seq;
  }
  if (lem_t1_) {
    const Vector3d r1 = vec(lem_t1_->r_m);
    j["phi_1_deg"] = deg(prograde_angle(r0, r1, r0.cross(v0).normalized()));
  }
  if (!before_burn_ || !after_burn_) {
    j["dv1_applied"] = false;
    return j;
  }
  j["dv1_applied"] = true;
  const Vector3d dv = vec(after_burn_->dv_sensed_mps) - vec(before_burn_->dv_sensed_mps);
  j["dv1_sensed_fps"] = m_to_ft(dv.norm());
  const Vector3d pad_dv(value_of(p, "BGDELV.x"), value_of(p, "BGDELV.y"), value_of(p, "BGDELV.z"));
  j["dv1_off_pad_deg"] = deg(std::acos(std::clamp(dv.normalized().dot(pad_dv.normalized()), -1.0, 1.0)));
  j["burn_frames_from_s"] = before_burn_->t_s;
  j["burn_frames_to_s"] = after_burn_->t_s;
  const auto a2 = apsides_m(vec(after_burn_->r_m), vec(after_burn_->v_mps), mu);
  j["H_P2_nm"] = m_to_nm(a2[0] - R);
  j["H_A2_nm"] = m_to_nm(a2[1] - R);
  if (!lem_ta_ || !csm_ta_) {
    j["arrived"] = false;
    return j;
  }
  j["arrived"] = true;
  // At the CMC's t_A: the truth LEM against the truth CSM.
  const Vector3d rl = vec(lem_ta_->r_m), rc = vec(csm_ta_->r_m);
  j["miss_at_t_a_nm"] = m_to_nm((rl - rc).norm());
  const double dv2 = m_to_ft((vec(csm_ta_->v_mps) - vec(lem_ta_->v_mps)).norm());
  j["dv2_fps"] = dv2;
  j["dvt_fps"] = m_to_ft(dv.norm()) + dv2;
  j["closest_approach_nm"] = m_to_nm(closest_m_);
  j["t_closest_s"] = t_closest_s_;
  if (lem_t1_) {
    // phi_2: from the LEM at t1 to the CSM at t_A, about the LEM's orbit normal after Delta V1.
    const Vector3d n = vec(after_burn_->r_m).cross(vec(after_burn_->v_mps)).normalized();
    j["phi_2_deg"] = deg(prograde_angle(vec(lem_t1_->r_m), rc, n));
  }
  return j;
}

}  // namespace bench
