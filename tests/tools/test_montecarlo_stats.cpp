// The Monte Carlo aggregation shared by the local pool and tools/lgc-mc: statistics fed one
// summary at a time and merged give the bytes of all summaries at once; a run directory without
// summary.json, or a run named failed, is counted failed and listed, never dropped; the
// progress line's two forms.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/random.hpp"
#include "tools/lgc-bench/campaign_progress.hpp"
#include "tools/lgc-bench/midcourse_statistics.hpp"
#include "tools/lgc-bench/montecarlo.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// A summary shaped like the bench's: nested numbers, arrays, a string, a bool, and a P20 block
// with corrections (decision, ignition, kind, |dV| commanded, measured).
ordered_json fake_summary(int k) {
  sim::Rng rng(7, "fake." + std::to_string(k));
  ordered_json s;
  s["duration_s"] = 600.0;
  s["end_reason"] = "duration";
  s["vehicles"]["lem"]["final"]["speed_fps"] = 5500 + 10 * rng.normal();
  s["vehicles"]["lem"]["final"]["staged"] = true;
  s["marks"] = {rng.normal(), rng.normal(), rng.normal()};
  if (k % 3 != 2) s["only_some_runs"] = rng.uniform();
  ordered_json c = ordered_json::array();
  for (int i = 0; i < 2 + (k % 5 == 0); ++i)
    c.push_back({540.0 + 60 * i + rng.uniform(), 560.0 + 60 * i, "svc", 10 + rng.normal(), 10.1 + rng.normal()});
  s["lem_rendezvous"]["corrections"] = c;
  s["lem_rendezvous"]["final_miss_ft"] = 300 + 50 * rng.normal();
  s["lem_rendezvous"]["sigma_position_ft"] = 100.0;
  s["lem_rendezvous"]["position_error_ft"] = 100 * std::abs(rng.normal());
  s["lem_rendezvous"]["sigma_velocity_fps"] = 0.5;
  s["lem_rendezvous"]["velocity_error_fps"] = 0.5 * std::abs(rng.normal());
  return s;
}

TEST(MonteCarloStatistics, StreamedAndMergedGiveTheBytesOfAllAtOnce) {
  std::vector<ordered_json> all;
  for (int k = 0; k < 50; ++k) all.push_back(fake_summary(k));
  const std::string at_once = bench::aggregate_summaries(all).dump(2);

  bench::SummaryStatistics streamed, first, second;
  for (int k = 0; k < 50; ++k) {
    streamed.add(all[static_cast<std::size_t>(k)]);
    (k < 20 ? first : second).add(all[static_cast<std::size_t>(k)]);
  }
  first.merge(second);
  EXPECT_EQ(streamed.result().dump(2), at_once);
  EXPECT_EQ(first.result().dump(2), at_once);
  // What it holds: one double per numeric leaf and run, not the summaries.
  EXPECT_EQ(streamed.values(), first.values());
  const auto st = streamed.result();
  EXPECT_EQ(st["only_some_runs"]["n"].get<int>(), 34);
  EXPECT_FALSE(st.contains("vehicles.lem.final.staged"));  // booleans are not numbers here
  EXPECT_TRUE(st.contains("marks[2]"));

  bench::MidcourseStatistics mid;
  for (const auto& s : all) mid.add(s);
  EXPECT_EQ(mid.result().dump(2), bench::midcourse_statistics(all).dump(2));
  EXPECT_EQ(mid.result()["modal_corrections"].get<int>(), 2);
  EXPECT_TRUE(bench::MidcourseStatistics().result().is_null());
}

TEST(MonteCarloStatistics, AggregateCountsMissingAndNamedFailuresAndListsThem) {
  const fs::path dir = fs::temp_directory_path() / ("lgcb_mc_agg_" + std::to_string(getpid()));
  fs::remove_all(dir);
  bench::MonteCarloOptions opt;
  opt.scenario_path = std::string(LGCB_SOURCE_DIR) + "/scenarios/default.yaml";
  opt.runs = 5;
  opt.out_dir = dir.string();
  std::vector<ordered_json> ok;
  for (int k = 0; k < opt.runs; ++k) {
    fs::create_directories(bench::montecarlo_run_dir(opt.out_dir, k));
    if (k == 1) continue;  // run 1 left no summary.json
    std::ofstream(fs::path(bench::montecarlo_run_dir(opt.out_dir, k)) / "summary.json") << fake_summary(k).dump(2) << "\n";
    if (k != 3) ok.push_back(fake_summary(k));
  }
  EXPECT_EQ(bench::aggregate_montecarlo(opt, {3}), 2);  // run 3 named failed (its summary is not read)
  std::ifstream in(dir / "montecarlo.json");
  const auto mc = ordered_json::parse(in);
  EXPECT_EQ(mc["runs"].get<int>(), 5);
  EXPECT_EQ(mc["failed"].get<int>(), 2);
  ASSERT_EQ(mc["run_list"].size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(mc["run_list"][k]["ok"].get<bool>(), k != 1 && k != 3) << k;
    EXPECT_EQ(mc["run_list"][k]["seed"].get<std::uint64_t>(), bench::montecarlo_seed(mc["base_seed"].get<std::uint64_t>(), k));
  }
  EXPECT_EQ(mc["statistics"].dump(2), bench::aggregate_summaries(ok).dump(2));
  EXPECT_EQ(mc["lem_rendezvous_midcourse"].dump(2), bench::midcourse_statistics(ok).dump(2));
  fs::remove_all(dir);
}

TEST(MonteCarloProgress, BarOnATerminalPlainLinesElsewhere) {
  using M = bench::CampaignProgress::Mode;
  EXPECT_EQ(bench::CampaignProgress::line(M::bar, 200, 50, 1, 25.0),
            "  montecarlo [######------------------] 50/200 runs, 1 failed, 2.00 runs/s, 1m15s left");
  EXPECT_EQ(bench::CampaignProgress::line(M::lines, 200, 50, 1, 25.0),
            "montecarlo: 50/200 runs, 1 failed, 2.00 runs/s, 1m15s left, 25s elapsed");
  EXPECT_EQ(bench::CampaignProgress::line(M::lines, 10, 0, 0, 1.0), "montecarlo: 0/10 runs, 0 failed, -- runs/s, -- left, 1s elapsed");
  EXPECT_EQ(bench::CampaignProgress::line(M::bar, 4, 4, 0, 2.0),
            "  montecarlo [########################] 4/4 runs, 0 failed, 2.00 runs/s, 0s left");
  EXPECT_EQ(bench::CampaignProgress::line(M::lines, 100000, 1, 0, 3.0),
            "montecarlo: 1/100000 runs, 0 failed, 0.33 runs/s, 83h19m left, 3s elapsed");

  // Plain lines: the first at once, then at most one every 10 s, and the last.
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  {
    bench::CampaignProgress p(M::lines, 3, f);
    p.update(0, 0);
    p.update(1, 0);
    p.update(2, 1);
    p.finish(3, 1);
  }
  std::fclose(f);
  const std::string out(buf, len);
  std::free(buf);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2) << out;
  EXPECT_NE(out.find("montecarlo: 3/3 runs, 1 failed"), std::string::npos) << out;
}

}  // namespace
