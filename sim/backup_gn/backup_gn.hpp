#pragma once
// The LEM's back-up G&N flying R-446 9.2.2's Delta V_1 (config: backup_gn_config.hpp). One job:
// from the LEM's state, command the burn attitude and the ascent engine on LEM_EFFECTORS.
//
// What it models, and no more, since R-446 9.2.2 says no more of the back-up system:
//  - its navigation is perfect: the local vertical and the orbital plane are the truth's (it reads
//    LEM_TRUTH as the sensor models do); R-446's stated error is in the attitude, alpha_1;
//  - the attitude: body +X (the ascent engine's thrust axis) alpha_1 above the local horizontal,
//    forward in the orbital plane (plus the optional seeded error), re-commanded every frame from
//    attitude_lead_s before ignition to the cut-off, so that the thrust stays at alpha_1 to the
//    turning local horizontal through the burn ("applied horizontally ... with an angular error
//    alpha_1 with respect to the local horizontal");
//  - the engine: ascent engine on at t_dv1_s - ignition_lead_s (stamped inside its frame), off when
//    the accelerometers have sensed dv1_fps: the sensed velocity change since ignition (the truth's
//    dv_sensed, a perfect strapdown accelerometer's integral), the cut-off stamped inside its frame
//    from the last frame's sensed acceleration, as a computer's timed cut-off would be. The engine's
//    own thrust-termination dispersion is the truth's (sim.lem.thrust_termination_sigma_fps).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "lgcb/voice_pad_t.hpp"
#include "sim/backup_gn/backup_gn_config.hpp"
#include "sim/core/lockstep.hpp"
#include "sim/core/time.hpp"

namespace sim::backup_gn {

// Body -> MCI attitude with body +X (the thrust axis) pitch_rad above the local horizontal of
// (r, v), forward in the orbital plane, turned yaw_rad out of the plane toward r x v; body +Y
// along -(r x v) when yaw is 0 (any roll serves: R-446 states none). (w, x, y, z).
std::array<double, 4> burn_attitude(const double r_mci_m[3], const double v_mci_mps[3], double pitch_rad,
                                    double yaw_rad);

// The time into a frame at which the sensed Delta V reaches its goal, from the remaining Delta V
// and the sensed acceleration; negative when it falls beyond the frame (frame_s).
double cutoff_in_frame_s(double remaining_mps, double accel_mps2, double frame_s);

// R-446 9.2.3's Delta V1 by voice (guidance voice_pad): why the back-up G&N refuses a pad, or ""
// to accept it. Refused: a value not finite; a number not above the last accepted (last_seq); an
// ignition (the burn centred on t_ig_s) less than min_lead_s after the pad was read (now_s), or a
// burn already started; |Delta V1| zero or above the budget; an arrival not after t_ig_s.
std::string refuse_pad(const lgcb::voice_pad_t& pad, double now_s, const VoicePadBurn& cfg, int last_seq,
                       bool burn_started);

// The ascent engine's burn time for dv_fps on the checklist's stage (the rocket equation).
double pad_burn_time_s(double dv_fps, const VoicePadBurn& cfg);

// Body -> MCI attitude with body +X along u (unit, MCI); body +Y normal to u and r (any roll
// serves). (w, x, y, z).
std::array<double, 4> thrust_attitude(const std::array<double, 3>& u, const double r_mci_m[3]);

class BackupGnComponent final : public sim::Component {
 public:
  BackupGnComponent(bus::Bus& b, const BackupGnConfig& cfg, std::uint64_t scenario_seed, time_ns frame_ns);
  std::string_view name() const override { return "LEM_BACKUP_GN"; }
  bool ready(std::int64_t frame) const override { return truth_.has(frame); }
  void step(std::int64_t frame) override;

  // The attitude error drawn for this run, in the plane (added to alpha_1) and out of it [rad].
  double pitch_error_rad() const { return pitch_error_rad_; }
  double yaw_error_rad() const { return yaw_error_rad_; }
  // Voice pads refused (each also reported on stderr with its reason) and accepted.
  int pads_refused() const { return pads_refused_; }
  int pads_accepted() const { return last_seq_; }

 private:
  enum class Phase : std::int8_t { coast, burn, done };
  bus::Bus& bus_;
  BackupGnConfig cfg_;
  time_ns frame_ns_;
  time_ns t_ignition_ns_, t_attitude_ns_;
  sim::Latest<lgcb::truth_state_t> truth_;
  double pitch_error_rad_ = 0.0, yaw_error_rad_ = 0.0;
  void take_pad(const lgcb::voice_pad_t& pad);
  Phase phase_ = Phase::coast;
  // guidance voice_pad: the accepted pad's burn (inertial direction, goal), its pads.
  std::vector<lgcb::voice_pad_t> pads_in_;
  std::optional<std::array<double, 4>> pad_q_;
  double goal_mps_ = 0.0;
  int last_seq_ = 0, pads_refused_ = 0;
  time_ns t_now_ns_ = 0;
  std::array<double, 3> dv_at_ignition_{};  // dv_sensed at the start of the ignition frame (no thrust before)
  double sensed_last_mps_ = 0.0;
  time_ns t_last_ns_ = 0;
  lgcb::effector_cmd_t cmd_{};
};

}  // namespace sim::backup_gn
