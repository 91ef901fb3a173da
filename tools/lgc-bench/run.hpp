#pragma once
// One bench run: builds the components of a scenario on a bus, runs them in lockstep, and
// writes DIR/run.lcmlog and DIR/summary.json.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/core/lockstep.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace bench {

struct RunOptions {
  std::string out_dir;      // empty: write nothing
  bool progress = false;    // a progress line on stderr
  std::string self_exe;     // this executable, to start node processes for udpm
  std::function<void(std::int64_t frame)> on_frame;  // after each frame (tests, benchmarks)
  std::function<void(bus::Bus&)> on_bus;   // the run's bus, once made (tests/fuzz inject messages on it)
};

struct RunResult {
  nlohmann::ordered_json summary;
  sim::LockstepStats stats;
  std::int64_t log_events = 0;
};

// Throws cfg::Error (bad scenario), bus::Error (bus trouble) or std::runtime_error; on any
// failure the output directory holds no summary.json and no run.lcmlog.
RunResult run_scenario(Scenario& sc, const RunOptions& opt);

// A node process of a multi-process run: hosts `node` ("truth") on the scenario's bus.
void run_node(const std::string& node, Scenario& sc);

}  // namespace bench
