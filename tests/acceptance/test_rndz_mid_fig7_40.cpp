// R-446 Fig. 7.40 (comparison of midcourse correction criteria, statistical study), items 1-5:
// the SVC logic against the fixed-time schedules of 7.5.3 (TC: 5, 20, 40 min ...; and 10, 25,
// 40 min ...), each as a 200-seed Monte Carlo in the Fig. 7.22 setting (monte_carlo_sets), with
// no Delta-V threshold (a statistical study; 7.5.3's 1 fps threshold belongs to flight, Fig. 7.42).
//  item 1: the standard ascent (phi 132.5 deg, I 2.2 deg; fig7_30_case01.yaml);
//  item 2: the ascent of Figs. 6.8/7.34 (cut-off 60,000 ft, 5576 fps, +0.26 deg, I 0.5 deg; we
//          get phi 152.7 deg against R-446's 153.5);
//  item 3: the ascent of Figs. 6.10/7.36 (5580 fps, -0.18 deg, I 0.5 deg, meeting the CSM radius
//          descending; phi 214.4 deg against 213): its SVC correction is delayed by the
//          180 +/- 20 deg band (R-446's dagger: 17 min);
//  item 4: abort D-8 (Fig. 8.18; fig8_18_abort_d8.yaml): from the hover, 50,000 ft, CSM 12.4 deg
//          ahead, phi 206 deg, I = 0; the two-point injection state of test_rndz_mid_abort.hpp
//          (5577.11 fps, -0.798 deg, T_A 3964 s). In the band from 2 to 14 min;
//  item 5: abort D-2 (Fig. 8.17; fig8_17_abort_d2.yaml): after 150 s of the landing from the
//          equal-period descent, 60,000 ft, LEM 7 deg ahead, phi 237 deg, I = 0 (5641.15 fps,
//          +1.316 deg, T_A 4996 s). In the band from 11 to 24 min.
// Items 4-5 use Fig. 7.27's (E_LEM)_0 for the draws and the filter, as items 1-3 (8.5: D-2 was
// flown with "the standard LEM ascent injection matrix", with "negligible difference" from its own;
// D-8 with all of Fig. 7.27 but the injection errors).
//
// Items 4-5 side by side (min / rms fps per correction, the last at 25 nm; total rms; bench: 200
// draws; docs/lgc-rendezvous.md, "The aborts D-8 and D-2"):
//  item logic        R-446                                    bench                                     total
//  4    SVC          17+/27.1 31/5.8 2.4 (Fig. 7.23: 840 s)   17/16.4 34/6.3 2.2                        35.3 / 25.0
//  4    TC 5/20/40   1.5 [15.0?] 14.6 6 0.2                   9.2 10.7 6.9 0.5                          35.8 / 27.3
//  4    TC 10/25/40  21.5 6.9 4.2 0.2                         11.6 8.7 4.9 0.5                        (32.8) / 25.8
//  5    SVC          25+/10.2 43/1.7 71/1.4 0.3               28/20.4 47/5.5 63/2.6 2.3                 13.6 / 30.8
//  5    TC 5/20/..   2.5 9.5 2.8 0.5 1.2                      9.4 10.0 7.2 3.9 3.1                      16.5 / 33.6
//  5    TC 10/25/..  5.7 5.7 1.5 0.6 1.2                      15.1 7.3 4.9 3.8 3.1                    (14.7) / 34.2
// The counts of corrections agree in every row; most values do not. The checks that fail are
// registered, guarded disagreements (tests/acceptance/disagreements.yaml, fig7_40.item4_* and
// item5_*), with their cause: D-2 comes out about twice R-446's in everything that scales with the
// injection errors, and D-8's first correction is small.
//
// Checks (same reasoning as test_rndz_mid_fig7_22): R-446's "total rms Delta-V" within 10%;
// items 1 and 2 per-correction rms within 15% and SVC times within 60 s; item 3's delayed first
// SVC correction within 60 s of 17 min; items 4-5 through the R-446 registry: total within 10%,
// every per-correction rms within 15%, every SVC time within one mark interval (60 s), the final
// (25 nm) time of item 4 within 30 s of Fig. 7.23's 2520 s. And R-446's conclusions: TC 10/25
// essentially equal to SVC for the two ascents below 180 deg, TC 5/20 worse; TC 10/25 better than
// SVC above 180 deg for items 3 and 4, "not noted for the trajectory of item 5".
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>

#include "tests/acceptance/r446_registry.hpp"
#include "test_rndz_mid_support.hpp"

using namespace rndz_mid;

namespace {

constexpr int kSeeds = 200;

const std::vector<std::string> kItem2 = {"geometry.injection_altitude_ft=60000.0", "geometry.injection_velocity_fps=5576.0",
                                         "geometry.flight_path_angle_deg=0.26", "geometry.out_of_plane_deg=0.5"};
const std::vector<std::string> kItem3 = {"geometry.injection_altitude_ft=60000.0", "geometry.injection_velocity_fps=5580.0",
                                         "geometry.flight_path_angle_deg=-0.18", "geometry.out_of_plane_deg=0.5",
                                         "geometry.arrival=descending"};
const std::vector<std::string> kTc5 = {"midcourse.schedule=fixed_time", "midcourse.fixed_times_min=[5.0, 20.0, 40.0]",
                                       "midcourse.min_dv_fps=0.0"};
const std::vector<std::string> kTc10 = {"midcourse.schedule=fixed_time", "midcourse.fixed_times_min=[10.0, 25.0, 40.0]",
                                        "midcourse.min_dv_fps=0.0"};

// Items 1-3 are geometry overrides of the standard ascent's file; items 4-5 have their own files
// (the abort injection states, test_rndz_mid_abort.hpp).
const char* item_file(int item) { return item == 4 ? "fig8_18_abort_d8" : (item == 5 ? "fig8_17_abort_d2" : "fig7_30_case01"); }

const Ensemble& ensemble(int item, const std::vector<std::string>& logic) {
  static std::map<std::string, Ensemble> cache;
  auto sets = monte_carlo_sets(1.0, 0.33);
  const auto& geo = item == 2 ? kItem2 : (item == 3 ? kItem3 : std::vector<std::string>{});
  sets.insert(sets.end(), geo.begin(), geo.end());
  sets.insert(sets.end(), logic.begin(), logic.end());
  std::string key = item_file(item);
  for (const auto& s : sets) key += ";" + s;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, run_ensemble(load_case(case_path(item_file(item)), sets), kSeeds)).first;
  return it->second;
}

struct Fig740 {
  int item;
  const char* logic_name;
  const std::vector<std::string>* logic;
  std::vector<double> t_min;  // SVC times, empty for TC
  std::vector<double> rms_fps;  // per correction, the last at 25 nm
  double total_fps;             // R-446's printed total, or the sum of its rms values where blank
};
const std::vector<std::string> kSvc;
const Fig740 kFig740[] = {
    {1, "SVC", &kSvc, {9, 23}, {13.8, 7.7, 5.5}, 27.0},
    {1, "TC 5/20", &kTc5, {}, {10.3, 12.1, 6.6}, 29.0},
    {1, "TC 10/25", &kTc10, {}, {14.6, 8.0, 3.8}, 26.4},
    {2, "SVC", &kSvc, {10, 26}, {13.2, 7.2, 2.5}, 22.9},
    {2, "TC 5/20", &kTc5, {}, {9.6, 9.6, 4.7}, 23.9},
    {2, "TC 10/25", &kTc10, {}, {13.2, 6.7, 2.4}, 22.3},
    {3, "SVC", &kSvc, {17, 28, 37}, {18.4, 4.6, 1.3, 1.7}, 26.0},
    {3, "TC 5/20/40", &kTc5, {}, {10.0, 7.6, 6.3, 1.2}, 25.1},
    {3, "TC 10/25/40", &kTc10, {}, {13.5, 5.4, 3.1, 1.1}, 23.1},
    // Item 4's first SVC time is printed 17 min here; Fig. 7.23 prints 840 s (14 min) for the same
    // row (27.1, 5.8, 2.4 fps; 35.3). Its TC 5/20/40 first correction is printed 1.5 fps, yet the
    // printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2). Both are checked as printed.
    {4, "SVC", &kSvc, {17, 31}, {27.1, 5.8, 2.4}, 35.3},
    {4, "TC 5/20/40", &kTc5, {}, {1.5, 14.6, 6.0, 0.2}, 35.8},
    {4, "TC 10/25/40", &kTc10, {}, {21.5, 6.9, 4.2, 0.2}, 32.8},
    {5, "SVC", &kSvc, {25, 43, 71}, {10.2, 1.7, 1.4, 0.3}, 13.6},
    {5, "TC 5/20/40/60", &kTc5, {}, {2.5, 9.5, 2.8, 0.5, 1.2}, 16.5},
    {5, "TC 10/25/40/60", &kTc10, {}, {5.7, 5.7, 1.5, 0.6, 1.2}, 14.7},
};

void PrintTo(const Fig740& c, std::ostream* os) { *os << "item " << c.item << " " << c.logic_name; }

std::string row_name(const Fig740& r) {
  std::string s = "item" + std::to_string(r.item) + "_";
  for (const char* c = r.logic_name; *c; ++c) s += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return s;
}

// Items 4-5 (the aborts): every number of the row through the R-446 registry, with the bounds the
// statistical rows use (test_rndz_mid_fig7_22): an rms over 200 runs has a sampling sd of about
// 5%, so per-correction rms within 15% (3 sd) and the sum within 10%; SVC times within one mark
// interval (60 s, their quantum). Item 4's final (25 nm) correction against Fig. 7.23's 2520 s
// (its row 1 is this row) within 30 s, as Fig. 7.22's 2050 s.
void check_abort_row(const Fig740& r, const Ensemble& e) {
  const std::string id = "fig7_40." + row_name(r);
  const int n = static_cast<int>(r.rms_fps.size());
  r446::check(id + ".total_rms", e.sum_rms_dv_fps(), r.total_fps, 0.10 * r.total_fps);
  for (int k = 0; k < n; ++k)
    r446::check(id + ".rms" + std::to_string(k + 1), e.rms_dv_fps(k), r.rms_fps[static_cast<std::size_t>(k)],
                0.15 * r.rms_fps[static_cast<std::size_t>(k)]);
  for (std::size_t k = 0; k < r.t_min.size(); ++k)
    r446::check(id + ".t" + std::to_string(k + 1) + "_min", e.median_time_s(static_cast<int>(k)) / 60.0, r.t_min[k], 1.0);
  if (r.item == 4 && r.t_min.size() == 2) {
    r446::check("fig7_23.row1.t1_s", e.median_time_s(0), 840.0, 60.0);
    r446::check("fig7_23.row1.final_s", e.median_time_s(n - 1), 2520.0, 30.0);
  }
}

class RndzMidFig7_40 : public ::testing::TestWithParam<Fig740> {};

TEST_P(RndzMidFig7_40, Row) {
  const Fig740& r = GetParam();
  const Ensemble& e = ensemble(r.item, *r.logic);
  std::printf("Fig. 7.40 item %d %s: %d corrections:", r.item, r.logic_name, e.modal_corrections());
  for (int k = 0; k < e.modal_corrections(); ++k) std::printf(" %.1f min %.1f fps", e.median_time_s(k) / 60, e.rms_dv_fps(k));
  std::printf("; total rms %.1f fps (R-446 %.1f)\n", e.sum_rms_dv_fps(), r.total_fps);
  ASSERT_EQ(e.modal_corrections(), static_cast<int>(r.rms_fps.size()));
  if (r.item >= 4) {
    check_abort_row(r, e);
    return;
  }
  EXPECT_NEAR(e.sum_rms_dv_fps(), r.total_fps, 0.10 * r.total_fps);
  if (r.item == 3) {
    if (!r.t_min.empty()) {
      EXPECT_NEAR(e.median_time_s(0), 60.0 * r.t_min[0], 60.0) << "delayed first SVC correction";
    }
    return;
  }
  for (std::size_t k = 0; k < r.t_min.size(); ++k) EXPECT_NEAR(e.median_time_s(static_cast<int>(k)), 60.0 * r.t_min[k], 60.0);
  const int n = static_cast<int>(r.rms_fps.size());
  for (int k = 0; k + 1 < n; ++k) EXPECT_NEAR(e.rms_dv_fps(k), r.rms_fps[k], 0.15 * r.rms_fps[k]) << "correction " << k + 1;
  // The last (25 nm) correction: the registry holds the rows where it disagrees.
  r446::check("fig7_40." + row_name(r) + ".last_rms", e.rms_dv_fps(n - 1), r.rms_fps[n - 1], 0.15 * r.rms_fps[n - 1]);
}

INSTANTIATE_TEST_SUITE_P(Items, RndzMidFig7_40, ::testing::ValuesIn(kFig740), [](const auto& info) { return row_name(info.param); });

// 7.5.3: "the selection of 10 minutes and 25 minutes yields results which are essentially
// identical to the SVC logic for the two ascents (items 1 and 2)"; "on an ensemble basis [the
// 5/20 min] schedule is not as good as the one selected on the basis of SVC logic"; items 3, 4
// (above 180 deg): "the TC logic (10 minutes, 25 minutes) yields lower total rms Delta-V than the
// SVC logic".
TEST(RndzMidFig7_40Conclusions, FixedTimeAgainstSvc) {
  for (int item : {1, 2}) {
    const double svc = ensemble(item, kSvc).sum_rms_dv_fps(), tc5 = ensemble(item, kTc5).sum_rms_dv_fps(),
                 tc10 = ensemble(item, kTc10).sum_rms_dv_fps();
    std::printf("item %d: SVC %.1f, TC 5/20 %.1f, TC 10/25 %.1f fps\n", item, svc, tc5, tc10);
    EXPECT_NEAR(tc10, svc, 0.05 * svc) << "item " << item;  // "essentially identical"
    EXPECT_GT(tc5, svc) << "item " << item;
  }
  const double svc3 = ensemble(3, kSvc).sum_rms_dv_fps(), tc10_3 = ensemble(3, kTc10).sum_rms_dv_fps();
  std::printf("item 3: SVC %.1f, TC 10/25/40 %.1f fps\n", svc3, tc10_3);
  EXPECT_LT(tc10_3, svc3);
}

// Items 4-5 (7.5.3): "For two of the trajectories with central angles greater than 180 degrees
// (items 3 and 4 ...) the TC logic (10 minutes, 25 minutes) yields lower total rms Delta-V than the
// SVC logic ... This improvement is not noted for the trajectory of item 5" (R-446: 32.8 against
// 35.3 fps; 14.7 against 13.6). Registered as 1 (holds) or 0.
TEST(RndzMidFig7_40Conclusions, AbortsFixedTimeAgainstSvc) {
  const double svc4 = ensemble(4, kSvc).sum_rms_dv_fps(), tc10_4 = ensemble(4, kTc10).sum_rms_dv_fps();
  const double svc5 = ensemble(5, kSvc).sum_rms_dv_fps(), tc10_5 = ensemble(5, kTc10).sum_rms_dv_fps();
  std::printf("item 4: SVC %.1f, TC 10/25/40 %.1f fps (R-446 35.3, 32.8); item 5: SVC %.1f, TC 10/25/40/60 %.1f fps "
              "(13.6, 14.7)\n",
              svc4, tc10_4, svc5, tc10_5);
  r446::check("fig7_40.item4.tc10_below_svc", tc10_4 < svc4 ? 1.0 : 0.0, 1.0, 0.0);
  r446::check("fig7_40.item5.tc10_not_below_svc", tc10_5 >= svc5 ? 1.0 : 0.0, 1.0, 0.0);
}

}  // namespace

namespace {

// The 180 deg band on item 3 (phi 214 deg), R-446 7.5.2: without it the first SVC correction comes
// inside the band and needs more ("midcourse velocity corrections ... will require larger values
// of Delta-V within this band"); holding SVC off delays it (Fig. 7.40's dagger); the projection of
// R-hat into the original plane allows the early correction, and "the small error implicit in this
// solution is more than compensated for by the savings in Delta-V".
TEST(RndzMidFig7_40Band, Item3DelayResonanceAndProjection) {
  const Ensemble& held = ensemble(3, kSvc);
  const Ensemble& none = ensemble(3, {"midcourse.band_deg=0.0"});
  const Ensemble& proj = ensemble(3, {"midcourse.band_policy=project"});
  int held_runs = 0;
  for (const auto& r : held.runs) held_runs += r.held_in_band > 0;
  std::printf("item 3 SVC: held in the band in %d of %zu runs; first correction: held %.0f s %.1f fps, no band %.0f s "
              "%.1f fps, projected %.0f s %.1f fps; totals %.1f / %.1f / %.1f fps\n",
              held_runs, held.runs.size(), held.median_time_s(0), held.rms_dv_fps(0), none.median_time_s(0),
              none.rms_dv_fps(0), proj.median_time_s(0), proj.rms_dv_fps(0), held.sum_rms_dv_fps(), none.sum_rms_dv_fps(),
              proj.sum_rms_dv_fps());
  EXPECT_EQ(held_runs, static_cast<int>(held.runs.size()));
  EXPECT_LT(none.median_time_s(0), held.median_time_s(0));
  EXPECT_GT(none.rms_dv_fps(0), held.rms_dv_fps(0));
  EXPECT_LT(proj.median_time_s(0), held.median_time_s(0));
  EXPECT_LT(proj.sum_rms_dv_fps(), held.sum_rms_dv_fps());
}

}  // namespace
