#pragma once
// The CSM-retrieval acceptance tests' own truths (R-446 9.3.2 Fig. 9.9, 9.3.3.1 Fig. 9.11): a
// two-body RK4 of Delta V1's coast from the truths 1 s after the SPS cutoff (the closest approach,
// its relative speed, the LEM's altitude), the conic of a truth state, the central angle about an
// orbit normal, the summary's accessors and the bad-input check. Independent of the bench's arithmetic.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/core/config.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace retrieval_truths {

using Json = nlohmann::ordered_json;
using V3 = std::array<double, 3>;
using V6 = std::array<double, 6>;
constexpr double kMu = 4.904e12;       // profile r446 (DESIGN.md), typed here
constexpr double kRadius = 1741.6e3;   // profile r446's datum for altitudes
constexpr double kNm = 1852.0, kFt = 0.3048, kPi = 3.14159265358979323846;

inline double num(const Json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) {
    ADD_FAILURE() << "summary lacks " << key << ": " << j.dump();
    return NAN;
  }
  return j[key].get<double>();
}
inline V3 vec(const Json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) {
    ADD_FAILURE() << "summary lacks " << key << ": " << j.dump();
    return {NAN, NAN, NAN};
  }
  return {j[key][0].get<double>(), j[key][1].get<double>(), j[key][2].get<double>()};
}

inline double norm(const V3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// Two-body RK4 (the test's own integrator).
inline V6 deriv(const V6& s) {
  const double r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]), k = -kMu / (r * r * r);
  return {s[3], s[4], s[5], k * s[0], k * s[1], k * s[2]};
}
inline V6 rk4(const V6& s, double h) {
  auto add = [](const V6& a, const V6& b, double c) {
    V6 o;
    for (std::size_t i = 0; i < 6; ++i) o[i] = a[i] + c * b[i];
    return o;
  };
  const V6 k1 = deriv(s), k2 = deriv(add(s, k1, h / 2)), k3 = deriv(add(s, k2, h / 2)), k4 = deriv(add(s, k3, h));
  V6 o;
  for (std::size_t i = 0; i < 6; ++i) o[i] = s[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return o;
}
inline V3 pos(const V6& s) { return {s[0], s[1], s[2]}; }
inline V3 vel(const V6& s) { return {s[3], s[4], s[5]}; }

// The conic of (r, v): apolune and perilune altitudes above kRadius, nm.
inline void apsides_nm(const V3& r, const V3& v, double& ha, double& hp) {
  const double a = 1.0 / (2.0 / norm(r) - dot(v, v) / kMu);
  const double h = norm(cross(r, v)), e = std::sqrt(std::max(0.0, 1.0 - h * h / (kMu * a)));
  ha = (a * (1 + e) - kRadius) / kNm;
  hp = (a * (1 - e) - kRadius) / kNm;
}

// Delta V1's coast by the test's own RK4 from the truths 1 s after the cutoff: the closest
// approach with no later correction, its time, the relative speed and the LEM's altitude there.
struct Coast {
  double t_s = 0, miss_nm = 1e30, rel_speed_fps = 0, lem_alt_nm = 0, max_range_nm = 0;
  V3 r_csm{};
};
inline Coast coast(const Json& burn, double t_end_s) {
  const V3 rc = vec(burn, "r_csm_after_mci_m"), vc = vec(burn, "v_csm_after_mci_mps");
  const V3 rl = vec(burn, "r_lem_after_mci_m"), vl = vec(burn, "v_lem_after_mci_mps");
  V6 c{rc[0], rc[1], rc[2], vc[0], vc[1], vc[2]}, l{rl[0], rl[1], rl[2], vl[0], vl[1], vl[2]};
  Coast out;
  const double h = 0.5;
  for (double t = num(burn, "t_after_s"); t < t_end_s; t += h) {
    const double d = norm(sub(pos(l), pos(c))) / kNm;
    out.max_range_nm = std::max(out.max_range_nm, d);
    if (d < out.miss_nm) {
      out.miss_nm = d;
      out.t_s = t;
      out.rel_speed_fps = norm(sub(vel(l), vel(c))) / kFt;
      out.lem_alt_nm = (norm(pos(l)) - kRadius) / kNm;
      out.r_csm = pos(c);
    }
    c = rk4(c, h);
    l = rk4(l, h);
  }
  return out;
}

// The central angle from a to b about the normal n (the CSM's direction of motion), deg in [0, 360).
inline double central_angle_deg(const V3& a, const V3& b, const V3& n) {
  double ang = std::atan2(dot(cross(a, b), n) / norm(n), dot(a, b)) * 180.0 / kPi;
  if (ang < 0) ang += 360.0;
  return ang;
}

// One flight of a retrieval scenario (`sets` as --set), its summary.
inline Json fly_file(const std::string& file, const std::vector<std::string>& sets = {}) {
  bench::Scenario sc = bench::load_scenario(file, sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

// Bad input: loading `file` with `sets` must be refused with a message containing `reason`.
inline void expect_load_refused(const std::string& file, const std::vector<std::string>& sets, const std::string& reason) {
  try {
    (void)bench::load_scenario(file, sets);
    ADD_FAILURE() << sets[0] << " was accepted";
  } catch (const cfg::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(reason), std::string::npos) << m;
  }
}

}  // namespace retrieval_truths
