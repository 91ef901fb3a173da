// lgc-bench: the bench runner. See README.md and DESIGN.md ("Contracts").
//   lgc-bench run SCENARIO [--out DIR] [--set key.path=value]... [--seed N]
//                          [--transport memq|lcm-memq|udpm] [--realtime X] [--quiet]
//   lgc-bench scenario show SCENARIO [--set key.path=value]...
//   lgc-bench montecarlo SCENARIO --runs N [--jobs J] [--out DIR] [--set ...] [--quiet]
//                                 [--seeds | --aggregate [--failed K,...]]
//   lgc-bench node NAME --scenario FILE --run-id HEX --plan FILE --report FILE
//                                            (internal: one process of a udpm run)
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "sim/core/bus.hpp"
#include "sim/core/config.hpp"
#include "tools/lgc-bench/montecarlo.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

std::string self_exe(const char* argv0) {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

void print_state(const char* vehicle, const nlohmann::ordered_json& v) {
  for (const char* when : {"initial", "final"}) {
    const auto& s = v[when];
    std::printf("  %-4s %-7s t %9.2f s  alt %12.1f ft  speed %9.2f fps  mass %9.1f lb  %s\n", vehicle, when,
                s["t_s"].get<double>(), s["altitude_ft"].get<double>(), s["speed_fps"].get<double>(),
                s["mass_lb"].get<double>(), s["phase"].get<std::string>().c_str());
  }
}

void print_summary(const bench::RunResult& r, const bench::Scenario& sc, const std::string& out) {
  const auto& j = r.summary;
  std::printf("\nlgc-bench: %s (seed %llu)\n", sc.name.c_str(), static_cast<unsigned long long>(sc.seed));
  if (!sc.description.empty()) std::printf("  %s\n", sc.description.c_str());
  std::printf("  %lld frames of %.0f ms, %.2f s sim time, ended by %s\n", static_cast<long long>(j["frames"].get<std::int64_t>()),
              sc.frame_ms, j["duration_s"].get<double>(), j["end_reason"].get<std::string>().c_str());
  for (const auto& [name, v] : j["vehicles"].items()) print_state(name.c_str(), v);
  if (j.contains("lem_lgc")) {
    const auto& l = j["lem_lgc"];
    std::string alarms;
    for (const auto& a : l["alarms"]) alarms += " " + std::to_string(a["code"].get<int>()) + "@" + std::to_string(static_cast<int>(a["t_s"].get<double>())) + "s";
    std::printf("  lgc  P%02d  duty mean %.1f%% max %.1f%% (stolen %.1f%%)  alarms:%s  restarts %d",
                l["program"].get<int>(), 100 * l["duty_mean"].get<double>(), 100 * l["duty_max"].get<double>(),
                100 * l["stolen_mean"].get<double>(), alarms.empty() ? " none" : alarms.c_str(),
                l["restarts_software"].get<int>() + l["restarts_hardware"].get<int>());
    if (l.contains("position_error_ft")) std::printf("  nav error %.1f ft", l["position_error_ft"].get<double>());
    std::printf("\n");
  }
  std::printf("  wall %.3f s: %.0fx real time on %s", r.stats.wall_s, r.stats.wall_s > 0 ? r.stats.sim_s / r.stats.wall_s : 0.0,
              std::string(cfg::name_of(sc.bus.transport)).c_str());
  if (sc.realtime > 0)
    std::printf(" (paced at %gx: %lld frame overruns, worst %.1f ms late)", sc.realtime,
                static_cast<long long>(r.stats.overruns), r.stats.worst_lag_s * 1e3);
  std::printf("\n");
  if (!out.empty()) std::printf("  wrote %s/summary.json and %s/run.lcmlog (%lld events)\n", out.c_str(), out.c_str(), static_cast<long long>(r.log_events));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lgc-bench: the emulated LEM Guidance Computer bench"};
  app.require_subcommand(1);
  std::string scenario_path, out_dir, transport, node_name, node_run_id, node_plan, node_report;
  std::vector<std::string> sets;
  // --seed, --transport and --realtime are read as text and applied as the last --set: the
  // scenario's own checks judge them (a seed of -1 is refused, not wrapped to 2^64-1).
  std::string seed, realtime;
  bool quiet = false;
  int runs = 10, jobs = 2;
  bool mc_seeds = false, mc_aggregate = false;
  std::vector<int> mc_failed;

  auto* run = app.add_subcommand("run", "run a scenario");
  run->add_option("scenario", scenario_path, "scenario YAML file")->required();
  run->add_option("--out", out_dir, "output directory (run.lcmlog, summary.json)");
  run->add_option("--set", sets, "override a scenario field: key.path=value");
  run->add_option("--seed", seed, "scenario seed (as --set seed=N)");
  run->add_option("--transport", transport, "memq | lcm-memq | udpm")->check(CLI::IsMember({"memq", "lcm-memq", "udpm"}));
  run->add_option("--realtime", realtime, "pace at X times real time (0: as fast as possible; as --set realtime=X)");
  run->add_flag("--quiet", quiet, "no progress line or summary table");

  auto* scen = app.add_subcommand("scenario", "scenario tools");
  scen->require_subcommand(1);
  auto* show = scen->add_subcommand("show", "print the fully resolved scenario");
  show->add_option("scenario", scenario_path, "scenario YAML file")->required();
  show->add_option("--set", sets, "override a scenario field: key.path=value");

  auto* mc = app.add_subcommand("montecarlo", "seeded variants of a scenario on local cores");
  mc->add_option("scenario", scenario_path, "scenario YAML file")->required();
  mc->add_option("--runs", runs, "number of runs")->check(CLI::PositiveNumber);
  mc->add_option("--jobs", jobs, "concurrent runs")->check(CLI::PositiveNumber);
  mc->add_option("--out", out_dir, "output directory")->default_val("out/montecarlo");
  mc->add_option("--set", sets, "override a scenario field: key.path=value");
  mc->add_flag("--quiet", quiet, "no progress on stderr");
  auto* mc_seeds_opt = mc->add_flag("--seeds", mc_seeds, "print the runs' seeds as JSON and run nothing (tools/lgc-mc)");
  mc->add_flag("--aggregate", mc_aggregate, "run nothing: build montecarlo.json from the run directories under --out")
      ->excludes(mc_seeds_opt);
  mc->add_option("--failed", mc_failed, "with --aggregate: runs that failed (their directories are not read)")
      ->delimiter(',');

  auto* node = app.add_subcommand("node", "internal: one process of a multi-process run");
  node->add_option("name", node_name)->required();
  node->add_option("--scenario", scenario_path)->required();
  node->add_option("--run-id", node_run_id, "the run's identity on the bus (hex)")->required();
  node->add_option("--plan", node_plan, "the run's lockstep order")->required();
  node->add_option("--report", node_report, "where to write what this node's bus counted");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*run) {
      if (!seed.empty()) sets.push_back("seed=" + seed);
      if (!transport.empty()) sets.push_back("bus.transport=" + transport);
      if (!realtime.empty()) sets.push_back("realtime=" + realtime);
      bench::Scenario sc = bench::load_scenario(scenario_path, sets);
      bench::RunOptions ro;
      ro.out_dir = out_dir;
      ro.progress = !quiet && isatty(STDERR_FILENO);
      ro.self_exe = self_exe(argv[0]);
      const bench::RunResult r = bench::run_scenario(sc, ro);
      if (!quiet) print_summary(r, sc, out_dir);
      if (r.end_reason == "interrupted") {
        std::fprintf(stderr, "lgc-bench: interrupted at frame %lld; summary written\n", static_cast<long long>(r.stats.frames));
        return 130;
      }
    } else if (*show) {
      bench::Scenario sc = bench::load_scenario(scenario_path, sets);
      std::cout << bench::dump_scenario(sc);
    } else if (*mc) {
      bench::MonteCarloOptions mo;
      mo.scenario_path = scenario_path;
      mo.sets = sets;
      mo.runs = runs;
      mo.jobs = jobs;
      mo.out_dir = out_dir;
      mo.progress = !quiet;
      mo.progress_tty = isatty(STDERR_FILENO);
      mo.self_exe = self_exe(argv[0]);
      if (mc_seeds) {
        const bench::Scenario base = bench::load_scenario(scenario_path, sets);
        nlohmann::ordered_json j;
        j["scenario"] = base.name;
        j["base_seed"] = base.seed;
        j["runs"] = runs;
        j["seeds"] = nlohmann::ordered_json::array();
        j["run_sets"] = nlohmann::ordered_json::array();
        for (int k = 0; k < runs; ++k) {
          j["seeds"].push_back(bench::montecarlo_seed(base.seed, k));
          j["run_sets"].push_back(bench::montecarlo_run_sets(base, k));
        }
        std::cout << j.dump() << "\n";
        return 0;
      }
      const int failed = mc_aggregate ? bench::aggregate_montecarlo(mo, std::set<int>(mc_failed.begin(), mc_failed.end()))
                                      : bench::run_montecarlo(mo);
      std::printf("montecarlo: %d runs, %d failed; statistics in %s/montecarlo.json\n", runs, failed, out_dir.c_str());
      return failed == 0 ? 0 : 1;
    } else if (*node) {
      bench::Scenario sc = bench::load_scenario(scenario_path, {});
      bench::NodeArgs na;
      na.node = node_name;
      na.run_id = std::stoull(node_run_id, nullptr, 16);
      na.plan_file = node_plan;
      na.report_file = node_report;
      bench::run_node(na, sc);
    }
  } catch (const cfg::Error& e) {
    std::fprintf(stderr, "lgc-bench: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lgc-bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
