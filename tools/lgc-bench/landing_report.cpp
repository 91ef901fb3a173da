#include "tools/lgc-bench/landing_report.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "lgc/programs/landing_program.hpp"
#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {
namespace {

using Eigen::Vector3d;
using sim::units::kFtPerM;

// MCI -> Moon-fixed at t (the fixed frame equals MCI at t = 0; the Moon turns about +z).
Vector3d to_fixed(const Vector3d& r, double w_radps, double t_s) {
  const double a = -w_radps * t_s;
  return {std::cos(a) * r.x() - std::sin(a) * r.y(), std::sin(a) * r.x() + std::cos(a) * r.y(), r.z()};
}

}  // namespace

LandingReport::Sample LandingReport::sample(const lgcb::truth_state_t& m) const {
  const double t = sim::to_seconds(m.t_ns);
  const Vector3d r(m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]);
  const Vector3d v(m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]);
  const Vector3d w(0, 0, moon_.rotation_rate_radps);
  const Vector3d v_rel = v - w.cross(r);
  const Vector3d up = r.normalized();
  const double h_dot = v_rel.dot(up);
  Sample s;
  s.t_s = t - judge_.t_ignition_s;
  s.h_ft = (r.norm() - moon_.radius_m) * kFtPerM;
  const Vector3d f = to_fixed(r, moon_.rotation_rate_radps, t).normalized();
  const Vector3d i0(ignition_fixed_->data());
  s.range_nm = moon_.radius_m * std::atan2(f.cross(i0).norm(), f.dot(i0)) / sim::units::kNmToM;
  s.v_h_fps = (v_rel - h_dot * up).norm() * kFtPerM;
  const Vector3d site = Vector3d(judge_.site_fixed_m.data()).normalized();
  s.from_site_ft = moon_.radius_m * std::atan2(f.cross(site).norm(), f.dot(site)) * kFtPerM;
  s.h_dot_fps = h_dot * kFtPerM;
  s.thrust_lbf = m.thrust_n / sim::units::kLbfToN;
  s.weight_lb = m.mass_kg / sim::units::kLbToKg;
  return s;
}

void LandingReport::on_lem(const lgcb::truth_state_t& m) {
  if (!judge_.enabled) return;
  const double t = sim::to_seconds(m.t_ns);
  if (t + 1e-9 < judge_.t_ignition_s) return;
  if (!ignition_fixed_) {
    const Vector3d f = to_fixed(Vector3d(m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]), moon_.rotation_rate_radps, t);
    const Vector3d u = f.normalized();
    ignition_fixed_ = std::array<double, 3>{u.x(), u.y(), u.z()};
  }
  const Sample s = sample(m);
  // The timeline at exact times from TIG: linear between the two truth samples around each (TIG
  // need not fall on a frame boundary; a frame is 10 ms).
  while (s.t_s + 1e-9 >= next_sample_s_) {
    Sample row = s;
    if (last_ && s.t_s > last_->t_s && next_sample_s_ > last_->t_s) {
      const double f = (next_sample_s_ - last_->t_s) / (s.t_s - last_->t_s);
      const auto lerp = [f](double a, double b) { return a + f * (b - a); };
      row.t_s = next_sample_s_;
      row.h_ft = lerp(last_->h_ft, s.h_ft);
      row.range_nm = lerp(last_->range_nm, s.range_nm);
      row.v_h_fps = lerp(last_->v_h_fps, s.v_h_fps);
      row.h_dot_fps = lerp(last_->h_dot_fps, s.h_dot_fps);
      row.thrust_lbf = lerp(last_->thrust_lbf, s.thrust_lbf);
      row.weight_lb = lerp(last_->weight_lb, s.weight_lb);
      row.from_site_ft = lerp(last_->from_site_ft, s.from_site_ft);
    }
    timeline_.push_back(row);
    next_sample_s_ += judge_.every_s;
  }
  const Vector3d site(judge_.site_fixed_m.data());
  const Vector3d r(m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]);
  truth_h_site_ft_ = (r.norm() - site.norm()) * kFtPerM;
  const bool after_approach = last_phase_ >= static_cast<int>(lgc::programs::LandingPhase::vertical);
  if (!hover_ && after_approach && std::hypot(s.v_h_fps, s.h_dot_fps) < judge_.hover_speed_fps) hover_ = s;
  last_ = s;
}

void LandingReport::on_downlink(const lgcb::lgc_downlink_t& d) {
  if (!judge_.enabled) return;
  int phase = -1;
  for (int i = 0; i < d.n_values; ++i) {
    if (d.names[i] == "WCHPHASE") phase = static_cast<int>(std::lround(d.values[i]));
    if (d.names[i] == "RGU.x") rgu_x_ft_ = d.values[i];
  }
  if (phase >= 0 && phase != last_phase_) {
    phases_.emplace_back(phase, sim::to_seconds(d.t_ns));
    if (phase == static_cast<int>(lgc::programs::LandingPhase::vertical) && !low_gate_seen_) {
      low_gate_seen_ = true;
      low_gate_h_error_ft_ = rgu_x_ft_ - truth_h_site_ft_;
    }
    last_phase_ = phase;
  }
  if (sim::to_seconds(d.t_ns) >= judge_.t_ignition_s) {
    duty_sum_ += d.duty_average;
    duty_max_ = std::max(duty_max_, d.duty_average);
    ++duty_n_;
  }
}

nlohmann::ordered_json LandingReport::json() const {
  nlohmann::ordered_json j;
  j["t_ignition_s"] = judge_.t_ignition_s;
  const auto row = [](const Sample& s) {
    return nlohmann::ordered_json{{"t_from_ignition_s", s.t_s}, {"altitude_ft", s.h_ft},   {"range_nm", s.range_nm},
                                  {"v_horizontal_fps", s.v_h_fps}, {"h_dot_fps", s.h_dot_fps}, {"thrust_lbf", s.thrust_lbf},
                                  {"weight_lb", s.weight_lb}, {"from_site_ft", s.from_site_ft}};
  };
  nlohmann::ordered_json ph = nlohmann::ordered_json::array();
  for (const auto& [p, t] : phases_)
    ph.push_back({{"phase", lgc::programs::landing_phase_name(static_cast<lgc::programs::LandingPhase>(p))},
                  {"t_from_ignition_s", t - judge_.t_ignition_s}});
  j["lgc_phases"] = ph;
  if (hover_) j["hover_reached"] = row(*hover_);
  if (low_gate_seen_) j["low_gate_altitude_error_ft"] = low_gate_h_error_ft_;
  if (last_) j["last"] = row(*last_);
  j["lgc_duty_mean"] = duty_n_ ? duty_sum_ / duty_n_ : 0.0;
  j["lgc_duty_max"] = duty_max_;
  nlohmann::ordered_json tl = nlohmann::ordered_json::array();
  for (const Sample& s : timeline_) tl.push_back(row(s));
  j["timeline"] = tl;
  return j;
}

}  // namespace bench
