// Issue 19's campaign target: a 1000-run Monte Carlo of the whole chain (scenarios/r446/
// chain_fig7_34.yaml, lift-off to 500 ft, log off) in under 5 minutes on 2 cores. Runs the local
// pool (`lgc-bench montecarlo`'s) and prints the wall time against the target (scaled to 1000 runs
// when fewer are asked), the CPU per run and the largest run's memory; asserts nothing
// (docs/CONVENTIONS.md). A shorter campaign measures the same rate: its runs are alike.
//   bench_montecarlo [RUNS [JOBS]]   (1000, 2)
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tools/lgc-bench/montecarlo.hpp"

int main(int argc, char** argv) {
  constexpr double kTargetS = 300.0;  // issue 19: 1000 runs in under 5 minutes
  constexpr int kTargetRuns = 1000;
  bench::MonteCarloOptions opt;
  opt.runs = argc > 1 ? std::stoi(argv[1]) : kTargetRuns;
  opt.jobs = argc > 2 ? std::stoi(argv[2]) : 2;
  opt.scenario_path = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/chain_fig7_34.yaml";
  opt.sets = {"log.enabled=false"};
  opt.out_dir = (std::filesystem::temp_directory_path() / ("lgcb_bench_mc_" + std::to_string(getpid()))).string();
  const auto t0 = std::chrono::steady_clock::now();
  const int failed = bench::run_montecarlo(opt);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  const double cpu_s = static_cast<double>(children.ru_utime.tv_sec + children.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(children.ru_utime.tv_usec + children.ru_stime.tv_usec);
  const double wall_1000_s = wall_s * kTargetRuns / opt.runs;
  std::printf("chain Monte Carlo: %d runs on %d jobs, %d failed\n", opt.runs, opt.jobs, failed);
  std::printf("  wall %.1f s (%.1f s scaled to %d runs); target %.0f s: %.2f of the target's time (%s)\n", wall_s,
              wall_1000_s, kTargetRuns, kTargetS, wall_1000_s / kTargetS,
              wall_1000_s <= kTargetS ? "met" : "not met");
  std::printf("  %.3f s CPU per run; the largest run's peak RSS %.1f MB (RUSAGE_CHILDREN)\n", cpu_s / opt.runs,
              static_cast<double>(children.ru_maxrss) / 1024.0);
  std::filesystem::remove_all(opt.out_dir);
  return failed == 0 ? 0 : 1;
}
