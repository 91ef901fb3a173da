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

}  // namespace

void RetrievalReport::on_lem(const lgcb::truth_state_t& m) {
  lem_ = m;
  relative(m.frame);
}

void RetrievalReport::on_csm(const lgcb::truth_state_t& m) {
  csm_ = m;
  const double t = sim::to_seconds(m.t_ns);
  if (m.sps_on && !sps_on_) {
    Burn b;
    b.t_on_s = t;
    for (int i = 0; i < 3; ++i) b.dv_on[static_cast<std::size_t>(i)] = m.dv_sensed_mci_mps[i];
    burns_.push_back(b);
  }
  if (!m.sps_on && sps_on_ && !burns_.empty()) burns_.back().t_off_s = t;
  sps_on_ = m.sps_on;
  relative(m.frame);
}

// Both truths of one frame: the crossings of 5 nm and 500 ft, the closest approach, each burn's
// state at ignition and 1 s after its cutoff (the cutoff impulse's tail in).
void RetrievalReport::relative(std::int64_t frame) {
  if (!lem_ || !csm_ || lem_->frame != frame || csm_->frame != frame) return;
  double range_m = 0, rdot_mps = 0;
  range_rdot(*csm_, *lem_, range_m, rdot_mps);
  const double t = sim::to_seconds(csm_->t_ns), range_ft = m_to_ft(range_m), rdot_fps = m_to_ft(rdot_mps);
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
  decisions_ = value(m, "RTDECCNT", 0);
  const double made = value(m, "RTMCCNT", 0), held = value(m, "RTHELD", 0);
  // RTHELD counts in the decision's job; RTMCCNT when the burn is complete, before the next decision.
  if (held > held_) called_.push_back({value(m, "RTTDEC_s", -1), value(m, "RTLASTDV_fps", 0), false});
  if (made > corrections_) called_.push_back({value(m, "RTTDEC_s", -1), value(m, "RTLASTDV_fps", 0), true});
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
  double mid_dv = 0, term_dv = 0;
  for (const Burn& b : burns_) {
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
  j["total_dv_fps"] = mid_dv + term_dv;
  j["min_range_ft"] = min_range_ft_;
  j["min_range_t_s"] = min_range_t_s_;
  j["cmc_mass_lb"] = mass_lb_;
  return j;
}

}  // namespace bench
