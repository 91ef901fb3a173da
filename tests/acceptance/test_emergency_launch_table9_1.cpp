// R-446 9.2.2, Tables 9.1 and 9.2: the emergency launch from the lunar surface under the LEM's
// back-up guidance, the CSM not visible. Each row is a bench run of
// scenarios/r446/emergency_launch_<V_co>.yaml with its alpha_co and alpha_1 set (tools/proto/
// emergency_launch_scenarios.py): the LEM at injection (H_co 50,000 ft, V_co, alpha_co), the
// primary G&N failed (no LGC), the back-up G&N (sim/backup_gn) applying Delta V_1 = 200 fps
// alpha_1 above the local horizontal with the ascent engine, cut off on its accelerometers, the
// burn centred on R-446's t. The columns come from summary.json `lem_emergency_launch` (the truth).
//
// Two independent references:
//   1. R-446 Table 9.1's printed cells (typed below as printed; the reading precision comes from
//      the print): altitudes printed to whole nm within 1.0 nm (half a unit of rounding plus the
//      r446 profile's own 0.5 nm two-body fit to this table, DESIGN.md "Units and constants");
//      to 0.1 nm within 0.5 nm (the profile's fit; the rounding is 0.05); angles printed to whole
//      degrees within 2 deg (the rounding, and phi_A2's sensitivity where the orbit after Delta V_1
//      is nearly circular: H_A2 - H_P2 = 9-13 nm at alpha_co 4); alpha_1, a condition of the
//      table, within 0.5 deg (half its printed unit). phi_A2 compared modulo 360 (R-446's 180 and
//      -177 are neighbours).
//   2. A two-body conic computed here from the injection state alone (vis-viva, Kepler's equation
//      by Newton, an impulsive Delta V_1 at t): the injection orbit and the coast exactly (the
//      truth's gravity is a point mass), the orbit after Delta V_1 to the finite burn's difference
//      from an impulse (see the bounds at the checks). Tables 9.1 and 9.2 both; for Table 9.2 (its
//      rows withheld from our copy) this is the only reference and ours is printed for judging.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "sim/core/config.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFt = 0.3048, kNm = 1852.0;
constexpr double kR = 1741.6e3, kMu = 4.904e12;  // profile r446 (DESIGN.md), typed here, not read from sim/
constexpr double kHco_ft = 50000.0, kDv1_fps = 200.0;  // R-446 9.2.2

// One row of Table 9.1 as printed (text, so that each cell's printed precision is known), or of
// Table 9.2's conditions (no printed cells in our copy).
struct Row {
  const char* table;  // "9.1" | "9.2"
  int v_co_fps;
  double t_s;
  int alpha_co_deg, alpha_1_deg;
  // R-446 Table 9.1: H_P1, H_A1, phi_1, H_dV1 (per alpha_co), H_P2, H_A2, phi_A2 (per row).
  const char *h_p1, *h_a1, *phi_1, *h_dv1, *h_p2, *h_a2, *phi_a2;
};

constexpr Row kTable9_1[] = {
    {"9.1", 5500, 1865, 8, 0, "-118", "148", "85", "148", "14.4", "148", "0"},
    {"9.1", 5500, 1865, 7, -5, "-102", "131", "87", "131", "32.6", "131.3", "-5"},
    {"9.1", 5500, 1865, 7, 5, "-102", "131", "87", "131", "32.7", "131.1", "3"},
    {"9.1", 5500, 1865, 6, -5, "-85", "115", "89", "115", "51.4", "114.9", "-9"},
    {"9.1", 5500, 1865, 6, 5, "-85", "115", "89", "115", "51.7", "114.6", "3"},
    {"9.1", 5500, 1865, 5, -5, "-69", "98", "91", "98", "69.9", "99.0", "-21"},
    {"9.1", 5500, 1865, 5, 5, "-69", "98", "91", "98", "70.7", "98.1", "7"},
    {"9.1", 5500, 1865, 4, -5, "-52", "82", "93", "82", "79.4", "92.1", "-132"},
    {"9.1", 5500, 1865, 4, 5, "-52", "82", "93", "82", "81.1", "90.4", "154"},
    {"9.1", 5500, 1865, 3, -5, "-36", "65", "95", "65", "64.7", "109.4", "-170"},
    {"9.1", 5500, 1865, 3, 5, "-36", "65", "95", "65", "64.8", "109.3", "172"},
    {"9.1", 5500, 1865, 2, -5, "-19", "49", "97", "49", "48.5", "128.2", "-177"},
    {"9.1", 5500, 1865, 2, 5, "-19", "49", "97", "49", "48.3", "128.5", "173"},
    {"9.1", 5500, 1865, 1, -5, "-3", "33", "99", "32", "32.2", "147.2", "180"},
    {"9.1", 5500, 1865, 1, 5, "-3", "33", "99", "32", "31.8", "147.7", "173"},
    {"9.1", 5500, 1865, 0, -5, "8.2", "21", "102", "16", "15.9", "166.2", "177"},
    {"9.1", 5500, 1865, 0, 5, "8.2", "21", "102", "16", "15.4", "166.9", "172"},
};

// gtest's name for a row (else it prints the struct's bytes).
void PrintTo(const Row& r, std::ostream* os) {
  *os << "Table " << r.table << " V_co " << r.v_co_fps << " alpha_co " << r.alpha_co_deg << " alpha_1 " << r.alpha_1_deg;
}

// Table 9.2's conditions (V_co 5,600 fps, t = 2261 s) in Table 9.1's layout.
std::vector<Row> table9_2_rows() {
  std::vector<Row> rows;
  for (const Row& r : kTable9_1) rows.push_back({"9.2", 5600, 2261, r.alpha_co_deg, r.alpha_1_deg, "", "", "", "", "", "", ""});
  return rows;
}

double value(const char* cell) { return std::strtod(cell, nullptr); }
// The tolerance a printed cell supports (the file's header): whole units or tenths.
double altitude_tolerance_nm(const char* cell) { return std::string(cell).find('.') == std::string::npos ? 1.0 : 0.5; }
constexpr double kAngleTolerance_deg = 2.0, kAlpha1Tolerance_deg = 0.5;

std::string tag(int alpha_1) { return alpha_1 == 0 ? "0" : (alpha_1 < 0 ? "m" : "p") + std::to_string(std::abs(alpha_1)); }
std::string file_of(const Row& r) { return "emergency_launch_" + std::to_string(r.v_co_fps) + ".yaml"; }
std::vector<std::string> sets_of(const Row& r) {
  return {"sim.lem.injection.flight_path_deg=" + std::to_string(r.alpha_co_deg),
          "lem.backup_gn.alpha_1_deg=" + std::to_string(r.alpha_1_deg)};
}
std::string row_name(const Row& r) { return "aco" + std::to_string(r.alpha_co_deg) + "_a1" + tag(r.alpha_1_deg); }
std::string id_alpha_co(const Row& r, const char* q) { return "table9_1.aco" + std::to_string(r.alpha_co_deg) + "." + q; }
std::string id_row(const Row& r, const char* q) { return "table9_1." + row_name(r) + "." + q; }

// ---- the conic (reference 2), from the injection state alone ----
using V3 = std::array<double, 3>;
V3 add(V3 a, V3 b, double k = 1.0) { return {a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]}; }
V3 mul(V3 a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 unit(V3 a) { return mul(a, 1.0 / norm(a)); }
double deg(double rad) { return rad * 180.0 / kPi; }
double signed_angle(V3 a, V3 b, V3 n) { return std::atan2(dot(cross(a, b), n), dot(a, b)); }

struct Elements {
  double a, e, r_peri, r_apo;
  V3 e_vec;
};
Elements elements(V3 r, V3 v) {
  const double rm = norm(r), v2 = dot(v, v);
  Elements el{};
  el.a = 1.0 / (2.0 / rm - v2 / kMu);  // vis-viva
  el.e_vec = mul(add(mul(r, v2 - kMu / rm), v, -dot(r, v)), 1.0 / kMu);
  el.e = norm(el.e_vec);
  el.r_peri = el.a * (1.0 - el.e);
  el.r_apo = el.a * (1.0 + el.e);
  return el;
}
double eccentric_anomaly(V3 r, V3 v, const Elements& el) {
  return std::atan2(dot(r, v) / std::sqrt(kMu * el.a), 1.0 - norm(r) / el.a);
}
// Kepler's equation by Newton, then f and g.
void propagate(V3 r0, V3 v0, double dt, V3& r1, V3& v1) {
  const Elements el = elements(r0, v0);
  const double n = std::sqrt(kMu / (el.a * el.a * el.a)), e0 = eccentric_anomaly(r0, v0, el);
  const double m = e0 - el.e * std::sin(e0) + n * dt;
  double big_e = m;
  for (int i = 0; i < 60; ++i) big_e -= (big_e - el.e * std::sin(big_e) - m) / (1.0 - el.e * std::cos(big_e));
  const double de = big_e - e0, r0m = norm(r0);
  const double f = 1.0 - el.a / r0m * (1.0 - std::cos(de)), g = dt - (de - std::sin(de)) / n;
  r1 = add(mul(r0, f), v0, g);
  const double r1m = norm(r1);
  const double fd = -std::sqrt(kMu * el.a) / (r1m * r0m) * std::sin(de), gd = 1.0 - el.a / r1m * (1.0 - std::cos(de));
  v1 = add(mul(r0, fd), v0, gd);
}

struct ConicRow {
  double h_p1_nm, h_a1_nm, phi_1_deg, h_dv1_nm, h_p2_nm, h_a2_nm, phi_a2_deg, t_apolune_s;
};
// Injection at +x moving toward +y (any placement serves: the columns are relative).
ConicRow conic_row(double v_co_fps, double alpha_co_deg, double t_s, double alpha_1_deg) {
  const double g = alpha_co_deg * kPi / 180.0, b = alpha_1_deg * kPi / 180.0;
  const V3 r0{kR + kHco_ft * kFt, 0.0, 0.0}, v0{v_co_fps * kFt * std::sin(g), v_co_fps * kFt * std::cos(g), 0.0};
  const Elements e1 = elements(r0, v0);
  ConicRow c{};
  c.h_p1_nm = (e1.r_peri - kR) / kNm;
  c.h_a1_nm = (e1.r_apo - kR) / kNm;
  const double e0 = eccentric_anomaly(r0, v0, e1);
  c.t_apolune_s = (kPi - (e0 - e1.e * std::sin(e0))) / std::sqrt(kMu / (e1.a * e1.a * e1.a));
  V3 r1, v1;
  propagate(r0, v0, t_s, r1, v1);
  const V3 n = unit(cross(r0, v0)), up = unit(r1), fwd = cross(n, up);
  double phi = signed_angle(r0, r1, n);
  if (phi < 0) phi += 2 * kPi;
  c.phi_1_deg = deg(phi);
  c.h_dv1_nm = (norm(r1) - kR) / kNm;
  const V3 v2 = add(v1, add(mul(fwd, std::cos(b)), up, std::sin(b)), kDv1_fps * kFt);  // the impulse at t
  const Elements e2 = elements(r1, v2);
  c.h_p2_nm = (e2.r_peri - kR) / kNm;
  c.h_a2_nm = (e2.r_apo - kR) / kNm;
  c.phi_a2_deg = deg(signed_angle(r1, mul(e2.e_vec, -1.0), unit(cross(r1, v2))));
  return c;
}

// The injection orbit's apolune time and altitude for another mu (the same closed forms): how far
// the profile's 0.5 nm fit to Table 9.1 (DESIGN.md) lets the apolune time move.
void apolune_for_mu(double mu, double v_co_fps, double alpha_co_deg, double& t_s, double& h_a_nm) {
  const double r = kR + kHco_ft * kFt, v = v_co_fps * kFt, g = alpha_co_deg * kPi / 180.0;
  const double a = 1.0 / (2.0 / r - v * v / mu), h = r * v * std::cos(g), e = std::sqrt(1.0 - h * h / (mu * a));
  const double big_e = std::atan2(r * v * std::sin(g) / std::sqrt(mu * a), 1.0 - r / a);
  t_s = (kPi - (big_e - e * std::sin(big_e))) / std::sqrt(mu / (a * a * a));
  h_a_nm = (a * (1.0 + e) - kR) / kNm;
}
double apolune_time_per_fit_s(double v_co_fps) {
  double t_hi, h_hi, t_lo, h_lo;
  apolune_for_mu(kMu * 1.0001, v_co_fps, 8.0, t_hi, h_hi);
  apolune_for_mu(kMu * 0.9999, v_co_fps, 8.0, t_lo, h_lo);
  return std::abs((t_hi - t_lo) / (h_hi - h_lo)) * 0.5;
}

// The angle difference modulo 360, in (-180, 180].
double angle_diff_deg(double a, double b) { return std::remainder(a - b, 360.0); }

nlohmann::ordered_json fly(const std::string& file, std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

double num(const nlohmann::ordered_json& j, const char* key) {
  EXPECT_TRUE(j.contains(key)) << key;
  return j.contains(key) ? j[key].get<double>() : std::nan("");
}

// One row flown: the conic reference always, R-446's cells for Table 9.1.
void fly_row(const Row& row) {
  const nlohmann::ordered_json s = fly(file_of(row), sets_of(row));
  ASSERT_TRUE(s.contains("lem_emergency_launch")) << s.dump(2);
  const auto& e = s["lem_emergency_launch"];
  ASSERT_TRUE(e["dv1_applied"].get<bool>()) << e.dump(2);
  EXPECT_EQ(s["end_reason"], "duration");
  const double h_p1 = num(e, "H_P1_nm"), h_a1 = num(e, "H_A1_nm"), phi_1 = num(e, "phi_1_deg"), h_dv1 = num(e, "H_dV1_nm");
  const double alpha_1 = num(e, "alpha_1_deg"), h_p2 = num(e, "H_P2_nm"), h_a2 = num(e, "H_A2_nm"), phi_a2 = num(e, "phi_A2_deg");
  const ConicRow c = conic_row(row.v_co_fps, row.alpha_co_deg, row.t_s, row.alpha_1_deg);
  std::printf("Table %s V_co %d alpha_co %d alpha_1 %+d | ours: H_P1 %.2f H_A1 %.2f phi_1 %.2f H_dV1 %.2f alpha_1 %+.3f "
              "H_P2 %.2f H_A2 %.2f phi_A2 %+.2f | conic: %.2f %.2f %.2f %.2f - %.2f %.2f %+.2f\n",
              row.table, row.v_co_fps, row.alpha_co_deg, row.alpha_1_deg, h_p1, h_a1, phi_1, h_dv1, alpha_1, h_p2, h_a2,
              phi_a2, c.h_p1_nm, c.h_a1_nm, c.phi_1_deg, c.h_dv1_nm, c.h_p2_nm, c.h_a2_nm, c.phi_a2_deg);
  if (std::string(row.table) == "9.1")
    std::printf("  R-446: H_P1 %s H_A1 %s phi_1 %s H_dV1 %s alpha_1 %+d H_P2 %s H_A2 %s phi_A2 %s\n", row.h_p1, row.h_a1,
                row.phi_1, row.h_dv1, row.alpha_1_deg, row.h_p2, row.h_a2, row.phi_a2);

  // The injection as configured (H_co, V_co, alpha_co): the truth starts there.
  EXPECT_NEAR(num(e, "H_co_ft"), kHco_ft, 1e-3);
  EXPECT_NEAR(num(e, "V_co_fps"), row.v_co_fps, 1e-6);
  EXPECT_NEAR(num(e, "alpha_co_deg"), row.alpha_co_deg, 1e-9);
  // Reference 2, the conic. The injection orbit is the same state's: 1e-3 nm (2 m) is rounding.
  EXPECT_NEAR(h_p1, c.h_p1_nm, 1e-3);
  EXPECT_NEAR(h_a1, c.h_a1_nm, 1e-3);
  // At t the LEM is half a burn (5.25 s) into Delta V_1: a t^2 / 2 = 79 m along the thrust beyond
  // the coast's conic (0.04 nm; 0.0024 deg of arc, its alpha_1 = 5 deg vertical part 7 m).
  EXPECT_NEAR(phi_1, c.phi_1_deg, 0.005);
  EXPECT_NEAR(h_dv1, c.h_dv1_nm, 0.01);
  // The back-up's burn: 200 fps sensed (the cut-off timed inside its frame), alpha_1 as commanded
  // (the thrust follows the turning local horizontal, the burn centred on t).
  EXPECT_NEAR(num(e, "dv1_sensed_fps"), kDv1_fps, 0.01);
  EXPECT_NEAR(alpha_1, row.alpha_1_deg, 0.05);
  EXPECT_NEAR(num(e, "dv1_out_of_plane_deg"), 0.0, 1e-6);
  // The finite burn against the impulse at t: centred, they differ to second order in its arc
  // (10.5 s, 0.5 deg of orbit); our prototype's RK4 burn put it at 0.01 nm and 0.05 deg at these
  // rows, so the bounds are 0.05 nm and 0.5 deg.
  EXPECT_NEAR(h_p2, c.h_p2_nm, 0.05);
  EXPECT_NEAR(h_a2, c.h_a2_nm, 0.05);
  EXPECT_NEAR(angle_diff_deg(phi_a2, c.phi_a2_deg), 0.0, 0.5);

  // R-446 9.2.2: t "is equal to the time between injection and apolune for the alpha_co = 8
  // degrees case" (both tables; Table 9.2's t is among the conditions our copy keeps). The truth's
  // injection orbit gives that time; the bound is what our profile can say: t printed to 1 s
  // (0.5 s), plus the apolune time's change when mu moves the apolune by the profile's 0.5 nm fit
  // (from the conic: dt_A / dH_A1 along mu, about 10 s per nm).
  if (row.alpha_co_deg == 8) {
    const double t_apo = num(e, "t_injection_to_apolune_1_s"), bound = 0.5 + apolune_time_per_fit_s(row.v_co_fps);
    EXPECT_NEAR(t_apo, c.t_apolune_s, 1e-3);
    std::printf("  t = %.0f s against the injection-to-apolune time %.2f s (bound %.2f s)\n", row.t_s, t_apo, bound);
    r446::check(std::string(row.table) == "9.1" ? "table9_1.t_equals_apolune_time_aco8_s" : "table9_2.t_equals_apolune_time_aco8_s",
                t_apo, row.t_s, bound);
  }

  if (std::string(row.table) != "9.1") return;
  // Reference 1, R-446 Table 9.1. The per-alpha_co cells from the alpha_1 = -5 (or the only) row:
  // the two rows share the injection and the coast up to ignition.
  if (row.alpha_1_deg <= 0) {
    r446::check(id_alpha_co(row, "h_p1_nm"), h_p1, value(row.h_p1), altitude_tolerance_nm(row.h_p1));
    r446::check(id_alpha_co(row, "h_a1_nm"), h_a1, value(row.h_a1), altitude_tolerance_nm(row.h_a1));
    r446::check(id_alpha_co(row, "phi_1_deg"), phi_1, value(row.phi_1), kAngleTolerance_deg);
    r446::check(id_alpha_co(row, "h_dv1_nm"), h_dv1, value(row.h_dv1), altitude_tolerance_nm(row.h_dv1));
  }
  r446::check(id_row(row, "alpha_1_deg"), alpha_1, row.alpha_1_deg, kAlpha1Tolerance_deg);
  r446::check(id_row(row, "h_p2_nm"), h_p2, value(row.h_p2), altitude_tolerance_nm(row.h_p2));
  r446::check(id_row(row, "h_a2_nm"), h_a2, value(row.h_a2), altitude_tolerance_nm(row.h_a2));
  // Modulo 360: ours is brought to within 180 deg of R-446's before the check.
  const double r446_phi_a2 = value(row.phi_a2);
  r446::check(id_row(row, "phi_a2_deg"), r446_phi_a2 + angle_diff_deg(phi_a2, r446_phi_a2), r446_phi_a2, kAngleTolerance_deg);

}

class EmergencyLaunchTable9_1 : public ::testing::TestWithParam<Row> {};
TEST_P(EmergencyLaunchTable9_1, Row) { fly_row(GetParam()); }
INSTANTIATE_TEST_SUITE_P(R446, EmergencyLaunchTable9_1, ::testing::ValuesIn(kTable9_1),
                         [](const ::testing::TestParamInfo<Row>& i) { return row_name(i.param); });

// Table 9.2's conditions: the conic reference only (R-446's rows are withheld), ours printed.
class EmergencyLaunchTable9_2 : public ::testing::TestWithParam<Row> {};
TEST_P(EmergencyLaunchTable9_2, Row) { fly_row(GetParam()); }
INSTANTIATE_TEST_SUITE_P(R446, EmergencyLaunchTable9_2, ::testing::ValuesIn(table9_2_rows()),
                         [](const ::testing::TestParamInfo<Row>& i) { return row_name(i.param); });

// R-446's own arithmetic, from its printed numbers alone: the injection at alpha_co = 0 is its
// perilune (H_P1 = H_co = 50,000 ft = 8.23 nm, printed 8.2); at alpha_co = 8 Delta V_1 comes at
// the apolune (t is the apolune time, so H_dV1 = H_A1), and a horizontal impulse there leaves it
// the apolune (H_A2 = H_dV1, phi_A2 = 0); each alpha_co's two alpha_1 rows share the injection.
TEST(EmergencyLaunchTable9_1, R446SelfConsistency) {
  EXPECT_NEAR(value(kTable9_1[15].h_p1), kHco_ft * kFt / kNm, 0.05);
  EXPECT_EQ(value(kTable9_1[0].h_dv1), value(kTable9_1[0].h_a1));
  EXPECT_EQ(value(kTable9_1[0].h_a2), value(kTable9_1[0].h_dv1));
  EXPECT_EQ(value(kTable9_1[0].phi_a2), 0.0);
  for (std::size_t i = 1; i + 1 < std::size(kTable9_1); i += 2) {
    const Row &a = kTable9_1[i], &b = kTable9_1[i + 1];
    EXPECT_EQ(a.alpha_co_deg, b.alpha_co_deg);
    EXPECT_EQ(std::string(a.h_p1) + a.h_a1 + a.phi_1 + a.h_dv1, std::string(b.h_p1) + b.h_a1 + b.phi_1 + b.h_dv1);
  }
  // H_dV1 <= H_A1 everywhere (t is at or before each orbit's apolune: the apolune time falls with
  // alpha_co from 3337 s at 0 deg to 1868 s at 8 deg on the conic): 0 deg, 16 against 21.
  for (const Row& r : kTable9_1) EXPECT_LE(value(r.h_dv1), value(r.h_a1)) << r.alpha_co_deg;
}

// The back-up G&N's configuration is checked at load, naming the key.
void expect_refused(const std::vector<std::string>& sets, const std::string& key, const std::string& reason) {
  try {
    bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/emergency_launch_5500.yaml", sets);
    ADD_FAILURE() << "accepted: " << sets.front();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(BackupGn, BadConfigurationNamesTheKey) {
  expect_refused({"lem.backup_gn.alpha_1_deg=95"}, "lem.backup_gn.alpha_1_deg", "must be within (-90, 90)");
  expect_refused({"lem.backup_gn.dv1_fps=0"}, "lem.backup_gn.dv1_fps", "must be within (0, 2000]");
  expect_refused({"lem.backup_gn.pointing_sigma_deg=-1"}, "lem.backup_gn.pointing_sigma_deg", "must be within 0 .. 30");
  expect_refused({"lem.backup_gn.ignition_lead_s=2000"}, "lem.backup_gn.ignition_lead_s", "must be less than t_dv1_s");
  expect_refused({"lem.backup_gn.attitude_lead_s=-5"}, "lem.backup_gn.attitude_lead_s", "must not be negative");
  expect_refused({"lem.backup_gn.t_dv1_s=5000"}, "", "beyond duration_s");
  expect_refused({"sim.lem.initial=on_surface"}, "", "sim.lem must start in flight");
  expect_refused({"lem.lgc.enabled=true", "lem.lgc.programs=[]", "lem.lgc.bus.publish_effectors=true",
                  "lem.lgc.bus.require_imu=false", "lem.lgc.bus.require_cdu=false"},
                 "lem.backup_gn", "the primary G&N failed");
  expect_refused({"sim.lem.injection.flight_path_deg=90"}, "sim.lem.injection.flight_path_deg", "must be within (-90, 90)");
  expect_refused({"sim.lem.injection.speed_fps=-1"}, "sim.lem.injection.speed_fps", "must be positive");
  expect_refused({"sim.lem.injection.altitude_ft=-10"}, "sim.lem.injection.altitude_ft", "injection at or below the lunar surface");
}

// Determinism: the seeded attitude error is the scenario seed's; the same seed gives the same
// summary, another seed another alpha_1.
TEST(BackupGn, SeededPointingErrorIsDeterministic) {
  const std::vector<std::string> sets = {"lem.backup_gn.pointing_sigma_deg=1.0", "sim.lem.thrust_termination_sigma_fps=0.5"};
  const auto a = fly("emergency_launch_5500.yaml", sets);
  const auto b = fly("emergency_launch_5500.yaml", sets);
  auto c_sets = sets;
  c_sets.push_back("seed=2");
  const auto c = fly("emergency_launch_5500.yaml", c_sets);
  EXPECT_EQ(a.dump(), b.dump());
  const double a1 = a["lem_emergency_launch"]["alpha_1_deg"].get<double>(), c1 = c["lem_emergency_launch"]["alpha_1_deg"].get<double>();
  std::printf("alpha_1 with a 1 deg sigma: seed 1 %+.4f deg, seed 2 %+.4f deg (commanded -5)\n", a1, c1);
  EXPECT_NE(a1, c1);
  EXPECT_GT(std::abs(a["lem_emergency_launch"]["dv1_out_of_plane_deg"].get<double>()), 1e-6);
}

}  // namespace
