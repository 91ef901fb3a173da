// R-446 Ch. 8's descent-orbit injections flown end to end on the bench (scenarios/r446/descent_*.yaml):
// the LGC's SERVICER navigates from the IMU model's PIPA pulses (preset perfect), the DOI is P12's
// E guidance on the descent engine at full thrust (R-446 6.1; lgc/programs/doi_program.cpp), cut
// off from the Waitlist, and the truth coasts the LEM to a little past perilune. The truth's
// perilune (altitude and time, from its final state by two-body Kepler here) must lie at R-446's
// 50,000 ft +/- 2,000 ft (1 fps of injection error is 4,290 ft: section 5.1) and within a few
// seconds of the descent case's perilune time, the landing's TIG.
//
// The independent truth is the vis-viva / Kepler arithmetic of docs/descent-guidance.md section 5,
// done again below in double from the orbit geometry alone (80 nm circular, 50,000 ft perilune,
// the r446 Moon), not read from the ground code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "sim/core/config.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFt = 0.3048, kNm = 1852.0;
constexpr double kR = 1741.6e3, kMu = 4.904e12;  // profile r446 (DESIGN.md)

bench::Scenario load(const std::string& file, std::vector<std::string> sets = {}) {
  return bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
}

// Section 5's numbers, from the geometry.
struct Section5 {
  double rdot_fps, vtheta_fps, coast_s, v_perilune_fps, csm_behind_deg;
};
Section5 section5(bool hohmann) {
  const double rc = kR + 80.0 * kNm, rp = kR + 50000.0 * kFt;
  const double vc = std::sqrt(kMu / rc), nc = vc / rc;
  Section5 s{};
  if (hohmann) {
    const double a = 0.5 * (rc + rp);
    s.rdot_fps = 0.0;
    s.vtheta_fps = std::sqrt(kMu * (2.0 / rc - 1.0 / a)) / kFt;  // vis-viva at the apolune
    s.coast_s = kPi * std::sqrt(a * a * a / kMu);                // half a period
    s.v_perilune_fps = std::sqrt(kMu * (2.0 / rp - 1.0 / a)) / kFt;
    s.csm_behind_deg = 180.0 - nc * s.coast_s * 180.0 / kPi;
  } else {
    const double a = rc, e = 1.0 - rp / a;                       // the CSM's period
    s.rdot_fps = -e * vc / kFt;                                   // at E = -90 deg: sin gamma = -e
    s.vtheta_fps = vc * std::sqrt(1.0 - e * e) / kFt;
    s.coast_s = (kPi / 2.0 - e) / nc;                            // Kepler: M = E - e sin E
    s.v_perilune_fps = std::sqrt(kMu * (2.0 / rp - 1.0 / a)) / kFt;
    const double nu_deg = (kPi / 2.0 + std::asin(e)) * 180.0 / kPi;  // cos nu = -e
    s.csm_behind_deg = nu_deg - nc * s.coast_s * 180.0 / kPi;
  }
  return s;
}

// r' and v_theta on the descent orbit dt_s after perilune (Kepler's equation by Newton).
Section5 on_descent_orbit(bool hohmann, double dt_s) {
  const double rc = kR + 80.0 * kNm, rp = kR + 50000.0 * kFt;
  const double a = hohmann ? 0.5 * (rc + rp) : rc, e = 1.0 - rp / a;
  const double n = std::sqrt(kMu / (a * a * a)), m = n * dt_s;
  double big_e = m;
  for (int i = 0; i < 50; ++i) big_e -= (big_e - e * std::sin(big_e) - m) / (1.0 - e * std::cos(big_e));
  const double r = a * (1.0 - e * std::cos(big_e));
  Section5 s{};
  s.rdot_fps = std::sqrt(kMu * a) * e * std::sin(big_e) / r / kFt;         // r' = sqrt(mu a) e sin E / r
  s.vtheta_fps = std::sqrt(kMu * a * (1.0 - e * e)) / r / kFt;             // h / r
  return s;
}

struct Perilune {
  double altitude_ft, t_s, speed_fps;
  double dir[3];  // unit vector to the perilune
};
// Two-body elements of a state at time t: the last (or next) perilune passage.
Perilune perilune_of(const double r[3], const double v[3], double t) {
  const double rm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
  const double a = 1.0 / (2.0 / rm - v2 / kMu);
  Perilune p{};
  double ev[3], emag = 0.0;
  for (int i = 0; i < 3; ++i) {
    ev[i] = ((v2 - kMu / rm) * r[i] - rv * v[i]) / kMu;
    emag += ev[i] * ev[i];
  }
  emag = std::sqrt(emag);
  for (int i = 0; i < 3; ++i) p.dir[i] = ev[i] / emag;
  const double cos_e = (1.0 - rm / a) / emag, sin_e = rv / (emag * std::sqrt(kMu * a));
  const double big_e = std::atan2(sin_e, cos_e);
  const double m = big_e - emag * std::sin(big_e);
  p.t_s = t - m / std::sqrt(kMu / (a * a * a));
  p.altitude_ft = (a * (1.0 - emag) - kR) / kFt;
  p.speed_fps = std::sqrt(kMu * (2.0 / (a * (1.0 - emag)) - 1.0 / a)) / kFt;
  return p;
}

void fly_and_check(const char* name, const std::string& file, bool hohmann) {
  const Section5 x = section5(hohmann);
  bench::Scenario sc = load(file);
  // The scenario goes on to land; the perilune is judged on the coast, before P63 starts (TIG - 30 s).
  sc.duration_s = sc.lem.lgc.landing.t_ignition_s - 31.0;
  const auto& doi = sc.lem.lgc.doi;
  // Section 5's table (printed to 0.1 fps) from the geometry.
  EXPECT_NEAR(x.vtheta_fps, hohmann ? 5187.9 : 5272.1, 0.05) << name;
  EXPECT_NEAR(x.rdot_fps, hohmann ? 0.0 : -371.7, 0.05) << name;
  // TIG at perilune = DOI TIG + half the finite burn (7.6 s, 30.6 s: section 5) + the coast.
  const double half_burn = sc.lem.lgc.landing.t_ignition_s - doi.t_ignition_s - x.coast_s;
  EXPECT_NEAR(half_burn, hohmann ? 3.80 : 15.32, 0.05) << name;
  // The ground's targets: the descent orbit half a burn past the injection point (0.01 fps: both double).
  const Section5 bo = on_descent_orbit(hohmann, -x.coast_s + half_burn);
  EXPECT_NEAR(doi.rdot_d_fps, bo.rdot_fps, 0.01) << name;
  EXPECT_NEAR(doi.vtheta_d_fps, bo.vtheta_fps, 0.01) << name;
  std::printf("%s: targets at cutoff rdot_D %.2f fps, v_theta_D %.2f fps (impulsive %.2f, %.2f)\n", name,
              doi.rdot_d_fps, doi.vtheta_d_fps, x.rdot_fps, x.vtheta_fps);

  bench::RunOptions opt;
  const bench::RunResult r = bench::run_scenario(sc, opt);
  const auto& s = r.summary;
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u) << name;
  double rl[3], vl[3], rc[3];
  const auto& fl = s["vehicles"]["lem"]["final"];
  const auto& fc = s["vehicles"]["csm"]["final"];
  for (int i = 0; i < 3; ++i) {
    rl[i] = fl["r_mci_ft"][i].get<double>() * kFt;
    vl[i] = fl["v_mci_fps"][i].get<double>() * kFt;
    rc[i] = fc["r_mci_ft"][i].get<double>() * kFt;
  }
  const Perilune p = perilune_of(rl, vl, sc.duration_s);
  // The CSM at the perilune time (circular: back along its orbit by n_c (t_end - t_p)).
  const double rcm = std::sqrt(rc[0] * rc[0] + rc[1] * rc[1] + rc[2] * rc[2]);
  const double csm_now = std::atan2(rc[1], rc[0]);
  const double csm_at_p = csm_now - std::sqrt(kMu / (rcm * rcm * rcm)) * (sc.duration_s - p.t_s);
  const double behind_deg = std::remainder(std::atan2(p.dir[1], p.dir[0]) - csm_at_p, 2.0 * kPi) * 180.0 / kPi;
  const double t_expected = sc.lem.lgc.landing.t_ignition_s;
  std::printf("%s (LGC DOI): perilune %.0f ft (%+.0f), at %.2f s (descent case %.2f: %+.2f s), %.1f fps (section 5 "
              "%.1f), CSM %.2f deg behind (section 5 %.2f)\n",
              name, p.altitude_ft, p.altitude_ft - 50000.0, p.t_s, t_expected, p.t_s - t_expected, p.speed_fps,
              x.v_perilune_fps, behind_deg, x.csm_behind_deg);
  // 2,000 ft: the bound, half a fps of injection (section 5.1's 4,290 ft/fps).
  r446::check(std::string(hohmann ? "descent_hohmann" : "descent_equal_period") + ".h_perilune.lgc", p.altitude_ft,
              50000.0, 2000.0);
  // A few seconds: the finite burn's centre stands for the impulse (its offset is a fraction of a
  // second at these burn lengths), and 1 fps of in-track error moves the perilune ~1 s.
  EXPECT_NEAR(p.t_s, t_expected, 3.0) << name;
  EXPECT_NEAR(p.speed_fps, x.v_perilune_fps, 5.0) << name;   // ~1 fps per 1,000 ft of perilune
  EXPECT_NEAR(behind_deg, x.csm_behind_deg, 0.05) << name;   // 0.05 deg: ~3 s of the LEM's motion
}

TEST(LgcDoi, Hohmann) { fly_and_check("Hohmann", "descent_hohmann.yaml", true); }

TEST(LgcDoi, EqualPeriod) { fly_and_check("equal period", "descent_equal_period.yaml", false); }

// Section 5's numbers themselves against R-446's own rounding (8.3.1, 8.4.1: the CSM 9.4 and 8.1
// deg behind at ignition), as the independent check of the r446 profile's mu and radius.
TEST(LgcDoi, Section5AgainstR446) {
  EXPECT_NEAR(section5(true).csm_behind_deg, 9.4, 0.05);
  EXPECT_NEAR(section5(false).csm_behind_deg, 8.1, 0.05);
  EXPECT_NEAR(section5(true).coast_s, 3492.7, 0.1);
  EXPECT_NEAR(section5(false).coast_s, 1760.2, 0.1);
}

// Bad input: an unknown kind names its key; an unreachable site is the ground's error.
TEST(DescentCase, UnknownKindNamesTheKey) {
  try {
    load("descent_hohmann.yaml", {"descent_case.kind=lunar_orbit_rendezvous"});
    ADD_FAILURE() << "an unknown kind was accepted";
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "descent_case.kind") << e.what();
  }
}

TEST(DescentCase, DoiOnTheAscentEngineNamesTheKey) {
  try {
    load("descent_hohmann.yaml", {"lem.lgc.bus.ascent_stage=true"});
    ADD_FAILURE() << "doi on the ascent engine was accepted";
  } catch (const cfg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("doi needs the descent engine: set bus.ascent_stage false"), std::string::npos)
        << e.what();
  }
}

TEST(DescentCase, StartPeriluneIsOnTheDescentOrbit) {
  const bench::Scenario sc = load("descent_equal_period.yaml", {"descent_case.start=perilune"});
  const auto& st = sc.sim.lem.state;
  const Perilune p = perilune_of(st.r_mci_m.data(), st.v_mci_mps.data(), 0.0);
  EXPECT_NEAR(p.altitude_ft, 50000.0, 0.5);
  EXPECT_NEAR(p.t_s, sc.lem.lgc.landing.t_ignition_s, 1e-3);
  EXPECT_NEAR(p.speed_fps, 5670.9, 0.05);
  EXPECT_LT(sc.lem.lgc.doi.t_ignition_s, 0.0);  // no DOI to fly
  // W0 at perilune (section 8): ascent stage + descent stage + propellant.
  const auto& m = sc.sim.lem.mass;
  EXPECT_NEAR(m.ascent_dry_lb + m.ascent_propellant_lb + m.rcs_propellant_lb, 8835.0, 1e-9);
  EXPECT_NEAR(m.ascent_dry_lb + m.ascent_propellant_lb + m.rcs_propellant_lb + m.descent_dry_lb +
                  m.descent_propellant_lb, 27303.0, 1e-6);
}

TEST(DescentCase, SeparatedWeightsOfSection8) {
  for (const char* f : {"descent_hohmann.yaml", "descent_equal_period.yaml"}) {
    const bench::Scenario sc = load(f);
    const auto& m = sc.sim.lem.mass;
    const double w = m.ascent_dry_lb + m.ascent_propellant_lb + m.rcs_propellant_lb + m.descent_dry_lb +
                     m.descent_propellant_lb;
    EXPECT_NEAR(w, std::string(f) == "descent_hohmann.yaml" ? 26555.0 : 28372.0, 2.0) << f;  // section 8, to 1 lb
    EXPECT_NEAR(m.descent_dry_lb, 2165.0, 1e-9);
  }
}

}  // namespace
