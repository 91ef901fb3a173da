// The two-computer rendezvous's speed (issue 16, Speed: "the LEM active, the CSM monitoring, at
// 1500x real time or more in one process"): R-446 Fig. 7.30 case 1's 2100 s coast with the LGC's
// P20 and the CMC's monitoring navigation (scenarios/r446/cmc_monitor_case01.yaml), the same with
// the data link's reports and flags (cmc_monitor_flag_case01.yaml), and the LGC alone
// (p20_standard_ascent.yaml) beside them, as simulated seconds per wall second (the lockstep's)
// and per CPU second (the whole run_scenario: on a busy shared host the fairer figure), best of N
// runs, with the log as the scenario sets it and off. Prints, never asserts (docs/CONVENTIONS.md).
// Usage: bench_two_computers [runs]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tools/bench/scenario_speed.hpp"

namespace {

void print_ratio(const char* name, const bench_speed::Best& b, double target) {
  const double ratio = b.sim_s / b.wall_s;
  std::printf("  %-44s %.0f s simulated in %.3f s wall: %5.0fx real time, %.2f of the target (CPU %.3f s: %.0fx)\n", name,
              b.sim_s, b.wall_s, ratio, ratio / target, b.cpu_s, b.sim_s / b.cpu_s);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
  const double target = 1500.0;
  std::printf("two-computer rendezvous, best of %d, target %.0fx:\n", runs, target);
  const std::vector<std::string> no_log{"log.enabled=false"};
  const auto m = [&](const char* file, const std::vector<std::string>& sets) {
    return bench_speed::measure(file, sets, runs, "lgcb_bench_two_computers");
  };
  print_ratio("LGC alone (p20_standard_ascent), log", m("p20_standard_ascent.yaml", {}), target);
  print_ratio("LGC alone (p20_standard_ascent), no log", m("p20_standard_ascent.yaml", no_log), target);
  print_ratio("LGC + CMC monitoring, log", m("cmc_monitor_case01.yaml", {}), target);
  print_ratio("LGC + CMC monitoring, no log", m("cmc_monitor_case01.yaml", no_log), target);
  print_ratio("LGC + CMC + data link flags, log", m("cmc_monitor_flag_case01.yaml", {}), target);
  print_ratio("LGC + CMC + data link flags, no log", m("cmc_monitor_flag_case01.yaml", no_log), target);
  return 0;
}
