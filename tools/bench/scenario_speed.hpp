#pragma once
// A scenario's speed for the benchmarks: simulated seconds per wall second (the lockstep's wall
// time) and per CPU second (the whole run_scenario, all threads: on a busy shared host the fairer
// figure), best of N runs, the run's output in a scratch directory removed after.
#include <algorithm>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace bench_speed {

struct Best {
  double sim_s = 0, wall_s = 1e30, cpu_s = 1e30;
};

// The process's CPU time (all its threads).
inline double cpu_now_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// scenarios/r446/<file> with the `key=value` sets, best of `runs`.
inline Best measure(const std::string& file, const std::vector<std::string>& sets, int runs, const std::string& scratch) {
  const std::string path = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file;
  const auto out = std::filesystem::temp_directory_path() / scratch;
  Best b;
  for (int i = 0; i < runs; ++i) {
    std::filesystem::remove_all(out);
    bench::Scenario sc = bench::load_scenario(path, sets);
    bench::RunOptions opt;
    opt.out_dir = out.string();
    const double cpu0 = cpu_now_s();
    const bench::RunResult r = bench::run_scenario(sc, opt);
    b.cpu_s = std::min(b.cpu_s, cpu_now_s() - cpu0);
    if (r.stats.wall_s < b.wall_s) {
      b.wall_s = r.stats.wall_s;
      b.sim_s = r.stats.sim_s;
    }
  }
  std::filesystem::remove_all(out);
  return b;
}

}  // namespace bench_speed
