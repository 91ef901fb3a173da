// R-446 Fig. 7.44 (7.6.2): the parabolic R-Rdot criterion on the Fig. 7.43 case, "referenced to the
// desired docking conditions":
//   engine off: (Rdot + 5 fps)^2 / 2 (R - 500 ft) = 1/6 fps^2,  engine on: ... = 1/3 fps^2.
// "This criteria required seven velocity corrections ... the seventh or final thrust period was
// left on until the desired -5 fps terminal velocity was achieved. The total time for the maneuver
// was four minutes shorter than that of Fig. 7.43."
//
// The final-period rule is ours (R-446 gives none): a thrust period is the last when the coast it
// would leave before the next engine-on is shorter than CriteriaConfig::min_coast_s (15 s). The
// count depends on that choice (docs/lgc-rendezvous.md: 9, 8, 7, 6, 5 corrections for 5, 10, 15,
// 20-25, 30 s), so the seven is a reading, not an independent check; the four minutes and the
// engine-on/off levels are.
//
// Tolerances: "four minutes", a whole number of minutes, is held to [3.5, 4.5] min. The braking
// level at each engine-on may exceed 1/3 fps^2 by what one 2 s guidance cycle of coasting adds.
#include <gtest/gtest.h>

#include "test_rndz_term_support.hpp"

namespace {
using namespace term_test;

RunSetup setup(const char* kind) {
  RunSetup su;
  su.kase = kFig743;
  su.cfg.burn.steering = lgc::rendezvous::terminal::Steering::delta_v;  // the mode of R-446's Fig. 7.43 timeline (test_rndz_term_fig7_43)
  cfg::parse_enum(kind, su.cfg.criteria.kind);
  return su;
}

double braking_level_fps2(const Sample& s) {
  const double d = s.rdot_fps + 5.0;
  return d * d / (2.0 * (s.range_ft - 500.0));
}

TEST(RndzTermFig744, ParabolicCriterion) {
  const RunResult fixed = run(setup("fixed_schedule"));
  const RunResult r = run(setup("parabolic"));
  print(r, "Fig. 7.44, parabolic, perfect navigation, delta_v");
  ASSERT_TRUE(r.ended);
  const auto c = corrections(r);
  EXPECT_EQ(c.size(), 7u);
  ASSERT_FALSE(c.empty());
  EXPECT_TRUE(c.back().final);
  EXPECT_NEAR(c.back().rdot_d_mps / kFtToM, -5.0, 1e-9);  // left on to -5 fps
  EXPECT_NEAR(r.rdot_500ft_fps, -5.0, 1.0);
  const double shorter_min = (fixed.duration_s() - r.duration_s()) / 60.0;
  std::printf("Fig. 7.43 %.1f s, Fig. 7.44 %.1f s: %.2f min shorter (R-446: four minutes)\n", fixed.duration_s(),
              r.duration_s(), shorter_min);
  EXPECT_GE(shorter_min, 3.5);
  EXPECT_LE(shorter_min, 4.5);
  // Engine on at 1/3 fps^2, and off (all but the last) at 1/6 fps^2, on the truth R and Rdot.
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Sample& on = sample_at(r, c[k].t_ignition_s);
    const double a_on = braking_level_fps2(on);
    const double one_cycle = std::pow(on.rdot_fps + 5.0, 2) * (-on.rdot_fps * 2.0) /
                             (2.0 * std::pow(on.range_ft - 500.0, 2));  // d(level)/dt x 2 s
    EXPECT_GE(a_on, 1.0 / 3.0 - 1e-6) << "correction " << k;
    EXPECT_LE(a_on, 1.0 / 3.0 + one_cycle + 1e-6) << "correction " << k;
    if (k + 1 < c.size()) {
      const Sample& off = sample_at(r, c[k].t_cutoff_s);
      std::printf("correction %zu: on at %.0f ft level %.3f, off at %.0f ft level %.3f fps^2\n", k, on.range_ft, a_on,
                  off.range_ft, braking_level_fps2(off));
      // The thrust period ends on the engine-off parabola it was aimed at from its start range
      // (7.2.4.2's impulsive view): in the band between the two levels, nearer 1/6.
      EXPECT_GT(braking_level_fps2(off), 1.0 / 6.0 - 0.02) << "correction " << k;
      EXPECT_LT(braking_level_fps2(off), 0.25) << "correction " << k;
    }
  }
}

}  // namespace
