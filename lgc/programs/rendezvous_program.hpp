#pragma once
// P20, rendezvous navigation with the rendezvous radar (R-446 Vol. II 7.2.2-7.2.4, 7.4, 7.6),
// flown in the emulated LGC. Started at power-up, or (with P12) when P12's engine-off flag is
// seen. P20 (rendezvous_program.cpp) orchestrates four rooms, each with its own erasable block,
// restart group and flag bits (declared in the room's header):
//   mark cycle     mark_cycle.hpp: every mark interval (60 s) the mark job points the LEM and the
//                  RR at the CSM (designate, autotrack, spiral search: rr_acquisition.hpp), takes
//                  the reading at RADARUPT and hands it to the navigation. Restart group 5.
//   navigation     rendezvous_navigation.hpp: the reading's range rate (range in the terminal
//                  phase) and RR angles incorporated in the word navigator (all on the LGC's
//                  words, lgc/rendezvous/word_navigator.hpp); the state change is added to
//                  SERVICER's state in its guidance step. No restart group (nothing to
//                  re-establish: p20_common.hpp).
//   midcourse      midcourse_correction.hpp (lem.lgc.rendezvous.midcourse, 7.2.4.1, Fig. 7.12):
//                  the decision after each cycle's marks on a shadow Navigator<RefArith>, the
//                  25 nm final correction, the RCS burn along Delta-V-hat and its cutoff. Group 6.
//   terminal       terminal_thrusting.hpp (lem.lgc.rendezvous.terminal, 7.2.4.2, 7.6;
//                  terminal_phase.hpp): from 5 nm, SERVICER's guidance step runs the terminal
//                  program every cycle and the room flies its attitude, jets, ascent engine and
//                  cutoffs. Group 3, phase 2 (after P12's).
// What they share (SERVICER's words, RRFLAG, RNDCDUC, Kepler, CALCGA through the IMU error
// counters) is p20_common.hpp, with P20Links: what a room asks of another, answered by P20.
// docs/lgc-rendezvous.md tells the whole program; docs/ARCHITECTURE.md the rooms.
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/servicer.hpp"

namespace lgc::programs {

// What P20 did, decoded (tests and reports).
struct RendezvousReadout {
  int marks = 0, misses = 0;
  int rr_searches = 0, rr_losses = 0, rr_reacquisitions = 0;  // lgc/programs/rr_acquisition.hpp
  double t_mark_s = -1;
  double sigma_pos_m = 0, sigma_vel_mps = 0;
  double bias_rdot_mps = 0, bias_beta_rev = 0, bias_theta_rev = 0;
  double last_residual[3] = {0, 0, 0};  // range rate [m/s], beta, theta [rev]
};

class RendezvousProgram {
 public:
  virtual ~RendezvousProgram() = default;
  // Schedules the start (now, or when P12's ASCFLAG engine-off bit is seen). Call after
  // servicer.start() and after P12's start().
  virtual void start() = 0;
  virtual RendezvousReadout readout() const = 0;
};

std::unique_ptr<RendezvousProgram> make_rendezvous_program(Computer& c, Servicer& servicer, const LgcConfig& cfg);

}  // namespace lgc::programs
