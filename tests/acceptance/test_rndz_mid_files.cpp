// The midcourse case files (scenarios/r446/rendezvous/) and the case geometry rebuilt from
// R-446 Fig. 7.26.
//  - Every file loads with the project's visitor; bad input is an error naming the file, the
//    dotted key and the reason.
//  - The reference ascent from Fig. 7.26's cut-off state (50,600 ft, 5594 fps, +0.26 deg) on the
//    r446 Moon reproduces Fig. 7.26's other numbers: the 132.5 deg central angle to the 80 nm CSM
//    orbit, the 8.5 deg CSM lead, the 49,000 ft perilune, and (the check of the out-of-plane
//    reading) the -319 fps range rate at 5 nm (R_f; Fig. 7.45: "R_0 = -319 fps"); and Fig. 7.22's
//    "measurements taken every 60 secs up to 2050 secs (25 n.m. range)".
#include <gtest/gtest.h>

#include <filesystem>

#include "test_rndz_mid_support.hpp"

using namespace rndz_mid;

namespace {

TEST(RndzMidFiles, EveryCaseFileLoads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/rendezvous")) {
    if (f.path().extension() != ".yaml") continue;
    const MidcourseCaseSpec c = load_case(f.path().string());
    EXPECT_EQ(c.name, f.path().stem().string());
    EXPECT_NO_THROW(make_geometry(c.geometry, c.mu.lgc_mu_m3ps2)) << f.path();
    ++n;
  }
  EXPECT_EQ(n, 16);  // Fig. 7.30 cases 1-9, Fig. 7.32 cases 10-14, Figs. 8.17/8.18 (aborts D-2, D-8)
}

// The dumped case reloads to the same dump (every field is named once by the visitor).
TEST(RndzMidFiles, DumpRoundTrips) {
  MidcourseCaseSpec c = load_case(case_path("fig7_32_case12"));
  const std::string once = cfg::dump(c);
  MidcourseCaseSpec again = parse_case(once, "dump");
  EXPECT_EQ(cfg::dump(again), once);
}

void expect_error(const std::vector<std::string>& sets, const std::string& key, const std::string& reason_part) {
  try {
    load_case(case_path("fig7_30_case01"), sets);
    ADD_FAILURE() << "no error for " << sets.front();
  } catch (const cfg::Error& e) {
    EXPECT_NE(std::string(e.file()).find("fig7_30_case01.yaml"), std::string::npos);
    EXPECT_EQ(e.key_path(), key);
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
  }
}

TEST(RndzMidFiles, BadInputNamesFileKeyAndReason) {
  expect_error({"tracking.actual.angle_nois_mr=2.0"}, "tracking.actual.angle_nois_mr", "unknown key");
  expect_error({"midcourse.schedule=weekly"}, "midcourse.schedule", "must be one of svc, fixed_time");
  expect_error({"tracking.kind=sextant"}, "tracking.kind", "radar, optics or range_rate");
  expect_error({"midcourse.ratio=abc"}, "midcourse.ratio", "expected a number");
  expect_error({"injection_errors.position_ft=[1.0, 2.0]"}, "injection_errors.position_ft", "3 values");
  expect_error({"midcourse.fixed_times_min=[25.0, 10.0]"}, "midcourse.fixed_times_min", "increasing");
  expect_error({"e_lem0.cross_ft_fps=[1e5, 0.0, 0.0]"}, "e_lem0", "positive definite");
  EXPECT_THROW(parse_case("geometry: [1, 2", "broken.yaml"), cfg::Error);
}

TEST(RndzMidGeometry, Fig7_26FromTheCutOffState) {
  const MidcourseCaseSpec c = load_case(case_path("fig7_30_case01"));
  const double mu = c.mu.lgc_mu_m3ps2;
  const Geometry g = make_geometry(c.geometry, mu);
  std::printf("phi %.2f deg (R-446 132.5), CSM lead %.2f deg along track (8.5; %.2f between the vectors), perilune %.0f ft "
              "(49,000), wedge %.2f deg, T_A %.1f s\n",
              g.phi_deg, g.theta0_along_track_deg, g.theta0_deg, g.perilune_ft, g.wedge_deg, g.t_arrival_s);
  EXPECT_NEAR(g.phi_deg, 132.5, 0.5);
  EXPECT_NEAR(g.theta0_along_track_deg, 8.5, 0.2);
  EXPECT_NEAR(g.perilune_ft, 49000.0, 500.0);

  // The nominal ascent meets the CSM at the aim point at T_A (truth RK4, not the LGC's conics).
  S6 l = g.lem0, k = g.csm0;
  fly(l, g.t_arrival_s, mu);
  fly(k, g.t_arrival_s, mu);
  EXPECT_LT(norm(sub(l.r, g.r_aim)), 5.0);
  EXPECT_LT(norm(sub(k.r, g.r_aim)), 5.0);

  // Range 25 nm and 5 nm on the nominal, and the range rate there.
  l = g.lem0, k = g.csm0;
  double t = 0, t25 = -1;
  while (norm(sub(k.r, l.r)) > 5 * kNmToM) {
    fly(l, 1.0, mu);
    fly(k, 1.0, mu);
    t += 1.0;
    if (t25 < 0 && norm(sub(k.r, l.r)) <= 25 * kNmToM) t25 = t;
  }
  const V3 p = sub(k.r, l.r), w = sub(k.v, l.v);
  const double rf_fps = dot(p, w) / norm(p) / kFtToM;
  std::printf("25 nm at %.0f s (R-446 2050), R_f at 5 nm %.1f fps (R-446 -319)\n", t25, rf_fps);
  EXPECT_NEAR(t25, 2050.0, 30.0);
  EXPECT_NEAR(rf_fps, -319.0, 10.0);
}

// The planar reading of I (the wedge between the planes) instead: R_f comes out 55 fps short,
// which is why the case files read I as the injection point's offset from the CSM plane.
TEST(RndzMidGeometry, WedgeReadingMissesRf) {
  MidcourseCaseSpec c = load_case(case_path("fig7_30_case01"), {"geometry.out_of_plane_reading=wedge"});
  const Geometry g = make_geometry(c.geometry, c.mu.lgc_mu_m3ps2);
  S6 l = g.lem0, k = g.csm0;
  while (norm(sub(k.r, l.r)) > 5 * kNmToM) {
    fly(l, 1.0, c.mu.lgc_mu_m3ps2);
    fly(k, 1.0, c.mu.lgc_mu_m3ps2);
  }
  const double rf_fps = dot(sub(k.r, l.r), sub(k.v, l.v)) / norm(sub(k.r, l.r)) / kFtToM;
  std::printf("wedge reading: R_f %.1f fps\n", rf_fps);
  EXPECT_GT(std::abs(rf_fps + 319.0), 30.0);
}

}  // namespace
