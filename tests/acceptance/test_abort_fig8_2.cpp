// R-446 Fig. 8.2, "LEM abort trajectories prior to lunar landing" (Sec. 8.2): the abort aim point
// (lgc/targeting/abort_aimpoint.hpp) at the table's six abort points B on the Hohmann descent
// coast (tools/ground/abort_case.hpp), in the reference (double) and flight (fixed point)
// instances. Tolerances (the issue's): Delta V1 and Delta V2 +/-15 fps, phi_2 +/-5 deg, h_per
// +/-2 nm. The truths: R-446's table, the analytic Hohmann ellipse, the double instance of the same
// algorithm, and a brute-force scan of the same trial trajectories (not the search's output).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#ifdef LGC_CALC_EXE
#include <nlohmann/json.hpp>
#endif

#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/units.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/ground/abort_case.hpp"

namespace {

namespace lt = lgc::targeting;
using sim::units::kFtToM;
using sim::units::kNmToM;
constexpr double kPi = std::numbers::pi;

// Fig. 8.2's table, as printed.
struct Row {
  const char* id;      // registry id stem
  double phi1_deg;     // abort point B, central angle from A
  double theta0_deg;   // phase angle at B, LEM ahead of the CSM positive
  double phi2_deg;     // abort trajectory central angle
  double dv1_fps;      // injection Delta V at B
  double dv2_fps;      // terminal rendezvous Delta V
  double h_per_nm;     // perilune altitude of the abort trajectory
};
constexpr Row kRows[] = {
    {"row1", 28.9, -0.45, 292, 124, 22, 74.1},  {"row2", 58.4, -0.37, 295, 145, 94, 58.8},
    {"row3", 88.9, 0.68, 298, 119, 207, 37.1},  {"row4", 120.5, 2.9, 287, 104, 293, 21.1},
    {"row5", 153.3, 6.3, 275, 96, 354, 11.1},   {"row6", 175.5, 8.9, 265, 98, 377, 8.3},
};

struct RowRun {
  ground::AbortFig8_2Spec spec;
  ground::AbortFig8_2Case c;
  lt::AbortAimInputs in;
  lt::AbortAimResult ref, flight;
  lgc::mct_t mct = 0;
};

const std::vector<RowRun>& runs() {
  static const std::vector<RowRun> all = [] {
    std::vector<RowRun> v;
    for (const Row& row : kRows) {
      RowRun r;
      r.spec.phi1_deg = row.phi1_deg;
      r.c = ground::make_abort_fig8_2_case(r.spec);
      r.in = ground::abort_inputs(r.c, r.spec);
      const lt::AbortAimConfig cfg;
      r.ref = lt::abort_aimpoint(r.in, cfg, lt::Arithmetic::reference);
      r.flight = lt::abort_aimpoint(r.in, cfg, lt::Arithmetic::flight, &r.mct);
      v.push_back(r);
    }
    return v;
  }();
  return all;
}

std::string id(const Row& row, const char* quantity, const char* arith) {
  return std::string("fig8_2.") + row.id + "." + quantity + (arith[0] ? "." : "") + arith;
}

// One reference trial of Fig. 5.6 at t_A (from t_B), through the same candidate evaluation the
// search uses: for the scans below, which do not go through the search.
struct Trial {
  double phi2_deg = 0, dv1_fps = 0, dv2_fps = 0, h_per_nm = 0;
  bool ok = false;
};
Trial reference_trial(const RowRun& r, double t_a_s) {
  using R = lgc::fixed::RefArith;
  const lt::AbortAimProblem<R> p = lt::scale_abort_problem<R>(r.in, lt::AbortAimConfig{});
  const auto csm = lt::OrbitCalls<R>::kepler(p.r_csm, p.v_csm, p.dt_csm, p.k.mu);
  const auto at = lt::OrbitCalls<R>::kepler(csm.r, csm.v, t_a_s * 100.0, p.k.mu);
  const auto n = lt::orbit_normal<R>(csm.r, csm.v);
  const lt::Candidate<R> c = lt::evaluate_candidate<R>(p.k, p.r1, n, at.r, at.v, t_a_s * 100.0, &p.v_before);
  Trial t;
  t.phi2_deg = c.phi * 360.0;
  t.dv1_fps = c.dv1 * 100.0 / kFtToM;
  t.dv2_fps = c.dv2 * 100.0 / kFtToM;
  t.h_per_nm = c.perilune_alt / kNmToM;
  t.ok = c.ok();
  return t;
}

// t_A at which the CSM (circular, rate n) reaches the central angle phi_2 from B: it must travel
// phi_2 - (its lead at B) = phi_2 + theta_0 (Fig. 8.2's sign).
double t_a_for_phi2(const RowRun& r, double phi2_deg) {
  return (phi2_deg + r.c.theta0_fig8_2_deg) * kPi / 180.0 / r.c.descent.n_csm_radps;
}

// The Hohmann descent against its closed form (independent of descent_case's Kepler solution):
// a = (r_c + r_p)/2, coast = pi sqrt(a^3/mu); the CSM lags 180 deg - n_c coast at P, which
// R-446 8.3.1 gives as 9.4 deg ("the CSM is behind the ignition point ... by an angle of 9.4").
// Each B lies on the ellipse r = p/(1 + e cos nu) with the vis-viva speed.
TEST(AbortFig8_2, HohmannDescentGeometry) {
  const ground::AbortFig8_2Spec spec;
  const double rc = spec.moon_radius_m + 80.0 * kNmToM, rp = spec.moon_radius_m + 50000.0 * kFtToM;
  const double a = 0.5 * (rc + rp), e = (rc - rp) / (rc + rp), mu = spec.mu_m3ps2;
  const double coast = kPi * std::sqrt(a * a * a / mu);
  const double lag_deg = 180.0 - std::sqrt(mu / (rc * rc * rc)) * coast * 180.0 / kPi;
  for (const RowRun& r : runs()) {
    const double rb = std::hypot(r.c.lem_b.r_m[0], r.c.lem_b.r_m[1]);
    const double vb = std::hypot(r.c.lem_b.v_mps[0], r.c.lem_b.v_mps[1]);
    const double nu = (r.c.phi1_deg - 180.0) * kPi / 180.0;
    EXPECT_NEAR(rb, a * (1 - e * e) / (1 + e * std::cos(nu)), 1e-3) << r.c.phi1_deg;
    EXPECT_NEAR(vb, std::sqrt(mu * (2.0 / rb - 1.0 / a)), 1e-6) << r.c.phi1_deg;
    // B's angle from A (MCI -x) is phi_1.
    const double ang = std::atan2(-r.c.lem_b.r_m[1], -r.c.lem_b.r_m[0]) * 180.0 / kPi;
    EXPECT_NEAR(std::remainder(ang - r.c.phi1_deg, 360.0), 0.0, 1e-9) << r.c.phi1_deg;
  }
  const ground::AbortFig8_2Case p = ground::make_abort_fig8_2_case([] {
    ground::AbortFig8_2Spec s;
    s.phi1_deg = 180.0;
    return s;
  }());
  std::printf("Hohmann coast A -> P %.2f s (closed form %.2f s); CSM behind at P %.3f deg (R-446 9.4)\n", p.t_b_s,
              coast, p.theta0_fig8_2_deg);
  EXPECT_NEAR(p.t_b_s, coast, 1e-6);
  EXPECT_NEAR(p.theta0_fig8_2_deg, lag_deg, 1e-9);
  EXPECT_NEAR(lag_deg, 9.4, 0.05);  // R-446's one decimal
}

// theta_0 at each B, a check on the geometry: the phase angle the abort program measures from the
// two state vectors (Sec. 5.4's CSM lead, so Fig. 8.2's theta_0 is its negative) against the table.
// Tolerance 0.05 deg: half a unit of the table's one-decimal entries; the two-decimal ones are held
// to the same because the lunar profile is a fit (R-446's 9.4 deg lag at P is 9.41 here).
TEST(AbortFig8_2, PhaseAngleTheta0AtEachAbortPoint) {
  for (std::size_t i = 0; i < std::size(kRows); ++i) {
    const Row& row = kRows[i];
    const RowRun& r = runs()[i];
    const double ours = -r.ref.theta0_deg;
    std::printf("phi1 %5.1f: t_B %7.1f s, LEM at %.2f nm, theta0 %+.3f deg (R-446 %+.2f, %+.3f); from the anomaly "
                "%+.4f\n", row.phi1_deg, r.c.t_b_s, r.c.lem_altitude_b_nm, ours, row.theta0_deg, ours - row.theta0_deg,
                r.c.theta0_fig8_2_deg);
    // The search's measurement from the vectors against the case's closed form (Kepler's equation).
    EXPECT_NEAR(ours, r.c.theta0_fig8_2_deg, 1e-6);
    r446::check(id(row, "theta0", ""), ours, row.theta0_deg, 0.05);
  }
}

void print_row(const Row& row, const lt::AbortAimResult& a, lgc::mct_t mct) {
  std::printf("phi1 %5.1f %-9s: phi2 %6.2f (%+6.2f) dV1 %6.1f (%+5.1f) dV2 %6.1f (%+5.1f) h_per %5.2f nm (%+5.2f) "
              "dVT %6.1f t_A %7.1f s, %s, %d trials%s\n",
              row.phi1_deg, a.arithmetic.c_str(), a.phi2_deg, a.phi2_deg - row.phi2_deg, a.dv1_fps,
              a.dv1_fps - row.dv1_fps, a.dv2_fps, a.dv2_fps - row.dv2_fps, a.perilune_ft * kFtToM / kNmToM,
              a.perilune_ft * kFtToM / kNmToM - row.h_per_nm, a.dvt_fps, a.t_a_s, a.status.c_str(), a.trials,
              mct > 0 ? (", " + std::to_string(mct) + " MCT").c_str() : "");
}

// The table, row by row: the minimum-Delta V_T aim point (the Ch. 5 walk from phi 340 deg toward
// 185 deg) against R-446's phi_2, Delta V1, Delta V2, h_per, in both arithmetics.
void check_rows(bool flight) {
  for (std::size_t i = 0; i < std::size(kRows); ++i) {
    const Row& row = kRows[i];
    const RowRun& r = runs()[i];
    const lt::AbortAimResult& a = flight ? r.flight : r.ref;
    print_row(row, a, flight ? r.mct : 0);
    ASSERT_TRUE(a.found) << a.status;
    EXPECT_GE(a.perilune_ft, 30000.0);  // Fig. 8.2's restriction, which the search enforces
    const char* ar = flight ? "flight" : "ref";
    r446::check(id(row, "phi2", ar), a.phi2_deg, row.phi2_deg, 5.0);
    r446::check(id(row, "dv1", ar), a.dv1_fps, row.dv1_fps, 15.0);
    r446::check(id(row, "dv2", ar), a.dv2_fps, row.dv2_fps, 15.0);
    r446::check(id(row, "h_per", ar), a.perilune_ft * kFtToM / kNmToM, row.h_per_nm, 2.0);
  }
}
TEST(AbortFig8_2, TableRowsReference) { check_rows(false); }
TEST(AbortFig8_2, TableRowsFlight) { check_rows(true); }

// The trial trajectory at R-446's own phi_2 (t_A from the CSM's travel, not from the search):
// whether the conic computations agree with R-446's, apart from where the search stops. Tolerance:
// R-446's integers and the fitted lunar profile; 5 fps and 0.5 nm (an order tighter than the
// table's check, which also carries the choice of phi_2).
TEST(AbortFig8_2, TrajectoryAtR446Phi2) {
  for (std::size_t i = 0; i < std::size(kRows); ++i) {
    const Row& row = kRows[i];
    const RowRun& r = runs()[i];
    const Trial t = reference_trial(r, t_a_for_phi2(r, row.phi2_deg));
    std::printf("phi1 %5.1f at R-446's phi2 %.0f (ours %.3f): dV1 %.1f (%+.1f) dV2 %.1f (%+.1f) h_per %.2f (%+.2f) "
                "dVT %.1f against the search's %.1f\n",
                row.phi1_deg, row.phi2_deg, t.phi2_deg, t.dv1_fps, t.dv1_fps - row.dv1_fps, t.dv2_fps,
                t.dv2_fps - row.dv2_fps, t.h_per_nm, t.h_per_nm - row.h_per_nm, t.dv1_fps + t.dv2_fps, r.ref.dvt_fps);
    EXPECT_NEAR(t.phi2_deg, row.phi2_deg, 0.01);  // the circular CSM's travel lands on phi_2
    EXPECT_TRUE(t.ok);
    r446::check(id(row, "at_r446_phi2.dv1", "ref"), t.dv1_fps, row.dv1_fps, 5.0);
    r446::check(id(row, "at_r446_phi2.dv2", "ref"), t.dv2_fps, row.dv2_fps, 5.0);
    r446::check(id(row, "at_r446_phi2.h_per", "ref"), t.h_per_nm, row.h_per_nm, 0.5);
  }
}

// Which Delta V does R-446 minimise? A brute-force scan of the same trials (reference, every 0.25
// deg of CSM travel over the search range 185-340 deg, both checks passed) gives the minimum of
// Delta V_T = |Delta V1| + |Delta V2| and of Delta V1 alone; each reading is scored on the table's
// tolerances (phi_2 5 deg, Delta V 15 fps, h_per 2 nm). The scan's Delta V_T minimum is also an
// independent check of the search (golden section / edge) to within the scan's step.
TEST(AbortFig8_2, WhichDeltaVIsMinimised) {
  int match_dvt = 0, match_dv1 = 0;
  for (std::size_t i = 0; i < std::size(kRows); ++i) {
    const Row& row = kRows[i];
    const RowRun& r = runs()[i];
    Trial best_t, best_1;
    double t_best_t = 0;
    bool have = false;
    for (double phi = 185.0; phi <= 340.0 + 1e-9; phi += 0.25) {
      const double ta = t_a_for_phi2(r, phi);
      const Trial t = reference_trial(r, ta);
      if (!t.ok) continue;
      if (!have || t.dv1_fps + t.dv2_fps < best_t.dv1_fps + best_t.dv2_fps) best_t = t, t_best_t = ta;
      if (!have || t.dv1_fps < best_1.dv1_fps) best_1 = t;
      have = true;
    }
    ASSERT_TRUE(have);
    auto fits = [&](const Trial& t) {
      return std::abs(t.phi2_deg - row.phi2_deg) <= 5.0 && std::abs(t.dv1_fps - row.dv1_fps) <= 15.0 &&
             std::abs(t.dv2_fps - row.dv2_fps) <= 15.0 && std::abs(t.h_per_nm - row.h_per_nm) <= 2.0;
    };
    match_dvt += fits(best_t);
    match_dv1 += fits(best_1);
    std::printf("phi1 %5.1f: min dVT at phi2 %6.2f (dV1 %5.1f dV2 %5.1f h %5.2f)%s | min dV1 at phi2 %6.2f (dV1 %5.1f "
                "dV2 %5.1f h %5.2f)%s | R-446 %3.0f (%3.0f %3.0f %4.1f)\n",
                row.phi1_deg, best_t.phi2_deg, best_t.dv1_fps, best_t.dv2_fps, best_t.h_per_nm,
                fits(best_t) ? " fits" : "     ", best_1.phi2_deg, best_1.dv1_fps, best_1.dv2_fps, best_1.h_per_nm,
                fits(best_1) ? " fits" : "     ", row.phi2_deg, row.dv1_fps, row.dv2_fps, row.h_per_nm);
    // The search finds the scan's minimum: a free minimum within one scan step of t_A (0.25 deg
    // of CSM travel) plus the golden section's 0.5 s, with Delta V_T no worse than the scan's; a
    // minimum on the range's end within one step of the walk (1 deg), 0.05 fps above the scan's
    // (the curve falls 0.02 fps per degree there).
    const double deg_s = kPi / 180.0 / r.c.descent.n_csm_radps;
    const bool on_end = r.ref.status == "constrained";
    EXPECT_NEAR(r.ref.t_a_s, t_best_t, on_end ? deg_s : 0.25 * deg_s + 0.5) << row.phi1_deg;
    EXPECT_LE(r.ref.dvt_fps, best_t.dv1_fps + best_t.dv2_fps + (on_end ? 0.05 : 0.01)) << row.phi1_deg;
  }
  std::printf("rows fitting R-446 on all four columns: minimum Delta V_T %d of 6, minimum Delta V1 %d of 6\n", match_dvt,
              match_dv1);
  EXPECT_GT(match_dvt, match_dv1);  // Delta V_T is the reading Fig. 8.2 follows
}

// Flight against reference. Bounds, from docs/lgc-orbit.md's measured flight-reference errors
// (Kepler <= 2.3 mm/s on these coasts, Lambert <= 1.9 mm/s up to 330 deg): Delta V1 is one
// Lambert, 1.9 mm/s (0.02 fps asserted); Delta V2 carries that error through the LEM's coast of
// about 300 deg, where a velocity error grows up to 7-fold (the circular-orbit transition matrix:
// (4 cos nt - 3) along track), plus two Keplers: 7 x 1.9 + 2 x 2.3 = 18 mm/s = 0.06 fps (0.1 fps
// asserted). The perilune moves about 4 r dv / v = 4 x 1.8e6 m x 1.9 mm/s / 1.65 km/s = 8 m with V1
// (100 ft asserted). The search's own outcome: Delta V_T at the minimum within
// 0.1 fps (as Fig. 5.7's FlightMatchesReference), t_A within 60 s (a flat minimum: Delta V_T
// moves 0.05 fps over 2 deg of phi_2 near it, so a few hundredths of a fps of fixed-point noise can
// move the minimum's t_A by tens of seconds), and the same status.
TEST(AbortFig8_2, FlightMatchesReference) {
  for (std::size_t i = 0; i < std::size(kRows); ++i) {
    const Row& row = kRows[i];
    const RowRun& r = runs()[i];
    const lt::AbortAimResult &f = r.flight, &d = r.ref;
    ASSERT_TRUE(f.found && d.found);
    const Trial same_t = reference_trial(r, f.t_a_s);
    std::printf("phi1 %5.1f flight - reference: t_A %+.2f s, phi2 %+.3f deg, dVT %+.4f fps; at the flight's t_A: dV1 "
                "%+.4f dV2 %+.4f fps, h_per %+.1f ft; aim miss %.1f ft\n",
                row.phi1_deg, f.t_a_s - d.t_a_s, f.phi2_deg - d.phi2_deg, f.dvt_fps - d.dvt_fps,
                f.dv1_fps - same_t.dv1_fps, f.dv2_fps - same_t.dv2_fps,
                f.perilune_ft - same_t.h_per_nm * kNmToM / kFtToM, f.aim_miss_ft);
    EXPECT_EQ(f.status, d.status);
    EXPECT_NEAR(f.dvt_fps, d.dvt_fps, 0.1);
    EXPECT_NEAR(f.t_a_s, d.t_a_s, 60.0);
    EXPECT_NEAR(f.dv1_fps, same_t.dv1_fps, 0.02);
    EXPECT_NEAR(f.dv2_fps, same_t.dv2_fps, 0.1);
    EXPECT_NEAR(f.perilune_ft, same_t.h_per_nm * kNmToM / kFtToM, 100.0);
    // The impulse is the required velocity less the LEM's: |V1 - V'_LEM| = Delta V1.
    const double dv = std::hypot(f.dv1_mci_mps[0], f.dv1_mci_mps[1], f.dv1_mci_mps[2]) / kFtToM;
    EXPECT_NEAR(dv, f.dv1_fps, 0.01);
  }
}

// The cost of one search in the LGC's arithmetic (the input to whether it fits the duty cycle in
// powered flight, R-446 8.3.2): MCT per row at the default 1 deg walk, and at 2 and 5 deg steps.
TEST(AbortFig8_2, SearchCostInMct) {
  for (const double step : {1.0, 2.0, 5.0}) {
    lt::AbortAimConfig cfg;
    cfg.phi_step_deg = step;
    lgc::mct_t worst = 0, total = 0;
    int trials = 0;
    for (std::size_t i = 0; i < std::size(kRows); ++i) {
      const RowRun& r = runs()[i];
      lgc::mct_t mct = 0;
      const lt::AbortAimResult f = lt::abort_aimpoint(r.in, cfg, lt::Arithmetic::flight, &mct);
      ASSERT_TRUE(f.found);
      std::printf("step %.0f deg, phi1 %5.1f: %3d trials, %9lld MCT = %6.2f s of LGC time, phi2 %.2f dVT %.2f\n", step,
                  kRows[i].phi1_deg, f.trials, static_cast<long long>(mct), static_cast<double>(mct) * lgc::kMctSeconds,
                  f.phi2_deg, f.dvt_fps);
      worst = std::max(worst, mct);
      total += mct;
      trials += f.trials;
      // A coarser walk brackets the same free minimum (a minimum on the range's end is the last
      // trial inside it, which moves with the step).
      if (f.status == "ok") {
        EXPECT_NEAR(f.dvt_fps, r.flight.dvt_fps, 0.1) << "step " << step;
      }
    }
    std::printf("step %.0f deg: mean %.0f MCT per search (%.1f s), worst %lld MCT (%.1f s), %.0f MCT per trial\n", step,
                static_cast<double>(total) / 6.0, static_cast<double>(total) / 6.0 * lgc::kMctSeconds,
                static_cast<long long>(worst), static_cast<double>(worst) * lgc::kMctSeconds,
                static_cast<double>(total) / trials);
  }
}

#ifdef LGC_CALC_EXE
// `lgc-calc abortaim` end to end: the Fig. 8.2 case through the executable gives the library's
// numbers (the same code: equal to the last bit, JSON carries round-trip doubles), the flight run
// its MCT count; a misspelt key is refused naming it (exit 2).
struct CalcRun {
  int code = -1;
  nlohmann::json out;
  std::string err;
};
CalcRun calc(const std::string& args, const std::string& in) {
  const auto dir = std::filesystem::temp_directory_path() / ("lgc_calc_abort_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "in.json") << in;
  const std::string cmd = std::string(LGC_CALC_EXE) + " abortaim " + args + " < " + (dir / "in.json").string() +
                          " > " + (dir / "out.json").string() + " 2> " + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  CalcRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::stringstream s;
    s << std::ifstream(p).rdbuf();
    return s.str();
  };
  const std::string out = slurp(dir / "out.json");
  if (!out.empty()) r.out = nlohmann::json::parse(out);
  r.err = slurp(dir / "err.txt");
  std::filesystem::remove_all(dir);
  return r;
}

TEST(AbortFig8_2, LgcCalcAbortaimIsTheLibrary) {
  const RowRun& r = runs()[3];  // phi_1 = 120.5 deg
  for (const bool flight : {false, true}) {
    const CalcRun c = calc(flight ? "--arith flight" : "--arith reference", R"({"fig8_2": {"phi1_deg": 120.5}})");
    ASSERT_EQ(c.code, 0) << c.err;
    const lt::AbortAimResult& a = flight ? r.flight : r.ref;
    EXPECT_EQ(c.out["status"], a.status);
    EXPECT_DOUBLE_EQ(c.out["phi2_deg"].get<double>(), a.phi2_deg);
    EXPECT_DOUBLE_EQ(c.out["t_arrival_s"].get<double>(), a.t_arrival_s);
    EXPECT_DOUBLE_EQ(c.out["dv1_fps"].get<double>(), a.dv1_fps);
    EXPECT_DOUBLE_EQ(c.out["dv2_fps"].get<double>(), a.dv2_fps);
    EXPECT_DOUBLE_EQ(c.out["perilune_ft"].get<double>(), a.perilune_ft);
    EXPECT_DOUBLE_EQ(c.out["case"]["theta0_fig8_2_deg"].get<double>(), r.c.theta0_fig8_2_deg);
    if (flight) {
      EXPECT_EQ(c.out["mct"].get<long long>(), static_cast<long long>(r.mct));
    }
  }
  const CalcRun bad = calc("", R"({"fig8_2": {"phi1_deg": 120.5}, "abort": {"perilune_min_fts": 1}})");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("abort.perilune_min_fts"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.is_null());
}
#endif

}  // namespace
