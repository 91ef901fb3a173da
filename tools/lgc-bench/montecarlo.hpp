#pragma once
// Seeded variants of a scenario on local cores. Run k's seed is derived from the base seed and
// k, is written beside its result, and `lgc-bench run SCENARIO --seed S` reruns it alone.
// The statistics (DIR/montecarlo.json) are built from the run directories DIR/run_NNNN by one
// aggregation, aggregate_montecarlo(), which the local pool and the Dask driver (tools/lgc-mc,
// through `lgc-bench montecarlo --aggregate`) share: the same runs give the same bytes.
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/lgc-bench/scenario.hpp"

namespace bench {

struct MonteCarloOptions {
  std::string scenario_path;
  std::vector<std::string> sets;
  int runs = 10;
  int jobs = 2;
  std::string out_dir = "out/montecarlo";
  bool progress = false;      // progress on stderr (campaign_progress.hpp)
  bool progress_tty = false;  // as a bar redrawn in place (a terminal), not plain lines
  std::string self_exe;
};

std::uint64_t montecarlo_seed(std::uint64_t base_seed, int run);

// Run k's udpm URL: the base URL's port + 1 + k (wrapping within 1024..65534).
std::string udpm_url_for_run(const std::string& url, int run);

// What run k changes in the scenario besides its seed, as --set arguments of `lgc-bench run`
// (its udpm port, on udpm): what the pool applies to run k, for a driver running it elsewhere.
std::vector<std::string> montecarlo_run_sets(const Scenario& base, int run);

// DIR/run_NNNN, as written in montecarlo.json's run_list.
std::string montecarlo_run_dir(const std::string& out_dir, int run);

// Mean, standard deviation and percentiles of every numeric leaf of the runs' summaries, fed one
// summary at a time: what it keeps is one double per numeric leaf per run (not the parsed
// summaries; in deques, so without a vector's growth slack), and the statistics are exact (the
// same bytes as from all summaries at once).
class SummaryStatistics {
 public:
  void add(const nlohmann::ordered_json& summary);
  // Exact merge: `other`'s runs after this one's (as if they had been added here in that order).
  void merge(const SummaryStatistics& other);
  nlohmann::ordered_json result() const;
  std::size_t values() const;  // doubles held

 private:
  std::map<std::string, std::deque<double>> fields_;
};

nlohmann::ordered_json aggregate_summaries(const std::vector<nlohmann::ordered_json>& summaries);

// Returns the number of failed runs.
int run_montecarlo(const MonteCarloOptions& opt);

// Builds DIR/montecarlo.json from DIR/run_NNNN/summary.json for k < opt.runs, reading one summary
// at a time. A run is failed if it is in `failed` or has no summary.json. Returns the number of
// failed runs. run_montecarlo() ends with it; `lgc-bench montecarlo --aggregate` calls it alone.
int aggregate_montecarlo(const MonteCarloOptions& opt, const std::set<int>& failed = {});

}  // namespace bench
