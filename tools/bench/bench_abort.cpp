// The abort chain's speed (issue 15, Speed: "The chain from separation through an abort at 300 s
// to 500 ft from the CSM runs at 2000x real time or more"): scenarios/r446/abort_chain_hohmann_300
// .yaml, separation, the DOI, the coast, P63 with R12, the abort staged at 300 s (P71), P20's
// midcourse corrections and terminal phase to 500 ft, every unit in the loop. Simulated seconds per
// wall second and per CPU second (the whole run_scenario: on a busy shared host the fairer figure),
// best of N runs, with the log on (the scenario's setting) and off. Prints, never asserts
// (docs/CONVENTIONS.md). Usage: bench_abort [runs] [key=value ...]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/bench/scenario_speed.hpp"

namespace {

using bench_speed::Best;

Best measure(const std::string& file, const std::vector<std::string>& sets, int runs) {
  return bench_speed::measure(file, sets, runs, "lgcb_bench_abort");
}

void print(const char* what, const Best& b) {
  std::printf("  %-44s %8.0f s sim  %7.3f s wall %7.0fx   %7.3f s CPU %7.0fx   (target 2000x)\n", what, b.sim_s, b.wall_s,
              b.sim_s / b.wall_s, b.cpu_s, b.sim_s / b.cpu_s);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> sets;
  for (int i = 2; i < argc; ++i) sets.emplace_back(argv[i]);
  std::printf("bench_abort: separation -> DOI -> P63 -> abort at 300 s (P71) -> P20 -> 500 ft, best of %d\n", runs);
  print("abort_chain_hohmann_300, log on", measure("abort_chain_hohmann_300.yaml", sets, runs));
  std::vector<std::string> off = sets;
  off.emplace_back("log.enabled=false");
  print("abort_chain_hohmann_300, log off", measure("abort_chain_hohmann_300.yaml", off, runs));
  return 0;
}
