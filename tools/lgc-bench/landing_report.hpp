#pragma once
// The powered landing judged from the truth, for summary.json's `lem_landing` (R-446 Figs. 8.4,
// 8.12 quantities): from the LGC's TIG, every `every_s` seconds the altitude above the reference
// radius, the ground range from the ignition point (the arc on the lunar sphere between the
// Moon-fixed points below the LEM at TIG and now, as R-446's R_1), the horizontal and vertical
// speed relative to the rotating surface, the thrust and the weight; the time the hover is
// reached (speed relative to the surface below hover_speed_fps after the approach); the LGC's
// phase changes from its downlink (WCHPHASE); its altitude error at the low gate (RGU.x against
// the truth's height above the site's radius: what the landing radar is there to make small);
// and its duty cycle from TIG.
#include <array>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

struct LandingJudge {
  bool enabled = false;
  double t_ignition_s = 0;
  std::array<double, 3> site_fixed_m{};  // the truth's landing site, Moon-fixed
  double hover_speed_fps = 1.0;
  double every_s = 25.0;
};

class LandingReport {
 public:
  LandingReport(LandingJudge j, sim::MoonProfile moon) : judge_(j), moon_(std::move(moon)) {}
  void on_lem(const lgcb::truth_state_t& m);
  void on_downlink(const lgcb::lgc_downlink_t& d);
  bool enabled() const { return judge_.enabled; }
  nlohmann::ordered_json json() const;

 private:
  struct Sample {
    double t_s = 0;  // from TIG
    double h_ft = 0, range_nm = 0, v_h_fps = 0, h_dot_fps = 0, thrust_lbf = 0, weight_lb = 0;
    double from_site_ft = 0;  // horizontal distance from the site (the arc between the Moon-fixed points)
  };
  Sample sample(const lgcb::truth_state_t& m) const;
  LandingJudge judge_;
  sim::MoonProfile moon_;
  std::optional<std::array<double, 3>> ignition_fixed_;  // unit vector, Moon-fixed
  std::vector<Sample> timeline_;
  std::optional<Sample> hover_, last_;
  double next_sample_s_ = 0;
  int last_phase_ = -1;
  std::vector<std::pair<int, double>> phases_;  // (WCHPHASE, sim time of the first downlink showing it)
  double low_gate_h_error_ft_ = 0;
  bool low_gate_seen_ = false;
  double truth_h_site_ft_ = 0;  // the truth's height above the site radius at the last truth message
  double duty_sum_ = 0, duty_max_ = 0;
  int duty_n_ = 0;
  double rgu_x_ft_ = 0;
};

}  // namespace bench
