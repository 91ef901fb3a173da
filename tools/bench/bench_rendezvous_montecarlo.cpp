// The standard ascent rendezvous Monte Carlo flown by the LGC (issue 6: 200 runs in under 2 min
// on 2 cores): `lgc-bench montecarlo` of scenarios/r446/p20_fig7_22.yaml (Fig. 7.22, injection
// errors drawn per seed) with the log off, timed by the wall clock. Prints the wall time, the
// ratio to the 120 s target, the time per run and per core, and the campaign's Fig. 7.22 sum;
// asserts nothing.
//   bench_rendezvous_montecarlo [RUNS [JOBS [SCENARIO]]]   (200, 2, the Fig. 7.22 scenario)
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/lgc-bench/montecarlo.hpp"

int main(int argc, char** argv) {
  constexpr double kTargetS = 120.0;
  bench::MonteCarloOptions opt;
  opt.runs = argc > 1 ? std::stoi(argv[1]) : 200;
  opt.jobs = argc > 2 ? std::stoi(argv[2]) : 2;
  opt.scenario_path = argc > 3 ? argv[3] : std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_fig7_22.yaml";
  opt.sets = {"log.enabled=false"};
  opt.out_dir = (std::filesystem::temp_directory_path() / ("lgcb_bench_rndz_mc_" + std::to_string(getpid()))).string();
  const auto t0 = std::chrono::steady_clock::now();
  const int failed = bench::run_montecarlo(opt);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream in(opt.out_dir + "/montecarlo.json");
  const auto mc = nlohmann::json::parse(in);
  std::printf("rendezvous Monte Carlo: %s, %d runs on %d jobs, %d failed\n", opt.scenario_path.c_str(), opt.runs, opt.jobs,
              failed);
  std::printf("  wall %.1f s; target %.0f s for 200 runs on 2 cores: ratio %.2f (scaled to 200 runs: %.2f)\n", wall_s,
              kTargetS, wall_s / kTargetS, wall_s * 200.0 / opt.runs / kTargetS);
  std::printf("  %.3f s per run wall, %.3f s per run per job\n", wall_s / opt.runs, wall_s * opt.jobs / opt.runs);
  if (mc.contains("lem_rendezvous_midcourse")) {
    const auto& m = mc["lem_rendezvous_midcourse"];
    std::printf("  Fig. 7.22 sum of rms Delta-V %.1f fps (R-446 27 on the first row), mean total %.1f fps\n",
                m["sum_rms_dv_fps"].get<double>(), m["total_dv_commanded_fps"]["mean"].get<double>());
  }
  std::filesystem::remove_all(opt.out_dir);
  return failed == 0 ? 0 : 1;
}
