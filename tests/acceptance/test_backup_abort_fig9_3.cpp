// R-446 Sec. 9.2.3.1, Figs. 9.3 and 9.4: aborts from the landing under the LEM back-up G&N, the
// CSM in tracking range. The LEM is injected (H_co 50,000 ft, V_co 5,500 fps, alpha_co, INCL);
// the CSM (circular, 80 nm, theta_0 ahead of the LEM) tracks it and computes the first midcourse
// correction Delta V1 at t_phi1 with "the aim point minimum Delta V, two-impulse program (Section
// 5.4)", within the 630 fps budget and a 50,000 ft perilune after Delta V1. R-446 does not say how
// t_phi1 was chosen. Found with tools/proto/fig9_3_backup_abort.py (independent: numpy, its own
// Kepler and Lambert) and checked here:
//
//   1. At R-446's own t_phi1 the aim point search of Secs. 5.4/8.2 (lgc/targeting/abort_aimpoint,
//      the LGC's code in its double instance; both families, 340 -> 185 and 10 -> 175 deg, the
//      lower Delta V_T) gives R-446's phi_2, Delta V1, H_P2, H_A2 and Delta V_T on 6 of the 8 rows
//      (ids figN_M.<row>.*). Fig. 9.3 prints H_P1 3.5, -8.5, -8.4 and H_P2 2.5, 5.4, 1.5 nm: read
//      as misplaced decimal points (-35, -85, -84; 25, 54, 15), see docs/emergency-launch.md.
//   2. R-446's own (t_phi1, phi_2) evaluated by a Lambert written here (not the library's), with
//      the CSM ahead (theta_0 > 0): Delta V_T within 15 fps of R-446's on every row, with the CSM
//      behind off by 24-1,320 fps on 7 of 8 (ids ...at_r446_point.dvt_fps): the sign of theta_0.
//   3. t_phi1 itself is NOT the least Delta V_T over t1 (the 60 s measurement grid from 600 s;
//      ids ...min_over_t1.t_phi1_s): registered as disagreements with the Delta V_T each costs.
//
// The injection: in the CSM's plane, alpha_co above the local horizontal, prograde; INCL adds an
// out-of-plane velocity V_co cos(alpha_co) tan(INCL) (R-446: "a 2 degree out-of-plane velocity
// component"), so the speed grows by 3.4 fps: R-446's H_P1/H_A1 at INCL 2 (-84/116 against -85/115
// at INCL 0) need it (ours -84.31/116.07; a rotated velocity keeps -85.33/114.75).
//
// Tolerances (the issue's, each justified): Delta V +-15 fps (R-446 prints whole fps; the Fig. 8.2
// tolerance; Delta V_T is flat along t_A near its minimum, a few fps over 5 deg); phi_2 +-5 deg
// (the same flatness); phi_1 +-1 deg (a pure coast, printed to whole degrees, plus the profile's
// fit); heights +-1.0 nm (whole-nm print plus the r446 profile's 0.5 nm fit, as Table 9.1); t_phi1
// +-60 s (one radar measurement interval, R-446 9.2.3).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "lgc/targeting/abort_aimpoint.hpp"
#include "tests/acceptance/r446_registry.hpp"

namespace {

namespace lt = lgc::targeting;
using V3 = std::array<double, 3>;

constexpr double kPi = std::numbers::pi;
constexpr double kFt = 0.3048, kNm = 1852.0;
constexpr double kR = 1741.6e3, kMu = 4.904e12;  // profile r446 (DESIGN.md), typed here
constexpr double kHco = 50000.0 * kFt, kVco = 5500.0 * kFt, kRcsm = kR + 80.0 * kNm;
const double kWcsm = std::sqrt(kMu / (kRcsm * kRcsm * kRcsm));  // rad/s
constexpr double kBudgetFps = 630.0, kPeriluneFt = 50000.0;     // R-446 9.2.3's constraints

V3 add(V3 a, V3 b, double k = 1.0) { return {a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]}; }
V3 mul(V3 a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
double deg(double rad) { return rad * 180.0 / kPi; }
const V3 kZ{0.0, 0.0, 1.0};  // the CSM's orbit normal

// Central angle from a to b, prograde about +z, in [0, 2 pi).
double prograde_angle(V3 a, V3 b) {
  double th = std::atan2(dot(cross(a, b), kZ), dot(a, b));
  return th < 0.0 ? th + 2.0 * kPi : th;
}

// Perilune and apolune altitude [nm] of the conic through (r, v).
void apsides_nm(V3 r, V3 v, double& hp, double& ha) {
  const double rm = norm(r), v2 = dot(v, v);
  const double a = 1.0 / (2.0 / rm - v2 / kMu);
  const double e = norm(mul(add(mul(r, v2 - kMu / rm), v, -dot(r, v)), 1.0 / kMu));
  hp = (a * (1.0 - e) - kR) / kNm;
  ha = (a * (1.0 + e) - kR) / kNm;
}

// Elliptic Kepler (Newton on the eccentric anomaly difference), then f and g: any plane.
void kepler(V3 r0, V3 v0, double dt, V3& r1, V3& v1) {
  const double r0m = norm(r0), a = 1.0 / (2.0 / r0m - dot(v0, v0) / kMu), n = std::sqrt(kMu / (a * a * a));
  const double sig = dot(r0, v0) / std::sqrt(kMu * a), c0 = 1.0 - r0m / a;  // e sin E0, e cos E0
  double de = n * dt;
  for (int i = 0; i < 60; ++i) {
    const double f = de + sig * (1.0 - std::cos(de)) - c0 * std::sin(de) - n * dt;
    de -= f / (1.0 + sig * std::sin(de) - c0 * std::cos(de));
  }
  const double f = 1.0 - a / r0m * (1.0 - std::cos(de)), g = dt - (de - std::sin(de)) / n;
  r1 = add(mul(r0, f), v0, g);
  const double r1m = norm(r1);
  const double fd = -std::sqrt(kMu * a) / (r1m * r0m) * std::sin(de), gd = 1.0 - a / r1m * (1.0 - std::cos(de));
  v1 = add(mul(r0, fd), v0, gd);
}

// Zero-revolution Lambert, universal variables (Stumpff C, S), bisection on z; prograde about +z.
double stumpff_c(double z) {
  if (z > 1e-8) return (1.0 - std::cos(std::sqrt(z))) / z;
  if (z < -1e-8) return (std::cosh(std::sqrt(-z)) - 1.0) / (-z);
  return 0.5 - z / 24.0;
}
double stumpff_s(double z) {
  if (z > 1e-8) return (std::sqrt(z) - std::sin(std::sqrt(z))) / std::pow(z, 1.5);
  if (z < -1e-8) return (std::sinh(std::sqrt(-z)) - std::sqrt(-z)) / std::pow(-z, 1.5);
  return 1.0 / 6.0 - z / 120.0;
}
bool lambert(V3 r1, V3 r2, double tof, V3& v1, V3& v2) {
  const double r1m = norm(r1), r2m = norm(r2), th = prograde_angle(r1, r2);
  const double a = std::sin(th) * std::sqrt(r1m * r2m / (1.0 - std::cos(th)));
  auto y = [&](double z) { return r1m + r2m + a * (z * stumpff_s(z) - 1.0) / std::sqrt(stumpff_c(z)); };
  auto t = [&](double z) {
    const double yz = y(z);
    return (std::pow(yz / stumpff_c(z), 1.5) * stumpff_s(z) + a * std::sqrt(yz)) / std::sqrt(kMu);
  };
  double lo = -4.0 * kPi * kPi, hi = 4.0 * kPi * kPi * 0.9999;
  if (y(lo) < 0.0) {  // y < 0 below a root (a > 0): start above it
    double l = lo, h = hi;
    for (int i = 0; i < 100; ++i) (y(0.5 * (l + h)) < 0.0 ? l : h) = 0.5 * (l + h);
    lo = h;
  }
  if (!(t(lo) <= tof && tof <= t(hi))) return false;
  for (int i = 0; i < 200; ++i) (t(0.5 * (lo + hi)) < tof ? lo : hi) = 0.5 * (lo + hi);
  const double yz = y(0.5 * (lo + hi));
  const double f = 1.0 - yz / r1m, g = a * std::sqrt(yz / kMu), gd = 1.0 - yz / r2m;
  v1 = mul(add(r2, r1, -f), 1.0 / g);
  v2 = mul(add(mul(r2, gd), r1, -1.0), 1.0 / g);
  return true;
}

// One row of Fig. 9.3 / 9.4 as printed.
struct Row {
  const char* fig;  // "9_3" | "9_4"
  double theta0_deg;
  int alpha_co_deg, incl_deg;
  double h_p1, h_a1, phi_1, t_phi1, dv1, h_p2, h_a2, phi_2, dvt;
};
constexpr Row kRows[] = {
    {"9_3", 1.4, 0, 0, 8.2, 21, 43, 780, 146, 8.6, 125, 241, 450},
    {"9_3", 1.4, 3, 0, 3.5, 65, 62, 1200, 126, 2.5, 92, 140, 275},
    {"9_3", 1.4, 6, 0, -8.5, 115, 59, 1200, 270, 5.4, 107, 313, 408},
    {"9_3", 1.4, 6, 2, -8.4, 116, 31, 600, 431, 1.5, 81, 52, 563},
    {"9_4", 13.9, 0, 0, 8.2, 21, 75, 1380, 96, 9.7, 80, 159, 189},
    {"9_4", 13.9, 3, 0, -35, 65, 121, 2400, 130, 39.5, 80, 267, 184},
    {"9_4", 13.9, 6, 0, -85, 115, 40, 800, 506, 33.8, 80, 327, 568},
    {"9_4", 13.9, 6, 2, -84, 116, 59, 1200, 286, 15, 109, 311, 578},
};

std::string id(const Row& r, const std::string& q) {
  return std::string("fig") + r.fig + ".aco" + std::to_string(r.alpha_co_deg) + "_incl" + std::to_string(r.incl_deg) + "." + q;
}

struct Case {
  V3 r0, v0;          // the LEM at injection (t = 0)
  V3 rc0, vc0;        // the CSM at t = 0
  explicit Case(const Row& row, double theta0_sign = 1.0) {
    const double al = row.alpha_co_deg * kPi / 180.0, in = row.incl_deg * kPi / 180.0;
    r0 = {kR + kHco, 0.0, 0.0};
    v0 = {kVco * std::sin(al), kVco * std::cos(al), kVco * std::cos(al) * std::tan(in)};
    const double u = theta0_sign * row.theta0_deg * kPi / 180.0, vc = kRcsm * kWcsm;
    rc0 = {kRcsm * std::cos(u), kRcsm * std::sin(u), 0.0};
    vc0 = {-vc * std::sin(u), vc * std::cos(u), 0.0};
  }
  void csm_at(double t, V3& r, V3& v) const {
    const double u = std::atan2(rc0[1], rc0[0]) + kWcsm * t, vc = kRcsm * kWcsm;
    r = {kRcsm * std::cos(u), kRcsm * std::sin(u), 0.0};
    v = {-vc * std::sin(u), vc * std::cos(u), 0.0};
  }
};

struct Aim {
  bool found = false;
  double phi1, dv1, dvt, h_p2, h_a2, phi2, t_a;
  std::string status;
};

// The aim point search at t1 (abort_aimpoint, double): both families, the lower Delta V_T.
Aim search(const Case& c, double t1, double phi_step_deg = 1.0) {
  V3 r1, v1;
  kepler(c.r0, c.v0, t1, r1, v1);
  lt::AbortAimInputs in;
  in.r_lem_mci_m = r1;
  in.v_lem_mci_mps = v1;
  in.t1_s = t1;
  in.r_csm_mci_m = c.rc0;
  in.v_csm_mci_mps = c.vc0;
  in.t_csm_s = 0.0;
  in.moon_radius_m = kR;
  in.mu_m3ps2 = kMu;
  Aim best;
  if (norm(r1) < kR) return best;  // the injection orbit has met the surface
  for (const auto& fam : {std::array<double, 2>{340.0, 185.0}, std::array<double, 2>{10.0, 175.0}}) {
    lt::AbortAimConfig cfg;
    cfg.dv_limit_fps = kBudgetFps;
    cfg.perilune_min_ft = kPeriluneFt;
    cfg.phi_start_deg = fam[0];
    cfg.phi_stop_deg = fam[1];
    cfg.phi_step_deg = phi_step_deg;
    const lt::AbortAimResult r = lt::abort_aimpoint(in, cfg, lt::Arithmetic::reference);
    if (!r.found || (best.found && r.dvt_fps >= best.dvt)) continue;
    best.found = true;
    best.phi1 = deg(prograde_angle(c.r0, r1));
    best.dv1 = r.dv1_fps;
    best.dvt = r.dvt_fps;
    best.phi2 = r.phi2_deg;
    best.t_a = r.t_a_s;
    best.status = r.status;
    apsides_nm(r1, r.v1_mci_mps, best.h_p2, best.h_a2);
  }
  return best;
}

// R-446's own point: Delta V1 at t_phi1, the intercept phi_2 ahead of the LEM there (the CSM's
// first arrival), by the Lambert above.
double dvt_at_r446_point(const Case& c, const Row& row) {
  V3 r1, v1m, rc, vc;
  kepler(c.r0, c.v0, row.t_phi1, r1, v1m);
  c.csm_at(row.t_phi1, rc, vc);
  const double lead = deg(prograde_angle({r1[0], r1[1], 0.0}, rc));
  const double t_a = std::fmod(row.phi_2 - lead + 720.0, 360.0) * kPi / 180.0 / kWcsm;
  V3 r2, v2c, v1, v2;
  c.csm_at(row.t_phi1 + t_a, r2, v2c);
  if (!lambert(r1, r2, t_a, v1, v2)) return 1e9;
  return (norm(add(v1, v1m, -1.0)) + norm(add(v2, v2c, -1.0))) / kFt;
}

TEST(BackupAbortFig9_3, InjectionOrbits) {
  for (const Row& row : kRows) {
    const Case c(row);
    double hp, ha;
    apsides_nm(c.r0, c.v0, hp, ha);
    std::printf("Fig. %s aco %d incl %d: H_P1 %.2f (%.1f) H_A1 %.2f (%.0f) nm\n", row.fig, row.alpha_co_deg,
                row.incl_deg, hp, row.h_p1, ha, row.h_a1);
    r446::check(id(row, "h_p1_nm"), hp, row.h_p1, 1.0);
    r446::check(id(row, "h_a1_nm"), ha, row.h_a1, 1.0);
  }
}

TEST(BackupAbortFig9_3, AimPointAtR446FirstCorrectionTime) {
  for (const Row& row : kRows) {
    const Aim a = search(Case(row), row.t_phi1);
    ASSERT_TRUE(a.found) << id(row, "");
    std::printf("Fig. %s aco %d incl %d, t_phi1 %.0f s: phi_1 %.1f (%.0f), Delta V1 %.1f (%.0f), H_P2 %.1f (%.1f), "
                "H_A2 %.1f (%.0f), phi_2 %.1f (%.0f), Delta V_T %.1f (%.0f) [%s]\n",
                row.fig, row.alpha_co_deg, row.incl_deg, row.t_phi1, a.phi1, row.phi_1, a.dv1, row.dv1, a.h_p2, row.h_p2,
                a.h_a2, row.h_a2, a.phi2, row.phi_2, a.dvt, row.dvt, a.status.c_str());
    r446::check(id(row, "phi_1_deg"), a.phi1, row.phi_1, 1.0);
    r446::check(id(row, "dv1_fps"), a.dv1, row.dv1, 15.0);
    r446::check(id(row, "h_p2_nm"), a.h_p2, row.h_p2, 1.0);
    r446::check(id(row, "h_a2_nm"), a.h_a2, row.h_a2, 1.0);
    r446::check(id(row, "phi_2_deg"), a.phi2, row.phi_2, 5.0);
    r446::check(id(row, "dvt_fps"), a.dvt, row.dvt, 15.0);
    // R-446's constraints hold at our aim point (a property of the search, not of R-446's print).
    EXPECT_LE(a.dvt, kBudgetFps);
    EXPECT_GE(a.h_p2, kPeriluneFt * kFt / kNm - 1e-6);
  }
}

TEST(BackupAbortFig9_3, R446PointFixesTheSignOfTheta0) {
  int behind_off = 0;
  for (const Row& row : kRows) {
    const double ahead = dvt_at_r446_point(Case(row, +1.0), row);
    const double behind = dvt_at_r446_point(Case(row, -1.0), row);
    std::printf("Fig. %s aco %d incl %d at R-446's (t_phi1, phi_2): Delta V_T %.1f CSM ahead, %.1f behind (%.0f)\n",
                row.fig, row.alpha_co_deg, row.incl_deg, ahead, behind, row.dvt);
    r446::check(id(row, "at_r446_point.dvt_fps"), ahead, row.dvt, 15.0);
    if (std::abs(behind - row.dvt) > 15.0) ++behind_off;
  }
  EXPECT_GE(behind_off, 7);  // the CSM behind misses R-446's Delta V_T on 7 of the 8 rows (measured)
}

TEST(BackupAbortFig9_3, FirstCorrectionTimeIsNotTheLeastDeltaVT) {
  for (const Row& row : kRows) {
    const Case c(row);
    Aim best;
    double t_best = 0.0;
    for (double t1 = 600.0; t1 <= 3600.0; t1 += 60.0) {
      const Aim a = search(c, t1, 2.0);
      if (a.found && (!best.found || a.dvt < best.dvt)) {
        best = a;
        t_best = t1;
      }
    }
    ASSERT_TRUE(best.found);
    const Aim at = search(c, row.t_phi1, 2.0);
    std::printf("Fig. %s aco %d incl %d: least Delta V_T over t1 at %.0f s (R-446 %.0f): %.1f fps, phi_2 %.1f; "
                "at R-446's t_phi1 %.1f fps (R-446 %.0f)\n",
                row.fig, row.alpha_co_deg, row.incl_deg, t_best, row.t_phi1, best.dvt, best.phi2, at.dvt, row.dvt);
    r446::check(id(row, "min_over_t1.t_phi1_s"), t_best, row.t_phi1, 60.0);
    EXPECT_LE(best.dvt, at.dvt + 1e-9);
  }
}

}  // namespace
