// P20's RR acquisition on the bench (lgc/programs/rr_acquisition.hpp; R-446 7.4: designate along
// the computed line of sight, lock-on automatic in the beam, else a spiral search about it;
// reacquisition after lock is lost "is the same procedure"), on the standard-ascent scenario of
// test_lgc_rendezvous.cpp (scenarios/r446/p20_standard_ascent.yaml). Truths:
//  - the designation error: the angle between the LGC's line of sight and the true one at the
//    look that started the search, from the LGC's loaded states and the truth's initial states
//    flown by the harness's two-body RK4 (tests/acceptance/test_rndz_mid_support.hpp), not by the
//    LGC or the truth simulation;
//  - the time to lock, bounded from the spiral's geometry (docs/sensors-radar.md: Archimedean
//    r = p phi / 2 pi, arm spacing p = 3 deg, 6 deg/s along it, restarting past 12 deg; lock after
//    0.25 s in the 2 deg half beam): with p under the 4 deg beam, the spiral crosses the target's
//    bearing at some radius within p/2 of its offset delta, so the beam is on it at the latest by
//    the arc length s(delta + p/2), where s(phi) = (p / 2 pi) (phi sqrt(1 + phi^2) + asinh phi) / 2
//    (exact for this spiral); plus the 0.25 s, and the LGC sees the lock at its next look (2 s).
//    From below, s(delta - 2 deg) + 0.25 s: the beam cannot reach the target sooner;
//  - a loss-of-lock window (the radar's loss_of_lock fault): the loss is seen at the first look
//    inside it, the search runs, and the lock comes after the window within one spiral period
//    (s(12 deg) / 6 deg/s) plus the slew back from its edge to the centre at 10 deg/s and the
//    dwell, seen at the LGC's next look;
//  - a correction's thrust attitude (R-446 Fig. 7.30 case 1, three corrections): the harness's
//    case-1 ensemble puts the line of sight outside the gimbal limits in that attitude (a second
//    method); the bench loses lock at the first mark cycle after the correction and reacquires
//    within the LEM's turn back at 10 deg/s plus three looks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/acceptance/test_rndz_mid_support.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace rndz_mid;

const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_standard_ascent.yaml";
const std::string kCase = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/rendezvous/fig7_30_case01.yaml";

// The radar model's spiral and beam (radar::RrConfig defaults, docs/sensors-radar.md).
constexpr double kPitchDeg = 3.0, kSweepDps = 6.0, kMaxRadiusDeg = 12.0, kHalfBeamDeg = 2.0;
constexpr double kAcquisitionS = 0.25, kSlewDps = 10.0;
constexpr double kLookS = 2.0;      // P20 looks every 2 s while acquiring
constexpr double kMarkCycleS = 60.0, kFirstCycleS = 60.0;

// Arc length of the spiral r = p phi / 2 pi out to radius r_deg [deg].
double spiral_arc_deg(double r_deg) {
  const double phi = 2 * kPi * r_deg / kPitchDeg;
  return kPitchDeg / (2 * kPi) * 0.5 * (phi * std::sqrt(1 + phi * phi) + std::asinh(phi));
}

struct Events {
  std::vector<double> search, loss, reacquired;
};
Events events(const nlohmann::ordered_json& r) {
  Events e;
  for (const auto& k : r["rr_events"]) {
    const double t = k[0].get<double>();
    const std::string w = k[1].get<std::string>();
    (w == "search" ? e.search : w == "loss_of_lock" ? e.loss : e.reacquired).push_back(t);
  }
  return e;
}

S6 state(const std::array<double, 3>& r, const std::array<double, 3>& v) {
  return {{r[0], r[1], r[2]}, {v[0], v[1], v[2]}};
}

TEST(LgcRrAcquisition, StandardRunAcquiresOnTheFirstLook) {
  // The standard run's designation is good (the LGC's states are the nominal, 4170 ft off): no
  // search, no loss, every cycle marks (test_lgc_rendezvous.cpp checks its figures).
  bench::Scenario sc = bench::load_scenario(kScenario, {});
  const auto s = bench::run_scenario(sc, bench::RunOptions{}).summary["lem_rendezvous"];
  EXPECT_EQ(s["rr_searches"].get<int>(), 0);
  EXPECT_EQ(s["rr_losses_of_lock"].get<int>(), 0);
  EXPECT_EQ(s["rr_reacquisitions"].get<int>(), 0);
  EXPECT_EQ(s["mark_cycles_missed"].get<int>(), 0);
}

// One run with the LGC's LEM load off_km above the nominal (a void function: gtest ASSERTs).
void poor_designation(double off_km) {
  const MidcourseCaseSpec c = load_case(kCase);
  const double mu = c.mu.lgc_mu_m3ps2;
  bench::Scenario sc = bench::load_scenario(kScenario, {});
  auto& lem_load = sc.lem.lgc.load.lem;
  const V3 up = unit({lem_load.r_mci_m[0], lem_load.r_mci_m[1], lem_load.r_mci_m[2]});
  for (int k = 0; k < 3; ++k) lem_load.r_mci_m[k] += off_km * 1e3 * up[k];
  const S6 lgc_lem0 = state(lem_load.r_mci_m, lem_load.v_mci_mps);
  const S6 lgc_csm0 = state(sc.lem.lgc.load.csm.r_mci_m, sc.lem.lgc.load.csm.v_mci_mps);
  const S6 lem0 = state(sc.sim.lem.state.r_mci_m, sc.sim.lem.state.v_mci_mps);
  const S6 csm0 = state(sc.sim.csm.state.r_mci_m, sc.sim.csm.state.v_mci_mps);
  const auto s = bench::run_scenario(sc, bench::RunOptions{}).summary["lem_rendezvous"];
  const Events ev = events(s);
  ASSERT_GE(ev.search.size(), 1u) << "designation and autotrack should not lock this far off";
  ASSERT_GE(ev.reacquired.size(), 1u) << "the spiral did not lock";
  const double t_search = ev.search[0], t_lock = ev.reacquired[0];
  // The designation error at the search's start, on the harness's RK4.
  S6 a = lgc_lem0, b = lgc_csm0, ta = lem0, tb = csm0;
  for (S6* x : {&a, &b, &ta, &tb}) fly(*x, t_search, mu);
  const V3 los_lgc = unit(sub(b.r, a.r)), los_true = unit(sub(tb.r, ta.r));
  const double delta_deg = std::acos(std::min(1.0, dot(los_lgc, los_true))) / kDeg;
  const double bound_s = spiral_arc_deg(delta_deg + kPitchDeg / 2) / kSweepDps + kAcquisitionS + kLookS;
  // And from below: the beam reaches the target only once the spiral is out to delta - 2 deg.
  const double floor_s = spiral_arc_deg(delta_deg - kHalfBeamDeg) / kSweepDps + kAcquisitionS;
  std::printf("LEM load %.0f km off: search at %.1f s, designation error %.2f deg, lock seen at %.1f s: %.1f s "
              "(bounds %.1f..%.1f s)\n",
              off_km, t_search, delta_deg, t_lock, t_lock - t_search, floor_s, bound_s);
  std::printf("marks %d, missed %d, searches %d, losses %d, reacquisitions %d\n", s["marks_taken"].get<int>(),
              s["mark_cycles_missed"].get<int>(), s["rr_searches"].get<int>(), s["rr_losses_of_lock"].get<int>(),
              s["rr_reacquisitions"].get<int>());
  EXPECT_GT(delta_deg, kHalfBeamDeg);
  EXPECT_LT(delta_deg, kMaxRadiusDeg - kPitchDeg / 2);  // inside the pattern (else the bound does not hold)
  EXPECT_GE(t_lock - t_search, floor_s);
  EXPECT_LE(t_lock - t_search, bound_s);
  // Marks resume: the first cycle marks (the search locked inside it), every later one on its
  // first look (the marks took the error out of the estimate).
  EXPECT_EQ(s["rr_searches"].get<int>(), 1);
  EXPECT_EQ(s["mark_cycles_missed"].get<int>(), 0);
  EXPECT_GE(s["marks_taken"].get<int>(), 33);
}

TEST(LgcRrAcquisition, SpiralSearchAcquiresAPoorDesignation) {
  // The LGC's LEM load 20 or 40 km above the nominal: the computed line of sight is off by about
  // 20 km / 167 nm = 3.7 deg (or twice that), outside the 2 deg half beam.
  for (double off_km : {20.0, 40.0}) {
    SCOPED_TRACE(off_km);
    poor_designation(off_km);
  }
}

TEST(LgcRrAcquisition, ReacquiresAfterALossOfLockWindow) {
  constexpr double kFaultStart = 630.0, kFaultEnd = 700.0;
  bench::Scenario sc = bench::load_scenario(kScenario, {});
  radar::FaultWindow w;
  w.kind = radar::FaultKind::kLossOfLock;
  w.channel = radar::FaultChannel::all;
  w.start_s = kFaultStart;
  w.end_s = kFaultEnd;
  sc.lem.rr.faults.push_back(w);
  const auto s = bench::run_scenario(sc, bench::RunOptions{}).summary["lem_rendezvous"];
  const Events ev = events(s);
  std::printf("marks %d, missed %d, searches %d, losses %d, reacquisitions %d\n", s["marks_taken"].get<int>(),
              s["mark_cycles_missed"].get<int>(), s["rr_searches"].get<int>(), s["rr_losses_of_lock"].get<int>(),
              s["rr_reacquisitions"].get<int>());
  ASSERT_EQ(ev.loss.size(), 1u);
  ASSERT_EQ(ev.search.size(), 1u);
  ASSERT_EQ(ev.reacquired.size(), 1u);
  // The loss is seen at the first mark cycle inside the window; the search starts in that cycle
  // after a designation and an autotrack look with the LEM and the antenna held (the LEM first
  // turns from the attitude of the last mark, 60 s of line-of-sight rotation old).
  const double first_look = kFirstCycleS + kMarkCycleS * std::ceil((kFaultStart - kFirstCycleS) / kMarkCycleS);
  std::printf("loss seen %.1f s (first look in the window %.1f s), search %.1f s, reacquired %.1f s\n", ev.loss[0],
              first_look, ev.search[0], ev.reacquired[0]);
  EXPECT_NEAR(ev.loss[0], first_look, 0.1);
  EXPECT_GE(ev.search[0], first_look + 2 * kLookS - 0.1);
  EXPECT_LT(ev.search[0], first_look + kMarkCycleS - 5.0);
  // The target is at the pattern's centre (the designation is good): after the window the running
  // pattern ends (at most one period), the antenna slews back from its 12 deg edge (10 deg/s per
  // axis; the shaft offset is 12 deg / cos T, |T| < 70 deg in coverage) and the beam, on the
  // centre again, dwells 0.25 s. The LGC looks every 2 s through a cycle but not in its last
  // 5 s (the job ends there, the next cycle looks at its start): seen within 5 s of the lock.
  const double slew_back_s = kMaxRadiusDeg / std::cos(70.0 * kDeg) / kSlewDps;
  const double lock_by = kFaultEnd + spiral_arc_deg(kMaxRadiusDeg) / kSweepDps + slew_back_s + kAcquisitionS;
  const double seen_by = lock_by + 5.0;
  std::printf("lock by %.1f s (spiral period %.1f s, slew back %.1f s), seen by %.1f s\n", lock_by,
              spiral_arc_deg(kMaxRadiusDeg) / kSweepDps, slew_back_s, seen_by);
  EXPECT_GT(ev.reacquired[0], kFaultEnd);
  EXPECT_LE(ev.reacquired[0], seen_by + 0.1);
  // Marks resume at the reacquisition and every cycle after: the cycles missed are those from the
  // loss to the one before the reacquisition.
  const int missed = static_cast<int>(std::lround((ev.reacquired[0] - ev.loss[0]) / kMarkCycleS));
  EXPECT_EQ(s["mark_cycles_missed"].get<int>(), missed);
  EXPECT_GE(s["marks_taken"].get<int>(), 33 - missed);
  const auto& h = s["history"];
  int after = 0;
  for (const auto& m : h) after += m[0].get<double>() >= ev.reacquired[0] ? 1 : 0;
  const int cycles_after = static_cast<int>(std::floor((2040.0 - ev.reacquired[0]) / kMarkCycleS)) + 1;
  EXPECT_GE(after, cycles_after);
}

}  // namespace

namespace {

const std::string kCase1 = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_case01.yaml";

// The line of sight's RR gimbal angles [deg] in a correction's thrust attitude as P20 orients it
// (body +X along Delta-V-hat, +Y along minus the LEM's orbit normal; boresight (sin S cos T,
// -sin T, cos S cos T), docs/sensors-radar.md), from the harness's truth states.
std::pair<double, double> los_gimbals_deg(const Correction& k) {
  const V3 n = unit(cross(k.lem.r, k.lem.v));
  const V3 x = unit(k.dv_mps);
  const V3 y = unit(sub(mul(n, -1.0), mul(x, dot(mul(n, -1.0), x))));
  const V3 z = cross(x, y);
  const V3 l = unit(sub(k.csm.r, k.lem.r));
  return {std::atan2(dot(l, x), dot(l, z)) / kDeg, std::asin(-dot(l, y)) / kDeg};
}

TEST(LgcRrAcquisition, CorrectionAttitudesBreakTrackAndMarksResume) {
  // R-446 Fig. 7.30 case 1 on the bench (scenarios/r446/p20_case01.yaml): three RCS corrections,
  // each flown with body +X along Delta-V-hat. Second method for "the thrust attitude takes the
  // CSM out of the gimbal coverage": the harness's case-1 ensemble (the 100 draws
  // test_lgc_rendezvous_midcourse compares with), the line of sight in that attitude against the
  // mode-1 limits (Luminary RRLIMCHK: -70 < S < 60, |T| < 70 deg).
  const Ensemble ens = run_ensemble(load_case(kCase), 100);
  int out[3] = {0, 0, 0}, n[3] = {0, 0, 0};
  for (const auto& r : ens.runs)
    for (std::size_t i = 0; i < r.corrections.size() && i < 3; ++i) {
      const auto [sh, tr] = los_gimbals_deg(r.corrections[i]);
      ++n[i];
      out[i] += (sh <= -70 || sh >= 60 || std::abs(tr) >= 70) ? 1 : 0;
    }
  for (int i = 0; i < 3; ++i) std::printf("harness correction %d: out of coverage in %d of %d draws\n", i + 1, out[i], n[i]);
  ASSERT_EQ(out[0], n[0]) << "the first correction's attitude should always break track";

  bench::Scenario sc = bench::load_scenario(kCase1, {});
  const auto s = bench::run_scenario(sc, bench::RunOptions{}).summary["lem_rendezvous"];
  const Events ev = events(s);
  std::vector<double> ignitions;
  for (const auto& k : s["corrections"]) ignitions.push_back(k[1].get<double>());
  std::printf("marks %d, missed %d, searches %d, losses %d, reacquisitions %d\n", s["marks_taken"].get<int>(),
              s["mark_cycles_missed"].get<int>(), s["rr_searches"].get<int>(), s["rr_losses_of_lock"].get<int>(),
              s["rr_reacquisitions"].get<int>());
  ASSERT_GE(ev.loss.size(), 1u);
  ASSERT_LE(ev.loss.size(), ignitions.size());
  ASSERT_EQ(ev.reacquired.size(), ev.loss.size());
  // Each loss is seen at the first mark cycle after a correction's ignition (the cycles during
  // one are skipped; the first correction's is certain). Reacquisition: the LEM turns back to the
  // pointing attitude at its 10 deg/s (sim rate_limit_dps; at most 180 deg), then a designation
  // and an autotrack look with the attitude held, and the look that sees data good (2 s each).
  const double reacq_bound_s = 180.0 / 10.0 + 3 * kLookS;
  const auto next_cycle = [](double t) { return kFirstCycleS + kMarkCycleS * std::ceil((t - kFirstCycleS) / kMarkCycleS); };
  EXPECT_NEAR(ev.loss[0], next_cycle(ignitions[0]), 0.5);
  for (std::size_t i = 0; i < ev.loss.size(); ++i) {
    bool after_ignition = false;
    for (double t : ignitions) after_ignition = after_ignition || std::abs(ev.loss[i] - next_cycle(t)) < 0.5;
    std::printf("  loss %.1f s, reacquired %.1f s (%.1f s, bound %.1f s)\n", ev.loss[i], ev.reacquired[i],
                ev.reacquired[i] - ev.loss[i], reacq_bound_s);
    EXPECT_TRUE(after_ignition) << ev.loss[i];
    EXPECT_GT(ev.reacquired[i], ev.loss[i]);
    EXPECT_LE(ev.reacquired[i] - ev.loss[i], reacq_bound_s);
  }
  // The designation after the turn back is good: no search. Marks resume in the same cycle.
  EXPECT_EQ(s["rr_searches"].get<int>(), 0);
  EXPECT_EQ(s["mark_cycles_missed"].get<int>(), 0);
  for (double t : ev.reacquired) {
    bool marked = false;
    for (const auto& m : s["history"]) marked = marked || (m[0].get<double>() >= t && m[0].get<double>() < t + 3.0);
    EXPECT_TRUE(marked) << "no mark after the reacquisition at " << t;
  }
}

}  // namespace
