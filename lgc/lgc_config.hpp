#pragma once
// Configuration of one LGC on the bus (scenario key `lem.lgc`): the computer, its bus adapter,
// the programs started at power-up, SERVICER's period and constants, and the pre-launch erasable
// load. The load is the LGC's own estimate, typed into the scenario as the ground would have
// uplinked it: the LGC never reads the truth at run time, so a scenario can make it wrong.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lgc/exec/computer.hpp"
#include "lgc/io/bus_adapter.hpp"
#include "lgc/programs/aimpoint_program_config.hpp"
#include "lgc/programs/ascent_config.hpp"
#include "lgc/programs/doi_config.hpp"
#include "lgc/programs/landing_config.hpp"
#include "lgc/programs/pinball.hpp"
#include "lgc/programs/lr_update_config.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/abort_config.hpp"
#include "lgc/programs/uplink_send_config.hpp"
#include "lgc/programs/cmc_monitor_config.hpp"
#include "lgc/programs/cmc_backup_targeting_config.hpp"
#include "lgc/programs/cmc_retrieval_config.hpp"
#include "sim/core/config.hpp"

namespace lgc {

// A state vector in the Moon-centred inertial frame at an epoch.
struct StateVectorLoad {
  std::array<double, 3> r_mci_m{0.0, 0.0, 0.0};
  std::array<double, 3> v_mci_mps{0.0, 0.0, 0.0};
  double epoch_s = 0.0;  // sim time the state belongs to

  template <class A>
  void visit(A& a) {
    a.field("r_mci_m", r_mci_m, "position, Moon-centred inertial [m]");
    a.field("v_mci_mps", v_mci_mps, "velocity, Moon-centred inertial [m/s]");
    a.field("epoch_s", epoch_s, "sim time of this state [s]");
    a.check(epoch_s >= 0.0, "must not be negative");
  }
};

// The LGC's lunar constants (its rope). A scenario may set them apart from the truth's profile
// to fly with a wrong mu.
struct LgcMoonConstants {
  double mu_m3ps2 = 4.904e12;                 // profile r446 (sim/truth/moon.hpp)
  double rotation_rate_radps = 2.6616995e-6;  // sidereal, 27.321661 d (sim/truth/moon.hpp)

  template <class A>
  void visit(A& a) {
    a.field("mu_m3ps2", mu_m3ps2, "lunar gravitational parameter the LGC uses [m^3/s^2]");
    a.check(mu_m3ps2 > 4.0e12 && mu_m3ps2 < 6.0e12, "must be within 4e12..6e12 (B36 m^3/cs^2 scaling)");
    a.field("rotation_rate_radps", rotation_rate_radps, "lunar rotation rate about MCI +z [rad/s]");
    a.check(rotation_rate_radps >= 0.0 && rotation_rate_radps < 2.9e-6, "must be within 0..2.9e-6");
  }
};

// What the pre-launch load says the LEM is doing (PrelaunchLoad::lem_initial).
enum class LemLoad : std::int8_t { orbit, surface };
constexpr auto enum_names(LemLoad) { return cfg::names("orbit", "surface"); }

// The pre-launch erasable load (ground uplink / crew entry before the program starts).
struct PrelaunchLoad {
  // true: the bench fills lem_initial, lem, csm, site_fixed_m and q_sm_to_mci from the
  // scenario's initial conditions before the run (ground::apply_scenario_load, tools/ground/: what the ground
  // knew, exactly); false: the values below as written (a scenario can make them wrong).
  bool from_scenario = true;
  // "orbit": the LEM's own state vector is `lem`. "surface": the LEM stands at `site_fixed_m`
  // (Moon-fixed, equal to MCI at t = 0) and rotates with the Moon until lift-off.
  LemLoad lem_initial = LemLoad::orbit;
  StateVectorLoad lem;
  StateVectorLoad csm;
  std::array<double, 3> site_fixed_m{0.0, 0.0, 0.0};
  // REFSMMAT: orientation of the stable member in MCI, (w, x, y, z) with v_mci = q v_sm q*.
  std::array<double, 4> q_sm_to_mci{1.0, 0.0, 0.0, 0.0};

  template <class A>
  void visit(A& a) {
    a.field("from_scenario", from_scenario, "fill the load from the scenario's initial conditions [-]");
    a.field("lem_initial", lem_initial, "orbit (state vector `lem`) or surface (site vector) [-]");
    a.child("lem", lem);
    a.child("csm", csm);
    a.field("site_fixed_m", site_fixed_m, "landing site, Moon-fixed frame (= MCI at t = 0) [m]");
    a.field("q_sm_to_mci", q_sm_to_mci, "REFSMMAT as a quaternion (w, x, y, z), stable member -> MCI [-]");
  }
};

// Whose state SERVICER navigates (ServicerConfig::vehicle): the LGC's own, the LEM's; or, in the
// CSM's computer (the CMC), the CSM's (R-446 9.3.2: the CSM flies the retrieval on its own IMU).
enum class OwnVehicle : std::int8_t { lem, csm };
constexpr auto enum_names(OwnVehicle) { return cfg::names("lem", "csm"); }

struct ServicerConfig {
  int period_cs = 200;            // READACCS period (Luminary: 2 s)
  // lem: RN, VN start from load.lem and are stored in RLEM, VLEM, TLEM each cycle (the LGC). csm:
  // they start from load.csm and are stored in RCSM, VCSM, TCSM (the CMC), load.lem stays the
  // LEM's state as the CMC knows it.
  OwnVehicle vehicle = OwnVehicle::lem;
  double start_s = 0.0;           // first READACCS (the state-vector epoch when in orbit)
  double liftoff_s = -1.0;        // ignition time the LGC was given (surface only; < 0: none)
  bool reference_shadow = false;  // also run the double instance on the same PIPA readings

  template <class A>
  void visit(A& a) {
    a.field("vehicle", vehicle, "whose state SERVICER navigates: lem (the LGC) or csm (the CMC) [-]");
    a.field("period_cs", period_cs, "READACCS / Average-G period [cs]");
    a.check(period_cs >= 10 && period_cs <= 1000, "must be within 10..1000 cs");
    a.field("start_s", start_s, "time of the first READACCS [s]");
    a.check(start_s >= 0.0, "must not be negative");
    a.field("liftoff_s", liftoff_s, "surface: ignition time known to the LGC, < 0 for none [s]");
    a.field("reference_shadow", reference_shadow, "run the double-precision instance alongside [-]");
  }
};

struct DownlinkConfig {
  bool enabled = true;
  int period_cs = 100;  // one list a second

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "publish <V>_DOWNLINK [-]");
    a.field("period_cs", period_cs, "downlink period [cs]");
    a.check(period_cs >= 1 && period_cs <= 16250, "must be within 1..16250 cs");
  }
};

// The bus adapter for an LGC that navigates: a frame also waits for its PIPA pulses.
inline io::BusAdapterConfig navigating_bus() {
  io::BusAdapterConfig b;
  b.require_imu = true;
  return b;
}

// A deliberately wrong state (a test of the monitoring, docs/csm-computer.md): at at_s the bench
// adds dr, dv to the computer's own navigated state (SERVICER's RN, VN and RLEM, VLEM), once, as
// a fault from outside would (the GOJAM's kind of injection). at_s < 0: none.
struct StateFault {
  double at_s = -1.0;
  std::array<double, 3> dr_m{0.0, 0.0, 0.0};
  std::array<double, 3> dv_mps{0.0, 0.0, 0.0};

  template <class A>
  void visit(A& a) {
    a.field("at_s", at_s, "time of the corruption, < 0 for none [s]");
    a.field("dr_m", dr_m, "added to the position, MCI [m]");
    a.field("dv_mps", dv_mps, "added to the velocity, MCI [m/s]");
  }
};

struct LgcConfig {
  bool enabled = true;
  // Started at power-up, in order, through the program registry (lgc/programs/program_table.cpp).
  // Empty: P00, the Executive and Waitlist alone.
  std::vector<std::string> programs{"servicer"};
  ComputerConfig computer;
  io::BusAdapterConfig bus = navigating_bus();
  LgcMoonConstants moon;
  PrelaunchLoad load;
  ServicerConfig servicer;
  programs::AscentConfig ascent;  // P12's targets (used when programs has p12)
  programs::RendezvousConfig rendezvous;  // P20's marks and statistics (used when programs has p20)
  DownlinkConfig downlink;
  // Restart testing: a GOJAM (hardware restart, as a power transient or a parity fail would
  // cause) at each of these sim times; the programs' restart groups must carry them through.
  std::vector<double> gojam_at_s;
  programs::AimpointProgramConfig aimpoint;  // the prelaunch aim point search (programs has aimpoint)
  programs::LandingConfig landing;  // the powered landing's pad load (programs has p63)
  programs::LrUpdateConfig lr_update;  // R12's landing-radar weights (programs has r12)
  programs::DoiConfig doi;  // the descent-orbit injection's targets (programs has doi)
  programs::AbortConfig abort;  // P70/P71's pad load: the time-of-arrival polynomial (programs has abort)
  programs::DskyConfig dsky;  // PINBALL's timing and the programs started by V37 (programs has pinball)
  programs::UplinkSendConfig uplink_send;  // the loads sent over the data link (programs has uplink_send)
  programs::MonitorConfig monitor;  // the CMC's comparison with the LGC (programs has cmc_monitor)
  programs::BackupTargetingConfig backup_targeting;  // the CMC's Delta V1 for the LEM's back-up G&N (programs has cmc_backup_targeting)
  programs::RetrievalConfig retrieval;  // the CSM's retrieval of the LEM after a normal ascent (programs has cmc_retrieval)
  StateFault state_fault;  // the monitoring's test: the computer's state made wrong once

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "the vehicle carries an emulated LGC [-]");
    a.field("programs", programs, "programs started at power-up: servicer, p12, doi, p20, aimpoint, p63, r12, abort, pinball, uplink, uplink_send, cmc_monitor, cmc_backup_targeting, cmc_retrieval [-]");
    const std::string bad_list = programs::check_program_list(programs);
    a.check(bad_list.empty(), bad_list);
    a.child("computer", computer);
    a.child("bus", bus);
    const std::string unwired = programs::check_wiring(programs, bus);
    a.check(unwired.empty(), unwired);
    a.child("moon", moon);
    a.child("load", load);
    a.child("servicer", servicer);
    a.child("ascent", ascent);
    a.child("rendezvous", rendezvous);
    a.child("downlink", downlink);
    a.field("gojam_at_s", gojam_at_s, "GOJAM (hardware restart) at these sim times, ascending [s]");
    bool ascending = true;
    for (std::size_t i = 0; i < gojam_at_s.size(); ++i)
      ascending = ascending && gojam_at_s[i] >= 0.0 && (i == 0 || gojam_at_s[i] > gojam_at_s[i - 1]);
    a.check(ascending, "must be non-negative and ascending");
    a.child("aimpoint", aimpoint);
    a.child("landing", landing);
    a.child("lr_update", lr_update);
    a.child("doi", doi);
    a.child("abort", abort);
    a.child("dsky", dsky);
    a.child("uplink_send", uplink_send);
    a.child("monitor", monitor);
    a.child("backup_targeting", backup_targeting);
    a.child("retrieval", retrieval);
    a.child("state_fault", state_fault);
    a.check(programs::check_v37(programs, dsky.v37).empty(), programs::check_v37(programs, dsky.v37));
  }
};

}  // namespace lgc
