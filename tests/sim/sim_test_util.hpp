#pragma once
// Helpers shared by the truth-simulation tests: configs with one vehicle, commands, vectors.
#include <array>
#include <cmath>

#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/sim_config.hpp"
#include "sim/truth/truth_sim.hpp"
#include "sim/core/units.hpp"

namespace simtest {

struct V3 {
  double x, y, z;
};
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 r_of(const lgcb::truth_state_t& s) { return {s.r_mci_m[0], s.r_mci_m[1], s.r_mci_m[2]}; }
inline V3 v_of(const lgcb::truth_state_t& s) {
  return {s.v_mci_mps[0], s.v_mci_mps[1], s.v_mci_mps[2]};
}
inline V3 dvs_of(const lgcb::truth_state_t& s) {
  return {s.dv_sensed_mci_mps[0], s.dv_sensed_mci_mps[1], s.dv_sensed_mci_mps[2]};
}

// Independent unit constants (not the library's): international foot, pound, standard gravity.
using sim::units::kFtToM;
using sim::units::kLbToKg;
inline constexpr double kG0 = 9.80665;
inline constexpr double kLbf = kLbToKg * kG0;

inline sim::SimConfig csm_only() {
  sim::SimConfig c;
  c.lem.enabled = false;
  c.csm.thrust_termination_sigma_fps = 0.0;
  return c;
}

// A LEM ascent stage alone, coasting in a 60,000 ft circular orbit, no cutoff dispersion.
inline sim::SimConfig lem_ascent_in_orbit() {
  sim::SimConfig c;
  c.csm.enabled = false;
  c.lem.initial = sim::LemInitial::orbit;
  c.lem.staged = true;
  c.lem.thrust_termination_sigma_fps = 0.0;
  return c;
}

inline lgcb::truth_state_t truth(const sim::TruthSim& s, sim::Vehicle v) {
  lgcb::truth_state_t t{};
  s.fill_truth(v, t);
  return t;
}

inline lgcb::effector_cmd_t idle_cmd(sim::time_ns t_ns = 0) {
  lgcb::effector_cmd_t c{};
  c.t_ns = t_ns;
  c.descent_throttle = 1.0;
  c.q_cmd_body_to_mci[0] = 1.0;
  return c;
}

}  // namespace simtest
