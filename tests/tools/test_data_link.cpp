// The data link CSM -> LEM (issue 16, item 1; docs/csm-computer.md): the CMC's uplink sender
// (lgc/programs/uplink_send_program.cpp) composes V71 blocks from its own erasable words and sends
// them a character at a time on channel 34; the radio (tools/lgc-bench/data_link.cpp) carries them,
// with injected faults, to the LGC's UPRUPT and its block assembly (lgc/programs/uplink_program.cpp).
// The truths: the flown uplink's word form and the AGC's ones-complement sum written out plainly
// here; the sender's own erasable words (a load must land as those words, one for one); and the
// receiver's destination words read before the faulty block, which must be unchanged after it.
#include <gtest/gtest.h>

#include "tests/tools/bench_cli.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <lgcb/frame_clock_t.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lgc/lgc_component.hpp"
#include "lgc/uplink/uplink_format.hpp"
#include "tools/lgc-bench/data_link.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

namespace ul = lgc::uplink;
using lgc::programs::UplinkLoad;
using lgc::programs::UplinkSendItem;

// ---- the word form and the checksum, against plain statements of them ----

TEST(UplinkFormat, AWordIsItsCharacterThreeTimesAndNothingElsePassesTheTest) {
  // Luminary 099 UPRPT1/UPTEST: bits 15-11 = c, 10-6 = not c, 5-1 = c. Every 15-bit word.
  int good = 0;
  for (int w = 0; w < 0100000; ++w) {
    const int c = w & 037;
    const bool triple = ((w >> 10) & 037) == c && ((w >> 5) & 037) == (~c & 037);
    const auto got = ul::inlink_char(static_cast<std::uint16_t>(w));
    ASSERT_EQ(got.has_value(), triple) << std::oct << w;
    if (triple) {
      ++good;
      EXPECT_EQ(*got, c);
      EXPECT_EQ(ul::inlink_word(static_cast<std::uint16_t>(c)), w);
    }
  }
  EXPECT_EQ(good, 32);
}

TEST(UplinkFormat, TheChecksumMakesTheBlockSumToMinusZero) {
  // The ones-complement sum of 15-bit words is their sum modulo 2^15 - 1 (end-around carry),
  // with -0 (077777) standing for 0: so a block with its checksum sums to 0 modulo 32767.
  std::vector<std::uint16_t> payload;
  std::uint32_t x = 12345;
  for (int i = 0; i < 14; ++i) payload.push_back(static_cast<std::uint16_t>((x = x * 1103515245u + 12345u) >> 17 & 077777));
  const auto w = ul::block_words(ul::LoadType::csm_state, 7, payload);
  ASSERT_EQ(w.size(), 18u);
  EXPECT_EQ(w[0], 17);  // words after N
  EXPECT_EQ(w[1], 2);
  EXPECT_EQ(w[2], 7);
  std::uint64_t sum = 0;
  for (auto v : w) sum += v;
  EXPECT_EQ(sum % 077777, 0u);
  // One word changed by any amount breaks it (not a multiple of 32767 away).
  auto bad = w;
  bad[5] = static_cast<std::uint16_t>((bad[5] + 1) & 077777);
  EXPECT_NE(ul::checksum_of(bad), 0);
  EXPECT_EQ(ul::checksum_of(w), 0);
  // The characters: RSET, V71E, 5 octal digits and E per word, V33E (117 for a state vector).
  const auto chars = ul::block_chars(w);
  EXPECT_EQ(chars.size(), 5u + 18u * 6u + 4u);
}

// ---- the two computers and the radio, on one memq bus ----

constexpr std::int64_t kFrameNs = 10'000'000;

// The CMC's load: a CSM state and a LEM state (made up, in range), the pad's target and maneuver.
lgc::LgcConfig cmc_config(std::vector<UplinkSendItem> loads) {
  lgc::LgcConfig c = lgc::default_lgc_config();
  c.programs = {"uplink_send"};
  c.bus = lgc::io::BusAdapterConfig{};
  c.bus.vehicle = "CSM";
  c.bus.require_cdu = false;
  c.bus.uplink_tx = true;
  c.load.from_scenario = false;
  c.load.csm = {{1.8e6, -2.1e5, 3.3e4}, {210.5, 1620.25, -3.5}, 12.34};
  c.load.lem = {{1.75e6, 1.1e5, -2.0e3}, {-95.0, 1655.5, 1.0}, 56.78};
  c.uplink_send.char_interval_cs = 1;  // one character a frame: a state-vector block in 1.17 s
  c.uplink_send.loads = std::move(loads);
  c.uplink_send.t_arrival_s = 3456.7;
  c.uplink_send.r_aim_mci_m = {-1.2e6, 1.3e6, 5.0e3};
  c.uplink_send.delta_v_mci_mps = {3.25, -1.5, 0.125};
  c.uplink_send.t_ignition_s = 2345.6;
  return c;
}

lgc::LgcConfig lgc_config() {
  lgc::LgcConfig c = lgc::default_lgc_config();
  c.programs = {"uplink"};
  c.bus = lgc::io::BusAdapterConfig{};
  c.bus.require_cdu = false;
  c.bus.uplink = true;
  c.load.from_scenario = false;
  return c;
}

struct Link {
  bus::Bus b{"memq://"};
  lgc::LgcComponent lgc;
  lgc::LgcComponent cmc;
  bench::DataLink link;
  std::int64_t k = 0;

  Link(const lgc::LgcConfig& lgc_cfg, const lgc::LgcConfig& cmc_cfg, bench::DataLinkConfig link_cfg = {})
      : lgc(b, lgc_cfg), cmc(b, cmc_cfg), link(b, link_cfg) {}
  // The lockstep order: the LGC, the CMC, the radio (tools/lgc-bench/run.cpp).
  void run_s(double s, const std::function<void(std::int64_t)>& each = {}) {
    const auto n = static_cast<std::int64_t>(std::llround(s * 100));
    for (std::int64_t i = 0; i < n; ++i, ++k) {
      lgcb::frame_clock_t clk{};
      clk.t_ns = k * kFrameNs;
      clk.frame = k;
      clk.frame_ns = static_cast<std::int32_t>(kFrameNs);
      b.set_frame(k, kFrameNs);
      b.publish("FRAME_CLOCK", clk);
      b.deliver();
      lgc.step(k);
      b.deliver();
      cmc.step(k);
      b.deliver();
      link.step(k);
      b.deliver();
      if (each) each(k);
    }
  }
};

std::vector<std::uint16_t> words(lgc::LgcComponent& c, const char* name) {
  const lgc::ErasableVar& v = c.computer().registry().at(name);
  std::vector<std::uint16_t> w;
  for (int i = 0; i < v.words; ++i) w.push_back(c.computer().erasable().read(static_cast<lgc::addr::address_t>(v.address + i)));
  return w;
}
double value(lgc::LgcComponent& c, const char* name) {
  return lgc::read_sp(c.computer().erasable(), c.computer().registry().at(name));
}
const char* const kCsmState[] = {"RCSM", "VCSM", "TCSM"};
const char* const kLemState[] = {"RLEM", "VLEM", "TLEM"};
const char* const kTarget[] = {"UPTARR", "UPRAIM"};
const char* const kManeuver[] = {"UPDELV", "UPTIG"};

// A state-vector block is 117 characters, 1.17 s at one a frame: loads 3 s apart do not overlap.
TEST(DataLink, EveryKindOfLoadLandsWordForWord) {
  Link l(lgc_config(), cmc_config({{1.0, UplinkLoad::csm_state, 0},
                                   {4.0, UplinkLoad::lem_state, 0},
                                   {7.0, UplinkLoad::target, 0},
                                   {10.0, UplinkLoad::maneuver, 0}}));
  // The sender's words are its load: the CSM's position to its B27 LSB (2^-1 m), TCSM in cs.
  EXPECT_NEAR(lgc::read_dp(l.cmc.computer().erasable(), l.cmc.computer().registry().at("RCSM"), 0), 1.8e6, 0.5);
  EXPECT_EQ(lgc::read_dp(l.cmc.computer().erasable(), l.cmc.computer().registry().at("TCSM")), 1234.0);
  l.run_s(14.0);
  EXPECT_EQ(value(l.lgc, "UPACC"), 4);
  EXPECT_EQ(value(l.lgc, "UPSEQ"), 4);
  EXPECT_EQ(value(l.lgc, "UPLAST"), 4);
  for (const char* r : {"UPRJCCC", "UPRJFMT", "UPRJTRN", "UPRJSUM", "UPRJSEQ", "UPLOCK"}) EXPECT_EQ(value(l.lgc, r), 0) << r;
  for (const auto* group : {&kCsmState, &kLemState})
    for (const char* n : *group) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
  for (const char* n : kTarget) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
  for (const char* n : kManeuver) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
  EXPECT_EQ(value(l.cmc, "UPOSENT"), 4);
  // UPLINK ACTY went out with the last V33.
  EXPECT_FALSE(l.lgc.computer().channels().test(lgc::io::chan::kUplinkActivity));
}

// The LGC's destination words before a faulty block, to compare after it.
std::vector<std::vector<std::uint16_t>> snapshot(lgc::LgcComponent& c, std::initializer_list<const char*> names) {
  std::vector<std::vector<std::uint16_t>> s;
  for (const char* n : names) s.push_back(words(c, n));
  return s;
}

// Stream index of the first digit of payload word 3 in the first block: RSET V 7 1 E (5), then
// three header words of 6 characters each.
constexpr int kFirstPayloadDigit = 5 + 3 * 6;

TEST(DataLink, ABadChecksumIsRefusedCountedAndLeavesTheWordsAsTheyWere) {
  // One digit of the CSM state changed to another, consistently in its three copies: only the
  // checksum can see it. The next block (the maneuver) still lands.
  const auto cmc = cmc_config({{1.0, UplinkLoad::csm_state, 0}, {4.0, UplinkLoad::maneuver, 0}});
  bench::DataLinkConfig faults;
  {
    bus::Bus scratch{"memq://"};
    lgc::LgcComponent sender(scratch, cmc);
    const int digit = (words(sender, "RCSM")[0] >> 12) & 7;  // the word's first octal digit
    bench::LinkFault f;
    f.kind = bench::LinkFaultKind::substitute;
    f.word = kFirstPayloadDigit;
    f.key = ul::key::digit((digit + 1) % 8);
    faults.faults.push_back(f);
  }
  Link l(lgc_config(), cmc, faults);
  const auto before = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"});
  l.run_s(7.0);
  EXPECT_EQ(value(l.lgc, "UPRJSUM"), 1);
  EXPECT_EQ(value(l.lgc, "UPACC"), 1);
  EXPECT_EQ(value(l.lgc, "UPLAST"), 4);
  EXPECT_EQ(snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"}), before);
  EXPECT_NE(words(l.lgc, "RCSM"), words(l.cmc, "RCSM"));
  for (const char* n : kManeuver) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
}

TEST(DataLink, ABadWordLocksTheUplinkOutUntilResetAndItsBlockIsRefused) {
  const auto cmc = cmc_config({{1.0, UplinkLoad::csm_state, 0}, {4.0, UplinkLoad::maneuver, 0}});
  bench::DataLinkConfig faults;
  bench::LinkFault f;
  f.kind = bench::LinkFaultKind::flip_bit;
  f.word = kFirstPayloadDigit + 10;
  f.bit = 7;  // in the complement's copy
  faults.faults.push_back(f);
  Link l(lgc_config(), cmc, faults);
  const auto before = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"});
  bool locked_seen = false;
  l.run_s(3.5, [&](std::int64_t) { locked_seen = locked_seen || value(l.lgc, "UPLOCK") == 1; });
  EXPECT_TRUE(locked_seen);
  EXPECT_EQ(value(l.lgc, "UPLOCK"), 1) << "locked until the next block's RSET";
  l.run_s(3.5);
  EXPECT_EQ(value(l.lgc, "UPLOCK"), 0);
  EXPECT_EQ(value(l.lgc, "UPRJCCC"), 1);
  EXPECT_EQ(value(l.lgc, "UPRJTRN"), 0) << "counted once, as the word that failed";
  EXPECT_EQ(snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"}), before);
  EXPECT_EQ(value(l.lgc, "UPACC"), 1);
  for (const char* n : kManeuver) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
}

TEST(DataLink, ALoadOutOfSequenceIsRefusedAndCounted) {
  // Sequence 1, then 5, then an older 3 (a stale load arriving after a newer one).
  Link l(lgc_config(), cmc_config({{1.0, UplinkLoad::csm_state, 1}, {4.0, UplinkLoad::target, 5}, {7.0, UplinkLoad::maneuver, 3}}));
  const auto before = snapshot(l.lgc, {"UPDELV", "UPTIG"});
  l.run_s(10.0);
  EXPECT_EQ(value(l.lgc, "UPRJSEQ"), 1);
  EXPECT_EQ(value(l.lgc, "UPACC"), 2);
  EXPECT_EQ(value(l.lgc, "UPSEQ"), 5);
  EXPECT_EQ(snapshot(l.lgc, {"UPDELV", "UPTIG"}), before);
  for (const char* n : kTarget) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
}

TEST(DataLink, ABlockCutShortIsRefusedAsTruncatedAndTheNextLands) {
  // The outage takes the block's last 45 characters (its V33 among them): the next block's RSET
  // ends it, refused; that block lands.
  const auto cmc = cmc_config({{1.0, UplinkLoad::csm_state, 0}, {4.0, UplinkLoad::maneuver, 0}});
  bench::DataLinkConfig faults;
  bench::LinkFault f;
  f.kind = bench::LinkFaultKind::outage;
  f.from_s = 1.7;
  f.to_s = 3.0;
  faults.faults.push_back(f);
  Link l(lgc_config(), cmc, faults);
  const auto before = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"});
  l.run_s(3.5);
  EXPECT_EQ(value(l.lgc, "UPRJTRN"), 0) << "not yet known: the block may still be going";
  l.run_s(3.5);
  EXPECT_EQ(value(l.lgc, "UPRJTRN"), 1);
  EXPECT_EQ(value(l.lgc, "UPACC"), 1);
  EXPECT_EQ(snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"}), before);
  for (const char* n : kManeuver) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
}

TEST(DataLink, AnOutageInsideABlockIsRefusedAndTheLinkCarriesOnAfterIt) {
  // 0.3 s lost from the middle of the first block: the words either side run together (a word of
  // more than five digits), refused as malformed; a long outage then swallows the second block
  // whole, and the third lands. Nothing of the first two reaches the destinations.
  const auto cmc = cmc_config({{1.0, UplinkLoad::csm_state, 0}, {4.0, UplinkLoad::lem_state, 0}, {8.0, UplinkLoad::maneuver, 0}});
  bench::DataLinkConfig faults;
  bench::LinkFault a;
  a.kind = bench::LinkFaultKind::outage;
  a.from_s = 1.42;
  a.to_s = 1.72;
  bench::LinkFault b = a;
  b.from_s = 3.5;
  b.to_s = 7.0;
  faults.faults = {a, b};
  Link l(lgc_config(), cmc, faults);
  const auto before = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM", "RLEM", "VLEM", "TLEM"});
  l.run_s(10.0);
  EXPECT_EQ(value(l.lgc, "UPRJFMT") + value(l.lgc, "UPRJTRN"), 1);
  EXPECT_EQ(value(l.lgc, "UPACC"), 1);
  EXPECT_EQ(value(l.lgc, "UPLAST"), 4);
  EXPECT_EQ(value(l.lgc, "UPSEQ"), 3) << "the lost load's number is skipped, not waited for";
  EXPECT_EQ(snapshot(l.lgc, {"RCSM", "VCSM", "TCSM", "RLEM", "VLEM", "TLEM"}), before);
  for (const char* n : kManeuver) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
}

TEST(DataLink, ARestartOfTheLgcDuringABlockNeverAppliesPartOfIt) {
  // A GOJAM at 16 points through the first block (1.0 s to 1.2 s, its V33 and the copy at the
  // end), one run each: whatever character or check it catches, the destination is either
  // unchanged or the whole load.
  const auto cmc = cmc_config({{1.0, UplinkLoad::csm_state, 0}});
  for (double t = 1.005; t < 1.21; t += 0.013) {
    auto cfg = lgc_config();
    cfg.gojam_at_s = {t};
    Link l(cfg, cmc);
    const auto before = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"});
    l.run_s(2.5);
    const auto after = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"});
    const auto sent = snapshot(l.cmc, {"RCSM", "VCSM", "TCSM"});
    EXPECT_TRUE(after == before || after == sent) << "GOJAM at " << t << " s";
    EXPECT_EQ(value(l.lgc, "UPACC"), after == sent ? 1 : 0) << t;
  }
}

TEST(DataLink, ARestartOfTheSenderCutsItsBlockAndItCarriesOnWithTheNextTimes) {
  // The CMC's GOJAM at 1.5 s, in the middle of the 1.0 s block: its restart group drops the
  // block and sets the repeated load again (4.0 s, 7.0 s). The LGC refuses the cut block at the
  // 4.0 s block's RSET and lands the two after it.
  auto cmc = cmc_config({{1.0, UplinkLoad::csm_state, 0, 3.0}});
  cmc.gojam_at_s = {1.5};
  Link l(lgc_config(), cmc);
  const auto before = snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"});
  l.run_s(3.5);
  EXPECT_EQ(value(l.cmc, "UPOBUSY"), 0);
  EXPECT_EQ(value(l.lgc, "UPACC"), 0);
  EXPECT_EQ(snapshot(l.lgc, {"RCSM", "VCSM", "TCSM"}), before);
  l.run_s(5.0);
  EXPECT_EQ(l.cmc.computer().restarts().hardware, 1);
  EXPECT_EQ(value(l.lgc, "UPRJTRN"), 1);
  EXPECT_EQ(value(l.lgc, "UPACC"), 2);
  EXPECT_EQ(value(l.cmc, "UPOSENT"), 2);
  for (const char* n : kCsmState) EXPECT_EQ(words(l.lgc, n), words(l.cmc, n)) << n;
}

TEST(DataLink, TheOtherWayTheLgcsOwnStateReachesTheCmc) {
  // LEM -> CSM: the LGC sends its LEM state vector with the same sender, the CMC receives it with
  // the same receiver (docs/csm-computer.md, "The LEM -> CSM direction").
  auto lgc_send = cmc_config({{1.0, UplinkLoad::lem_state, 0}});
  lgc_send.bus.vehicle = "LEM";
  lgc_send.load.lem = {{1.70e6, -3.0e5, 1.5e4}, {300.0, 1600.0, -2.0}, 10.0};
  auto cmc_recv = lgc_config();
  cmc_recv.bus.vehicle = "CSM";
  bench::DataLinkConfig faults;  // a fault on the other direction touches nothing here
  bench::LinkFault f;
  f.kind = bench::LinkFaultKind::flip_bit;
  f.direction = bench::LinkDirection::to_lem;
  f.word = 30;
  faults.faults.push_back(f);
  Link l(lgc_send, cmc_recv, faults);  // the LGC slot sends, the CMC slot receives
  l.run_s(3.0);
  EXPECT_EQ(value(l.cmc, "UPACC"), 1);
  EXPECT_EQ(value(l.cmc, "UPLAST"), 1);
  for (const char* n : kLemState) EXPECT_EQ(words(l.cmc, n), words(l.lgc, n)) << n;
  EXPECT_EQ(l.link.counts(bench::LinkDirection::to_csm).delivered, 117);
  EXPECT_EQ(l.link.counts(bench::LinkDirection::to_lem).sent, 0);
}

// ---- through the runner: the counts reach summary.json lem_lgc ----

TEST(DataLink, TheCountsReachTheSummary) {
  auto sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/cmc_uplink.yaml", {"duration_s=50"});
  bench::RunOptions ro;
  const auto s = bench::run_scenario(sc, ro).summary;
  ASSERT_TRUE(s.contains("lem_lgc")) << s.dump(2);
  const auto& v = s["lem_lgc"]["values"];
  // The scenario: three CSM-state loads, the second's checksum broken on the link.
  EXPECT_EQ(v["UPACC"].get<double>(), 2);
  EXPECT_EQ(v["UPRJSUM"].get<double>(), 1);
  EXPECT_EQ(s["csm_cmc"]["values"]["UPOSENT"].get<double>(), 3);
}

TEST(DataLink, ALinkProgramListedBeforeTheOwnerOfItsWordsIsRefusedAtLoad) {
  // P20 owns SIGPOS, which the LGC's report carries: the sender must come after it.
  try {
    bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/cmc_monitor_flag_case01.yaml",
                         {"lem.lgc.programs=[servicer, uplink_send, p20, uplink]"});
    ADD_FAILURE() << "accepted";
  } catch (const cfg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cmc_monitor_flag_case01.yaml: lem.lgc.programs: p20 holds words uplink_send reads or writes: list p20 before uplink_send"),
              std::string::npos)
        << e.what();
  }
}

TEST(DataLink, TheComputersInTheirOwnProcessesOverUdpmGiveTheSameSummary) {
  // udpm: the LGC (node lgc) and the CMC (node cmc) are processes of their own; the radio stays
  // in the main one. The words cross two process boundaries a frame apart, in the lockstep order.
  namespace fs = std::filesystem;
  const std::string scen = std::string(LGCB_SOURCE_DIR) + "/scenarios/cmc_uplink.yaml";
  fs::remove_all("link_memq");
  fs::remove_all("link_udpm");
  const auto a = bench_test::bench_cli("run " + scen + " --quiet --out link_memq");
  ASSERT_EQ(a.code, 0) << a.output;
  const auto b = bench_test::bench_cli("run " + scen + " --quiet --transport udpm --set 'bus.udpm_url=udpm://239.255.76.67:7714?ttl=0' --out link_udpm");
  if (b.code != 0 && b.output.find("multicast") != std::string::npos && geteuid() != 0)
    GTEST_SKIP() << "no multicast route and not root: " << b.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string sa = slurp("link_memq/summary.json");
  EXPECT_NE(sa.find("\"UPRJSUM\": 1.0"), std::string::npos) << sa;
  EXPECT_EQ(sa, slurp("link_udpm/summary.json"));
}

}  // namespace
