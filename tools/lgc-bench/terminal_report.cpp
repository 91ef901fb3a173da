#include "tools/lgc-bench/terminal_report.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"

namespace bench {

using sim::units::m_to_ft;

namespace {
constexpr double kStartRangeM = 5.0 * sim::units::kNmToM;  // R-446 7.6.1: the phase starts at 5 nm
constexpr double kDockRangeM = 500.0 * sim::units::kFtToM;  // ... and ends at 500 ft

void copy(const lgcb::truth_state_t& m, double r[3], double v[3]) {
  for (int i = 0; i < 3; ++i) {
    r[i] = m.r_mci_m[i];
    v[i] = m.v_mci_mps[i];
  }
}

// The first downlink value of that name, or `fallback`.
double value(const lgcb::lgc_downlink_t& d, const char* name, double fallback = 0) {
  for (int i = 0; i < d.n_values; ++i)
    if (d.names[static_cast<std::size_t>(i)] == name) return d.values[static_cast<std::size_t>(i)];
  return fallback;
}
}  // namespace

void TerminalReport::on_lem(const lgcb::truth_state_t& m) {
  lem_.t_ns = m.t_ns;
  copy(m, lem_.r, lem_.v);
  if (csm_.t_ns == lem_.t_ns) on_pair();
}

void TerminalReport::on_csm(const lgcb::truth_state_t& m) {
  csm_.t_ns = m.t_ns;
  copy(m, csm_.r, csm_.v);
  if (csm_.t_ns == lem_.t_ns) on_pair();
}

void TerminalReport::on_pair() {
  double d[3], w[3];
  for (int i = 0; i < 3; ++i) {
    d[i] = csm_.r[i] - lem_.r[i];
    w[i] = csm_.v[i] - lem_.v[i];
  }
  const double range = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double rdot = (d[0] * w[0] + d[1] * w[1] + d[2] * w[2]) / range;
  const double t = sim::to_seconds(lem_.t_ns);
  range_now_ft_ = m_to_ft(range);
  rdot_now_fps_ = m_to_ft(rdot);
  past_[n_past_++ % kPast] = {t, range_now_ft_, rdot_now_fps_};
  if (range_prev_m_ > 0) {
    // Crossings inward, interpolated inside the frame.
    auto crossing = [&](double level, double& t_x, double& rdot_x) {
      if (t_x >= 0 || !(range_prev_m_ > level && range <= level)) return;
      const double f = (range_prev_m_ - level) / (range_prev_m_ - range);
      t_x = t_prev_s_ + f * (t - t_prev_s_);
      rdot_x = m_to_ft(rdot_prev_mps_ + f * (rdot - rdot_prev_mps_));
    };
    crossing(kStartRangeM, t_start_range_s_, rdot_start_range_fps_);
    crossing(kDockRangeM, t_dock_range_s_, rdot_dock_range_fps_);
  }
  if (t_start_range_s_ >= 0 && (closest_ft_ < 0 || m_to_ft(range) < closest_ft_)) {
    closest_ft_ = m_to_ft(range);
    t_closest_s_ = t;
  }
  range_prev_m_ = range;
  rdot_prev_mps_ = rdot;
  t_prev_s_ = t;
}

const TerminalReport::RangeAt* TerminalReport::truth_at(double t_s) const {
  const RangeAt* best = nullptr;
  for (const RangeAt& p : past_)
    if (p.t_s >= 0 && (best == nullptr || std::fabs(p.t_s - t_s) < std::fabs(best->t_s - t_s))) best = &p;
  return best != nullptr && std::fabs(best->t_s - t_s) < 0.02 ? best : nullptr;
}

void TerminalReport::on_downlink(const lgcb::lgc_downlink_t& d) {
  if (std::none_of(d.names.begin(), d.names.end(), [](const std::string& n) { return n == "TRMFLAG"; })) return;
  seen_ = true;
  const int flag = static_cast<int>(value(d, "TRMFLAG"));
  if (!(flag & 1)) return;  // not started
  if (t_phase_start_s_ < 0) {
    t_phase_start_s_ = value(d, "TRMTSTRT");
    mass_start_lb_ = value(d, "TRMMASS");
  }
  const int n = static_cast<int>(value(d, "TRMCNT"));
  while (static_cast<int>(periods_.size()) < n) periods_.emplace_back();
  if (n > 0) {
    ThrustPeriod& p = periods_.back();
    // TRMTIG may lie ahead when the period is counted (a thrust point found a cycle ahead, lit by a
    // Waitlist task): the truth is read once it has passed.
    if (!p.ignition_judged) {
      p.t_ignition_s = value(d, "TRMTIG");
      if (const RangeAt* a = truth_at(p.t_ignition_s)) {
        p.range_ignition_ft = a->range_ft;
        p.rdot_ignition_fps = a->rdot_fps;
        p.ignition_judged = true;
      }
    }
    p.t_call_s = value(d, "TRMTCALL", -1);
    p.t_cutoff_s = value(d, "TRMTCUT", -1);
    p.dv_fps = value(d, "TRMDV");
    p.thruster = static_cast<int>(value(d, "TRMKIND"));
    if (p.t_cutoff_s > 0 && !p.cutoff_judged)
      if (const RangeAt* a = truth_at(p.t_cutoff_s)) {
        p.range_cutoff_ft = a->range_ft;
        p.rdot_cutoff_fps = a->rdot_fps;
        p.cutoff_judged = true;
      }
  }
  if (const double cyc = value(d, "TWTCYC", -1); cyc >= 0) {
    twin_.seen = true;
    twin_.cycles = static_cast<int>(cyc);
    twin_.mismatches = static_cast<int>(value(d, "TWTMIS"));
    twin_.first_mismatch_s = value(d, "TWTMIST", -1);
    twin_.straddles = static_cast<int>(value(d, "TWTSTR"));
    twin_.stopped_s = value(d, "TWTSTOP", -1);
    twin_.worst_cutoff_s = value(d, "TWTCUT");
    twin_.worst_cutoff_ratio = value(d, "TWTCUTA");
  }
  if (!ended_) {
    duty_sum_ += d.duty_average;
    duty_max_ = std::max(duty_max_, d.duty_average);
    const double mct = value(d, "TRMMCT", 0);
    mct_sum_ += mct;
    mct_max_ = std::max(mct_max_, mct);
    ++duty_n_;
  }
  if ((flag & 8) && !ended_) {
    ended_ = true;
    t_end_s_ = sim::to_seconds(d.t_ns);
    range_end_ft_ = range_now_ft_;
    rdot_end_fps_ = rdot_now_fps_;
  }
}

nlohmann::ordered_json TerminalReport::json() const {
  nlohmann::ordered_json j;
  j["started"] = t_phase_start_s_ >= 0;
  j["t_start_s"] = t_phase_start_s_;
  j["mass_at_start_lb"] = mass_start_lb_;
  j["ended"] = ended_;
  j["t_end_s"] = t_end_s_;
  j["truth_range_at_end_ft"] = range_end_ft_;
  j["truth_range_rate_at_end_fps"] = rdot_end_fps_;
  j["truth_t_5nm_s"] = t_start_range_s_;
  j["truth_range_rate_at_5nm_fps"] = rdot_start_range_fps_;
  j["truth_t_500ft_s"] = t_dock_range_s_;
  j["truth_range_rate_at_500ft_fps"] = rdot_dock_range_fps_;
  j["truth_5nm_to_500ft_s"] = t_start_range_s_ >= 0 && t_dock_range_s_ >= 0 ? t_dock_range_s_ - t_start_range_s_ : -1.0;
  j["truth_closest_ft"] = closest_ft_;
  j["lgc_duty_mean_phase"] = duty_n_ ? duty_sum_ / duty_n_ : 0.0;
  j["lgc_duty_max_phase"] = duty_max_;
  j["guidance_cycle_mct_mean"] = duty_n_ ? mct_sum_ / duty_n_ : 0.0;
  j["guidance_cycle_mct_max"] = mct_max_;
  j["truth_t_closest_s"] = t_closest_s_;
  static const char* kNames[] = {"none", "rcs_2z", "rcs_4x", "ascent"};
  nlohmann::ordered_json p = nlohmann::ordered_json::array();
  double total = 0;
  for (const ThrustPeriod& t : periods_) {
    p.push_back({t.t_ignition_s, t.t_cutoff_s, kNames[std::clamp(t.thruster, 0, 3)], t.dv_fps, t.range_ignition_ft,
                 t.rdot_ignition_fps, t.range_cutoff_ft, t.rdot_cutoff_fps, t.t_call_s});
    total += t.dv_fps;
  }
  j["thrust_periods_columns"] = {"t_ignition_s", "t_cutoff_s", "thruster", "dv_sensed_fps", "truth_range_at_ignition_ft",
                                 "truth_range_rate_at_ignition_fps", "truth_range_at_cutoff_ft", "truth_range_rate_at_cutoff_fps",
                                 "t_thrust_point_s"};
  j["thrust_periods"] = p;
  j["total_dv_fps"] = total;
  if (twin_.seen) {  // lem.lgc.rendezvous.twin: the flight program against its double twin
    j["twin"] = {{"cycles", twin_.cycles},
                 {"mismatches", twin_.mismatches},
                 {"first_mismatch_t_s", twin_.first_mismatch_s},
                 {"straddles", twin_.straddles},
                 {"stopped_t_s", twin_.stopped_s},
                 {"worst_cutoff_diff_s", twin_.worst_cutoff_s},
                 {"worst_cutoff_over_allowance", twin_.worst_cutoff_ratio}};
  }
  return j;
}

}  // namespace bench
