// R-446 Fig. 7.40 (comparison of midcourse correction criteria, statistical study), items 1-3:
// the SVC logic against the fixed-time schedules of 7.5.3 (TC: 5, 20, 40 min ...; and 10, 25,
// 40 min ...), each as a 200-seed Monte Carlo in the Fig. 7.22 setting (monte_carlo_sets), with
// no Delta-V threshold (a statistical study; 7.5.3's 1 fps threshold belongs to flight, Fig. 7.42).
//  item 1: the standard ascent (phi 132.5 deg, I 2.2 deg; fig7_30_case01.yaml);
//  item 2: the ascent of Figs. 6.8/7.34 (cut-off 60,000 ft, 5576 fps, +0.26 deg, I 0.5 deg; we
//          get phi 152.7 deg against R-446's 153.5);
//  item 3: the ascent of Figs. 6.10/7.36 (5580 fps, -0.18 deg, I 0.5 deg, meeting the CSM radius
//          descending; phi 214.4 deg against 213): its SVC correction is delayed by the
//          180 +/- 20 deg band (R-446's dagger: 17 min).
// Items 4 and 5 (aborts D-8, D-2) need abort trajectories R-446 does not define here; not run.
//
// Checks (same reasoning as test_rndz_mid_fig7_22): R-446's "total rms Delta-V" within 10%;
// items 1 and 2 per-correction rms within 15% and SVC times within 60 s; item 3's delayed first
// SVC correction within 60 s of 17 min; and R-446's conclusions: TC 10/25 essentially equal to
// SVC for the two ascents below 180 deg, TC 5/20 worse; TC 10/25 better than SVC above 180 deg.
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

const Ensemble& ensemble(int item, const std::vector<std::string>& logic) {
  static std::map<std::string, Ensemble> cache;
  auto sets = monte_carlo_sets(1.0, 0.33);
  const auto& geo = item == 1 ? std::vector<std::string>{} : (item == 2 ? kItem2 : kItem3);
  sets.insert(sets.end(), geo.begin(), geo.end());
  sets.insert(sets.end(), logic.begin(), logic.end());
  std::string key;
  for (const auto& s : sets) key += s + ";";
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, run_ensemble(load_case(case_path("fig7_30_case01"), sets), kSeeds)).first;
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
};

void PrintTo(const Fig740& c, std::ostream* os) { *os << "item " << c.item << " " << c.logic_name; }

std::string row_name(const Fig740& r) {
  std::string s = "item" + std::to_string(r.item) + "_";
  for (const char* c = r.logic_name; *c; ++c) s += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return s;
}

class RndzMidFig7_40 : public ::testing::TestWithParam<Fig740> {};

TEST_P(RndzMidFig7_40, Row) {
  const Fig740& r = GetParam();
  const Ensemble& e = ensemble(r.item, *r.logic);
  std::printf("Fig. 7.40 item %d %s: %d corrections:", r.item, r.logic_name, e.modal_corrections());
  for (int k = 0; k < e.modal_corrections(); ++k) std::printf(" %.1f min %.1f fps", e.median_time_s(k) / 60, e.rms_dv_fps(k));
  std::printf("; total rms %.1f fps (R-446 %.1f)\n", e.sum_rms_dv_fps(), r.total_fps);
  ASSERT_EQ(e.modal_corrections(), static_cast<int>(r.rms_fps.size()));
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
