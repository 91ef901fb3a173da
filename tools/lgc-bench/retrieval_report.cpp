#include "tools/lgc-bench/retrieval_report.hpp"

#include <cmath>
#include <string>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {
namespace {

using sim::units::m_to_ft;
constexpr double kNmFt = 6076.11549;

// The truth's relative range and range rate (CSM -> LEM), SI.
void range_rdot(const lgcb::truth_state_t& c, const lgcb::truth_state_t& l, double& range_m, double& rdot_mps) {
  double r[3], v[3], rr = 0;
  for (int i = 0; i < 3; ++i) {
    r[i] = l.r_mci_m[i] - c.r_mci_m[i];
    v[i] = l.v_mci_mps[i] - c.v_mci_mps[i];
    rr += r[i] * r[i];
  }
  range_m = std::sqrt(rr);
  rdot_mps = (r[0] * v[0] + r[1] * v[1] + r[2] * v[2]) / range_m;
}

double value(const lgcb::lgc_downlink_t& m, const std::string& name, double fallback) {
  for (int i = 0; i < m.n_values; ++i)
    if (m.names[static_cast<std::size_t>(i)] == name) return m.values[static_cast<std::size_t>(i)];
  return fallback;
}

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }
double vec_norm(const lgcb::lgc_downlink_t& m, const std::string& name) {
  return norm3(value(m, name + ".x", 0), value(m, name + ".y", 0), value(m, name + ".z", 0));
}

// The conic of (r, v) about mu: apolune and perilune radii, m (apolune < 0 if not elliptic).
void apsides(const std::array<double, 3>& r, const std::array<double, 3>& v, double mu, double& ra_m, double& rp_m) {
  const double rr = norm3(r[0], r[1], r[2]), vv = norm3(v[0], v[1], v[2]);
  const double a = 1.0 / (2.0 / rr - vv * vv / mu);
  const double h = norm3(r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2], r[0] * v[1] - r[1] * v[0]);
  const double e = std::sqrt(std::max(0.0, 1.0 - h * h / (mu * a)));
  rp_m = a * (1.0 - e);
  ra_m = a > 0 ? a * (1.0 + e) : -1.0;
}

}  // namespace

// The truths are kept only once the CMC has said it retrieves (enabled_): relative() reads them
// only then, and each is its frame's (a copy of both every frame was 1 % of a chain run).
void RetrievalReport::on_lem(const lgcb::truth_state_t& m) {
  if (!enabled_) return;
  lem_ = m;
  relative(m.frame);
}

void RetrievalReport::on_csm(const lgcb::truth_state_t& m) {
  const double t = sim::to_seconds(m.t_ns);
  if (m.sps_on && !sps_on_) {
    Burn b;
    b.t_on_s = t;
    for (int i = 0; i < 3; ++i) b.dv_on[static_cast<std::size_t>(i)] = m.dv_sensed_mci_mps[i];
    for (int i = 0; i < 3; ++i) b.r_csm_on[static_cast<std::size_t>(i)] = m.r_mci_m[i];
    burns_.push_back(b);
  }
  if (!m.sps_on && sps_on_ && !burns_.empty()) burns_.back().t_off_s = t;
  sps_on_ = m.sps_on;
  if (!enabled_) return;
  csm_ = m;
  relative(m.frame);
}

// Both truths of one frame: the crossings of 5 nm and 500 ft, the closest approach, each burn's
// state at ignition and 1 s after its cutoff (the cutoff impulse's tail in).
void RetrievalReport::relative(std::int64_t frame) {
  if (!lem_ || !csm_ || lem_->frame != frame || csm_->frame != frame) return;
  // From the CMC's first downlink on: whether the approach is judged from an aim-point burn is
  // known from it (Fig. 9.11's vehicles start 0.7 nm apart, inside the 5 nm of the terminal phase).
  if (!enabled_) return;
  double range_m = 0, rdot_mps = 0;
  range_rdot(*csm_, *lem_, range_m, rdot_mps);
  const double t = sim::to_seconds(csm_->t_ns), range_ft = m_to_ft(range_m), rdot_fps = m_to_ft(rdot_mps);
  // With the CSM's own aim point the approach is judged from Delta V1 on (R-446 Fig. 9.9: the pass
  // at B before it had no terminal phase); the pass is kept as the closest approach before it.
  if (aim_mode_ && !aim_burn_done()) {
    if (range_ft < min_range_before_ft_) {
      min_range_before_ft_ = range_ft;
      min_range_before_t_s_ = t;
    }
    // Delta V1 (and the catch-up injection before it, Fig. 9.12): at ignition and 1 s after.
    for (std::size_t k = 0; k < burns_.size() && k <= aim_k(); ++k) {
      Burn& b = burns_[k];
      if (b.t_on_s == t) {
        b.range_on_ft = range_ft;
        b.rdot_on_fps = rdot_fps;
      }
      if (b.after_taken || b.t_off_s < 0 || t < b.t_off_s + 1.0) continue;
      b.after_taken = true;
      b.range_after_ft = range_ft;
      b.rdot_after_fps = rdot_fps;
      b.t_after_s = t;
      for (std::size_t i = 0; i < 3; ++i) {
        b.dv_after[i] = csm_->dv_sensed_mci_mps[i];
        b.r_csm_after[i] = csm_->r_mci_m[i];
        b.v_csm_after[i] = csm_->v_mci_mps[i];
        b.r_lem_after[i] = lem_->r_mci_m[i];
        b.v_lem_after[i] = lem_->v_mci_mps[i];
      }
    }
    return;
  }
  if (aim_mode_) {
    if (range_ft > max_range_after_ft_) {
      max_range_after_ft_ = range_ft;
      max_range_after_t_s_ = t;
    }
    if (!arrival_taken_ && aim_tarr_s_ > 0 && t >= aim_tarr_s_) {
      arrival_taken_ = true;
      arrival_t_s_ = t;
      arrival_range_ft_ = range_ft;
      arrival_lem_alt_ft_ = m_to_ft(norm3(lem_->r_mci_m[0], lem_->r_mci_m[1], lem_->r_mci_m[2]) - moon_.radius_m);
    }
  }
  if (range_ft > 5.0 * kNmFt) outside_5nm_ = true;
  if (outside_5nm_) {
    if (range_ft < min_range_ft_) {
      min_range_ft_ = range_ft;
      min_range_t_s_ = t;
    }
    if (t_5nm_s_ < 0 && range_ft <= 5.0 * kNmFt) {
      t_5nm_s_ = t;
      rdot_5nm_fps_ = rdot_fps;
    }
    if (t_500_s_ < 0 && range_ft <= 500.0) {
      t_500_s_ = t;
      rdot_500_fps_ = rdot_fps;
      range_500_ft_ = range_ft;
    }
  }
  if (burns_.empty()) return;
  Burn& b = burns_.back();
  if (b.t_on_s == t) {
    b.range_on_ft = range_ft;
    b.rdot_on_fps = rdot_fps;
  }
  if (b.t_off_s >= 0 && !b.after_taken && t >= b.t_off_s + 1.0) {
    b.after_taken = true;
    b.range_after_ft = range_ft;
    b.rdot_after_fps = rdot_fps;
    for (int i = 0; i < 3; ++i) b.dv_after[static_cast<std::size_t>(i)] = csm_->dv_sensed_mci_mps[i];
  }
}

void RetrievalReport::on_cmc_downlink(const lgcb::lgc_downlink_t& m) {
  const double flag = value(m, "RTFLAG", -1);
  if (flag < 0) return;
  enabled_ = true;
  if (value(m, "RTCUIGN", -2) > -2) {
    catch_up_mode_ = true;
    cu_t1_s_ = value(m, "RTCUTIG", -1);
    cu_ign_s_ = value(m, "RTCUIGN", -1);
    cu_dvc_fps_ = vec_norm(m, "RTCUDVC");
    cu_dvm_fps_ = vec_norm(m, "RTCUDVM");
  }
  if (value(m, "RTATIG", -2) > -2) {
    aim_mode_ = true;
    aim_failed_ = (static_cast<int>(flag) & 8192) != 0;  // RTFLAG's kAimFailed
    aim_t1_s_ = value(m, "RTATIG", -1);
    aim_tnav_s_ = value(m, "RTATNAV", -1);
    aim_tarr_s_ = value(m, "RTATARR", -1);
    aim_phi_deg_ = value(m, "RTAPHI", 0);
    aim_dv1_fps_ = vec_norm(m, "RTADV1");
    aim_dvt_fps_ = value(m, "RTADVT", 0);
    aim_dv2_fps_ = value(m, "RTADV2", 0);
    aim_per_ft_ = value(m, "RTAPER", 0);
    aim_trials_ = value(m, "RTATRL", 0);
    aim_ign_s_ = value(m, "RTAIGN", -1);
    aim_done_s_ = value(m, "RTATDON", -1);
    aim_dvc_fps_ = vec_norm(m, "RTADVC");
    aim_dvm_fps_ = vec_norm(m, "RTADVM");
    for (std::size_t i = 0; i < 3; ++i) aim_d_ft_[i] = value(m, std::string("RTAIMD.") + "xyz"[i], 0);
  }
  decisions_ = value(m, "RTDECCNT", 0);
  const double made = value(m, "RTMCCNT", 0), held = value(m, "RTHELD", 0);
  // RTHELD counts in the decision's job; RTMCCNT when the burn is complete, before the next decision.
  // (The downlink's names carry no unit suffix: RTTDEC in s, RTLASTDV in fps.)
  if (held > held_) called_.push_back({value(m, "RTTDEC", -1), value(m, "RTLASTDV", 0), false});
  if (made > corrections_) called_.push_back({value(m, "RTTDEC", -1), value(m, "RTLASTDV", 0), true});
  corrections_ = made;
  held_ = held;
  skipped_ = value(m, "RTSKIP", 0);
  dv_sensed_mid_fps_ = value(m, "RTDVSUM", 0);
  mass_lb_ = value(m, "RTMASS", 0);
  term_periods_ = value(m, "TRMCNT", 0);
  const double tstart = value(m, "TRMTSTRT", -1);
  const double tflag = value(m, "TRMFLAG", 0);
  term_start_s_ = tflag > 0 ? tstart : -1;
}

nlohmann::ordered_json RetrievalReport::json() const {
  nlohmann::ordered_json j;
  nlohmann::ordered_json mid = nlohmann::ordered_json::array(), term = nlohmann::ordered_json::array();
  double mid_dv = 0, term_dv = 0, aim_dv = 0, cu_dv = 0;
  nlohmann::ordered_json aim, cu;
  for (std::size_t k = 0; k < burns_.size(); ++k) {
    const Burn& b = burns_[k];
    nlohmann::ordered_json o;
    double dv2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double d = b.dv_after[static_cast<std::size_t>(i)] - b.dv_on[static_cast<std::size_t>(i)];
      dv2 += d * d;
    }
    const double dv_fps = b.after_taken ? m_to_ft(std::sqrt(dv2)) : -1.0;
    o["t_ignition_s"] = b.t_on_s;
    o["burn_s"] = b.t_off_s >= 0 ? b.t_off_s - b.t_on_s : -1.0;
    o["dv_fps"] = dv_fps;
    o["range_at_ignition_ft"] = b.range_on_ft;
    o["rdot_at_ignition_fps"] = b.rdot_on_fps;
    o["range_after_ft"] = b.range_after_ft;
    o["rdot_after_fps"] = b.rdot_after_fps;
    if (aim_mode_ && k <= aim_k()) {
      // Delta V1 (the first SPS burn; the second after a catch-up injection, which is the first):
      // truth beside the CMC's words; the post-burn conic of the CSM truth 1 s after the cutoff,
      // and both truths there (for a test's own propagation).
      const bool is_cu = catch_up_mode_ && k == 0;
      o["cmc_t_ignition_s"] = is_cu ? cu_ign_s_ : aim_ign_s_;
      o["dv_commanded_fps"] = is_cu ? cu_dvc_fps_ : aim_dvc_fps_;
      o["dv_sensed_cmc_fps"] = is_cu ? cu_dvm_fps_ : aim_dvm_fps_;
      double ra = 0, rp = 0;
      apsides(b.r_csm_after, b.v_csm_after, moon_.mu_m3ps2, ra, rp);
      o["apolune_alt_nm"] = ra > 0 ? (ra - moon_.radius_m) / 1852.0 : -1.0;
      o["perilune_alt_nm"] = (rp - moon_.radius_m) / 1852.0;
      o["t_after_s"] = b.t_after_s;
      const auto arr = [](const std::array<double, 3>& a) { return nlohmann::ordered_json::array({a[0], a[1], a[2]}); };
      o["r_csm_ignition_mci_m"] = arr(b.r_csm_on);
      o["r_csm_after_mci_m"] = arr(b.r_csm_after);
      o["v_csm_after_mci_mps"] = arr(b.v_csm_after);
      o["r_lem_after_mci_m"] = arr(b.r_lem_after);
      o["v_lem_after_mci_mps"] = arr(b.v_lem_after);
      (is_cu ? cu : aim) = o;
      (is_cu ? cu_dv : aim_dv) = dv_fps > 0 ? dv_fps : 0;
      continue;
    }
    const bool terminal = term_start_s_ >= 0 && b.t_on_s >= term_start_s_;
    (terminal ? term : mid).push_back(o);
    (terminal ? term_dv : mid_dv) += dv_fps > 0 ? dv_fps : 0;
  }
  j["decisions"] = decisions_;
  j["corrections_made"] = corrections_;
  j["corrections_held_below_minimum"] = held_;
  j["mark_cycles_skipped"] = skipped_;
  nlohmann::ordered_json called = nlohmann::ordered_json::array();
  for (const Called& c : called_) called.push_back({{"t_decision_s", c.t_s}, {"dv_fps", c.dv_fps}, {"made", c.made}});
  j["corrections_called"] = called;
  j["midcourse"] = mid;
  j["midcourse_count"] = mid.size();
  j["midcourse_dv_fps"] = mid_dv;
  j["midcourse_dv_sensed_fps"] = dv_sensed_mid_fps_;
  nlohmann::ordered_json t;
  t["start_t_s"] = term_start_s_;
  t["t_5nm_s"] = t_5nm_s_;
  t["rdot_5nm_fps"] = rdot_5nm_fps_;
  t["thrust_periods"] = term;
  t["thrust_periods_cmc"] = term_periods_;
  t["dv_fps"] = term_dv;
  t["t_500ft_s"] = t_500_s_;
  t["range_500ft_ft"] = range_500_ft_;
  t["rdot_500ft_fps"] = rdot_500_fps_;
  t["time_5nm_to_500ft_s"] = t_5nm_s_ >= 0 && t_500_s_ >= 0 ? t_500_s_ - t_5nm_s_ : -1.0;
  j["terminal"] = t;
  if (aim_mode_) {
    // R-446 9.3.2 Fig. 9.9: the CMC's search (its words) and the burn of its Delta V1 (truth).
    nlohmann::ordered_json a;
    a["found"] = !aim_failed_ && aim_tarr_s_ > 0;
    a["t_ignition_planned_s"] = aim_t1_s_;
    a["t_estimate_s"] = aim_tnav_s_;
    a["t_search_done_s"] = aim_done_s_;
    a["t_arrival_s"] = aim_tarr_s_;
    a["central_angle_deg"] = aim_phi_deg_;
    a["dv1_fps"] = aim_dv1_fps_;
    a["dv2_fps"] = aim_dv2_fps_;
    a["dvt_fps"] = aim_dvt_fps_;
    a["perilune_alt_nm"] = aim_per_ft_ / kNmFt;
    a["trials"] = aim_trials_;
    a["aim_point_mci_ft"] = nlohmann::ordered_json::array({aim_d_ft_[0], aim_d_ft_[1], aim_d_ft_[2]});
    a["burn"] = aim;
    a["min_range_before_ft"] = min_range_before_ft_;
    a["min_range_before_t_s"] = min_range_before_t_s_;
    a["max_range_after_nm"] = max_range_after_ft_ / kNmFt;
    a["max_range_after_t_s"] = max_range_after_t_s_;
    a["arrival_truth_t_s"] = arrival_t_s_;
    a["arrival_range_nm"] = arrival_range_ft_ / kNmFt;
    a["arrival_lem_alt_nm"] = arrival_lem_alt_ft_ / kNmFt;
    j["aim_point"] = a;
  }
  if (catch_up_mode_) {
    // R-446 9.3.3.1 Fig. 9.12: the catch-up injection at B' (truth; the CMC's words beside).
    nlohmann::ordered_json c;
    c["t_ignition_planned_s"] = cu_t1_s_;
    c["burn"] = cu;
    j["catch_up"] = c;
  }
  j["total_dv_fps"] = mid_dv + term_dv + aim_dv + cu_dv;
  j["min_range_ft"] = min_range_ft_;
  j["min_range_t_s"] = min_range_t_s_;
  j["cmc_mass_lb"] = mass_lb_;
  return j;
}

}  // namespace bench
