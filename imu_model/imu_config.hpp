#pragma once
// IMU configuration (scenario key `lem.imu`). Error sigmas come from a preset and may then be
// overridden one by one:
//   perfect        every error zero (the nominal R-446 trajectories)
//   r446_fig6_17   R-446 Vol. II Fig. 6.17 items 3-6 (the ascent injection error analysis):
//                  1 mr initial alignment, 0.1 mr accelerometer input-axis non-orthogonality,
//                  0.2 cm/s^2 bias, 100 ppm scale factor, 10 ppm/g acceleration-sensitive scale
//                  factor, 10 MERU bias drift, 10 MERU/g acceleration-sensitive drift,
//                  1 MERU/g^2 acceleration-squared-sensitive drift.
// Loading applies the preset when the `preset` key changes it, then reads the overrides, so the
// printed (dumped) scenario shows the resolved values.
#include <array>
#include <cstdint>
#include <string>

#include "imu_model/error_term.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace imu {

// 1 MERU (milli earth rate unit) = 0.015 deg/hr; Fig. 6.18 lists 10 MERU as 0.15 deg/hr.
inline constexpr double kMeruRadps = 0.015 * 3.14159265358979323846 / 180.0 / 3600.0;
// Standard gravity: the "g" of per-g and per-g^2 coefficients.
using sim::units::kG0Mps2;

struct ImuErrorConfig {
  // Initial platform misalignment: small rotation of the true SM from the intended SM, SM axes.
  ErrorTerm<3> misalignment_mrad;
  // Accelerometer input-axis non-orthogonality: PIPA i's input axis tilted toward SM axis j by
  // N_ij, order (xy, xz, yx, yz, zx, zy).
  ErrorTerm<6> accel_nonorthogonality_mrad;
  ErrorTerm<3> accel_bias_cmps2;
  ErrorTerm<3> accel_scale_factor_ppm;
  // Scale-factor error growing with |acceleration| along the input axis.
  ErrorTerm<3> accel_scale_factor_ppm_per_g;
  ErrorTerm<3> gyro_bias_meru;
  // Drift proportional to the specific force along the gyro's input axis (mass unbalance).
  ErrorTerm<3> gyro_accel_meru_per_g;
  // Drift proportional to the square of the specific force along the input axis (anisoelastic).
  ErrorTerm<3> gyro_accel2_meru_per_g2;

  template <class A>
  void visit(A& a) {
    a.child("misalignment_mrad", misalignment_mrad);
    a.child("accel_nonorthogonality_mrad", accel_nonorthogonality_mrad);
    a.child("accel_bias_cmps2", accel_bias_cmps2);
    a.child("accel_scale_factor_ppm", accel_scale_factor_ppm);
    a.child("accel_scale_factor_ppm_per_g", accel_scale_factor_ppm_per_g);
    a.child("gyro_bias_meru", gyro_bias_meru);
    a.child("gyro_accel_meru_per_g", gyro_accel_meru_per_g);
    a.child("gyro_accel2_meru_per_g2", gyro_accel2_meru_per_g2);
  }

  static ImuErrorConfig perfect() { return {}; }
  static ImuErrorConfig r446_fig6_17() {
    ImuErrorConfig e;
    e.misalignment_mrad.sigma = 1.0;              // Fig. 6.17 item 3 (per axis)
    e.accel_nonorthogonality_mrad.sigma = 0.1;    // item 4
    e.accel_bias_cmps2.sigma = 0.2;               // item 5
    e.accel_scale_factor_ppm.sigma = 100.0;       // item 5
    e.accel_scale_factor_ppm_per_g.sigma = 10.0;  // item 5
    e.gyro_bias_meru.sigma = 10.0;                // item 6
    e.gyro_accel_meru_per_g.sigma = 10.0;         // item 6
    e.gyro_accel2_meru_per_g2.sigma = 1.0;        // item 6
    return e;
  }
};

// Channel faults (issue 4 item 6), independent of the preset. A stuck PIPA emits no pulses
// while stuck (the velocity it misses is lost, as with a failed PIPA); PIPA noise adds an
// N(0, sigma^2) velocity error to each frame's increment, before the quantizer.
struct ImuFaultConfig {
  std::array<bool, 3> pipa_stuck{false, false, false};
  double pipa_noise_cmps = 0.0;  // 1-sigma per axis per frame [cm/s]

  template <class A>
  void visit(A& a) {
    a.field("pipa_stuck", pipa_stuck, "PIPA X, Y, Z stuck: no pulses");
    a.field("pipa_noise_cmps", pipa_noise_cmps, "PIPA noise, 1-sigma per axis per frame [cm/s]");
    a.check(pipa_noise_cmps >= 0.0, "must be >= 0");
  }
};

enum class Mode : int { caged = 0, coarse_align = 1, fine_align = 2, operate = 3 };
constexpr auto enum_names(Mode) { return cfg::names("caged", "coarse_align", "fine_align", "operate"); }

const char* mode_name(Mode m);

// The IMU's error preset (ImuConfig::preset): none, or R-446 Vol. II Fig. 6.17's.
enum class ImuPreset : std::int8_t { perfect, r446_fig6_17 };
constexpr auto enum_names(ImuPreset) { return cfg::names("perfect", "r446_fig6_17"); }

struct ImuConfig {
  ImuPreset preset = ImuPreset::perfect;
  ImuErrorConfig errors;
  ImuFaultConfig faults;
  Mode initial_mode = Mode::operate;
  // Intended (and, with zero misalignment, actual) SM orientation at t = 0, (w, x, y, z).
  std::array<double, 4> initial_q_sm_to_mci{1.0, 0.0, 0.0, 0.0};
  // Gimbal slew rate in caged and coarse align. Assumption (R-446 Vol. II gives none): a few
  // seconds for a large coarse align, as flown.
  double coarse_align_rate_dps = 10.0;
  // Gyro torquing: the LGC's pulse is 2^-21 rev (0.618 arcsec) and it torqued at 3,200 pulses/s
  // (AGC IMU interface as recalled from AGC documentation, unverified here; not in R-446).
  double gyro_torque_rate_pps = 3200.0;
  // PIPA pulse weight: LM PIPA 1 pulse = 1 cm/s.
  double pipa_pulse_mps = 0.01;
  // Middle gimbal |angle| thresholds. The geometric lock is 90 deg; the flown LGC lit the gimbal
  // lock warning at 70 deg and treated 85 deg as lock.
  double gimbal_lock_warning_deg = 70.0;
  double gimbal_lock_deg = 85.0;

  static ImuConfig perfect() { return {}; }
  static ImuConfig r446_fig6_17() {
    ImuConfig c;
    c.preset = ImuPreset::r446_fig6_17;
    c.errors = ImuErrorConfig::r446_fig6_17();
    return c;
  }
  void apply_preset() {
    errors = (preset == ImuPreset::r446_fig6_17) ? ImuErrorConfig::r446_fig6_17() : ImuErrorConfig::perfect();
  }

  template <class A>
  void visit(A& a) {
    const ImuPreset before = preset;
    a.field("preset", preset, "perfect | r446_fig6_17 (R-446 Vol. II Fig. 6.17), before overrides");
    if constexpr (A::loading) {
      if (preset != before) apply_preset();
    }
    a.child("errors", errors);
    a.child("faults", faults);
    a.field("initial_mode", initial_mode, "caged | coarse_align | fine_align | operate");
    a.field("initial_q_sm_to_mci", initial_q_sm_to_mci, "intended SM orientation at t=0 (w,x,y,z)");
    a.check(initial_q_sm_to_mci[0] * initial_q_sm_to_mci[0] + initial_q_sm_to_mci[1] * initial_q_sm_to_mci[1] +
                    initial_q_sm_to_mci[2] * initial_q_sm_to_mci[2] + initial_q_sm_to_mci[3] * initial_q_sm_to_mci[3] >
                1e-12,
            "must be a non-zero quaternion");
    a.field("coarse_align_rate_dps", coarse_align_rate_dps, "gimbal slew rate, caged/coarse align [deg/s]");
    a.check(coarse_align_rate_dps > 0.0, "must be positive");
    a.field("gyro_torque_rate_pps", gyro_torque_rate_pps, "gyro torquing rate [pulse/s]");
    a.check(gyro_torque_rate_pps > 0.0, "must be positive");
    a.field("pipa_pulse_mps", pipa_pulse_mps, "PIPA pulse weight [m/s]");
    a.check(pipa_pulse_mps > 0.0, "must be positive");
    a.field("gimbal_lock_warning_deg", gimbal_lock_warning_deg, "middle gimbal warning angle [deg]");
    a.field("gimbal_lock_deg", gimbal_lock_deg, "middle gimbal lock angle [deg]");
    a.check(gimbal_lock_deg > 0.0 && gimbal_lock_deg <= 90.0, "must be in (0, 90]");
  }
};

}  // namespace imu
