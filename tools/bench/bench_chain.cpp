// The whole chain's speed (issue 6, Speed): scenarios/r446/chain_fig7_34.yaml from lift-off to
// the docking range (P12, P20 with its midcourse corrections and terminal phase, every model and
// the LGC on, lockstep in one process), as simulated seconds per wall second against issue 6's
// 2000x floor and issue 19's 4000x / 6000x targets, best of N runs, with the log on (the
// scenario's setting) and off. Prints, never asserts (docs/CONVENTIONS.md). Usage: bench_chain [runs]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

struct Best {
  double sim_s = 0, wall_s = 1e30;
  double t_500ft_s = -1;
};

Best measure(const std::vector<std::string>& sets, int runs) {
  const std::string path = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/chain_fig7_34.yaml";
  const auto out = std::filesystem::temp_directory_path() / "lgcb_bench_chain";
  Best b;
  for (int i = 0; i < runs; ++i) {
    std::filesystem::remove_all(out);
    bench::Scenario sc = bench::load_scenario(path, sets);
    bench::RunOptions opt;
    opt.out_dir = out.string();
    const bench::RunResult r = bench::run_scenario(sc, opt);
    if (r.stats.wall_s < b.wall_s) {
      b.wall_s = r.stats.wall_s;
      b.sim_s = r.stats.sim_s;
    }
    const auto& s = r.summary;
    if (s.contains("lem_rendezvous") && s["lem_rendezvous"].contains("terminal"))
      b.t_500ft_s = s["lem_rendezvous"]["terminal"]["truth_t_500ft_s"].get<double>();
  }
  std::filesystem::remove_all(out);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  // Issue 6's floor for the chain, and issue 19's targets: 4000x with the log, 6000x without.
  constexpr double kFloor = 2000.0;
  std::printf("chain_fig7_34 (lift-off to 500 ft), best of %d; floor %.0fx, targets 4000x (log on) and 6000x (log off)\n",
              runs, kFloor);
  struct Case {
    const char* name;
    std::vector<std::string> sets;
    double target;
  };
  for (const Case& c : {Case{"log on ", {}, 4000.0}, Case{"log off", {"log.enabled=false"}, 6000.0}}) {
    const Best b = measure(c.sets, runs);
    const double ratio = b.sim_s / b.wall_s;
    std::printf("  %s: %.0f s simulated in %.2f s wall: %.0fx real time, %.2f of the floor, %.2f of the %.0fx target"
                " (500 ft at %.1f s)\n",
                c.name, b.sim_s, b.wall_s, ratio, ratio / kFloor, ratio / c.target, c.target, b.t_500ft_s);
  }
  return 0;
}
