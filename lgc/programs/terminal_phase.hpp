#pragma once
// P20's terminal rendezvous phase in the emulated LGC (R-446 Vol. II 7.2.4.2, 7.6): from the
// start range (5 nm) to the docking range (500 ft at -5 +/- 1 fps), each 2 s guidance cycle in
// SERVICER's guidance step runs lgc::rendezvous::terminal::TerminalProgram (the R-Rdot criterion,
// the aim point from T_GO = R / Rdot_d and Lambert, the engine choice of Fig. 7.45, the thrust
// period and its cutoff) on the LGC's own words: SERVICER's state, the CSM ephemeris, the PIPA
// counts of the cycle and the attitude from the IMU CDUs through REFSMMAT. This class turns the
// program's thrust axis and direction into CALCGA's inputs and its thruster into jets or the
// ascent engine; P20's terminal room drives the counters and channels (terminal_thrusting.hpp).
// The navigation changes of the phase (bias freeze, E inflation, range marks) are P20's
// navigation's (rendezvous_navigation.hpp) with terminal_nav.hpp.
//
// Erasable:
//   name     words  scale       what
//   TRMFLAG  SP     B14         1 started, 2 orienting, 4 thrusting, 8 ended (docking range)
//   TRMCNT   SP     B14         thrust periods started (a switched correction's second engine too)
//   TRMTIG   DP     B28 cs      ignition of the last thrust period (when the thruster was turned on)
//   TRMTCUT  DP     B28 cs      its cutoff
//   TRMDV    DP     B7 m/cs     its sensed velocity change (PIPAs), magnitude
//   TRMMASS  DP     B16 kg      the LGC's mass estimate (follows the sensed velocity, rocket equation)
//   TRMKIND  SP     B14         the thruster of the last period (1 rcs_2z, 2 rcs_4x, 3 ascent)
//   TRMTSTRT DP     B28 cs      start of the phase
// The program's records (each thrust period, each aim point) are kept in the object, not
// restart-protected, like the midcourse logic.
#include <Eigen/Dense>
#include <optional>

#include "lgc/erasable/registry.hpp"
#include "lgc/programs/terminal_phase_config.hpp"
#include "lgc/rendezvous/terminal_program.hpp"

namespace lgc::programs {

// The guidance cycle's inputs, from the LGC's words (reference axes, SI).
struct TerminalCycleIn {
  double t_cs = 0;                     // PIPTIME
  Eigen::Vector3d r_lem_m, v_lem_mps;  // SERVICER's RN, VN
  Eigen::Vector3d r_cm_m, v_cm_mps;    // the CSM ephemeris at t_cs
  Eigen::Vector3d dv_mps;              // DELVNAV through REFSMMAT^T: the PIPA counts of the cycle
  Eigen::Matrix3d body_to_ref;         // CDUX/Y/Z and REFSMMAT^T
};

// What P20 then does with the counters and channels.
struct TerminalCycleOut {
  bool point = false;                       // CALCGA: body +X along body_x_ref, +Y along -(plane normal)
  Eigen::Vector3d body_x_ref, normal_ref;
  int jets = 0;                             // RCS jets to fire from now on (channels 5, 6)
  bool ascent_engine = false;               // ascent engine on (channel 11)
  bool ignite = false;                      // the thruster above starts now
  bool cutoff = false;                      // everything off at t_cutoff_cs (a Waitlist task)
  double t_cutoff_cs = 0;
  bool ended = false;                       // the docking range was reached this cycle
};

class TerminalPhase {
 public:
  static constexpr int kStarted = 1, kOrienting = 2, kThrusting = 4, kEnded = 8;

  TerminalPhase(const TerminalExecConfig& cfg, double mu_m3ps2, ErasableRegistry& reg);

  void begin(Erasable& e, double t_cs, double mass_kg);
  TerminalCycleOut cycle(Erasable& e, const TerminalCycleIn& in);
  // The time P20 actually turned the thruster on (the guidance step runs after PIPTIME, later
  // when the computer is busy): TRMTIG.
  void note_ignition(Erasable& e, double t_cs) { write_dp(e, *tig_, t_cs); }

  bool started() const { return program_.has_value(); }
  // Orienting or thrusting (TRMFLAG): the program owns the attitude, P20's marks wait.
  bool holds_attitude(const Erasable& e) const {
    return started() && (static_cast<int>(read_sp(e, *flag_)) & (kOrienting | kThrusting)) != 0;
  }
  const rendezvous::terminal::TerminalProgram* program() const { return program_ ? &*program_ : nullptr; }
  const TerminalExecConfig& config() const { return cfg_; }

 private:
  int jets_for(rendezvous::terminal::ThrusterKind k) const;

  TerminalExecConfig cfg_;
  const ErasableVar *flag_, *cnt_, *tig_, *tcut_, *dv_, *mass_, *kind_, *tstart_;
  std::optional<rendezvous::terminal::TerminalProgram> program_;
  bool firing_ = false;
};

}  // namespace lgc::programs
