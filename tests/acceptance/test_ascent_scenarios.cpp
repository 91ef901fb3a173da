// The reproduced ascent cases (scenarios/r446/fig6_*.yaml) are built by the scenario's ascent_case
// section: the loaded scenario must hold exactly what ground::make_ascent_case gives for
// R-446's phi_FF, I0 and theta_0 at the stated ignition time, in the truth's initial conditions
// and in the LGC's pre-launch target load.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tools/ground/ascent_case.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

void check(const std::string& file, double phi_ff_deg) {
  const bench::Scenario s = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, {});
  ground::AscentCaseSpec spec;
  spec.phi_ff_deg = phi_ff_deg;
  spec.ignition_s = s.ascent_case.ignition_s;
  const auto c = ground::make_ascent_case(spec);
  EXPECT_EQ(s.sim.profile, sim::LunarProfile::r446);
  EXPECT_TRUE(s.sim.lem.staged);
  EXPECT_EQ(s.sim.lem.initial, sim::LemInitial::on_surface);
  EXPECT_NEAR(s.sim.lem.site.latitude_deg, c.site.latitude_deg, 1e-9);
  EXPECT_NEAR(s.sim.lem.site.longitude_deg, c.site.longitude_deg, 1e-9);
  EXPECT_NEAR(s.sim.csm.orbit.inclination_deg, c.csm.inclination_deg, 1e-9);
  EXPECT_NEAR(s.sim.csm.orbit.node_deg, c.csm.node_deg, 1e-9);
  EXPECT_NEAR(s.sim.csm.orbit.phase_deg, c.csm.phase_deg, 1e-9);
  EXPECT_NEAR(s.lem.lgc.ascent.t_arrival_s, c.t_arrival_s, 1e-9);
  EXPECT_NEAR(s.lem.lgc.servicer.liftoff_s, spec.ignition_s, 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.lem.lgc.ascent.r_aim_mci_m[i], c.r_aim_mci_m[i], 1e-6);
  // The run lasts past the time of arrival, where Delta V2 is taken.
  EXPECT_GE(s.duration_s, c.t_arrival_s);
  // The site at the nominal ignition is where the case's geometry has it (longitude 0 in MCI).
  const double lon_at_ignition = c.site.longitude_deg + 2.6616995e-6 * spec.ignition_s * 180.0 / 3.14159265358979;
  EXPECT_NEAR(lon_at_ignition, spec.site_longitude_deg, 1e-9);
}

TEST(AscentScenarios, Fig6_8MatchesCaseConstruction) { check("fig6_8.yaml", 153.5); }
TEST(AscentScenarios, Fig6_10MatchesCaseConstruction) { check("fig6_10.yaml", 213.5); }

}  // namespace
