#pragma once
// P20's configuration (scenario key `lem.lgc.rendezvous`): the mark schedule and the statistics the
// rendezvous navigation assumes (R-446 Vol. II 7.2.2, Fig. 7.27's "estimated" column), loaded
// before the program starts as the ground would have.
#include <array>
#include <string>

namespace lgc::programs {

struct RendezvousConfig {
  // flight: ScaledNavigator<FlightArith> (the covariance square root W in the LGC's DP, CSM Kepler
  // and CALCGA in fixed point). reference: the same source on RefArith (double, no cycle cost).
  std::string arithmetic = "flight";
  double mark_interval_s = 60.0;  // R-446 Fig. 7.27: marks every 60 s
  double first_mark_s = 60.0;     // first mark cycle after P20 starts (the slew and the lock-on)
  int priority = 26;              // Luminary's rendezvous navigation (lgc/exec/job.hpp)
  // alpha^2 per mark (R-446 Fig. 7.27): range rate 0.33 % RSS a 1 fps floor, angles 1 mr.
  double range_rate_pct = 0.33;
  double range_rate_floor_fps = 1.0;
  double angle_noise_mr = 1.0;
  // (E_BIAS)_0 (R-446 Fig. 7.27): angle biases 10 mr (read as mr^2 = 100), range rate none.
  double angle_bias_sd_mr = 10.0;
  double range_rate_bias_sd_fps = 0.0;
  // (E_LEM)_0 (R-446 Fig. 7.27) on the local axes of the loaded LEM state at P20's start: X
  // downrange, Y up, Z along the angular momentum (docs/lgc-rendezvous.md, "Readings" 3).
  std::array<double, 3> e_lem0_position_ft2{6.66e6, 3.28e6, 7.43e6};
  std::array<double, 3> e_lem0_cross_ft_fps{2010.0, 5938.0, 6451.0};
  std::array<double, 3> e_lem0_velocity_fps2{12.25, 42.25, 43.56};
  // Cycles charged for the parts still in double (the reference trajectory and Phi by RK4, the
  // b-vectors, the frame): an estimate, about 0.12 s of the LGC per mark cycle.
  int double_parts_mct = 10000;

  template <class A>
  void visit(A& a) {
    a.field("arithmetic", arithmetic, "flight (fixed-point W) or reference (double) [-]");
    a.check(arithmetic == "flight" || arithmetic == "reference", "must be flight or reference");
    a.field("mark_interval_s", mark_interval_s, "time between mark cycles [s]");
    a.check(mark_interval_s >= 10.0 && mark_interval_s <= 162.0, "must be within 10..162 s (one Waitlist call)");
    a.field("first_mark_s", first_mark_s, "first mark cycle after P20 starts [s]");
    a.check(first_mark_s >= 1.0 && first_mark_s <= 162.0, "must be within 1..162 s");
    a.field("priority", priority, "Executive priority of the mark job [-]");
    a.check(priority >= 1 && priority <= 40, "must be within 1..40");
    a.field("range_rate_pct", range_rate_pct, "range-rate sigma, proportional part [%]");
    a.field("range_rate_floor_fps", range_rate_floor_fps, "range-rate sigma floor, RSS [fps]");
    a.check(range_rate_floor_fps > 0.0, "must be positive (the fixed-point gain needs it, docs/lgc-rendezvous.md)");
    a.field("angle_noise_mr", angle_noise_mr, "RR angle sigma [mr]");
    a.check(angle_noise_mr > 0.0, "must be positive");
    a.field("angle_bias_sd_mr", angle_bias_sd_mr, "a-priori angle-bias sigma [mr]");
    a.field("range_rate_bias_sd_fps", range_rate_bias_sd_fps, "a-priori range-rate bias sigma [fps]");
    a.field("e_lem0_position_ft2", e_lem0_position_ft2, "(E_LEM)_0 position variances, local X Y Z [ft^2]");
    a.field("e_lem0_cross_ft_fps", e_lem0_cross_ft_fps, "(E_LEM)_0 position-velocity covariances [ft fps]");
    a.field("e_lem0_velocity_fps2", e_lem0_velocity_fps2, "(E_LEM)_0 velocity variances [fps^2]");
    a.field("double_parts_mct", double_parts_mct, "cycles charged per mark cycle for the double parts [MCT]");
    a.check(double_parts_mct >= 0, "must not be negative");
  }
};

}  // namespace lgc::programs
