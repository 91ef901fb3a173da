#include "tools/lgc-bench/montecarlo.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>

#include "sim/core/random.hpp"
#include "tools/lgc-bench/campaign_progress.hpp"
#include "tools/lgc-bench/midcourse_statistics.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace fs = std::filesystem;

namespace bench {

std::uint64_t montecarlo_seed(std::uint64_t base_seed, int run) {
  // Kept within 2^53 so the seed prints exactly in JSON and on a command line.
  return sim::derive_seed(base_seed, "montecarlo.run." + std::to_string(run)) >> 11;
}

std::string udpm_url_for_run(const std::string& url, int run) {
  const auto colon = url.rfind(':');
  const auto end = url.find('?', colon == std::string::npos ? 0 : colon);
  if (colon == std::string::npos || colon < std::string("udpm://").size()) return url;
  const std::string digits = url.substr(colon + 1, end == std::string::npos ? std::string::npos : end - colon - 1);
  int port = 0;
  try {
    port = std::stoi(digits);
  } catch (const std::exception&) {
    return url;
  }
  const int p = 1024 + (port - 1024 + 1 + run) % (65535 - 1024);
  return url.substr(0, colon + 1) + std::to_string(p) + (end == std::string::npos ? "" : url.substr(end));
}

namespace {

void collect_numeric(const nlohmann::ordered_json& j, const std::string& path, std::map<std::string, std::deque<double>>& out) {
  if (j.is_number() && !j.is_boolean()) {
    out[path].push_back(j.get<double>());
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) collect_numeric(v, path.empty() ? k : path + "." + k, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect_numeric(j[i], path + "[" + std::to_string(i) + "]", out);
  }
}

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.size() == 1) return sorted[0];
  const double pos = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

void SummaryStatistics::add(const nlohmann::ordered_json& summary) { collect_numeric(summary, "", fields_); }

void SummaryStatistics::merge(const SummaryStatistics& other) {
  for (const auto& [name, xs] : other.fields_) {
    auto& mine = fields_[name];
    mine.insert(mine.end(), xs.begin(), xs.end());
  }
}

std::size_t SummaryStatistics::values() const {
  std::size_t n = 0;
  for (const auto& [name, xs] : fields_) n += xs.size();
  return n;
}

nlohmann::ordered_json SummaryStatistics::result() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  std::vector<double> xs;
  for (const auto& [name, values] : fields_) {
    xs.assign(values.begin(), values.end());
    const double n = static_cast<double>(xs.size());
    double mean = 0;
    for (double x : xs) mean += x;
    mean /= n;
    double ss = 0;
    for (double x : xs) ss += (x - mean) * (x - mean);
    std::sort(xs.begin(), xs.end());
    nlohmann::ordered_json f;
    f["n"] = xs.size();
    f["mean"] = mean;
    f["std"] = xs.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    f["min"] = xs.front();
    f["p05"] = percentile(xs, 5);
    f["p50"] = percentile(xs, 50);
    f["p95"] = percentile(xs, 95);
    f["max"] = xs.back();
    out[name] = f;
  }
  return out;
}

nlohmann::ordered_json aggregate_summaries(const std::vector<nlohmann::ordered_json>& summaries) {
  SummaryStatistics st;
  for (const auto& s : summaries) st.add(s);
  return st.result();
}

std::vector<std::string> montecarlo_run_sets(const Scenario& base, int run) {
  if (base.bus.transport == Transport::udpm) return {"bus.udpm_url=" + udpm_url_for_run(base.bus.udpm_url, run)};
  return {};
}

std::string montecarlo_run_dir(const std::string& out_dir, int run) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%04d", run);
  return (fs::path(out_dir) / name).string();
}

int run_montecarlo(const MonteCarloOptions& opt) {
  Scenario base = load_scenario(opt.scenario_path, opt.sets);  // bad input fails here, once
  fs::create_directories(opt.out_dir);
  fs::remove(fs::path(opt.out_dir) / "montecarlo.json");
  auto run_dir = [&](int k) { return montecarlo_run_dir(opt.out_dir, k); };
  CampaignProgress progress(!opt.progress ? CampaignProgress::Mode::off
                            : opt.progress_tty ? CampaignProgress::Mode::bar
                                               : CampaignProgress::Mode::lines,
                            opt.runs);
  progress.update(0, 0);

  // Each run is a child process: its memory is returned when it exits, so a campaign's memory
  // does not grow with the number of runs.
  std::map<pid_t, int> running;
  std::vector<int> failed;
  int next = 0, finished = 0;
  auto reap_one = [&] {
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid <= 0) return;
    const int k = running[pid];
    running.erase(pid);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failed.push_back(k);
    ++finished;
    progress.update(finished, static_cast<int>(failed.size()));
  };
  while (next < opt.runs || !running.empty()) {
    while (next < opt.runs && static_cast<int>(running.size()) < opt.jobs) {
      const int k = next++;
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("fork failed");
      if (pid == 0) {
        int rc = 0;
        try {
          Scenario sc = base;
          sc.seed = montecarlo_seed(base.seed, k);
          // udpm: each run on a port of its own (the runs' identities keep them apart anyway;
          // their own ports spare each the others' traffic).
          if (sc.bus.transport == Transport::udpm) sc.bus.udpm_url = udpm_url_for_run(sc.bus.udpm_url, k);
          RunOptions ro;
          ro.out_dir = run_dir(k);
          ro.self_exe = opt.self_exe;
          // An interrupted run is not a result: it counts as failed.
          if (run_scenario(sc, ro).end_reason == "interrupted") rc = 130;
        } catch (const std::exception& e) {
          std::fprintf(stderr, "\nmontecarlo run %d: %s\n", k, e.what());
          rc = 1;
        }
        std::fflush(nullptr);
        _exit(rc);
      }
      running[pid] = k;
    }
    reap_one();
  }
  progress.finish(finished, static_cast<int>(failed.size()));
  return aggregate_montecarlo(opt, std::set<int>(failed.begin(), failed.end()));
}

int aggregate_montecarlo(const MonteCarloOptions& opt, const std::set<int>& failed) {
  const Scenario base = load_scenario(opt.scenario_path, opt.sets);
  // One summary at a time: the statistics keep one double per numeric leaf and run, and the
  // midcourse statistics only the few numbers per run they read.
  SummaryStatistics statistics;
  MidcourseStatistics midcourse;
  int n_failed = 0;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (int k = 0; k < opt.runs; ++k) {
    const std::string dir = montecarlo_run_dir(opt.out_dir, k);
    const fs::path summary = fs::path(dir) / "summary.json";
    nlohmann::ordered_json r;
    r["run"] = k;
    r["seed"] = montecarlo_seed(base.seed, k);
    r["dir"] = dir;
    const bool ok = failed.count(k) == 0 && fs::exists(summary);
    r["ok"] = ok;
    if (ok) {
      std::ifstream in(summary);
      const auto s = nlohmann::ordered_json::parse(in);
      statistics.add(s);
      midcourse.add(s);
    } else {
      ++n_failed;
    }
    runs.push_back(r);
  }
  nlohmann::ordered_json mc;
  mc["scenario"] = base.name;
  mc["base_seed"] = base.seed;
  mc["runs"] = opt.runs;
  mc["failed"] = n_failed;
  mc["rerun"] = "lgc-bench run " + opt.scenario_path + " --seed SEED  (SEED from runs[k].seed)";
  mc["statistics"] = statistics.result();
  if (auto m = midcourse.result(); !m.is_null()) mc["lem_rendezvous_midcourse"] = m;
  mc["run_list"] = runs;
  fs::create_directories(opt.out_dir);
  const std::string path = (fs::path(opt.out_dir) / "montecarlo.json").string();
  std::ofstream(path + ".partial") << mc.dump(2) << "\n";
  fs::rename(path + ".partial", path);
  return n_failed;
}

}  // namespace bench
