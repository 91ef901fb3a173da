// Truth cost of the powered ascent (R-446 Figs. 6.8 and 6.18 on the bench), before and after
// the burn integrator change of docs/sim.md "Cost of a burn", in the same run:
//   before: sim.integrator.burn_method=adams, defer_small_steps=false (CVODE restarting at
//           order 1 at every attitude command and slew end, as the truth did)
//   after:  the defaults (short segments on the one-step Verner, sub-microsecond attitude steps
//           carried in closed form)
// 1. End to end (lgc-bench's run_scenario, memq, log off): real-time ratio, best of N runs, and
//    the injection the LGC flew to (summary lem_ascent), which must not move.
// 2. The truth alone on the same commands: the LEM effector commands of one run are logged,
//    then replayed frame by frame into sim::TruthSim with each setting: integrator restarts,
//    steps, truth cost per frame, and how far each final state is from a reference (the
//    one-step integrator restarting at every target, at 10x tighter tolerances).
// Prints, never asserts (docs/CONVENTIONS.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lgcb/effector_cmd_t.hpp"
#include "sim/truth/truth_sim.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

struct Setting {
  const char* name;
  std::vector<std::string> sets;
};

const Setting kSettings[2] = {
    {"before", {"sim.integrator.burn_method=adams", "sim.integrator.defer_small_steps=false"}},
    {"after ", {}},
};

struct Case {
  const char* file;
  std::vector<std::string> sets;
};

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Frame {
  std::int64_t t_us;
  lgcb::effector_cmd_t cmd;
};

// LEM_EFFECTORS of one run, every message, in order.
std::vector<Frame> record(const std::string& src, const Case& c) {
  const auto dir = std::filesystem::temp_directory_path() / "lgcb_bench_sim_ascent";
  std::filesystem::remove_all(dir);
  bench::Scenario sc = bench::load_scenario(
      src + "/scenarios/r446/" + c.file,
      concat(c.sets, {"log.enabled=true", "log.periodic_every_n_frames=1000000",
                      "log.event_channels=[LEM_EFFECTORS]"}));
  bench::RunOptions ro;
  ro.out_dir = dir.string();
  bench::run_scenario(sc, ro);
  std::vector<Frame> out;
  lcm::LogFile log((dir / "run.lcmlog").string(), "r");
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    if (e->channel != "LEM_EFFECTORS") continue;
    Frame f{e->timestamp, {}};
    if (f.cmd.decode(e->data, 0, static_cast<int>(e->datalen)) < 0) continue;
    out.push_back(f);
  }
  std::filesystem::remove_all(dir);
  return out;
}

struct Replay {
  double ns_per_frame;
  long resets, steps;
  lgcb::truth_state_t last;
};

// As sim::TruthComponent: at frame k > 0 the latest command published before it, then advance.
Replay replay(const bench::Scenario& sc, const std::vector<Frame>& cmds) {
  sim::TruthSim truth(sc.sim, sc.seed);
  const sim::time_ns frame_ns = sc.frame_ns();
  const std::int64_t frames = sc.frames();
  std::size_t next = 0;
  bool have = false;
  lgcb::effector_cmd_t latest{};
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 1; k < frames; ++k) {
    const std::int64_t before_us = k * frame_ns / 1000;
    while (next < cmds.size() && cmds[next].t_us < before_us) {
      latest = cmds[next++].cmd;
      have = true;
    }
    if (have) truth.command(sim::Vehicle::lem, latest);
    if (truth.advance_to(k * frame_ns).ended) break;
  }
  const double wall = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  Replay r{wall / static_cast<double>(frames), truth.integrator_resets(sim::Vehicle::lem),
           truth.integrator_steps(sim::Vehicle::lem), {}};
  truth.fill_truth(sim::Vehicle::lem, r.last);
  return r;
}

double dist(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

// Usage: bench_sim_ascent [source_dir] [runs per setting]
int main(int argc, char** argv) {
  const std::string src = argc > 1 ? argv[1] : LGCB_SOURCE_DIR;
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const Case cases[] = {
      {"fig6_8.yaml", {"duration_s=446", "log.enabled=false"}},  // perfect IMU
      {"fig6_18.yaml", {"log.enabled=false"}},                   // Fig. 6.17 IMU errors
  };
  for (const Case& c : cases) {
    std::printf("%s (446 s: 20 s on the surface, the 421 s burn, coast):\n", c.file);
    for (const Setting& s : kSettings) {
      double best = 1e300;
      bench::RunResult r;
      for (int i = 0; i < reps; ++i) {
        bench::Scenario sc = bench::load_scenario(src + "/scenarios/r446/" + c.file, concat(c.sets, s.sets));
        bench::RunOptions ro;  // no output directory: nothing written
        r = bench::run_scenario(sc, ro);
        best = std::min(best, r.stats.wall_s);
      }
      const auto& a = r.summary["lem_ascent"];
      std::printf("  %s end to end: %6.0fx real time (best of %d, %.3f s wall, %.2f us per frame); "
                  "burn %.2f s, V1 %.4f fps, gamma %+.5f deg, altitude %.2f ft\n",
                  s.name, r.stats.sim_s / best, reps, best, best / static_cast<double>(r.stats.frames) * 1e6,
                  a.value("burn_s", 0.0), a.value("injection_velocity_fps", 0.0),
                  a.value("injection_flight_path_deg", 0.0), a.value("injection_altitude_ft", 0.0));
    }
    const std::vector<Frame> cmds = record(src, c);
    // Reference for the truth-alone runs: the one-step integrator restarting at every target
    // (no closed form; its restarts add no order-1 error) at 10x tighter tolerances.
    const Setting reference{"ref   ", {"sim.integrator.burn_method=erk", "sim.integrator.defer_small_steps=false",
                                       "sim.integrator.rtol=1e-13", "sim.integrator.atol_position_m=1e-7",
                                       "sim.integrator.atol_velocity_mps=1e-10", "sim.integrator.atol_dv_sensed_mps=1e-12"}};
    const Setting* settings[3] = {&kSettings[0], &kSettings[1], &reference};
    Replay rr[3];
    for (int i = 0; i < 3; ++i) {
      bench::Scenario sc = bench::load_scenario(src + "/scenarios/r446/" + c.file, concat(c.sets, settings[i]->sets));
      rr[i] = replay(sc, cmds);
    }
    for (int i = 0; i < 3; ++i)
      std::printf("  %s truth alone on the run's %zu LEM commands: %6ld integrator restarts, %6ld steps, "
                  "%5.0f ns per frame; minus the reference at the end: |dr| %.2e m, |dv| %.2e m/s, "
                  "|d dv_sensed| %.2e m/s\n",
                  settings[i]->name, cmds.size(), rr[i].resets, rr[i].steps, rr[i].ns_per_frame,
                  dist(rr[i].last.r_mci_m, rr[2].last.r_mci_m), dist(rr[i].last.v_mci_mps, rr[2].last.v_mci_mps),
                  dist(rr[i].last.dv_sensed_mci_mps, rr[2].last.dv_sensed_mci_mps));
    std::printf("  after - before at the end: |dr| %.3e m, |dv| %.3e m/s, |d dv_sensed| %.3e m/s, dm %.1e kg\n",
                dist(rr[1].last.r_mci_m, rr[0].last.r_mci_m), dist(rr[1].last.v_mci_mps, rr[0].last.v_mci_mps),
                dist(rr[1].last.dv_sensed_mci_mps, rr[0].last.dv_sensed_mci_mps),
                rr[1].last.mass_kg - rr[0].last.mass_kg);
  }
  return 0;
}
