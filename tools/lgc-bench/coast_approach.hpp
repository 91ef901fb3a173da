#pragma once
// The closest approach of two vehicles coasting from given states: both flown on two-body
// gravity (RK4, fixed step), the smallest sampled separation refined on the straight line of the
// relative motion through that sample (the curvature over one step at closest approach is far
// under a foot). summary.json's `lem_rendezvous.final_miss_ft`: the truth's miss once the run has
// ended after P20's last midcourse correction (R-446 Figs. 7.30/7.32's "final miss").
#include <array>

namespace bench {

struct CoastApproach {
  double miss_m = 0;  // closest separation
  double dt_s = 0;    // time of it after the given states
};

// A state (r, v; MCI, SI) coasted dt_s on two-body gravity by RK4 steps of at most step_s.
std::array<double, 6> coast_state(const std::array<double, 6>& s, double mu_m3ps2, double dt_s, double step_s);

// r, v of each vehicle (MCI, SI); search window [0, span_s] sampled every step_s.
CoastApproach coast_closest_approach(const std::array<double, 6>& a, const std::array<double, 6>& b, double mu_m3ps2,
                                     double span_s, double step_s);

}  // namespace bench
