// The whole per-frame path of a bench run (truth, bus, lockstep, logger, summary) allocates
// nothing on the heap once warm. Its own executable, since it interposes malloc.
#include <gtest/gtest.h>


#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

#include "tests/common/count_allocations.hpp"

using lgcb_test::g_allocations;

namespace {

long allocations_in_frames(const std::string& scenario_file, const std::vector<std::string>& sets, std::int64_t from,
                           std::int64_t to) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/" + scenario_file, sets);
  long at_from = 0, at_to = 0;
  bench::RunOptions ro;
  // A directory per test: ctest -j2 runs these tests at once, and a shared one made a run's
  // final rename fail now and then.
  ro.out_dir = std::string("no_alloc_out_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  ro.on_frame = [&](std::int64_t f) {
    if (f == from) at_from = g_allocations.load();
    if (f == to) at_to = g_allocations.load();
  };
  const long before_run = g_allocations.load();
  bench::run_scenario(sc, ro);
  // The counter sees the run's setup, so a zero below is not a counter that never counts.
  EXPECT_GT(g_allocations.load() - before_run, 100);
  return at_to - at_from;
}

// Warm means after the first 10 s: the LGC's Executive and erasable journal reach their working
// sizes within its first SERVICER cycles (about 11 allocations before frame 1000).
TEST(RunnerNoAlloc, DefaultScenarioWithLog) {
  EXPECT_EQ(allocations_in_frames("default.yaml", {"duration_s=60"}, 1000, 5900), 0);
}

TEST(RunnerNoAlloc, DefaultScenarioWithoutDownlink) {
  EXPECT_EQ(allocations_in_frames("default.yaml", {"duration_s=60", "lem.lgc.downlink.enabled=false"}, 1000, 5900), 0);
}

TEST(RunnerNoAlloc, DefaultScenarioWithoutLgc) {
  EXPECT_EQ(allocations_in_frames("default.yaml", {"duration_s=60", "lem.lgc.enabled=false"}, 100, 5900), 0);
}

TEST(RunnerNoAlloc, TwoComputersWithLog) {
  // The CSM's computer in P00 beside the LEM's LGC: its frames and downlink allocate nothing.
  EXPECT_EQ(allocations_in_frames("two_computers.yaml", {"duration_s=60"}, 1000, 5900), 0);
}

TEST(RunnerNoAlloc, EngineSequenceWithLog) {
  // Frames 3000-5900 cover staging, the ascent burn, RCS and the attitude slew.
  EXPECT_EQ(allocations_in_frames("engines.yaml", {"duration_s=60"}, 3100, 5900), 0);
}

}  // namespace
