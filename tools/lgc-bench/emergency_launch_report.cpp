#include "tools/lgc-bench/emergency_launch_report.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {

namespace {

using Eigen::Vector3d;
using sim::units::m_to_ft;

Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
double m_to_nm(double m) { return m / sim::units::kNmToM; }
double deg(double rad) { return rad * 180.0 / 3.14159265358979323846; }

// The two-body conic of (r, v): perilune and apolune radii, the unit vector to the perilune, the
// orbit normal, and (elliptic) the time from this state to the next apolune.
struct Conic {
  double r_peri_m = 0.0, r_apo_m = 0.0, t_to_apolune_s = 0.0;
  Vector3d peri_dir, normal;
};
Conic conic(const Vector3d& r, const Vector3d& v, double mu) {
  Conic c;
  const double rm = r.norm(), v2 = v.squaredNorm();
  const double a = 1.0 / (2.0 / rm - v2 / mu);
  const Vector3d e = ((v2 - mu / rm) * r - r.dot(v) * v) / mu;
  const double em = e.norm();
  c.r_peri_m = a * (1.0 - em);
  c.r_apo_m = a * (1.0 + em);
  c.peri_dir = e / em;
  c.normal = r.cross(v).normalized();
  if (em < 1.0) {
    // Kepler: M = E - e sin E; the apolune is M = pi.
    const double big_e = std::atan2(r.dot(v) / std::sqrt(mu * a), 1.0 - rm / a);
    const double mean = big_e - em * std::sin(big_e);
    c.t_to_apolune_s = (3.14159265358979323846 - mean) / std::sqrt(mu / (a * a * a));
  }
  return c;
}

// The central angle from a to b about the normal n, in the sense of the motion, in (-pi, pi].
double central_angle(const Vector3d& a, const Vector3d& b, const Vector3d& n) {
  return std::atan2(a.cross(b).dot(n), a.dot(b));
}

}  // namespace

EmergencyLaunchReport::State EmergencyLaunchReport::state_of(const lgcb::truth_state_t& m) {
  State s;
  s.t_s = sim::to_seconds(m.t_ns);
  for (std::size_t i = 0; i < 3; ++i) {
    s.r_m[i] = m.r_mci_m[i];
    s.v_mps[i] = m.v_mci_mps[i];
    s.dv_sensed_mps[i] = m.dv_sensed_mci_mps[i];
  }
  s.mass_kg = m.mass_kg;
  return s;
}

void EmergencyLaunchReport::on_lem(const lgcb::truth_state_t& m) {
  if (!judge_.enabled || m.phase != 1) return;
  const State s = state_of(m);
  if (!injection_) injection_ = s;
  // R-446's Delta V_1 point: the position at t (between two frames: the chord, 1e-5 m over 10 ms).
  if (!at_t_ && s.t_s >= judge_.t_dv1_s) {
    State p = previous_.value_or(s);
    const double span = s.t_s - p.t_s, w = span > 0.0 ? (judge_.t_dv1_s - p.t_s) / span : 1.0;
    for (std::size_t i = 0; i < 3; ++i) {
      p.r_m[i] += w * (s.r_m[i] - p.r_m[i]);
      p.v_mps[i] += w * (s.v_mps[i] - p.v_mps[i]);
    }
    p.t_s = judge_.t_dv1_s;
    at_t_ = p;
  }
  // The burn: from the last frame before the engine is seen on to the first after it is off.
  const bool on = m.ascent_engine_on || m.thrust_n > 0.0;
  if (on && !burning_ && !after_burn_) {
    burning_ = true;
    before_burn_ = previous_.value_or(s);
  } else if (!on && burning_) {
    burning_ = false;
    after_burn_ = s;
  }
  previous_ = s;
}

nlohmann::ordered_json EmergencyLaunchReport::json() const {
  nlohmann::ordered_json j;
  const double mu = moon_.mu_m3ps2, R = moon_.radius_m;
  const Vector3d r0 = vec(injection_->r_m), v0 = vec(injection_->v_mps);
  const Conic c1 = conic(r0, v0, mu);
  j["t_dv1_s"] = judge_.t_dv1_s;
  // The injection (R-446's H_co, V_co, alpha_co) as the truth has it.
  j["H_co_ft"] = m_to_ft(r0.norm() - R);
  j["V_co_fps"] = m_to_ft(v0.norm());
  j["alpha_co_deg"] = deg(std::asin(r0.normalized().dot(v0.normalized())));
  j["H_P1_nm"] = m_to_nm(c1.r_peri_m - R);
  j["H_A1_nm"] = m_to_nm(c1.r_apo_m - R);
  // R-446 9.2.2: "the time after injection at which Delta V_1 is applied ... is equal to the time
  // between injection and apolune for the alpha_co = 8 degrees case": this orbit's, for comparison.
  j["t_injection_to_apolune_1_s"] = c1.t_to_apolune_s;
  if (!at_t_) {
    j["dv1_applied"] = false;
    return j;
  }
  const Vector3d r1 = vec(at_t_->r_m);
  double phi_1 = central_angle(r0, r1, c1.normal);
  if (phi_1 < 0.0) phi_1 += 2.0 * 3.14159265358979323846;
  j["phi_1_deg"] = deg(phi_1);
  j["H_dV1_nm"] = m_to_nm(r1.norm() - R);
  if (!before_burn_ || !after_burn_) {
    j["dv1_applied"] = false;
    return j;
  }
  j["dv1_applied"] = true;
  // The sensed Delta V_1 (no other thrust between the two states) and its direction against R-446's
  // local horizontal at the Delta V_1 point: alpha_1 in the orbital plane, and out of it.
  const Vector3d dv = vec(after_burn_->dv_sensed_mps) - vec(before_burn_->dv_sensed_mps);
  const Vector3d up = r1.normalized(), forward = c1.normal.cross(up);
  j["alpha_1_deg"] = deg(std::atan2(dv.dot(up), dv.dot(forward)));
  j["dv1_out_of_plane_deg"] = deg(std::asin(dv.normalized().dot(c1.normal)));
  j["dv1_sensed_fps"] = m_to_ft(dv.norm());
  const Vector3d r2 = vec(after_burn_->r_m), v2 = vec(after_burn_->v_mps);
  const Conic c2 = conic(r2, v2, mu);
  j["H_P2_nm"] = m_to_nm(c2.r_peri_m - R);
  j["H_A2_nm"] = m_to_nm(c2.r_apo_m - R);
  // The new apolune is opposite the perilune; its angle from the Delta V_1 point, positive ahead.
  j["phi_A2_deg"] = deg(central_angle(r1, -c2.peri_dir, c2.normal));
  // The burn as the truth's frames saw it (to a frame): the states bracketing it.
  j["burn_frames_from_s"] = before_burn_->t_s;
  j["burn_frames_to_s"] = after_burn_->t_s;
  j["propellant_used_lb"] = sim::units::kg_to_lb(before_burn_->mass_kg - after_burn_->mass_kg);
  return j;
}

}  // namespace bench
