// Backbone benchmark: the default scenario in lockstep on the in-process bus with the log on,
// as sim-time / wall-time, and the per-frame cost of an idle bus (one clock message a frame,
// one subscriber). Prints ratios measured in this run; asserts nothing.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lgcb/frame_clock_t.hpp"
#include "sim/core/bus.hpp"
#include "sim/core/lockstep.hpp"
#include "tools/lgc-bench/montecarlo.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

class ClockOnly final : public sim::Component {
 public:
  explicit ClockOnly(bus::Bus& b) : bus_(b) {}
  std::string_view name() const override { return "clock"; }
  bool ready(std::int64_t) const override { return true; }
  void step(std::int64_t frame) override {
    msg_.t_ns = frame * sim::kDefaultFrameNs;
    msg_.frame = frame;
    bus_.publish("FRAME_CLOCK", msg_);
  }

 private:
  bus::Bus& bus_;
  lgcb::frame_clock_t msg_{};
};

double max_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string src = argc > 1 ? argv[1] : LGCB_SOURCE_DIR;
  const double duration_s = argc > 2 ? std::stod(argv[2]) : 7200.0;

  // 1. Idle bus: the lockstep loop with one clock message per frame and one subscriber.
  {
    bus::Bus b("memq://");
    std::int64_t seen = 0;
    b.subscribe<lgcb::frame_clock_t>("FRAME_CLOCK", [&seen](const lgcb::frame_clock_t&) { ++seen; });
    ClockOnly clock(b);
    sim::LockstepOptions lo;
    lo.frames = 2'000'000;
    const auto st = sim::run_lockstep(b, {&clock}, lo);
    std::printf("idle bus (memq, 1 message + 1 subscriber per frame): %.1f ns per frame, %.0fx real time\n",
                st.wall_s / static_cast<double>(st.frames) * 1e9, st.sim_s / st.wall_s);
  }
  // 2. The default scenario: the backbone alone (sensors and LGC off), log on and off; then as
  //    shipped, with the IMU, CDUs, RR and the LGC running SERVICER.
  struct Case {
    bool log_on, sensors_on;
  };
  for (const Case c : {Case{true, false}, Case{false, false}, Case{true, true}, Case{false, true}}) {
    const bool log_on = c.log_on;
    std::vector<std::string> sets = {"duration_s=" + std::to_string(duration_s), std::string("log.enabled=") + (log_on ? "true" : "false")};
    if (!c.sensors_on)
      for (const char* s : {"lem.imu.enabled=false", "lem.cdu.enabled=false", "lem.rr.enabled=false", "lem.lgc.enabled=false"})
        sets.push_back(s);
    bench::Scenario sc = bench::load_scenario(src + "/scenarios/default.yaml", sets);
    bench::RunOptions ro;
    ro.out_dir = (std::filesystem::temp_directory_path() / "lgcb_bench_backbone").string();
    const auto r = bench::run_scenario(sc, ro);
    std::printf("default scenario (%.0f s sim, two vehicles, 10 ms frames, memq, lockstep, log %s, %s): "
                "%.0fx real time, %.2f us per frame\n",
                duration_s, log_on ? "on " : "off", c.sensors_on ? "IMU+CDU+RR+LGC on" : "backbone only", r.stats.sim_s / r.stats.wall_s,
                r.stats.wall_s / static_cast<double>(r.stats.frames) * 1e6);
    std::filesystem::remove_all(ro.out_dir);
  }
  std::printf("max resident set: %.1f MB\n", max_rss_mb());

  // 3. Monte Carlo memory: the campaign's own resident set after 4 and after 16 more runs (each
  //    run is a child process that returns its memory when it exits).
  for (const int runs : {4, 16}) {
    bench::MonteCarloOptions mo;
    mo.scenario_path = src + "/scenarios/engines.yaml";
    mo.sets = {"duration_s=30"};
    mo.runs = runs;
    mo.jobs = 2;
    mo.out_dir = (std::filesystem::temp_directory_path() / "lgcb_bench_mc").string();
    const auto t0 = std::chrono::steady_clock::now();
    bench::run_montecarlo(mo);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage children{};
    getrusage(RUSAGE_CHILDREN, &children);
    std::printf("montecarlo %2d runs of 30 s on 2 jobs: %.2f s wall; campaign process %.1f MB, largest run %.1f MB\n",
                runs, wall, max_rss_mb(), static_cast<double>(children.ru_maxrss) / 1024.0);
    std::filesystem::remove_all(mo.out_dir);
  }
  return 0;
}
