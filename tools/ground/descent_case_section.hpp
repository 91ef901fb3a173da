#pragma once
// Scenario key `descent_case`: an R-446 Ch. 8 descent (docs/descent-guidance.md sections 5, 7, 8)
// from which ground::make_descent_case builds the run's initial conditions and the LGC's pad
// loads. When enabled it sets, after the file is read (its values win over the same keys written
// in the file; a scenario that wants a load wrong writes the keys itself and leaves this off):
//   sim.csm: the 80 nm circular orbit (MCI x-y plane, motion about +z);
//   sim.lem: start doi: on the CSM's orbit with it (the separation), at the DOI attitude (body +X
//            along the impulsive dV, body +Y along the orbit normal, as P12's CALCGA will hold it);
//            start perilune: on the descent orbit (state at t = 0, Kepler back from perilune),
//            body +X retrograde horizontal;
//   sim.lem.site: the landing site (equator, Moon-fixed longitude at t = 0 such that the Moon's
//            rotation brings it to site_range_deg downrange of perilune at the expected hover);
//   sim.lem.mass: R-446 8.3.2's split: the ascent stage 8,835 lb (its dry weight = 8,835 less the
//            ascent and RCS propellant the scenario gives), descent dry + unusable 2,165 lb (the
//            11,000 lb staging weight), descent propellant to make the LEM weigh W0 (section 8);
//   lem.lgc.doi (start doi): TIG, the targets rdot_D, v_theta_D (the descent orbit's where the
//            burn, centred on the injection point, ends: descent_case.hpp), the orbit normal, r_D;
//   lem.lgc.landing: t_ignition_s (the perilune), mass_ignition_lb (W0), zoom_s and the braking /
//            approach targets of section 7;
//   lem.lgc.load.site_fixed_m (RLS): the site, Moon-fixed;
//   lem.imu.initial_q_sm_to_mci (and so load.q_sm_to_mci): the landing REFSMMAT, stable-member X
//            up through the site at the hover time, Z downrange in the orbit plane, Y = -orbit
//            normal. Every thrust direction of the DOI and the landing (the coplanar descent) lies
//            in the SM X-Z plane, so body X never nears SM Y: the middle gimbal (asin of body X's
//            SM Y component, calcga.hpp) stays near zero, far from gimbal lock, from the DOI to
//            touchdown, and the inner gimbal alone turns through the pitch (as ascent_case does).
#include <array>

#include "lgc/lgc_config.hpp"
#include "sim/core/config.hpp"
#include "sim/truth/sim_config.hpp"
#include "tools/ground/descent_case.hpp"

namespace ground {
constexpr auto enum_names(DescentKind) { return cfg::names("hohmann", "equal_period"); }
constexpr auto enum_names(DescentStart) { return cfg::names("doi", "perilune"); }

struct DescentCaseSection {
  bool enabled = false;
  DescentKind kind = DescentKind::hohmann;
  DescentStart start = DescentStart::doi;
  double doi_ignition_s = 20.0;  // start doi: TIG of the injection
  double perilune_s = 10.0;      // start perilune: the time of perilune (the landing's TIG)

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "build the run from this R-446 Ch. 8 descent [-]");
    a.field("kind", kind, "hohmann | equal_period (R-446 8.2) [-]");
    a.field("start", start, "doi (the LEM with the CSM before the injection) | perilune [-]");
    a.field("doi_ignition_s", doi_ignition_s, "start doi: DOI ignition, sim time [s]");
    a.check(doi_ignition_s >= 2.0 && doi_ignition_s <= 3600.0, "must be within 2..3600 s");
    a.field("perilune_s", perilune_s, "start perilune: time of perilune (the landing's TIG), sim time [s]");
    a.check(perilune_s >= 0.0 && perilune_s <= 3600.0, "must be within 0..3600 s");
  }
};

// The section 7/8 numbers of one kind (the prototype's fit): W0, range, hover, ZOOMTIME, targets.
struct DescentPadLoad {
  double w0_lb, site_range_deg, hover_from_ignition_s, zoom_s;
  lgc::programs::LandingTargetsConfig braking, approach;
};
DescentPadLoad descent_pad_load(DescentKind kind);

// Applies an enabled section (see the header comment). Throws std::invalid_argument naming the
// key when the case has no geometry or the masses do not add up.
void apply_descent_case(const DescentCaseSection& c, sim::SimConfig& sim, lgc::LgcConfig& lgc,
                        std::array<double, 4>& imu_q_sm_to_mci);

}  // namespace ground
