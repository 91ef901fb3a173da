#pragma once
// Seeded variants of a scenario on local cores. Run k's seed is derived from the base seed and
// k, is written beside its result, and `lgc-bench run SCENARIO --seed S` reruns it alone.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bench {

struct MonteCarloOptions {
  std::string scenario_path;
  std::vector<std::string> sets;
  int runs = 10;
  int jobs = 2;
  std::string out_dir = "out/montecarlo";
  bool progress = false;
  std::string self_exe;
};

std::uint64_t montecarlo_seed(std::uint64_t base_seed, int run);

// Run k's udpm URL: the base URL's port + 1 + k (wrapping within 1024..65534).
std::string udpm_url_for_run(const std::string& url, int run);

// Mean, standard deviation and percentiles of every numeric leaf of the runs' summaries.
nlohmann::ordered_json aggregate_summaries(const std::vector<nlohmann::ordered_json>& summaries);

// Returns the number of failed runs.
int run_montecarlo(const MonteCarloOptions& opt);

}  // namespace bench
