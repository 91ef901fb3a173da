#pragma once
// One vehicle's truth: propulsion and mass bookkeeping, kinematic attitude, the surface rest
// state, and the CVODE-integrated flight state. Owned by sim::TruthSim.
//
// Between two events every force in the body frame and every propellant flow is constant, so a
// "segment" is integrated by CVODE without discontinuities; mass falls linearly within it, so
// tank depletion and lift-off times are known in closed form and set as CVODE stop times. The
// one exception is the descent engine's throttle lag (throttle_lag.hpp): after a throttle change
// its thrust and flow decay exponentially to the new setting, still smooth within the segment,
// with the depletion and lift-off times solved for, until the settle event ends the transient.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>

#include <Eigen/Geometry>

#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/attitude.hpp"
#include "sim/truth/cvode_integrator.hpp"
#include "sim/truth/erk_integrator.hpp"
#include "sim/truth/events.hpp"
#include "sim/truth/moon.hpp"
#include "sim/core/random.hpp"
#include "sim/truth/sim_config.hpp"
#include "sim/truth/throttle_lag.hpp"
#include "sim/core/time.hpp"

namespace sim {

class VehicleTruth final : public OdeSystem {
 public:
  VehicleTruth(Vehicle which, const SimConfig& config, const MoonProfile& moon,
               std::uint64_t scenario_seed);

  // Queues cmd for max(now, cmd.t_ns); applies at once if that is now.
  void command(const lgcb::effector_cmd_t& cmd, AdvanceResult& events);
  void advance_to(time_ns t_end, AdvanceResult& events);
  void fill(lgcb::truth_state_t& out) const;
  long steps() const { return integrator_.steps() + burn_integrator_.steps(); }
  long resets() const { return integrator_.resets() + burn_integrator_.resets(); }
  // The landing, if there was one (nullptr before); revision() grows at each update of it (the
  // contact, then the crew's engine stop if that comes later).
  const Touchdown* touchdown() const { return touchdown_revision_ > 0 ? &touchdown_ : nullptr; }
  int touchdown_revision() const { return touchdown_revision_; }

  void rhs(double t_s, const double* y, double* ydot) const override;
  void root_functions(double t_s, const double* y, double* g) const override;

 private:
  enum class Phase : std::int8_t { surface = 0, flight = 1, impacted = 2 };
  enum Tank { kAscentTank, kDescentTank, kRcsTank, kSpsTank, kTanks };
  static constexpr int kMainEngines = 3;  // Engine::ascent, descent, sps
  struct EngineModel {
    bool present = false;
    double thrust_n = 0.0;
    double mdot_kgps = 0.0;  // at full throttle
    double min_throttle = 1.0;  // the throttle's lower stop, a fraction of thrust_n
    int tank = kAscentTank;
  };
  struct Pending {
    time_ns t_ns;
    lgcb::effector_cmd_t cmd;
  };
  static constexpr int kMaxPending = 8;

  void apply(const lgcb::effector_cmd_t& cmd, AdvanceResult& events);
  void advance_segmented(time_ns t_end, AdvanceResult& events);
  // Starts a new constant-force segment at now from state y (reinitialises CVODE in flight).
  void begin_segment(const StateVector& y);
  void settle_tanks(double t_s);
  void handle_internal_events(AdvanceResult& events);
  void lift_off(AdvanceResult& events);
  // Contact with the surface in flight (vehicle_touchdown.cpp): a landing within the gear's
  // limits puts the LEM at rest at the contact point; anything else is the impact.
  bool lands(const StateVector& y) const;
  void touch_down(const StateVector& y, AdvanceResult& events);
  void impact(AdvanceResult& events);
  // The crew's engine stop after a landing: the descent engine off for good (a latch).
  void crew_engine_stop(AdvanceResult& events);
  StateVector state_now() const;
  // The surface rest state at t_s; also the attitude (body -> MCI) if q_mci is given.
  StateVector surface_state(double t_s, Eigen::Quaterniond* q_mci = nullptr) const;
  bool same_as_commanded(const lgcb::effector_cmd_t& cmd) const;
  Eigen::Quaterniond attitude(double t_s) const;
  // A new target that is a step of under ~1e-7 rad while thrusting and holding: carried in
  // closed form without a restart (vehicle_truth.cpp, "small attitude steps"). False: restart.
  bool defer_small_step(const Eigen::Quaterniond& q_now, const Eigen::Quaterniond& q_cmd);
  StateVector integrator_state() const;
  StateVector with_deferred(StateVector y) const;
  double liftoff_time_s() const;
  double lagged_liftoff_time_s(double f_up_c, double f_up_excess, double g_eff) const;
  // Propellant the descent engine's lag excess draws over dt from the segment's start (kg).
  double lag_drawn_kg(double dt) const;
  double perilune_radius_m(const StateVector& y) const;
  Eigen::Vector3d misaligned_rcs(const Eigen::Vector3d& f_body_n) const;
  Event event(EventKind kind, Engine engine, double value = 0.0) const;

  Vehicle which_;
  MoonProfile moon_;
  double impact_radius_m_;
  double rate_limit_radps_;
  double cutoff_sigma_mps_;
  Rng rng_;
  // The RCS thrust's misalignment (RcsConfig::thrust_misalignment_mr): sigma, its own stream, and
  // the current firing episode's two angles.
  double rcs_misalign_sigma_rad_ = 0.0;
  double rcs_misalign_end_s_ = -1.0;
  Rng rcs_misalign_rng_;
  double rcs_misalign_rad_[2] = {0.0, 0.0};

  std::array<EngineModel, kMainEngines> engines_{};
  bool has_rcs_ = false;
  double rcs_jet_thrust_n_ = 0.0;
  double rcs_jet_mdot_kgps_ = 0.0;
  double descent_dry_kg_ = 0.0;
  // Landing (TouchdownConfig), in SI.
  double max_sink_mps_ = 0.0;
  double max_horizontal_mps_ = 0.0;
  double engine_stop_delay_s_ = 0.0;
  bool descent_stopped_ = false;  // the crew's engine stop: no command relights the descent engine
  double engine_stop_s_ = std::numeric_limits<double>::infinity();  // pending engine stop
  Touchdown touchdown_{};
  int touchdown_revision_ = 0;

  // Commanded state (what the effector command asks for).
  std::array<bool, kMainEngines> engine_cmd_{};
  double throttle_cmd_ = 1.0;
  std::uint32_t rcs_cmd_ = 0;
  bool attitude_cmd_valid_ = false;
  Eigen::Quaterniond q_cmd_ = Eigen::Quaterniond::Identity();

  // Effective state of the current segment.
  std::array<bool, kMainEngines> engine_on_{};
  double throttle_ = 1.0;
  ThrottleLag lag_;  // the descent thrust's excess over its setting at t_seg_s_
  std::uint32_t rcs_on_ = 0;
  bool staged_ = false;
  Phase phase_ = Phase::flight;
  double t_seg_s_ = 0.0;
  std::array<double, kTanks> tank_kg_{};      // at t_seg_s_
  std::array<double, kTanks> tank_rate_{};    // kg/s drawn, constant in the segment
  std::array<double, kTanks> tank_empty_s_{}; // depletion time, +inf if not drawing
  double mdot_kgps_ = 0.0;
  double mass_seg_kg_ = 0.0;                  // on the surface: mass at t_seg_s_
  Eigen::Vector3d force_body_n_ = Eigen::Vector3d::Zero();
  double main_thrust_n_ = 0.0;
  bool thrusting_ = false;
  Slew slew_;
  double next_event_s_ = 0.0;  // earliest internal event (depletion, slew end, lift-off)
  // Impact detection is armed once a lifted-off LEM is clear of the surface (see root_functions).
  bool impact_armed_ = true;

  // Surface rest: position and attitude fixed in the Moon-fixed frame (= MCI at t = 0).
  Eigen::Vector3d r_fixed_m_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_fixed_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d dv_sensed0_ = Eigen::Vector3d::Zero();  // at t = 0

  time_ns now_ns_ = 0;
  double now_s_ = 0.0;
  CvodeIntegrator integrator_;      // coast (and every burn with integrator.burn_method adams)
  ErkIntegrator burn_integrator_;   // short thrusting segments (integrator.burn_method)
  BurnMethod burn_method_ = BurnMethod::automatic;
  bool on_erk_ = false;             // the current segment runs on burn_integrator_
  // Interval between the last two new attitude targets: short means the commands come every
  // frame or so (the LGC re-commanding under IMU drift), so the next segment will be short too.
  double t_last_target_s_ = -std::numeric_limits<double>::infinity();
  double target_interval_s_ = std::numeric_limits<double>::infinity();
  // Deferred small attitude steps since t_defer0_s_: the rotation they add (MCI, left factor of
  // slew_) and the sums of c_k, c_k ln m_k, c_k (t_k - t0) ln m_k, c_k Lambda(m_k).
  bool defer_small_steps_ = true;
  bool defer_active_ = false;
  double t_defer0_s_ = 0.0;
  Eigen::Quaterniond q_deferred_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d defer_s1_ = Eigen::Vector3d::Zero(), defer_s2_ = Eigen::Vector3d::Zero(),
                  defer_s3_ = Eigen::Vector3d::Zero(), defer_s4_ = Eigen::Vector3d::Zero();
  StateVector frozen_{};  // impact state
  std::array<Pending, kMaxPending> pending_{};
  int n_pending_ = 0;
};

}  // namespace sim
