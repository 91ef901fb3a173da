#include "tools/lgc-bench/midcourse_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "sim/core/random.hpp"

namespace bench {

namespace {

struct Run {
  std::vector<double> t_decision_s, t_ignition_s, dv_cmd_fps;
  std::vector<std::string> kind;
  double total_cmd_fps = 0, total_meas_fps = 0;
  double miss_ft = -1;
  double pos_ratio = -1, vel_ratio = -1;  // error / sigma at the last mark
};

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double x = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

double mean(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  return v.empty() ? 0.0 : m / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Fig. 7.22's total: the sum over corrections of the rms magnitude, over the given runs.
double sum_rms(const std::vector<const Run*>& runs, std::size_t n_corr) {
  double total = 0;
  for (std::size_t k = 0; k < n_corr; ++k) {
    double s = 0;
    for (const Run* r : runs) s += r->dv_cmd_fps[k] * r->dv_cmd_fps[k];
    total += std::sqrt(s / static_cast<double>(runs.size()));
  }
  return total;
}

nlohmann::ordered_json spread(const std::vector<double>& v) {
  nlohmann::ordered_json j;
  j["n"] = v.size();
  j["mean"] = mean(v);
  j["std"] = sd(v);
  // Normal interval of the mean (the runs are independent; n >= 100 in the figures' use).
  const double half = 1.96 * sd(v) / std::sqrt(static_cast<double>(std::max<std::size_t>(v.size(), 1)));
  j["mean_95"] = {mean(v) - half, mean(v) + half};
  j["p025"] = quantile(v, 0.025);
  j["p50"] = quantile(v, 0.5);
  j["p975"] = quantile(v, 0.975);
  return j;
}

}  // namespace

struct MidcourseStatistics::Runs {
  std::vector<Run> runs;
};

MidcourseStatistics::MidcourseStatistics() : runs_(std::make_unique<Runs>()) {}
MidcourseStatistics::~MidcourseStatistics() = default;

nlohmann::ordered_json midcourse_statistics(const std::vector<nlohmann::ordered_json>& summaries) {
  MidcourseStatistics st;
  for (const auto& s : summaries) st.add(s);
  return st.result();
}

void MidcourseStatistics::add(const nlohmann::ordered_json& s) {
  if (!s.contains("lem_rendezvous") || !s["lem_rendezvous"].contains("corrections")) return;
  const auto& r = s["lem_rendezvous"];
  Run run;
  for (const auto& c : r["corrections"]) {
    run.t_decision_s.push_back(c[0].get<double>());
    run.t_ignition_s.push_back(c[1].get<double>());
    run.kind.push_back(c[2].get<std::string>());
    run.dv_cmd_fps.push_back(c[3].get<double>());
    run.total_cmd_fps += c[3].get<double>();
    run.total_meas_fps += c[4].get<double>();
  }
  if (r.contains("final_miss_ft")) run.miss_ft = r["final_miss_ft"].get<double>();
  if (r.contains("sigma_position_ft") && r["sigma_position_ft"].get<double>() > 0) {
    run.pos_ratio = r["position_error_ft"].get<double>() / r["sigma_position_ft"].get<double>();
    run.vel_ratio = r["velocity_error_fps"].get<double>() / r["sigma_velocity_fps"].get<double>();
  }
  runs_->runs.push_back(std::move(run));
}

nlohmann::ordered_json MidcourseStatistics::result() const {
  const std::vector<Run>& runs = runs_->runs;
  if (runs.empty()) return nullptr;

  std::map<std::size_t, int> counts;
  for (const Run& r : runs) ++counts[r.dv_cmd_fps.size()];
  std::size_t modal = 0;
  int modal_n = -1;
  for (const auto& [k, n] : counts)
    if (n > modal_n) modal = k, modal_n = n;
  std::vector<const Run*> m_runs;
  for (const Run& r : runs)
    if (r.dv_cmd_fps.size() == modal) m_runs.push_back(&r);

  nlohmann::ordered_json j;
  j["runs"] = runs.size();
  nlohmann::ordered_json hist = nlohmann::ordered_json::object();
  for (const auto& [k, n] : counts) hist[std::to_string(k)] = n;
  j["corrections_count"] = hist;
  j["modal_corrections"] = modal;
  j["modal_fraction"] = static_cast<double>(modal_n) / static_cast<double>(runs.size());
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < modal; ++k) {
    std::vector<double> td, ti, dv;
    std::map<std::string, int> kinds;
    for (const Run* r : m_runs) {
      td.push_back(r->t_decision_s[k]);
      ti.push_back(r->t_ignition_s[k]);
      dv.push_back(r->dv_cmd_fps[k]);
      ++kinds[r->kind[k]];
    }
    double s2 = 0;
    for (double x : dv) s2 += x * x;
    nlohmann::ordered_json c;
    c["kind"] = std::max_element(kinds.begin(), kinds.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    c["t_decision_median_s"] = quantile(td, 0.5);
    c["t_ignition_median_s"] = quantile(ti, 0.5);
    c["rms_dv_fps"] = std::sqrt(s2 / static_cast<double>(dv.size()));
    c["mean_dv_fps"] = mean(dv);
    per.push_back(c);
  }
  j["per_correction"] = per;
  j["sum_rms_dv_fps"] = sum_rms(m_runs, modal);
  {
    // Percentile bootstrap over the runs, a fixed stream so the file is the same every time.
    sim::Rng rng(1, "montecarlo.bootstrap");
    std::vector<double> boots;
    std::vector<const Run*> pick(m_runs.size());
    for (int b = 0; b < 2000; ++b) {
      for (auto& p : pick) p = m_runs[std::min(m_runs.size() - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(m_runs.size())))];
      boots.push_back(sum_rms(pick, modal));
    }
    j["sum_rms_dv_fps_95"] = {quantile(boots, 0.025), quantile(boots, 0.975)};
  }
  std::vector<double> tc, tm, miss, pr, vr;
  for (const Run& r : runs) {
    tc.push_back(r.total_cmd_fps);
    tm.push_back(r.total_meas_fps);
    if (r.miss_ft >= 0) miss.push_back(r.miss_ft);
    if (r.pos_ratio >= 0) pr.push_back(r.pos_ratio * r.pos_ratio), vr.push_back(r.vel_ratio * r.vel_ratio);
  }
  j["total_dv_commanded_fps"] = spread(tc);
  j["total_dv_measured_fps"] = spread(tm);
  j["final_miss_ft"] = spread(miss);
  j["last_mark_position_error_over_sigma_rms"] = std::sqrt(mean(pr));
  j["last_mark_velocity_error_over_sigma_rms"] = std::sqrt(mean(vr));
  return j;
}

}  // namespace bench
