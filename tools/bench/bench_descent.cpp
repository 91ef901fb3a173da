// The powered landing's speed (issue 14, Speed): scenarios/r446/landing_hohmann.yaml from 40 s
// before perilune to touchdown (SERVICER and P63-P66 in the LGC on its words, the IMU and CDU
// models, the truth with the throttled descent engine), as simulated seconds per wall second
// against the 2000x target, best of N runs, with the log on (the scenario's setting) and off,
// and with any extra `--set` the caller gives (e.g. the landing radar on a terrain mesh).
// Prints, never asserts (docs/CONVENTIONS.md). Usage: bench_descent [runs] [key=value ...]
#include <algorithm>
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
};

Best measure(const std::string& file, const std::vector<std::string>& sets, int runs) {
  const std::string path = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file;
  const auto out = std::filesystem::temp_directory_path() / "lgcb_bench_descent";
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
  }
  std::filesystem::remove_all(out);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> extra;
  for (int i = 2; i < argc; ++i) extra.emplace_back(argv[i]);
  constexpr double kTarget = 2000.0;
  for (const char* file : {"landing_hohmann.yaml", "landing_equal_period.yaml"}) {
    std::printf("%s (TIG - 40 s to touchdown), best of %d, target %.0fx real time\n", file, runs, kTarget);
    for (const auto& [name, sets] : {std::pair<const char*, std::vector<std::string>>{"log on ", {}},
                                     {"log off", {"log.enabled=false"}}}) {
      std::vector<std::string> all = sets;
      all.insert(all.end(), extra.begin(), extra.end());
      const Best b = measure(file, all, runs);
      const double ratio = b.sim_s / b.wall_s;
      std::printf("  %s: %.0f s simulated in %.3f s wall: %.0fx real time, %.2f of the target\n", name, b.sim_s,
                  b.wall_s, ratio, ratio / kTarget);
    }
  }
  return 0;
}
