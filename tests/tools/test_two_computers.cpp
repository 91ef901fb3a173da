// The CSM's computer slot (issue 11): scenarios/two_computers.yaml gives the CSM an emulated
// computer with no programs (P00) beside the LEM's LGC. Judged against what the hardware alone
// does in P00, against the same run without the second computer, and across the transports.
#include <gtest/gtest.h>

#include "tests/tools/bench_cli.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lgc/exec/costs.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace fs = std::filesystem;

namespace {

bench::Scenario two_computers(std::vector<std::string> sets) {
  return bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/two_computers.yaml", sets);
}

nlohmann::ordered_json run_summary(bench::Scenario sc) {
  bench::RunOptions ro;
  return bench::run_scenario(sc, ro).summary;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The duty of a computer in P00, from the hardware alone (docs/lgc-executive.md; the counts are
// the AGC's, the T3RUPT overhead is the bench's stated estimate in lgc::ExecCosts): every 10 ms
// TIME1, TIME3, TIME4 and TIME5 count up, one stolen MCT each; every 16384 counts TIME1's
// overflow counts TIME2 up (one more), and TIME3's overflow raises T3RUPT, which finds the
// Waitlist empty (interrupt entry plus T3RUPT's overhead). TIME4 and TIME5 overflow unheard: no
// program set up their interrupts. One MCT is 11.71875 us, so n frames of 10 ms offer
// ceil(n * 2560 / 3) MCT slots.
double p00_duty(std::int64_t frames) {
  const lgc::ExecCosts c;
  const std::int64_t overflows = frames / 16384;  // ticks 16383, 32767, ... (timers start at +0)
  const std::int64_t used = 4 * frames + overflows * (1 + c.interrupt_entry_mct + c.t3rupt_mct);
  const std::int64_t slots = (frames * 2560 + 2) / 3;
  return static_cast<double>(used) / static_cast<double>(slots);
}

TEST(TwoComputers, CsmComputerInP00RunsItsCycleAndCountsItsDuty) {
  // 200 s: one TIME1/TIME3 overflow (at 163.83 s). The last downlink is at 200 s, after frame
  // 20000 ran: 20001 frames counted.
  const auto s = run_summary(two_computers({"duration_s=200"}));
  ASSERT_TRUE(s.contains("csm_cmc")) << s.dump(2);
  ASSERT_TRUE(s.contains("lem_lgc"));
  const auto& c = s["csm_cmc"];
  EXPECT_EQ(c["t_s"].get<double>(), 200.0);  // downlinked once a second to the end
  EXPECT_EQ(c["program"].get<int>(), 0);     // P00
  EXPECT_TRUE(c["alarms"].empty());
  EXPECT_EQ(c["restarts_software"].get<int>(), 0);
  EXPECT_EQ(c["restarts_hardware"].get<int>(), 0);
  // Within half an MCT of the whole run's count: the stolen cycles (timer increments) and the
  // one T3RUPT.
  const double slots = std::ceil(20001.0 * 2560 / 3);
  EXPECT_NEAR(c["stolen_mean"].get<double>(), (4.0 * 20001 + 1) / slots, 0.5 / slots);
  EXPECT_NEAR(c["duty_mean"].get<double>(), p00_duty(20001), 0.5 / slots);
  // The 1 s average never leaves [4/854, 4/853] but once: the overflow frame's 32 MCT move it
  // by a hundredth of the difference (a 10 ms frame in a 1 s average).
  const double lo = 4.0 / 854, hi = 4.0 / 853, spike = 32.0 / 853;
  EXPECT_GT(c["duty_max"].get<double>(), lo + 0.01 * (32.0 / 854 - hi));
  EXPECT_LT(c["duty_max"].get<double>(), hi + 0.01 * (spike - lo));
  // Its downlink list is MODREG alone: nothing else is allocated in P00.
  ASSERT_EQ(c["values"].size(), 1u);
  EXPECT_EQ(c["values"]["MODREG"].get<double>(), 0.0);
}

TEST(TwoComputers, TheLemIsTheSameWithOrWithoutTheCsmComputer) {
  // The second method: the same run without csm.cmc. Two computers on one bus share nothing
  // but the clock, so every LEM field (its LGC's downlink included) is unchanged.
  auto with = run_summary(two_computers({"duration_s=200"}));
  auto without = run_summary(two_computers({"duration_s=200", "csm.cmc.enabled=false"}));
  ASSERT_TRUE(with.contains("csm_cmc"));
  EXPECT_FALSE(without.contains("csm_cmc"));
  with.erase("csm_cmc");
  EXPECT_EQ(with.dump(), without.dump());
}

TEST(TwoComputers, CsmComputerRunsWithoutTheLemComputer) {
  const auto s = run_summary(two_computers({"duration_s=20", "lem.lgc.enabled=false"}));
  EXPECT_FALSE(s.contains("lem_lgc"));
  ASSERT_TRUE(s.contains("csm_cmc"));
  EXPECT_NEAR(s["csm_cmc"]["duty_mean"].get<double>(), p00_duty(2001), 0.5 / std::ceil(2001.0 * 2560 / 3));
}

TEST(TwoComputers, AGojamOnTheCsmComputerIsItsOwn) {
  // A hardware restart of the CMC is counted on its downlink; the LEM's LGC does not see it.
  const auto s = run_summary(two_computers({"duration_s=20", "csm.cmc.gojam_at_s=[10.005]"}));
  EXPECT_EQ(s["csm_cmc"]["restarts_hardware"].get<int>(), 1);
  EXPECT_EQ(s["lem_lgc"]["restarts_hardware"].get<int>(), 0);
  // With no restart group active, the restart costs its processing alone (lgc::ExecCosts
  // restart_mct) on top of P00's count: no job or task to re-enter.
  const double slots = std::ceil(2001.0 * 2560 / 3);
  EXPECT_NEAR(s["csm_cmc"]["duty_mean"].get<double>(), p00_duty(2001) + lgc::ExecCosts{}.restart_mct / slots, 0.5 / slots);
}

TEST(TwoComputers, BenchMemqAndLiblcmMemqGiveTheSameSummary) {
  const auto a = run_summary(two_computers({"duration_s=30"}));
  const auto b = run_summary(two_computers({"duration_s=30", "bus.transport=lcm-memq"}));
  ASSERT_TRUE(a.contains("csm_cmc"));
  EXPECT_EQ(a.dump(2), b.dump(2));
}

using bench_test::bench_cli;
using Cli = bench_test::CliResult;

TEST(TwoComputers, EachComputerInItsOwnProcessOverUdpmGivesTheSameSummary) {
  // udpm: the truth, the LGC (node lgc) and the CMC (node cmc) are three processes beside the
  // main one (sensors, logger, summary). Without the loopback multicast route (tools/setup.sh adds
  // it as root) this can only skip where setup could not add it: as root it must run.
  const std::string scen = std::string(LGCB_SOURCE_DIR) + "/scenarios/two_computers.yaml";
  fs::remove_all("two_memq");
  fs::remove_all("two_udpm");
  const Cli a = bench_cli("run " + scen + " --set duration_s=30 --quiet --out two_memq");
  ASSERT_EQ(a.code, 0) << a.output;
  const Cli b = bench_cli("run " + scen +
                          " --set duration_s=30 --quiet --transport udpm --set 'bus.udpm_url=udpm://239.255.76.67:7713?ttl=0' --out two_udpm");
  if (b.code != 0 && b.output.find("multicast") != std::string::npos && geteuid() != 0)
    GTEST_SKIP() << "no multicast route and not root: " << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string sa = slurp("two_memq/summary.json");
  EXPECT_NE(sa.find("\"csm_cmc\""), std::string::npos);
  EXPECT_EQ(sa, slurp("two_udpm/summary.json"));
}

TEST(TwoComputers, TheLemBackupGuidanceByTheCsmOverUdpmGivesTheSameSummary) {
  // R-446 9.2.3.1 (Fig. 9.3 in the loop): the CMC tracks the LEM, searches the aim point on its
  // words, the pad is read to the crew and the LEM's back-up G&N burns Delta V1 at t1 = 780 s
  // (burn frames 776-784 s). Over udpm the CMC is a process of its own, the voice link and the
  // back-up G&N are the main process's and the truth and the CSM's sensors the truth's: the
  // tracking, the pad and the burn's commands each cross a process boundary. 800 s takes the run
  // past the burn: the summary must be memq's, byte for byte, the burn's figures included.
  const std::string scen = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/backup_abort_fig9_3.yaml";
  const fs::path dir = fs::temp_directory_path() / ("lgcb_backup_udpm_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string m = (dir / "memq").string(), u = (dir / "udpm").string();
  const Cli a = bench_cli("run " + scen + " --set duration_s=800 --quiet --out " + m);
  ASSERT_EQ(a.code, 0) << a.output;
  const Cli b = bench_cli("run " + scen +
                          " --set duration_s=800 --quiet --transport udpm --set 'bus.udpm_url=udpm://239.255.76.67:7715?ttl=0' --out " + u);
  if (b.code != 0 && b.output.find("multicast") != std::string::npos && geteuid() != 0)
    GTEST_SKIP() << "no multicast route and not root: " << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string sa = slurp(m + "/summary.json");
  const auto j = nlohmann::json::parse(sa);
  ASSERT_TRUE(j.contains("lem_backup_abort")) << sa;
  EXPECT_TRUE(j["lem_backup_abort"]["dv1_applied"].get<bool>()) << "the run must reach the burn";
  EXPECT_EQ(sa, slurp(u + "/summary.json"));
  fs::remove_all(dir);
}

TEST(TwoComputers, ACsmComputerWithProgramsOrSensorsItLacksIsRefused) {
  const auto refused = [](const std::vector<std::string>& sets, const std::string& reason) {
    try {
      two_computers(sets);
      ADD_FAILURE() << sets[0] << " was accepted";
    } catch (const cfg::Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("two_computers.yaml: csm.cmc" + reason), std::string::npos) << m;
    }
  };
  // A program is refused first by the program table's own check (every program needs the IMU's
  // PIPAs, or SERVICER which does), then by the slot's P00 rule.
  refused({"csm.cmc.programs=[servicer]"}, ".bus: servicer needs the IMU's PIPA pulses: set bus.require_imu");
  refused({"csm.cmc.programs=[servicer, aimpoint]", "csm.cmc.bus.require_imu=true", "csm.cmc.bus.require_cdu=true"},
          ": programs may only be servicer, uplink_send, uplink, cmc_monitor, cmc_backup_targeting and cmc_retrieval (or empty, P00)");
  refused({"csm.cmc.bus.require_imu=true"}, ": bus.require_imu waits each frame for the IMU: enable csm.imu");
  refused({"csm.cmc.bus.publish_effectors=true"}, ": a computer in P00 commands nothing");
  // The data link's programs need their wiring (docs/csm-computer.md).
  refused({"csm.cmc.programs=[uplink_send]"}, ".bus: uplink_send needs the uplink transmitter (channel 34): set bus.uplink_tx");
}

}  // namespace
