// udpm against memq in the same sitting (issue 12, item 9): Fig. 6.8 and the rendezvous chain,
// unpaced, as simulated seconds per wall second, three processes over loopback multicast (the
// truth, the LGC, the rest) beside one process on the bench's queue; the wall time per 10 ms
// frame; and whether the two summaries agree field for field. Prints, never asserts
// (docs/CONVENTIONS.md). Usage: bench_udpm [duration_s (0: the whole scenario)] [runs] [spin_us,...]
// spin_us: the receive spin before a process sleeps in poll() (the URL's spin_us option; default
// 0); several values are measured one after the other in the same sitting. Each is measured with
// one LC02 datagram per message (bundle=0, lcm-spy's format, the default of a paced run) and with
// bundle=1 (a flush's messages packed into as few datagrams as fit, sim/core/udpm_socket.hpp; the
// default of an unpaced run, BusConfig::url).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

struct Best {
  double sim_s = 0, wall_s = 1e30;
  std::int64_t frames = 0;
  std::string summary;
};

Best measure(const std::string& scenario, const std::string& transport, double duration_s, int runs, int spin_us = 0,
             bool bundle = false) {
  Best b;
  for (int i = 0; i < runs; ++i) {
    std::vector<std::string> sets = {"bus.transport=" + transport, "log.enabled=false",
                                     "bus.udpm_url=udpm://239.255.76.67:7890?ttl=0&spin_us=" + std::to_string(spin_us) +
                                         (bundle ? "&bundle=1" : "&bundle=0")};
    if (duration_s > 0) sets.push_back("duration_s=" + std::to_string(duration_s));
    bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + scenario, sets);
    bench::RunOptions opt;
    opt.self_exe = LGCB_BENCH_EXE;
    const bench::RunResult r = bench::run_scenario(sc, opt);
    if (r.stats.wall_s < b.wall_s) {
      b.wall_s = r.stats.wall_s;
      b.sim_s = r.stats.sim_s;
      b.frames = r.stats.frames;
    }
    nlohmann::ordered_json j = r.summary;
    b.summary = j.dump();
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 0.0;
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  std::printf("udpm (3 processes) beside memq (1 process), unpaced, log off, best of %d%s\n", runs,
              duration_s > 0 ? (", first " + std::to_string(static_cast<int>(duration_s)) + " s").c_str() : "");
  std::vector<int> spins;
  for (const char* p = argc > 3 ? argv[3] : "0"; *p;) {
    char* end = nullptr;
    spins.push_back(static_cast<int>(std::strtol(p, &end, 10)));
    p = *end == ',' ? end + 1 : end;
    if (end == p && *p) break;
  }
  for (const char* scenario : {"fig6_8.yaml", "chain_fig7_34.yaml"}) {
    const Best m = measure(scenario, "memq", duration_s, runs);
    for (bool bundle : {false, true}) {
      for (int spin : spins) {
        const Best u = measure(scenario, "udpm", duration_s, runs, spin, bundle);
        std::printf("  %-19s memq %8.0fx real time (%6.2f us/frame) | udpm bundle=%d spin %4d us %6.0fx real time (%7.1f us/frame) | udpm/memq %.3f | summaries %s\n",
                    scenario, m.sim_s / m.wall_s, 1e6 * m.wall_s / static_cast<double>(m.frames), bundle ? 1 : 0, spin,
                    u.sim_s / u.wall_s, 1e6 * u.wall_s / static_cast<double>(u.frames), (u.sim_s / u.wall_s) / (m.sim_s / m.wall_s),
                    m.summary == u.summary ? "identical" : "DIFFER");
      }
    }
  }
  return 0;
}
