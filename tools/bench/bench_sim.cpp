// Wall cost of the truth simulation per 10 ms frame in the default two-vehicle coast (CSM in an
// 80 nm orbit, LEM resting at its site): advance_to + fill_truth for both vehicles, and the same
// with an unchanged effector command each frame (what the bus wrapper sends). Prints, never
// asserts (docs/CONVENTIONS.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "sim/truth/truth_sim.hpp"

namespace {

double cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

struct Cost {
  double wall_ns, cpu_ns;
};

Cost run(const sim::SimConfig& cfg, bool with_commands, long frames, long* csm_steps) {
  sim::TruthSim truth(cfg, 1);
  lgcb::effector_cmd_t cmd{};
  cmd.descent_throttle = 1.0;
  cmd.q_cmd_body_to_mci[0] = 1.0;
  lgcb::truth_state_t lem{}, csm{};
  double checksum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_ns();
  for (long k = 1; k <= frames; ++k) {
    const sim::time_ns t = k * sim::kDefaultFrameNs;
    if (with_commands) {
      cmd.t_ns = t - sim::kDefaultFrameNs;
      truth.command(sim::Vehicle::lem, cmd);
      truth.command(sim::Vehicle::csm, cmd);
    }
    truth.advance_to(t);
    truth.fill_truth(sim::Vehicle::lem, lem);
    truth.fill_truth(sim::Vehicle::csm, csm);
    checksum += csm.r_mci_m[0] + lem.r_mci_m[1];
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = cpu_ns();
  *csm_steps = truth.integrator_steps(sim::Vehicle::csm);
  if (checksum == 0.123) std::printf("-");  // keep the loop observable
  const double n = static_cast<double>(frames);
  return {std::chrono::duration<double, std::nano>(t1 - t0).count() / n, (c1 - c0) / n};
}

}  // namespace

// Usage: bench_sim [atol_velocity_mps]  (to see what the integrator tolerance costs)
int main(int argc, char** argv) {
  sim::SimConfig cfg;
  if (argc > 1) cfg.integrator.atol_velocity_mps = std::atof(argv[1]);
  const long frames = 1'000'000;  // 10,000 s of sim time, longer than one CSM orbit
  long steps = 0;
  const Cost plain = run(cfg, false, frames, &steps);
  std::printf("bench_sim: default coast, %ld frames of 10 ms: %.0f ns/frame wall, %.0f ns/frame "
              "CPU (CSM CVODE steps %ld, %.0f frames per step), sim/wall %.0fx\n",
              frames, plain.wall_ns, plain.cpu_ns, steps,
              static_cast<double>(frames) / static_cast<double>(steps), 1e7 / plain.wall_ns);
  const Cost cmds = run(cfg, true, frames, &steps);
  std::printf("bench_sim: with an unchanged command per vehicle per frame: %.0f ns/frame wall, "
              "%.0f ns/frame CPU\n", cmds.wall_ns, cmds.cpu_ns);
  return 0;
}
