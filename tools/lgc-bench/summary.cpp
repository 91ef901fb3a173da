#include "tools/lgc-bench/summary.hpp"

#include <cmath>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"
#include "tools/lgc-bench/coast_approach.hpp"

namespace bench {

using sim::units::kg_to_lb;
using sim::units::m_to_ft;

SummaryRecorder::SummaryRecorder(bus::Bus& b, sim::MoonProfile moon, bool has_lem, bool has_csm, AscentJudge ascent,
                                 sim::SurfaceSite lem_site)
    : moon_(std::move(moon)), has_lem_(has_lem), has_csm_(has_csm), ascent_(ascent, moon_), retrieval_(moon_),
      touchdown_(moon_, lem_site) {
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [this](const lgcb::truth_state_t& m) {
    on_truth(lem_, m);
    ascent_.on_lem(m);
    landing_.on_lem(m);
    abort_.on_lem(m);
    emergency_.on_lem(m);
    backup_abort_.on_lem(m);
    rendezvous_.on_lem(m);
    terminal_.on_lem(m);
    retrieval_.on_lem(m);
    Past& p = lem_past_[static_cast<std::size_t>(m.frame) % kPast];
    p.t_ns = m.t_ns;
    p.r_m = {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]};
    PastState& q = lem_mark_past_[static_cast<std::size_t>(m.frame) % kMarkPast];
    q.t_ns = m.t_ns;
    q.r_m = {m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]};
    q.v_mps = {m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]};
  });
  b.subscribe<lgcb::truth_state_t>("CSM_TRUTH", [this](const lgcb::truth_state_t& m) {
    on_truth(csm_, m);
    ascent_.on_csm(m);
    abort_.on_csm(m);
    terminal_.on_csm(m);
    backup_abort_.on_csm(m);
    retrieval_.on_csm(m);
  });
  b.subscribe<lgcb::voice_pad_t>("LEM_VOICE_PAD", [this](const lgcb::voice_pad_t& m) { backup_abort_.on_voice_pad(m); });
  b.subscribe<lgcb::touchdown_t>("LEM_TOUCHDOWN", [this](const lgcb::touchdown_t& m) { touchdown_.on_touchdown(m); });
  b.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [this](const lgcb::lgc_downlink_t& m) { on_downlink(m); });
  b.subscribe<lgcb::lgc_downlink_t>("CSM_DOWNLINK", [this](const lgcb::lgc_downlink_t& m) {
    csm_cmc_.on_downlink(m);
    backup_abort_.on_cmc_downlink(m);
    retrieval_.on_cmc_downlink(m);
  });
}

bool SummaryRecorder::ready(std::int64_t frame) const {
  // After an impact the truth stops; the run ends on that frame.
  if (impact_) return true;
  auto has = [frame](const Track& t) { return t.last && t.last->frame >= frame; };
  return (!has_lem_ || has(lem_)) && (!has_csm_ || has(csm_));
}

void SummaryRecorder::on_truth(Track& t, const lgcb::truth_state_t& m) {
  if (!t.first) t.first = m;
  t.last = m;
  if (m.phase == 2) impact_ = true;
}

void ComputerReport::on_downlink(const lgcb::lgc_downlink_t& m) {
  for (int i = 0; i < m.n_new_alarms; ++i) alarms_.emplace_back(m.new_alarm_codes[static_cast<std::size_t>(i)], m.new_alarm_t_ns[static_cast<std::size_t>(i)]);
  last_ = m;
}

nlohmann::ordered_json ComputerReport::json() const {
  // The computer's view of itself, not truth.
  const auto& d = *last_;
  nlohmann::ordered_json c;
  c["t_s"] = sim::to_seconds(d.t_ns);
  c["program"] = d.program;
  nlohmann::ordered_json alarms = nlohmann::ordered_json::array();
  for (const auto& [code, t] : alarms_) alarms.push_back({{"code", code}, {"t_s", sim::to_seconds(t)}});
  c["alarms"] = alarms;
  c["restarts_software"] = d.restarts_software;
  c["restarts_hardware"] = d.restarts_hardware;
  c["duty_mean"] = d.duty_mean;
  c["duty_max"] = d.duty_max;
  c["stolen_mean"] = d.stolen_mean;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (int i = 0; i < d.n_values; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::string unit = d.units[k] == "-" || d.units[k].empty() ? "" : "_" + d.units[k];
    values[d.names[k] + unit] = d.values[k];
  }
  c["values"] = values;
  return c;
}

void SummaryRecorder::on_downlink(const lgcb::lgc_downlink_t& m) {
  lem_lgc_.on_downlink(m);
  ascent_.on_downlink(m);
  landing_.on_downlink(m);
  abort_.on_downlink(m);
  rendezvous_.on_downlink(m);
  terminal_.on_downlink(m);
}

nlohmann::ordered_json SummaryRecorder::state_json(const lgcb::truth_state_t& m) const {
  nlohmann::ordered_json j;
  const double r = std::sqrt(m.r_mci_m[0] * m.r_mci_m[0] + m.r_mci_m[1] * m.r_mci_m[1] + m.r_mci_m[2] * m.r_mci_m[2]);
  const double v = std::sqrt(m.v_mci_mps[0] * m.v_mci_mps[0] + m.v_mci_mps[1] * m.v_mci_mps[1] + m.v_mci_mps[2] * m.v_mci_mps[2]);
  j["t_s"] = sim::to_seconds(m.t_ns);
  j["r_mci_ft"] = {m_to_ft(m.r_mci_m[0]), m_to_ft(m.r_mci_m[1]), m_to_ft(m.r_mci_m[2])};
  j["v_mci_fps"] = {m_to_ft(m.v_mci_mps[0]), m_to_ft(m.v_mci_mps[1]), m_to_ft(m.v_mci_mps[2])};
  j["mass_lb"] = kg_to_lb(m.mass_kg);
  j["radius_ft"] = m_to_ft(r);
  j["altitude_ft"] = m_to_ft(r - moon_.radius_m);
  j["speed_fps"] = m_to_ft(v);
  j["phase"] = m.phase == 0 ? "surface" : m.phase == 1 ? "flight" : "impact";
  j["staged"] = m.staged;
  return j;
}

nlohmann::ordered_json SummaryRecorder::summary() const {
  nlohmann::ordered_json j;
  j["moon_profile"] = moon_.name;
  j["end_reason"] = impact_ ? "surface_impact" : backup_abort_.done() ? "arrival" : "duration";
  nlohmann::ordered_json vehicles = nlohmann::ordered_json::object();
  for (const auto& [name, t] : {std::pair<const char*, const Track*>{"lem", &lem_}, {"csm", &csm_}}) {
    if (!t->first) continue;
    vehicles[name]["initial"] = state_json(*t->first);
    vehicles[name]["final"] = state_json(*t->last);
  }
  j["vehicles"] = vehicles;
  if (ascent_.enabled()) j["lem_ascent"] = ascent_.json();
  if (landing_.enabled()) j["lem_landing"] = landing_.json();
  if (abort_.enabled()) j["lem_abort"] = abort_.json();
  if (touchdown_.enabled()) j["lem_touchdown"] = touchdown_.json();
  if (emergency_.enabled()) j["lem_emergency_launch"] = emergency_.json();
  if (backup_abort_.enabled()) j["lem_backup_abort"] = backup_abort_.json();
  if (rendezvous_.enabled()) {
    j["lem_rendezvous"] = rendezvous_.json();
    if (terminal_.enabled()) j["lem_rendezvous"]["terminal"] = terminal_.json();
    if (rendezvous_.final_correction_done() && !terminal_.enabled() && lem_.last && csm_.last) {
      // The final miss (R-446 Figs. 7.30/7.32): both truths coasting on from the end of the run
      // (a run that flies the terminal phase burns again after the 25 nm correction: not a coast).
      auto s6 = [](const lgcb::truth_state_t& m) {
        return std::array<double, 6>{m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2], m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]};
      };
      const CoastApproach ca = coast_closest_approach(s6(*lem_.last), s6(*csm_.last), moon_.mu_m3ps2, 1500.0, 2.0);
      j["lem_rendezvous"]["final_miss_ft"] = m_to_ft(ca.miss_m);
      j["lem_rendezvous"]["final_miss_t_s"] = sim::to_seconds(lem_.last->t_ns) + ca.dt_s;
    }
  }
  if (lem_lgc_.enabled()) {
    // What the LEM's computer said about itself on its downlink: the LGC's view, not truth.
    nlohmann::ordered_json lgc = lem_lgc_.json();
    const nlohmann::ordered_json values = lgc["values"];  // a copy: lgc grows below
    // The navigation error: the LGC's position (valid at PIPTIME) against the truth then.
    if (values.contains("RN.x_ft") && values.contains("PIPTIME_s")) {
      const std::int64_t t_nav = sim::from_seconds(values["PIPTIME_s"].get<double>());
      for (const Past& p : lem_past_) {
        if (p.t_ns != t_nav) continue;
        double e2 = 0.0;
        for (int i = 0; i < 3; ++i) {
          const double dx = values[std::string("RN.") + "xyz"[i] + "_ft"].get<double>() - m_to_ft(p.r_m[static_cast<std::size_t>(i)]);
          e2 += dx * dx;
        }
        lgc["position_error_ft"] = std::sqrt(e2);
        lgc["position_error_t_s"] = sim::to_seconds(t_nav);
      }
    }
    // P20's estimate after its last marks (RNMARK, VNMARK at TMARK) against the truth then.
    mark_error(lgc, values, "RNMARK", "VNMARK", "TMARK_s", "mark");
    j["lem_lgc"] = lgc;
  }
  // The CSM's computer (csm.cmc), from CSM_DOWNLINK: its cycle, duty, alarms and restarts, and
  // the monitoring navigation's LEM estimate (CMRLEM, CMVLEM at CMTMARK) against the truth then.
  if (csm_cmc_.enabled()) {
    nlohmann::ordered_json cmc = csm_cmc_.json();
    const nlohmann::ordered_json values = cmc["values"];
    mark_error(cmc, values, "CMRLEM", "CMVLEM", "CMTMARK_s", "lem");
    j["csm_cmc"] = cmc;
  }
  // The CSM's retrieval (R-446 9.3.2): the SPS burns and the approach from the truth.
  if (retrieval_.enabled()) j["csm_retrieval"] = retrieval_.json();
  return j;
}

void SummaryRecorder::mark_error(nlohmann::ordered_json& out, const nlohmann::ordered_json& values, const std::string& r_name,
                                 const std::string& v_name, const std::string& t_name, const std::string& prefix) const {
  if (!values.contains(r_name + ".x_ft") || !values.contains(t_name) || values[t_name].get<double>() < 0) return;
  const std::int64_t t = sim::from_seconds(values[t_name].get<double>());
  const PastState& p = lem_mark_past_[static_cast<std::size_t>(t / 10'000'000) % kMarkPast];
  if (p.t_ns != t) return;  // older than the record, or not on a frame
  double er = 0.0, ev = 0.0;
  for (int i = 0; i < 3; ++i) {
    const std::string c(1, "xyz"[i]);
    const double dr = values[r_name + "." + c + "_ft"].get<double>() - m_to_ft(p.r_m[static_cast<std::size_t>(i)]);
    const double dv = values[v_name + "." + c + "_fps"].get<double>() - m_to_ft(p.v_mps[static_cast<std::size_t>(i)]);
    er += dr * dr;
    ev += dv * dv;
  }
  out[prefix + "_position_error_ft"] = std::sqrt(er);
  out[prefix + "_velocity_error_fps"] = std::sqrt(ev);
  out[prefix + "_error_t_s"] = sim::to_seconds(t);
}

}  // namespace bench
