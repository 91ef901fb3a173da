#include "tools/lgc-bench/abort_report.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"
#include "tools/lgc-bench/coast_approach.hpp"
#include "tools/lgc-bench/downlink_nav.hpp"

namespace bench {
namespace {

using Eigen::Vector3d;
using sim::units::m_to_ft;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

Vector3d r_of(const lgcb::truth_state_t& s) { return {s.r_mci_m[0], s.r_mci_m[1], s.r_mci_m[2]}; }
Vector3d v_of(const lgcb::truth_state_t& s) { return {s.v_mci_mps[0], s.v_mci_mps[1], s.v_mci_mps[2]}; }
std::array<double, 6> s6(const Vector3d& r, const Vector3d& v) { return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()}; }

double angle_deg(const Vector3d& a, const Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}
// The angle from a to b about n, in (-180, 180].
double signed_angle_deg(const Vector3d& a, const Vector3d& b, const Vector3d& n) {
  return std::atan2(n.normalized().dot(a.cross(b)), a.dot(b)) / kDeg;
}
// The Moon-fixed direction below a position at t (the Moon-fixed frame equals MCI at t = 0).
Vector3d fixed_dir(const Vector3d& r, double t_s, double w) {
  const double a = -w * t_s;
  return Vector3d(std::cos(a) * r.x() - std::sin(a) * r.y(), std::sin(a) * r.x() + std::cos(a) * r.y(), r.z()).normalized();
}

}  // namespace

void AbortReport::on_lem(const lgcb::truth_state_t& m) {
  if (!judge_.enabled) return;
  ring_[ring_n_++ % kRing] = m;
  const double t_s = sim::to_seconds(m.t_ns);
  if (!at_tig_ && t_s >= judge_.t_ignition_s) at_tig_ = m;
  if (!at_abort_) return;
  if (!at_t1_ && t1_s_ > 0 && t_s >= t1_s_) {
    at_t1_ = m;
    csm_at_t1_ = csm_;
  }
  if (!injection_) h_min_ft_ = std::min(h_min_ft_, m_to_ft(r_of(m).norm() - moon_.radius_m));
  if (m.staged && t_stage_s_ < 0) t_stage_s_ = t_s;
  if (!injection_ && t_cutoff_s_ > 0 && t_s >= t_cutoff_s_ && m.thrust_n == 0.0) {
    injection_ = m;
    if (csm_) csm_at_injection_ = csm_;
  }
}

void AbortReport::on_downlink(const lgcb::lgc_downlink_t& d) {
  if (!judge_.enabled) return;
  // TCUTOFF is P12's word, shared: a DOI before the landing leaves its own there. The abort's
  // cutoff is the one scheduled once ABTFLAG says so (bit 16); a free-fall abort has none.
  double tcutoff_s = -1;
  int abtflag = 0;
  for (int i = 0; i < d.n_values; ++i) {
    const std::string& n = d.names[static_cast<std::size_t>(i)];
    const double x = d.values[static_cast<std::size_t>(i)];
    if (n == "ABTFLAG") abtflag = static_cast<int>(x);
    if (n == "ABTFLAG") major_mode_ = (static_cast<int>(x) & 2) ? 71 : (static_cast<int>(x) & 1) ? 70 : 0;
    if (n == "TABORT") t_abort_s_ = x;
    if (n == "TARRABT") t_arrive_s_ = x;
    if (n == "TCUTOFF" && x > 0) tcutoff_s = x;
    if (n == "ABTSRCH") search_state_ = static_cast<int>(x);
    if (n == "ABTSRCH" && static_cast<int>(x) == 2 && t_found_s_ < 0) t_found_s_ = sim::to_seconds(d.t_ns);
    if (n == "TIGABT" && x > 0) t1_s_ = x;
    if (n == "DV1ABT") search_dv1_fps_ = x;
    if (n == "DV2ABT") search_dv2_fps_ = x;
  }
  if ((abtflag & 16) && tcutoff_s > 0) t_cutoff_s_ = tcutoff_s;
  if (abtflag & 8192) free_fall_ = true;
  if (injection_ && !nav_error_) {
    const DownlinkNav nav = downlink_nav(d);
    const auto& rn = nav.rn_m;
    const auto& vn = nav.vn_mps;
    const std::int64_t t_nav = sim::from_seconds(nav.piptime_s);
    if (nav.complete && t_nav >= injection_->t_ns) {
      for (std::size_t k = 0; k < std::min(ring_n_, kRing); ++k) {
        const lgcb::truth_state_t& s = ring_[(ring_n_ - 1 - k) % kRing];
        if (s.t_ns != t_nav) continue;
        const Vector3d r = r_of(s), v = v_of(s);
        const Vector3d up = r.normalized(), track = r.cross(v).normalized(), range = track.cross(up);
        const Vector3d dr = Vector3d(rn[0], rn[1], rn[2]) - r, dv = Vector3d(vn[0], vn[1], vn[2]) - v;
        nav_error_ = std::array<double, 6>{dr.dot(range), dr.dot(up), dr.dot(track), dv.dot(range), dv.dot(up), dv.dot(track)};
        break;
      }
    }
  }
  if (major_mode_ && !at_abort_ && t_abort_s_ > 0) {
    // The truth at TABORT, from the ring (the newest state not after it).
    const std::int64_t t_ns = sim::from_seconds(t_abort_s_);
    for (std::size_t k = 0; k < std::min(ring_n_, kRing); ++k) {
      const lgcb::truth_state_t& s = ring_[(ring_n_ - 1 - k) % kRing];
      if (s.t_ns <= t_ns) {
        at_abort_ = s;
        h_min_ft_ = m_to_ft(r_of(s).norm() - moon_.radius_m);
        break;
      }
    }
  }
}

nlohmann::ordered_json AbortReport::json() const {
  nlohmann::ordered_json j;
  j["major_mode"] = major_mode_;
  if (!at_abort_) {
    j["aborted"] = false;
    return j;
  }
  const double tig = judge_.t_ignition_s, w = moon_.rotation_rate_radps, mu = moon_.mu_m3ps2;
  const Vector3d r_ab = r_of(*at_abort_);
  j["aborted"] = true;
  j["t_abort_s"] = t_abort_s_ - tig;
  j["h_abort_ft"] = m_to_ft(r_ab.norm() - moon_.radius_m);
  // R_1 is from the LEM at TIG: a coast abort's run may end before it.
  if (at_tig_)
    j["r_abort_nm"] = angle_deg(fixed_dir(r_of(*at_tig_), sim::to_seconds(at_tig_->t_ns), w),
                                fixed_dir(r_ab, sim::to_seconds(at_abort_->t_ns), w)) * kDeg * moon_.radius_m / sim::units::kNmToM;
  if (search_state_ != 0) {
    // R-446 8.2's search (abort_program.hpp): its state and planned injection time t1.
    j["coast_search"] = {{"state", search_state_ == 2 ? "found" : search_state_ == 4 ? "none_found" : "running"},
                         {"t_injection_s", t1_s_ - tig}, {"delta_v1_fps", search_dv1_fps_},
                         {"delta_v2_fps", search_dv2_fps_}};
    // The downlink's first report of the aim point found (1 s cadence): the search's duration.
    if (t_found_s_ > 0) j["coast_search"]["found_after_abort_s"] = t_found_s_ - t_abort_s_;
    auto state = [](const lgcb::truth_state_t& m) {
      return nlohmann::ordered_json{{"t_s", sim::to_seconds(m.t_ns)},
                                    {"r_mci_m", {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]}},
                                    {"v_mci_mps", {m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]}}};
    };
    // The truth at t1 (Fig. 8.2's point B), for a search from it outside the LGC.
    if (at_t1_) j["coast_search"]["lem_at_t1"] = state(*at_t1_);
    if (csm_at_t1_) j["coast_search"]["csm_at_t1"] = state(*csm_at_t1_);
  }
  j["altitude_loss_ft"] = j["h_abort_ft"].get<double>() - h_min_ft_;
  if (t_stage_s_ >= 0) j["staging_s"] = t_stage_s_ - tig;
  j["free_fall"] = free_fall_;  // R-446 8.2's equal-period abort: no burn
  j["cut_off"] = injection_.has_value();
  if (!injection_) return j;
  const lgcb::truth_state_t& s = *injection_;
  const Vector3d r = r_of(s), v = v_of(s), h = r.cross(v);
  const Vector3d e = v.cross(h) / mu - r.normalized();
  const double p = h.squaredNorm() / mu, r_peri = p / (1 + e.norm());
  const double a = 1.0 / (2.0 / r.norm() - v.squaredNorm() / mu);
  j["injection_s"] = sim::to_seconds(s.t_ns) - tig;
  if (at_tig_) j["theta_t_deg"] = angle_deg(r_of(*at_tig_), r);
  {
    // Delta V1: the burn's velocity change against the coast it left (the abort's state carried
    // to the cutoff by Kepler), R-446 Fig. 8.2's column.
    const auto coast = coast_state(s6(r_ab, v_of(*at_abort_)), mu, sim::to_seconds(s.t_ns - at_abort_->t_ns), 1.0);
    j["delta_v1_fps"] = m_to_ft((v - Vector3d(coast[3], coast[4], coast[5])).norm());
  }
  j["v_co_fps"] = m_to_ft(v.norm());
  j["injection_altitude_ft"] = m_to_ft(r.norm() - moon_.radius_m);
  j["injection_flight_path_deg"] = std::asin(v.dot(r.normalized()) / v.norm()) / kDeg;
  j["perilune_altitude_ft"] = m_to_ft(r_peri - moon_.radius_m);
  j["apolune_altitude_ft"] = a > 0 ? m_to_ft(2 * a - r_peri - moon_.radius_m) : -1.0;
  j["mass_lb"] = sim::units::kg_to_lb(s.mass_kg);
  if (nav_error_) {
    const auto& n = *nav_error_;
    j["nav_error_at_injection"] = {{"range_ft", m_to_ft(n[0])},      {"altitude_ft", m_to_ft(n[1])},
                                   {"track_ft", m_to_ft(n[2])},      {"range_rate_fps", m_to_ft(n[3])},
                                   {"altitude_rate_fps", m_to_ft(n[4])}, {"track_rate_fps", m_to_ft(n[5])}};
  }
  j["injection_state"] = {{"t_s", sim::to_seconds(s.t_ns)}, {"r_mci_m", {r.x(), r.y(), r.z()}}, {"v_mci_mps", {v.x(), v.y(), v.z()}}};
  if (!csm_at_injection_) return j;
  const Vector3d rc = r_of(*csm_at_injection_), vc = v_of(*csm_at_injection_), nc = rc.cross(vc);
  j["csm_at_injection"] = {{"t_s", sim::to_seconds(csm_at_injection_->t_ns)}, {"r_mci_m", {rc.x(), rc.y(), rc.z()}},
                           {"v_mci_mps", {vc.x(), vc.y(), vc.z()}}};
  j["theta_f_deg"] = signed_angle_deg(r, rc, nc);
  if (major_mode_ == 0 || t_arrive_s_ <= sim::to_seconds(s.t_ns)) return j;
  // Both coasted to the LGC's time of arrival.
  const double dt = t_arrive_s_ - sim::to_seconds(s.t_ns);
  const auto lem_a = coast_state(s6(r, v), mu, dt, 1.0);
  const auto csm_a = coast_state(s6(rc, vc), mu, dt, 1.0);
  const Vector3d rl(lem_a[0], lem_a[1], lem_a[2]), vl(lem_a[3], lem_a[4], lem_a[5]);
  const Vector3d rca(csm_a[0], csm_a[1], csm_a[2]), vca(csm_a[3], csm_a[4], csm_a[5]);
  auto around = [&](const Vector3d& from, const Vector3d& to) {
    double x = signed_angle_deg(from, to, nc);
    return x < 0 ? x + 360.0 : x;
  };
  j["t_arrival_s"] = t_arrive_s_ - tig;
  j["free_fall_s"] = dt;
  j["phi_deg"] = around(r_ab, rca);
  j["phi_free_fall_deg"] = around(r, rca);
  // Fig. 8.2's phi_2: from the LEM at the search's injection time t1 (point B) to the aim point.
  if (at_t1_) j["phi_from_t1_deg"] = around(r_of(*at_t1_), rca);
  j["delta_v2_fps"] = m_to_ft((vca - vl).norm());
  j["miss_at_arrival_ft"] = m_to_ft((rca - rl).norm());
  return j;
}

}  // namespace bench
