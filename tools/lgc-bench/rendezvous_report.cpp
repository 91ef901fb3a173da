#include "tools/lgc-bench/rendezvous_report.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {

using sim::units::m_to_ft;

void RendezvousReport::on_lem(const lgcb::truth_state_t& m) {
  TruthAt& p = past_[static_cast<std::size_t>(m.frame) % kPast];
  p.t_ns = m.t_ns;
  for (int i = 0; i < 3; ++i) {
    p.r[static_cast<std::size_t>(i)] = m.r_mci_m[i];
    p.v[static_cast<std::size_t>(i)] = m.v_mci_mps[i];
  }
}

void RendezvousReport::on_downlink(const lgcb::lgc_downlink_t& d) {
  // Without P20 on the list nothing here applies: look before building the name map, so that a
  // run without P20 allocates nothing per downlink (tests/tools/test_runner_no_alloc.cpp).
  if (std::none_of(d.names.begin(), d.names.end(), [](const std::string& n) { return n == "MARKCNT"; })) return;
  values_.bind(d);
  const DownlinkValues& v = values_;
  if (!v.count("MARKCNT")) return;
  seen_ = true;
  misses_ = static_cast<int>(v["MARKMISS"]);
  // RR acquisition events: each new count with the time of the look that saw it (the downlink's
  // 1 s is shorter than the 2 s between looks, so none is missed).
  const struct {
    const char *count, *time, *what;
    int* seen;
  } kinds[] = {{"RRSRCH", "TRRSRCH", "search", &searches_}, {"RRLOSS", "TRRLOSS", "loss_of_lock", &losses_},
               {"RRACQ", "TRRACQ", "reacquired", &reacquisitions_}};
  for (const auto& k : kinds) {
    if (!v.count(k.count)) continue;
    const int n = static_cast<int>(v[k.count]);
    if (n != *k.seen) rr_events_.push_back({v[k.time], k.what});
    *k.seen = n;
  }
  if (v.count("MCDLATE")) decisions_late_ = static_cast<int>(v["MCDLATE"]);
  if (v.count("MCDCNT")) {
    const int nd = static_cast<int>(v["MCDCNT"]);
    if (nd != decisions_seen_) {
      decisions_seen_ = nd;
      decisions_.push_back({v["MCDTIME"], v["MCRATIO"], v["TWRATIO"], v["TWCSREL"], static_cast<int>(v["TWAPPLY"]), v["TWXREL"]});
    }
  }
  if (v.count("MCCNT")) {
    midcourse_ = true;
    marks_skipped_ = static_cast<int>(v["MCSKIP"]);
    const int nc = static_cast<int>(v["MCCNT"]);
    if (nc != corrections_seen_) {
      corrections_seen_ = nc;
      double c2 = 0, m2 = 0, cm = 0;
      for (const char* c : {"x", "y", "z"}) {
        const double a = v[std::string("DVCMD.") + c], b = v[std::string("DVMEAS.") + c];
        c2 += a * a, m2 += b * b, cm += a * b;
      }
      const double cosang = c2 > 0 && m2 > 0 ? std::clamp(cm / std::sqrt(c2 * m2), -1.0, 1.0) : 1.0;
      corrections_.push_back({v["MCTDEC"], v["MCTIME"], static_cast<int>(v["MCKIND"]), std::sqrt(c2), std::sqrt(m2),
                              std::acos(cosang) * 1e3, v.count("TWDVMC") ? v["TWDVMC"] : -1.0});
    }
  }
  const int n = static_cast<int>(v["MARKCNT"]);
  if (n == marks_) return;
  marks_ = n;
  const std::int64_t t_ns = sim::from_seconds(v["TMARK"]);
  for (const TruthAt& p : past_) {
    if (p.t_ns != t_ns) continue;
    double er = 0, ev = 0;
    for (int i = 0; i < 3; ++i) {
      const std::string c(1, "xyz"[i]);
      const double dr = v["RNMARK." + c] - m_to_ft(p.r[static_cast<std::size_t>(i)]);
      const double dv = v["VNMARK." + c] - m_to_ft(p.v[static_cast<std::size_t>(i)]);
      er += dr * dr;
      ev += dv * dv;
    }
    if (v["TWSIGR"] > 0) twin_ = true;
    double ur = 0, uv = 0;
    for (const char* c : {"x", "y", "z"}) ur += std::pow(v[std::string("DELRN.") + c], 2), uv += std::pow(v[std::string("DELVN.") + c], 2);
    history_.push_back({sim::to_seconds(t_ns), std::sqrt(er), std::sqrt(ev), v["SIGPOS"], v["SIGVEL"], v["EIGMIN"],
                        v["TWDR"], v["TWDV"], v["TWSIGR"], v["EIGMINT"], std::sqrt(ur), std::sqrt(uv), v["TWDW"],
                        v["TWBNDR"], v["TWBNDV"]});
  }
}

nlohmann::ordered_json RendezvousReport::json() const {
  nlohmann::ordered_json j;
  j["marks_taken"] = marks_;
  j["mark_cycles_missed"] = misses_;
  j["marks_judged"] = history_.size();
  j["rr_searches"] = searches_;
  j["rr_losses_of_lock"] = losses_;
  j["rr_reacquisitions"] = reacquisitions_;
  nlohmann::ordered_json ev = nlohmann::ordered_json::array();
  for (const RrEvent& k : rr_events_) ev.push_back({k.t_s, k.what});
  j["rr_events"] = ev;
  if (!history_.empty()) {
    const Mark& m = history_.back();
    j["last_mark_t_s"] = m.t_s;
    j["position_error_ft"] = m.position_error_ft;
    j["velocity_error_fps"] = m.velocity_error_fps;
    j["sigma_position_ft"] = m.sigma_position_ft;
    j["sigma_velocity_fps"] = m.sigma_velocity_fps;
  }
  nlohmann::ordered_json h = nlohmann::ordered_json::array();
  for (const Mark& m : history_)
    h.push_back({m.t_s, m.position_error_ft, m.velocity_error_fps, m.sigma_position_ft, m.sigma_velocity_fps});
  j["history_columns"] = {"t_s", "position_error_ft", "velocity_error_fps", "sigma_position_ft", "sigma_velocity_fps"};
  j["history"] = h;
  if (!history_.empty()) {
    // The flight covariance is positive definite at every mark cycle when this is finite
    // (> -127: log2 of the smallest eigenvalue of E's correlation matrix, EIGMIN).
    double lmin = 1e9;
    for (const Mark& m : history_) lmin = std::min(lmin, m.log2_eigmin);
    j["log2_eigmin_correlation_min"] = lmin;
  }
  if (twin_) {
    // The double twin on the same marks (lem.lgc.rendezvous.twin): the fixed point's part.
    nlohmann::ordered_json t = nlohmann::ordered_json::array();
    double dr_max = 0, dv_max = 0;
    for (const Mark& m : history_) {
      if (!(m.twin_sigma_position_ft > 0)) continue;  // the twin was not fed (terminal phase)
      t.push_back({m.t_s, m.twin_position_diff_ft, m.twin_velocity_diff_fps, m.sigma_position_ft, m.twin_sigma_position_ft,
                   m.log2_eigmin, m.twin_log2_eigmin, m.update_position_ft, m.update_velocity_fps, m.twin_w_diff_lsb,
                   m.twin_bound_position_ft, m.twin_bound_velocity_fps});
      dr_max = std::max(dr_max, m.twin_position_diff_ft);
      dv_max = std::max(dv_max, m.twin_velocity_diff_fps);
    }
    j["twin_columns"] = {"t_s", "position_diff_ft", "velocity_diff_fps", "sigma_position_ft", "twin_sigma_position_ft",
                         "log2_eigmin", "twin_log2_eigmin", "update_position_ft", "update_velocity_fps", "w_diff_lsb",
                         "bound_position_ft", "bound_velocity_fps"};
    j["twin"] = t;
    j["twin_position_diff_max_ft"] = dr_max;
    j["twin_velocity_diff_max_fps"] = dv_max;
  }
  if (midcourse_) {
    nlohmann::ordered_json c = nlohmann::ordered_json::array();
    double total = 0;
    for (const Correction& k : corrections_) {
      c.push_back({k.t_decision_s, k.t_s, k.kind == 3 ? "final_range" : k.kind == 2 ? "scheduled" : "svc", k.dv_cmd_fps, k.dv_meas_fps,
                   k.pointing_mr, k.twin_dv_diff_fps >= 0 ? nlohmann::ordered_json(k.twin_dv_diff_fps) : nlohmann::ordered_json()});
      total += k.dv_meas_fps;
    }
    j["midcourse_marks_skipped"] = marks_skipped_;
    j["corrections_columns"] = {"t_decision_s", "t_ignition_s", "kind", "dv_commanded_fps", "dv_measured_fps", "pointing_mr",
                                "twin_dv_diff_fps"};
    j["corrections"] = c;
    j["midcourse_total_dv_fps"] = total;
    // Each SVC test the LGC made (its mark time, its ratio, whether it applied), and the double
    // twin's on the same words when lem.lgc.rendezvous.twin is on.
    nlohmann::ordered_json d = nlohmann::ordered_json::array();
    for (const Decision& k : decisions_) {
      const bool fed = (k.bits & 4) != 0;
      d.push_back({k.t_s, k.ratio, (k.bits & 1) != 0, fed ? nlohmann::ordered_json(k.twin_ratio) : nlohmann::ordered_json(),
                   fed ? nlohmann::ordered_json((k.bits & 2) != 0) : nlohmann::ordered_json(),
                   fed ? nlohmann::ordered_json(k.cstar_rel) : nlohmann::ordered_json(),
                   fed ? nlohmann::ordered_json(k.x_rel) : nlohmann::ordered_json()});
    }
    j["decisions_late"] = decisions_late_;  // mark cycles not decided: the last decision's job had not run
    j["decisions_columns"] = {"t_mark_s", "ratio", "applied", "twin_ratio", "twin_applied", "cstar_relative_diff", "x_relative_diff"};
    j["decisions"] = d;
  }
  return j;
}

}  // namespace bench
