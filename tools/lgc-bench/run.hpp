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
  std::string end_reason;  // duration | surface_impact | interrupted
  sim::LockstepStats stats;
  std::int64_t log_events = 0;
};

// Throws cfg::Error (bad scenario, nothing written) or std::runtime_error. A run that fails
// once started (a node process died: end_reason peer_died; a stall: stalled) still writes its
// log, resolved scenario and a summary saying so, then throws naming the cause. SIGINT or
// SIGTERM ends the run at the next frame boundary (end_reason interrupted, no throw); a second
// signal exits at once.
RunResult run_scenario(Scenario& sc, const RunOptions& opt);

// A node process of a multi-process run (lgc-bench node NAME ...): hosts `node` ("truth",
// "lgc") in the run's lockstep order (plan_file), on the run's bus identity; writes what its
// bus counted to report_file.
struct NodeArgs {
  std::string node;
  std::uint64_t run_id = 0;
  std::string plan_file;
  std::string report_file;
};
void run_node(const NodeArgs& args, Scenario& sc);

}  // namespace bench
