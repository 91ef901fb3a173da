// The LEM's touchdown (sim/truth/vehicle_touchdown.cpp): a contact within sim.lem.touchdown's
// limits is a landing that leaves the LEM at rest where it touched, the descent engine stopped for
// good; above a limit it is the impact that ends the run. Truths computed here: radial Kepler fall
// with an initial speed, energy, the Moon's rotation, Simpson's rule on the support force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim_test_util.hpp"

using namespace simtest;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 4.904e12;      // r446 profile (DESIGN.md)
constexpr double kRadius = 1741.6e3;  // r446 profile (DESIGN.md)
constexpr double kOmega = 2.0 * kPi / (27.321661 * 86400.0);  // sidereal month (IAU)
constexpr double kSiteAltFt = 1000.0;
const double kRSite = kRadius + kSiteAltFt * kFtToM;

const sim::Event* find(const sim::AdvanceResult& r, sim::EventKind k) {
  for (int i = 0; i < r.count; ++i)
    if (r.events[static_cast<std::size_t>(i)].kind == k) return &r.events[static_cast<std::size_t>(i)];
  return nullptr;
}

// A LEM (both stages) `height_m` above the site radius on the unit vector `up`, moving with the
// rotating Moon plus `sink_mps` down and `drift_mps` along `across` (a horizontal unit vector).
sim::SimConfig lem_above_surface(V3 up, double height_m, double sink_mps, V3 across = {0, 0, 0},
                                 double drift_mps = 0.0) {
  sim::SimConfig c;
  c.csm.enabled = false;
  c.lem.initial = sim::LemInitial::state;
  c.lem.thrust_termination_sigma_fps = 0.0;
  c.lem.site.altitude_ft = kSiteAltFt;
  const V3 r = (kRSite + height_m) * up;
  const V3 v = cross(V3{0, 0, kOmega}, r) + (-sink_mps) * up + drift_mps * across;
  c.lem.state.r_mci_m = {r.x, r.y, r.z};
  c.lem.state.v_mci_mps = {v.x, v.y, v.z};
  // Body +X up (thrust against gravity): the MCI attitude whose +X is `up` (a rotation about y).
  const double th = std::acos(std::max(-1.0, std::min(1.0, up.x)));
  const double n = std::hypot(up.y, up.z);
  const V3 axis = n > 0 ? V3{0, -up.z / n, up.y / n} : V3{0, 1, 0};
  c.lem.attitude.q_body_to_mci = {std::cos(th / 2), std::sin(th / 2) * axis.x, std::sin(th / 2) * axis.y,
                                  std::sin(th / 2) * axis.z};
  return c;
}

struct Contact {
  sim::AdvanceResult at_contact;
  sim::time_ns frame_end = 0;  // the end of the frame holding the contact
};

// Frames of 10 ms until a touchdown or an impact (at most 30 s).
Contact until_contact(sim::TruthSim& sim, const lgcb::effector_cmd_t* every_frame = nullptr) {
  Contact run;
  for (sim::time_ns t = sim::kDefaultFrameNs; t < sim::from_seconds(30.0); t += sim::kDefaultFrameNs) {
    if (every_frame) sim.command(sim::Vehicle::lem, *every_frame);
    const sim::AdvanceResult r = sim.advance_to(t);
    if (find(r, sim::EventKind::touchdown) || find(r, sim::EventKind::impact)) {
      run.at_contact = r;
      run.frame_end = t;
      return run;
    }
  }
  return run;
}

// Radial Kepler fall (the degenerate ellipse of apoapsis ra): time from ra down to r.
double fall_time_from_apoapsis(double ra, double r) {
  const double x = r / ra;
  return std::sqrt(ra * ra * ra / (2.0 * kMu)) * (std::sqrt(x * (1.0 - x)) + std::acos(std::sqrt(x)));
}

}  // namespace

// Engine off at the north pole (no surface velocity there, so the fall is radial in MCI), 5 ft up,
// sinking at 3 fps: contact at the radial Kepler time with the energy's speed (about 7.9 fps,
// sqrt(v0^2 + 2 g h) to 1e-6): a landing, and the run goes on.
TEST(Touchdown, FreeFallContactAtTheKeplerTimeAndSpeed) {
  const double h = 5.0 * kFtToM, v0 = 3.0 * kFtToM;
  sim::TruthSim sim(lem_above_surface({0, 0, 1}, h, v0), 11);
  const double r0 = kRSite + h;
  const double ra = 1.0 / (1.0 / r0 - v0 * v0 / (2.0 * kMu));  // E = v0^2/2 - mu/r0 = -mu/ra
  const double t_expected = fall_time_from_apoapsis(ra, kRSite) - fall_time_from_apoapsis(ra, r0);
  const double v_expected = std::sqrt(v0 * v0 + 2.0 * kMu * (1.0 / kRSite - 1.0 / r0));
  const Contact run = until_contact(sim);
  const sim::Event* e = find(run.at_contact, sim::EventKind::touchdown);
  ASSERT_NE(e, nullptr);
  EXPECT_FALSE(run.at_contact.ended);
  EXPECT_EQ(find(run.at_contact, sim::EventKind::impact), nullptr);
  const sim::Touchdown* td = sim.touchdown(sim::Vehicle::lem);
  ASSERT_NE(td, nullptr);
  std::printf("touchdown: t %.9f s (Kepler %.9f s), sink %.9f m/s (energy %.9f m/s = %.4f fps), "
              "horizontal %.2e m/s\n",
              sim::to_seconds(e->t_ns), t_expected, e->value, v_expected, v_expected / kFtToM,
              td->horizontal_mps);
  // The root lies on CVODE's interpolant, good to about rtol |r| = 1e-12 * 1.74e6 m = 1.7e-6 m:
  // 7e-7 s at 2.4 m/s, 1.2e-6 m/s of gravity's speed-up; the bounds are twice that.
  EXPECT_NEAR(sim::to_seconds(e->t_ns), t_expected, 1.5e-6);
  EXPECT_NEAR(e->value, v_expected, 2.5e-6);
  EXPECT_NEAR(td->vertical_mps, -v_expected, 2.5e-6);
  EXPECT_LT(td->horizontal_mps, 1e-6);
  EXPECT_EQ(td->t_ns, e->t_ns);
  EXPECT_NEAR(std::sqrt(td->r_mci_m[0] * td->r_mci_m[0] + td->r_mci_m[1] * td->r_mci_m[1] +
                        td->r_mci_m[2] * td->r_mci_m[2]),
              kRSite, 1e-6);
  EXPECT_TRUE(td->engine_stopped);
  EXPECT_EQ(td->engine_stop_t_ns, td->t_ns);
  EXPECT_NEAR(td->descent_propellant_kg, 1000.0 * kLbToKg, 1e-9);  // the engine never burned
  // Still there a minute later, on the surface.
  sim.advance_to(sim.now() + sim::from_seconds(60.0));
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.phase, 0);
  EXPECT_NEAR(norm(r_of(s)), kRSite, 1e-6);
}

// The same fall from higher up: 13.2 fps at contact, above the 10 fps limit, is a crash.
TEST(Touchdown, SinkAboveTheLimitIsAnImpactThatEndsTheRun) {
  const double h = 20.0 * kFtToM, v0 = 8.0 * kFtToM;
  sim::TruthSim sim(lem_above_surface({0, 0, 1}, h, v0), 11);
  const Contact run = until_contact(sim);
  const sim::Event* e = find(run.at_contact, sim::EventKind::impact);
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(run.at_contact.ended);
  EXPECT_EQ(find(run.at_contact, sim::EventKind::touchdown), nullptr);
  EXPECT_EQ(sim.touchdown(sim::Vehicle::lem), nullptr);
  EXPECT_GT(e->value, 10.0 * kFtToM);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).phase, 2);
}

// Drifting sideways at 5 fps (the limit is 4), sinking gently: a crash too. Raising the limit
// (the key) makes the same contact a landing.
TEST(Touchdown, DriftAboveTheHorizontalLimitIsAnImpact) {
  const double h = 1.0 * kFtToM, v0 = 2.0 * kFtToM, drift = 5.0 * kFtToM;
  {
    sim::TruthSim sim(lem_above_surface({0, 0, 1}, h, v0, {1, 0, 0}, drift), 11);
    const Contact run = until_contact(sim);
    EXPECT_NE(find(run.at_contact, sim::EventKind::impact), nullptr);
    EXPECT_TRUE(run.at_contact.ended);
  }
  sim::SimConfig cfg = lem_above_surface({0, 0, 1}, h, v0, {1, 0, 0}, drift);
  cfg.lem.touchdown.max_horizontal_fps = 6.0;
  sim::TruthSim sim(cfg, 11);
  const Contact run = until_contact(sim);
  ASSERT_NE(find(run.at_contact, sim::EventKind::touchdown), nullptr);
  EXPECT_NEAR(sim.touchdown(sim::Vehicle::lem)->horizontal_mps, drift, 1e-3);
}

// An ascent stage alone has no landing gear: any contact is a crash.
TEST(Touchdown, AnAscentStageAloneCrashesEvenSlowly) {
  sim::SimConfig cfg = lem_above_surface({0, 0, 1}, 1.0 * kFtToM, 1.0 * kFtToM);
  cfg.lem.staged = true;
  sim::TruthSim sim(cfg, 11);
  EXPECT_TRUE(until_contact(sim).at_contact.ended);
}

// At latitude 30 deg, landed: the LEM then turns with the Moon at the contact point, and the
// accelerometer senses the gear's stopping impulse in the contact frame, then the support force
// (Simpson's rule on a - g over an hour).
TEST(Touchdown, LandedLemRestsOnTheRotatingMoonAndSensesTheSupportForce) {
  const double lat = 30.0 * kPi / 180.0, lon = 40.0 * kPi / 180.0;
  const V3 up{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  sim::TruthSim sim(lem_above_surface(up, 2.0 * kFtToM, 3.0 * kFtToM), 11);
  lgcb::truth_state_t before{};
  Contact run;
  for (sim::time_ns t = sim::kDefaultFrameNs; t < sim::from_seconds(30.0); t += sim::kDefaultFrameNs) {
    before = truth(sim, sim::Vehicle::lem);
    run.at_contact = sim.advance_to(t);
    run.frame_end = t;
    if (find(run.at_contact, sim::EventKind::touchdown)) break;
  }
  const sim::Event* e = find(run.at_contact, sim::EventKind::touchdown);
  ASSERT_NE(e, nullptr);
  const sim::Touchdown& td = *sim.touchdown(sim::Vehicle::lem);
  const double tc = sim::to_seconds(td.t_ns);
  const V3 rc{td.r_mci_m[0], td.r_mci_m[1], td.r_mci_m[2]};
  const V3 vc{td.v_mci_mps[0], td.v_mci_mps[1], td.v_mci_mps[2]};
  EXPECT_LT(td.horizontal_mps, 1e-4);  // Coriolis over a second of fall: micrometres per second
  // The contact frame: free fall up to tc (nothing sensed), then the stop (w x r - v) and the
  // support force for the rest of the frame (constant to 1e-9 over 10 ms).
  const lgcb::truth_state_t after = truth(sim, sim::Vehicle::lem);
  const V3 w{0, 0, kOmega};
  const double rn = norm(rc);
  const V3 support = (kMu / (rn * rn * rn)) * rc + cross(w, cross(w, rc));  // a - g: the centripetal a
  const V3 expect_step = (cross(w, rc) - vc) + (sim::to_seconds(run.frame_end) - tc) * support;
  std::printf("contact frame: sensed step %.9f m/s (expected %.9f m/s)\n",
              norm(dvs_of(after) - dvs_of(before)), norm(expect_step));
  EXPECT_LT(norm(dvs_of(after) - dvs_of(before) - expect_step), 1e-6);

  // An hour on: at the contact point turned by the Moon's rotation since tc.
  auto rest_at = [&](double t) {
    const double a = kOmega * (t - tc);
    return V3{std::cos(a) * rc.x - std::sin(a) * rc.y, std::sin(a) * rc.x + std::cos(a) * rc.y, rc.z};
  };
  const double t1 = sim::to_seconds(run.frame_end), t2 = t1 + 3600.0;
  sim.advance_to(sim::from_seconds(t2));
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.phase, 0);
  EXPECT_LT(norm(r_of(s) - rest_at(t2)), 1e-6);
  EXPECT_GT(norm(r_of(s) - rc), 500.0);  // it has moved with the Moon
  EXPECT_LT(norm(v_of(s) - cross(w, rest_at(t2))), 1e-9);
  const int n = 2000;
  V3 acc{0, 0, 0};
  for (int i = 0; i <= n; ++i) {
    const double t = t1 + (t2 - t1) * i / n;
    const V3 r = rest_at(t);
    const V3 f = (kMu / (rn * rn * rn)) * r + cross(w, cross(w, r));
    const double wt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    acc = acc + wt * f;
  }
  acc = ((t2 - t1) / (3.0 * n)) * acc;
  EXPECT_LT(norm(dvs_of(s) - dvs_of(after) - acc), 1e-6);
}

// Descending on the descent engine at 1 % above the weight, the crew's stop a second after contact
// (sim.lem.touchdown.engine_stop_delay_s): the LEM stays down meanwhile although thrust exceeds
// weight, the engine stops then for good (the LGC still commanding it on), and the propellant
// burned in that second is the thrust's flow.
TEST(Touchdown, EngineStopsAfterTheDelayAndTheLemDoesNotLiftOff) {
  const double delay_s = 1.0;
  sim::SimConfig cfg = lem_above_surface({0, 0, 1}, 1.0 * kFtToM, 3.0 * kFtToM);
  cfg.lem.touchdown.engine_stop_delay_s = delay_s;
  sim::TruthSim sim(cfg, 11);
  const double m0 = (5100.0 + 4900.0 + 500.0 + 4700.0 + 1000.0) * kLbToKg;
  const double thr = 1.01 * m0 * kMu / (kRSite * kRSite) / (10500.0 * kLbf);
  lgcb::effector_cmd_t on = idle_cmd();
  on.descent_engine_on = true;
  on.descent_throttle = thr;
  const Contact run = until_contact(sim, &on);
  ASSERT_NE(find(run.at_contact, sim::EventKind::touchdown), nullptr);
  const sim::Touchdown td0 = *sim.touchdown(sim::Vehicle::lem);
  EXPECT_FALSE(td0.engine_stopped);
  EXPECT_EQ(find(run.at_contact, sim::EventKind::engine_off), nullptr);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).descent_engine_on, 1);
  const double mdot = thr * 10500.0 * kLbf / (301.0 * kG0);
  bool off_seen = false;
  // The stop is now_s + delay at contact, rounded to the ns on its own: within 1 ns of t + delay.
  auto within_1ns = [](sim::time_ns a, sim::time_ns b) { return a - b <= 1 && b - a <= 1; };
  for (sim::time_ns t = run.frame_end + sim::kDefaultFrameNs; t < run.frame_end + sim::from_seconds(5.0);
       t += sim::kDefaultFrameNs) {
    sim.command(sim::Vehicle::lem, on);  // the LGC does not know it has landed
    const sim::AdvanceResult r = sim.advance_to(t);
    EXPECT_EQ(find(r, sim::EventKind::liftoff), nullptr) << "at " << sim::to_seconds(t) << " s";
    EXPECT_EQ(truth(sim, sim::Vehicle::lem).phase, 0);
    if (const sim::Event* e = find(r, sim::EventKind::engine_off)) {
      off_seen = true;
      EXPECT_EQ(e->engine, sim::Engine::descent);
      EXPECT_TRUE(within_1ns(e->t_ns, td0.t_ns + sim::from_seconds(delay_s))) << e->t_ns;
    }
  }
  EXPECT_TRUE(off_seen);
  const sim::Touchdown& td = *sim.touchdown(sim::Vehicle::lem);
  ASSERT_TRUE(td.engine_stopped);
  EXPECT_TRUE(within_1ns(td.engine_stop_t_ns, td0.t_ns + sim::from_seconds(delay_s)));
  EXPECT_NEAR(td0.descent_propellant_kg - td.descent_propellant_kg, mdot * delay_s, 1e-6);
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.descent_engine_on, 0);
  EXPECT_EQ(s.thrust_n, 0.0);
  EXPECT_NEAR(s.mass_kg, td.mass_kg, 1e-9);
  EXPECT_NEAR(td.mass_kg, td0.mass_kg - mdot * delay_s, 1e-6);
}

// The ascent engine still lifts a landed LEM off (the crew's stop latches the descent engine only).
TEST(Touchdown, TheAscentEngineLiftsOffAfterALanding) {
  sim::SimConfig cfg = lem_above_surface({0, 0, 1}, 1.0 * kFtToM, 3.0 * kFtToM);
  sim::TruthSim sim(cfg, 11);
  ASSERT_NE(find(until_contact(sim).at_contact, sim::EventKind::touchdown), nullptr);
  lgcb::effector_cmd_t up = idle_cmd();
  up.stage = true;
  up.ascent_engine_on = true;
  sim.command(sim::Vehicle::lem, up);
  const sim::AdvanceResult r = sim.advance_to(sim.now() + sim::from_seconds(1.0));
  EXPECT_NE(find(r, sim::EventKind::liftoff), nullptr);
  sim.advance_to(sim.now() + sim::from_seconds(10.0));
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).phase, 1);
  EXPECT_GT(norm(r_of(truth(sim, sim::Vehicle::lem))), kRSite + 10.0);
}

TEST(Touchdown, NegativeLimitsNameTheKey) {
  auto error_of = [](const sim::SimConfig& cfg) -> std::string {
    try {
      sim::TruthSim sim(cfg, 1);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  sim::SimConfig cfg;
  cfg.lem.touchdown.max_vertical_fps = -1.0;
  EXPECT_EQ(error_of(cfg).rfind("sim.lem.touchdown.max_vertical_fps: must not be negative", 0), 0u) << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.lem.touchdown.max_horizontal_fps = -0.5;
  EXPECT_EQ(error_of(cfg).rfind("sim.lem.touchdown.max_horizontal_fps: must not be negative", 0), 0u) << error_of(cfg);
  cfg = sim::SimConfig{};
  cfg.lem.touchdown.engine_stop_delay_s = -2.0;
  EXPECT_EQ(error_of(cfg).rfind("sim.lem.touchdown.engine_stop_delay_s: must be within 0 .. 10 s", 0), 0u)
      << error_of(cfg);
}
