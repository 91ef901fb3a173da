// The LEM's burns reported to the CMC (issue 16 item 3; R-446 7.7; docs/csm-computer.md, "The
// LEM's burns reported to the CMC"): on scenarios/r446/cmc_monitor_burns_case01.yaml (Fig. 7.30
// case 1's standard ascent with the LGC's P20 midcourse corrections, the CMC monitoring), the
// LGC sends each correction's sensed Delta-V and mid time as a maneuver load and the CMC takes it
// into its LEM estimate. The truths are the test's own: the burns are found in the LEM's truth
// (LEM_TRUTH: its velocity against a two-body RK4 step written here, frame by frame), each burn's
// Delta-V is the truth's, and the LGC's estimate is carried to the CMC's mark time by the RK4 with
// the truth's burns added at their mid times. The computers never read the truth.
#include <gtest/gtest.h>

#include <lgcb/lgc_downlink_t.hpp>
#include <lgcb/truth_state_t.hpp>
#include <lgcb/uplink_words_t.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sim/core/units.hpp"
#include "tests/tools/cmc_monitor_truths.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace cmc_monitor_truths;
using sim::units::kFtToM;
constexpr double kMpsToFps = 1.0 / 0.3048;

struct TruthSample {
  double t_s;
  V3 r_m, v_mps;
};
struct Burn {
  double t_on_s, t_off_s;
  V3 dv_mps;  // the truth's: its velocity after, against its coast over the burn
  double mid_s() const { return 0.5 * (t_on_s + t_off_s); }
};

// The burns in the truth: frames whose velocity change departs from the two-body coast by more
// than 0.05 m/s^2 (the four +X jets give about 0.37 m/s^2; the attitude jets fire in couples),
// grouped where less than 2 s apart.
std::vector<Burn> burns_in(const std::vector<TruthSample>& tr) {
  std::vector<Burn> out;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double dt = tr[i].t_s - tr[i - 1].t_s;
    const auto [r1, v1] = rk4(tr[i - 1].r_m, tr[i - 1].v_mps, dt);
    if ((tr[i].v_mps - v1).norm() / dt < 0.05) continue;
    if (!out.empty() && tr[i - 1].t_s - out.back().t_off_s < 2.0)
      out.back().t_off_s = tr[i].t_s;
    else
      out.push_back({tr[i - 1].t_s, tr[i].t_s, V3::Zero()});
  }
  const auto at = [&](double t) {
    return *std::min_element(tr.begin(), tr.end(), [t](const TruthSample& a, const TruthSample& b) { return std::fabs(a.t_s - t) < std::fabs(b.t_s - t); });
  };
  for (Burn& b : out) {
    const TruthSample before = at(b.t_on_s - 1.0), after = at(b.t_off_s + 1.0);
    b.dv_mps = after.v_mps - rk4(before.r_m, before.v_mps, after.t_s - before.t_s).second;
  }
  std::erase_if(out, [](const Burn& b) { return b.dv_mps.norm() < 0.003; });  // 0.01 fps: a frame's noise
  return out;
}

// A state carried from t0 to t1 by the RK4 with the truth's burns between added at their mid times.
std::pair<V3, V3> carry(V3 r, V3 v, double t0, double t1, const std::vector<Burn>& burns) {
  double t = t0;
  for (const Burn& b : burns)
    if (b.mid_s() > t0 && b.mid_s() <= t1) {
      std::tie(r, v) = rk4(r, v, b.mid_s() - t);
      v += b.dv_mps;
      t = b.mid_s();
    }
  return rk4(r, v, t1 - t);
}

struct BurnRun {
  nlohmann::ordered_json summary;
  std::vector<TruthSample> truth;
  std::vector<Estimate> lgc, cmc;
  double first_cmc_flag_s = -1;
  std::set<double> cmc_mtig_s;  // the CMMTIG values the CMC's downlink showed
  std::map<double, double> mtig_seen_s;  // ... and when each first showed
  std::vector<std::uint16_t> to_csm;  // the LGC's INLINK words sent, in order (LEM_UPLINK_TX)
  std::vector<double> to_csm_t_s;     // ... and the time of each
  std::vector<Burn> burns;
};

BurnRun burn_run(const std::vector<std::string>& sets, const std::vector<bench::LinkFault>& faults = {}) {
  auto sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/cmc_monitor_burns_case01.yaml", sets);
  sc.data_link.faults = faults;
  BurnRun f;
  bench::RunOptions ro;
  ro.on_bus = [&](bus::Bus& b) {
    b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) {
      f.truth.push_back({sim::to_seconds(m.t_ns), V3(m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]), V3(m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2])});
    });
    b.subscribe<lgcb::uplink_words_t>("LEM_UPLINK_TX", [&](const lgcb::uplink_words_t& m) {
      for (int i = 0; i < m.n_words; ++i) {
        f.to_csm.push_back(static_cast<std::uint16_t>(m.word[static_cast<std::size_t>(i)]));
        f.to_csm_t_s.push_back(sim::to_seconds(m.t_ns));
      }
    });
    b.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) {
      if (value(m, "MARKCNT") < 1) return;
      const Estimate e = estimate(m, "RNMARK", "VNMARK", "TMARK", "SIGPOS");
      if (f.lgc.empty() || f.lgc.back().t_s != e.t_s) f.lgc.push_back(e);
    });
    b.subscribe<lgcb::lgc_downlink_t>("CSM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) {
      if (value(m, "MONFLAG") == 1 && f.first_cmc_flag_s < 0) f.first_cmc_flag_s = sim::to_seconds(m.t_ns);
      if (const double t = value(m, "CMMTIG"); t > 0 && f.cmc_mtig_s.insert(t).second) f.mtig_seen_s[t] = sim::to_seconds(m.t_ns);
      if (value(m, "CMMARKS") < 1) return;
      const Estimate e = estimate(m, "CMRLEM", "CMVLEM", "CMTMARK", "CMSIGP");
      if (f.cmc.empty() || f.cmc.back().t_s != e.t_s) f.cmc.push_back(e);
    });
  };
  f.summary = bench::run_scenario(sc, ro).summary;
  f.burns = burns_in(f.truth);
  return f;
}

// |CMC - LGC| at each CMC mark, the LGC's last mark-time estimate carried there with the truth's
// burns, over the RSS of the two sigmas.
struct Agreement {
  double t_s, d_m, sigma_m;
};
std::vector<Agreement> agreement(const BurnRun& f) {
  std::vector<Agreement> out;
  for (const Estimate& c : f.cmc) {
    const Estimate* l = nullptr;
    for (const Estimate& x : f.lgc)
      if (x.t_s <= c.t_s) l = &x;
    if (l == nullptr) continue;
    const auto [rl, vl] = carry(l->r_m, l->v_mps, l->t_s, c.t_s, f.burns);
    out.push_back({c.t_s, (rl - c.r_m).norm(), std::hypot(c.sigma_pos_m, l->sigma_pos_m)});
  }
  return out;
}

const BurnRun& with_reports() {
  static const BurnRun f = burn_run({});
  return f;
}

TEST(CmcMonitorBurns, WithTheReportsTheTwoComputersAgreeAfterEveryBurnAndNothingIsFlagged) {
  const BurnRun& f = with_reports();
  const auto& cv = f.summary["csm_cmc"]["values"];
  const auto& lv = f.summary["lem_lgc"]["values"];
  const int corrections = static_cast<int>(lv["MCCNT"].get<double>());
  ASSERT_GE(corrections, 2) << "the scenario flies P20's corrections";
  ASSERT_EQ(static_cast<int>(f.burns.size()), corrections) << "each correction found in the truth";
  // Each correction reported and taken once, at the truth's mid time (to the burn's frame).
  EXPECT_EQ(cv["CMMANV"].get<double>(), corrections);
  EXPECT_EQ(lv["UPOBREP"].get<double>(), corrections);
  for (const Burn& b : f.burns) {
    bool seen = false;
    for (double t : f.cmc_mtig_s) seen = seen || std::fabs(t - b.mid_s()) < 0.1;
    EXPECT_TRUE(seen) << "burn at " << b.t_on_s << " s not taken at its mid time";
    std::printf("burn %.2f-%.2f s (mid %.2f): truth Delta-V %.2f fps\n", b.t_on_s, b.t_off_s, b.mid_s(), b.dv_mps.norm() * kMpsToFps);
    for (const auto& [tig, seen] : f.mtig_seen_s)
      if (std::fabs(tig - b.mid_s()) < 0.1) std::printf("  its report taken (on the CMC's downlink) at %.2f s\n", seen);
  }
  for (const char* n : {"UPRJCCC", "UPRJFMT", "UPRJTRN", "UPRJSUM", "UPRJSEQ"}) EXPECT_EQ(cv[n].get<double>(), 0) << n;
  // Agreement within 3 RSS sigmas at every CMC mark, and the CMC within 3 of its sigmas of the truth.
  const auto ag = agreement(f);
  ASSERT_GE(ag.size(), 30u);
  double worst = 0;
  for (const Agreement& a : ag) {
    EXPECT_LT(a.d_m, 3 * a.sigma_m) << "CMC - LGC at " << a.t_s << " s";
    worst = std::max(worst, a.d_m / a.sigma_m);
  }
  for (const Estimate& c : f.cmc) {
    const auto it = std::min_element(f.truth.begin(), f.truth.end(), [&](const TruthSample& a, const TruthSample& b) {
      return std::fabs(a.t_s - c.t_s) < std::fabs(b.t_s - c.t_s);
    });
    EXPECT_LT((c.r_m - it->r_m).norm(), 3 * c.sigma_pos_m) << "CMC - truth at " << c.t_s << " s";
  }
  for (const Burn& b : f.burns)
    for (const Agreement& a : ag)
      if (a.t_s > b.t_off_s) {
        std::printf("  first CMC mark after the burn at %.1f s: %.1f s, |CMC - LGC| %.0f ft, RSS sigma %.0f ft\n", b.t_on_s,
                    a.t_s, a.d_m / kFtToM, a.sigma_m / kFtToM);
        break;
      }
  std::printf("with the reports: worst |CMC - LGC| / RSS sigma %.2f over %zu marks; CMDISCNT %.0f of %.0f\n", worst, ag.size(),
              cv["CMDISCNT"].get<double>(), cv["CMCMPCNT"].get<double>());
  EXPECT_EQ(cv["CMDISCNT"].get<double>(), 0);
  EXPECT_LT(f.first_cmc_flag_s, 0);
}

TEST(CmcMonitorBurns, WithoutTheReportsTheCmcDepartsAndFlags) {
  const BurnRun w = burn_run({"lem.lgc.uplink_send.burn_reports.enabled=false"});
  const auto& cv = w.summary["csm_cmc"]["values"];
  ASSERT_GE(w.burns.size(), 2u);
  EXPECT_EQ(cv["CMMANV"].get<double>(), 0);
  // The CMC's estimate without the burns, at each of its marks from the first burn on: its
  // distance from the LGC's, its error against the truth, and the burns' Delta-V so far times the
  // time since each (what a navigator coasting through them would be off by, before its marks).
  // Measured: for four minutes after the first burn its size is about |dv| dt, not its direction
  // (the range-rate marks, 17.6 fps off against their 1 fps, act at once); then the marks hold it
  // at about half (docs/csm-computer.md).
  const auto ag = agreement(w);
  double worst_truth = 0;
  for (std::size_t i = 0; i < ag.size(); ++i) {
    const Agreement& g = ag[i];
    if (g.t_s < w.burns.front().t_on_s) continue;
    V3 coast_m = V3::Zero();
    for (const Burn& b : w.burns)
      if (b.mid_s() < g.t_s) coast_m += b.dv_mps * (g.t_s - b.mid_s());
    const Estimate& c = *std::find_if(w.cmc.begin(), w.cmc.end(), [&](const Estimate& x) { return x.t_s == g.t_s; });
    const auto it = std::min_element(w.truth.begin(), w.truth.end(), [&](const TruthSample& a, const TruthSample& b) {
      return std::fabs(a.t_s - c.t_s) < std::fabs(b.t_s - c.t_s);
    });
    // Its error against the truth over its own sigma: the CMC is the one that is wrong.
    worst_truth = std::max(worst_truth, (c.r_m - it->r_m).norm() / c.sigma_pos_m);
    std::printf("without: t %7.1f  |CMC - LGC| %7.0f ft  RSS sigma %6.0f ft  CMC - truth %7.0f ft (sigma %6.0f)  sum dv x dt %7.0f ft\n",
                g.t_s, g.d_m / kFtToM, g.sigma_m / kFtToM, (c.r_m - it->r_m).norm() / kFtToM, c.sigma_pos_m / kFtToM,
                coast_m.norm() / kFtToM);
  }
  double worst = 0, t_worst = 0;
  for (const Agreement& a : ag)
    if (a.d_m / a.sigma_m > worst) worst = a.d_m / a.sigma_m, t_worst = a.t_s;
  std::printf("without the reports: worst |CMC - LGC| / RSS sigma %.2f at %.1f s; CMDISCNT %.0f of %.0f; first flag %.1f s\n", worst,
              t_worst, cv["CMDISCNT"].get<double>(), cv["CMCMPCNT"].get<double>(), w.first_cmc_flag_s);
  std::printf("without the reports: worst |CMC - truth| / CMC sigma %.2f\n", worst_truth);
  EXPECT_GT(worst, 3.0);
  EXPECT_GT(worst_truth, 3.0);
  EXPECT_GE(cv["CMDISCNT"].get<double>(), 1);
  EXPECT_GT(w.first_cmc_flag_s, w.burns.front().t_off_s);
}

// The index in the LGC's word stream of the first maneuver block's first payload word's last
// digit: the blocks decoded here (RSET, V71E, then five digits and E per word; word 1 the type).
long first_maneuver_digit(const std::vector<std::uint16_t>& words) {
  constexpr std::uint16_t kRset = 022;
  const auto ch = [&](std::size_t i) { return static_cast<std::uint16_t>(words[i] & 037); };
  for (std::size_t i = 0; i + 40 < words.size(); ++i) {
    if (ch(i) != kRset) continue;
    // Word 1 (the type) is characters i+5+6 .. i+5+6+4.
    int type = 0;
    for (int k = 0; k < 5; ++k) {
      const std::uint16_t c = ch(i + 11 + static_cast<std::size_t>(k));
      type = type * 8 + (c == 020 ? 0 : c);
    }
    if (type == 4) return static_cast<long>(i + 5 + 18 + 4);
  }
  return -1;
}

TEST(CmcMonitorBurns, ACorruptedManeuverBlockIsRefusedCountedAndNotApplied) {
  const BurnRun& a = with_reports();
  const long at = first_maneuver_digit(a.to_csm);
  ASSERT_GT(at, 0);
  // One digit changed consistently (its three copies agree): only the checksum finds it.
  const std::uint16_t c = a.to_csm[static_cast<std::size_t>(at)] & 037;
  const int d = c == 020 ? 0 : c;
  const int other = (d + 1) % 8;
  const int key = other == 0 ? 020 : other;
  bench::LinkFault fault;
  fault.kind = bench::LinkFaultKind::substitute;
  fault.direction = bench::LinkDirection::to_csm;
  fault.word = static_cast<int>(at);
  fault.key = key;
  const BurnRun f = burn_run({}, {fault});
  const auto& cv = f.summary["csm_cmc"]["values"];
  const auto& lv = f.summary["lem_lgc"]["values"];
  EXPECT_EQ(cv["UPRJSUM"].get<double>(), 1);
  for (const char* n : {"UPRJCCC", "UPRJFMT", "UPRJTRN", "UPRJSEQ"}) EXPECT_EQ(cv[n].get<double>(), 0) << n;
  ASSERT_FALSE(f.burns.empty());
  const Burn& first = f.burns.front();
  for (double t : f.cmc_mtig_s) EXPECT_GT(std::fabs(t - first.mid_s()), 0.1) << "the corrupted report was applied";
  EXPECT_EQ(cv["CMMANV"].get<double>(), lv["MCCNT"].get<double>() - 1);
  std::printf("corrupted report of the burn at %.1f s (word %ld): UPRJSUM %.0f, CMMANV %.0f of %.0f corrections\n", first.t_on_s, at,
              cv["UPRJSUM"].get<double>(), cv["CMMANV"].get<double>(), lv["MCCNT"].get<double>());
}

// Restarts (R-446 has none to say; the bench's restart groups): a GOJAM of the CMC inside the mark
// step that takes the first report (its reading time + 0.25 s: the step runs in the second after
// the reading), and a GOJAM of the LGC while the first report's block is going out. Either way
// each correction is taken once: the CMC's step is dropped whole and the next mark takes it; the
// LGC's sender sends it again (the cut block refused as truncated).
TEST(CmcMonitorBurns, ARestartOfEitherComputerNeitherLosesNorDoublesAReport) {
  const BurnRun& a = with_reports();
  ASSERT_FALSE(a.burns.empty());
  const Burn& first = a.burns.front();
  double t_mark = -1;
  for (const Estimate& c : a.cmc)
    if (c.t_s > first.t_off_s + 2.0 && t_mark < 0) t_mark = c.t_s;  // after the report's arrival
  ASSERT_GT(t_mark, 0);
  const long at = first_maneuver_digit(a.to_csm);
  ASSERT_GT(at, 0);
  const double t_block = a.to_csm_t_s[static_cast<std::size_t>(at)];
  struct Case {
    std::string set;
    const char* what;
    bool cmc;
  };
  char cmc_set[80], lgc_set[80];
  std::snprintf(cmc_set, sizeof cmc_set, "csm.cmc.gojam_at_s=[%.2f]", t_mark + 0.25);
  std::snprintf(lgc_set, sizeof lgc_set, "lem.lgc.gojam_at_s=[%.2f]", t_block);
  for (const Case& k : {Case{cmc_set, "the CMC in the mark step", true}, Case{lgc_set, "the LGC mid-report", false}}) {
    const BurnRun f = burn_run({k.set});
    const auto& cv = f.summary["csm_cmc"]["values"];
    const auto& lv = f.summary["lem_lgc"]["values"];
    const double corrections = lv["MCCNT"].get<double>();
    EXPECT_EQ(cv["CMMANV"].get<double>(), corrections) << k.what;
    EXPECT_EQ(lv["UPOBREP"].get<double>(), corrections) << k.what;
    EXPECT_EQ(static_cast<double>(f.burns.size()), corrections) << k.what;
    for (const Burn& b : f.burns) std::printf("  burn %.2f-%.2f s, %.2f fps\n", b.t_on_s, b.t_off_s, b.dv_mps.norm() * kMpsToFps);
    double worst = 0;
    for (const Agreement& g : agreement(f)) {
      EXPECT_LT(g.d_m, 3 * g.sigma_m) << k.what << ": CMC - LGC at " << g.t_s << " s";
      worst = std::max(worst, g.d_m / g.sigma_m);
    }
    EXPECT_EQ(cv["CMDISCNT"].get<double>(), 0) << k.what;
    for (const auto& [tig, seen] : f.mtig_seen_s) std::printf("  report of TIG %.2f s taken (on the CMC's downlink) at %.2f s\n", tig, seen);
    // The GOJAM hit the step that took the first report: it was taken at a later mark, not then.
    if (k.cmc) {
      ASSERT_FALSE(f.mtig_seen_s.empty());
      EXPECT_GT(f.mtig_seen_s.begin()->second, t_mark + 30.0) << "the restart missed the mark step";
    } else {
      EXPECT_EQ(cv["UPRJTRN"].get<double>(), 1) << "the cut block refused";
    }
    std::printf("GOJAM of %s (%s): CMMANV %.0f of %.0f, UPRJTRN %.0f, worst |CMC - LGC| / sigma %.2f\n", k.what, k.set.c_str(),
                cv["CMMANV"].get<double>(), corrections, cv["UPRJTRN"].get<double>(), worst);
  }
}

}  // namespace
