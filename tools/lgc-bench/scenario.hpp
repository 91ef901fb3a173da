#pragma once
// A bench scenario: what to run, for how long, on which bus, with what world and hardware.
// Loaded from YAML by the config visitor (sim/core/config.hpp); `lgc-bench scenario show` prints it
// back with every default filled in.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/bus_faults.hpp"
#include "sim/core/config.hpp"
#include "sim/core/time.hpp"
#include "sim/truth/moon.hpp"
#include "sim/truth/sim_config.hpp"
#include "tools/ground/ascent_case_section.hpp"
#include "tools/ground/descent_case_section.hpp"
#include "tools/lgc-bench/avionics.hpp"
#include "tools/lgc-bench/data_link.hpp"
#include "tools/lgc-bench/voice_pad.hpp"
#include "tools/lgc-bench/channel_pattern.hpp"
#include "tools/lgc-bench/crew_config.hpp"

namespace bench {

struct LogConfig {
  bool enabled = true;
  // Channels published every frame are logged on every n-th frame; the event channels below
  // are logged whole. A one-hour run at 100 frames/s would otherwise log hundreds of megabytes.
  int periodic_every_n_frames = 10;
  std::vector<std::string> event_channels = {".*_RR_DATA", ".*_LR_DATA", ".*_AOT_MARK", ".*_AOT_REQUEST",
                                             ".*_CMD", ".*_DRIVE", ".*_DOWNLINK", ".*_EVENTS", ".*_TOUCHDOWN",
                                             ".*_DSKY_KEYS", ".*_DSKY_DISPLAY"};

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "write DIR/run.lcmlog");
    a.field("periodic_every_n_frames", periodic_every_n_frames, "log per-frame channels every n-th frame [-]");
    a.check(periodic_every_n_frames >= 1, "must be at least 1");
    a.field("event_channels", event_channels, "channel patterns logged whole (not decimated)");
    if constexpr (A::loading)
      for (std::size_t i = 0; i < event_channels.size(); ++i)
        if (const std::string why = channel_pattern_problem(event_channels[i]); !why.empty())
          a.check(false, "entry " + std::to_string(i) + " " + why);
  }
};

// Which vehicle a sequence step commands.
enum class SequenceVehicle : std::int8_t { lem, csm };
constexpr auto enum_names(SequenceVehicle) { return cfg::names("lem", "csm"); }
// A sequence step's effector change; none ("", the default) changes nothing.
enum class SequenceAction : std::int8_t {
  none, ascent_engine_on, ascent_engine_off, descent_engine_on, descent_engine_off, sps_on, sps_off, rcs, rcs_off,
  stage, attitude
};
constexpr auto enum_names(SequenceAction) {
  return cfg::names("", "ascent_engine_on", "ascent_engine_off", "descent_engine_on", "descent_engine_off", "sps_on",
                    "sps_off", "rcs", "rcs_off", "stage", "attitude");
}

// One scripted effector change, for scenarios flown without a computer (engine tests).
struct SequenceStep {
  double t_s = 0.0;
  SequenceVehicle vehicle = SequenceVehicle::lem;
  SequenceAction action = SequenceAction::none;
  double throttle = 1.0;
  std::int32_t rcs_jets = 0;
  std::array<double, 4> q_body_to_mci{1.0, 0.0, 0.0, 0.0};

  template <class A>
  void visit(A& a) {
    a.field("t_s", t_s, "when [s]");
    a.check(t_s >= 0.0, "must not be negative");
    a.field("vehicle", vehicle, "lem|csm");
    a.field("action", action, "effector change");
    a.field("throttle", throttle, "descent_engine_on: fraction of 10,500 lbf [-]");
    a.check(throttle >= 0.1 && throttle <= 1.0, "must be between 0.1 and 1.0");
    a.field("rcs_jets", rcs_jets, "rcs: bitmask of jets on [-]");
    a.check(rcs_jets >= 0 && rcs_jets < (1 << 16), "must be a 16-bit mask");
    a.field("q_body_to_mci", q_body_to_mci, "attitude: commanded quaternion w,x,y,z [-]");
  }
};

// How the components talk: one process on an in-memory bus (memq), the same through LCM's
// in-process provider (lcm-memq), or separate processes over UDP multicast (udpm).
enum class Transport : std::int8_t { memq, lcm_memq, udpm };
constexpr auto enum_names(Transport) { return cfg::names("memq", "lcm-memq", "udpm"); }

struct BusConfig {
  Transport transport = Transport::memq;
  std::string udpm_url = "udpm://239.255.76.67:7667?ttl=0";
  int stall_timeout_ms = 10'000;
  std::vector<bus::FaultInjection> faults;  // udpm: injected on the network (sim/core/bus_faults.hpp)

  template <class A>
  void visit(A& a) {
    a.field("transport", transport, "memq (one process) | lcm-memq | udpm (processes)");
    a.field("udpm_url", udpm_url, "LCM URL for udpm");
    a.field("stall_timeout_ms", stall_timeout_ms, "udpm: a process with no input for this long fails the run [ms]");
    a.check(stall_timeout_ms >= 100 && stall_timeout_ms <= 3'600'000, "must be between 100 and 3600000");
    a.list("faults", faults);  // udpm: faults injected on chosen channels (drop, duplicate, delay, corrupt, reorder)
  }
  // The URL the bus opens. An unpaced udpm run whose URL names no bundle option packs a
  // flush's messages into a few datagrams (bundle=1: on this machine 132x real time against
  // 61x; docs/reliability.md). A paced run, the one watched live with lcm-spy, keeps LCM's
  // one message a datagram. An explicit bundle=0 or bundle=1 in udpm_url wins.
  std::string url(double realtime) const {
    if (transport == Transport::udpm) {
      if (realtime > 0.0 || udpm_url.find("bundle=") != std::string::npos) return udpm_url;
      return udpm_url + (udpm_url.find('?') == std::string::npos ? "?" : "&") + "bundle=1";
    }
    if (transport == Transport::lcm_memq) return "lcm-memq://";
    return "memq://";
  }
};

struct Scenario {
  std::string name = "unnamed";
  std::string description;
  std::uint64_t seed = 1;
  double duration_s = 600.0;
  double frame_ms = 10.0;
  double realtime = 0.0;
  BusConfig bus;
  LogConfig log;
  sim::SimConfig sim;
  LemAvionics lem;
  CsmAvionics csm;
  DataLinkConfig data_link;  // the radio between the computers (data_link.hpp)
  VoicePadConfig voice_pad;  // the CSM crew reading the CMC's pad to the LEM's (voice_pad.hpp)
  std::vector<SequenceStep> sequence;
  std::vector<CrewAction> crew;  // the LEM crew's abort pushbuttons (crew_config.hpp)
  ground::AscentCaseSection ascent_case;  // applied after reading (tools/ground/ascent_case_section.hpp)
  ground::DescentCaseSection descent_case;  // applied after reading (tools/ground/descent_case_section.hpp)

  template <class A>
  void visit(A& a) {
    a.field("name", name, "scenario name");
    a.field("description", description, "what it shows, and the R-446 figure it reproduces");
    a.field("seed", seed, "scenario seed: every random source derives from it");
    a.field("duration_s", duration_s, "sim time to run [s]");
    a.check(duration_s > 0.0, "must be positive");
    a.field("frame_ms", frame_ms, "frame length [ms]; 10 ms is one AGC TIME3 tick");
    a.check(frame_ms >= 1.0 && frame_ms <= 100.0 && frame_ms * 1e6 == static_cast<double>(static_cast<std::int64_t>(frame_ms * 1e6)),
            "must be a whole number of nanoseconds between 1 and 100 ms");
    a.field("realtime", realtime, "0: lockstep as fast as possible; X: paced at X times real time");
    a.check(realtime >= 0.0, "must not be negative");
    a.child("bus", bus);
    a.child("log", log);
    a.child("ascent_case", ascent_case);
    a.child("descent_case", descent_case);
    a.check_struct(!(ascent_case.enabled && descent_case.enabled), "ascent_case and descent_case: enable one");
    a.child("sim", sim);
    a.child("lem", lem);
    a.check_struct(!lem.rr.enabled || sim.csm.enabled, "lem.rr tracks the CSM: the scenario has no CSM");
    // The landing radar's terrain sits at its own site on its own Moon: with the LEM on the
    // surface both must be the truth's, or the radar would see a different Moon.
    if (lem.lr.enabled) {
      const sim::MoonProfile moon = sim::moon_profile(sim.profile);
      a.check_struct(std::abs(lem.lr.moon.rate_radps - moon.rotation_rate_radps) <= 1e-12 * moon.rotation_rate_radps,
                     "lem.lr.moon.rate_radps differs from the rotation of sim.profile '" + std::string(cfg::name_of(sim.profile)) + "'");
      if (sim.lem.initial == sim::LemInitial::on_surface)
        a.check_struct(lem.lr.site.latitude_deg == sim.lem.site.latitude_deg &&
                           lem.lr.site.longitude_deg == sim.lem.site.longitude_deg,
                       "lem.lr.site (" + std::to_string(lem.lr.site.latitude_deg) + ", " +
                           std::to_string(lem.lr.site.longitude_deg) + " deg) differs from sim.lem.site (" +
                           std::to_string(sim.lem.site.latitude_deg) + ", " + std::to_string(sim.lem.site.longitude_deg) +
                           " deg): the LEM stands on the radar's terrain, set both");
    }
    a.child("csm", csm);
    a.check_struct(!csm.rr.enabled || sim.lem.enabled, "csm.rr tracks the LEM: the scenario has no LEM");
    // The CSM's retrieval (R-446 9.3.2) burns the SPS: the CSM must carry its propellant, and a
    // LEM to retrieve.
    if (csm.cmc.enabled && std::find(csm.cmc.programs.begin(), csm.cmc.programs.end(), "cmc_retrieval") != csm.cmc.programs.end()) {
      a.check_struct(sim.csm.enabled && sim.lem.enabled, "csm.cmc cmc_retrieval: the scenario needs both vehicles (sim.csm, sim.lem)");
      a.check_struct(sim.csm.mass.sps_propellant_lb > 0.0,
                     "sim.csm.mass.sps_propellant_lb: cmc_retrieval flies every correction on the SPS, which has no propellant (R-446 9.3.2 budgets 455 fps)");
    }
    a.child("data_link", data_link);
    a.child("voice_pad", voice_pad);
    a.list("sequence", sequence);  // steps after the end of the run are never reached
    for (const auto& st : sequence) {
      a.check_struct(!(st.vehicle == SequenceVehicle::lem && lem.lgc.enabled && lem.lgc.bus.publish_effectors),
                     "the sequence and lem.lgc both command the LEM's effectors");
      a.check_struct(!(st.vehicle == SequenceVehicle::lem && lem.backup_gn.enabled),
                     "the sequence and lem.backup_gn both command the LEM's effectors");
    }
    // The back-up G&N flies a LEM in flight from its injection (R-446 9.2.2), within the run.
    if (lem.backup_gn.enabled) {
      a.check_struct(sim.lem.enabled && sim.lem.initial != sim::LemInitial::on_surface,
                     "lem.backup_gn flies Delta V_1 after injection: sim.lem must start in flight (initial: injection, state or orbit)");
      if (lem.backup_gn.guidance == sim::backup_gn::Guidance::horizontal)
        a.check_struct(lem.backup_gn.t_dv1_s - lem.backup_gn.ignition_lead_s < duration_s,
                       "lem.backup_gn.t_dv1_s: the ignition (t_dv1_s - ignition_lead_s) is beyond duration_s");
      // R-446 9.2.3: the CSM computes the correction; its CMC must run the targeting.
      if (lem.backup_gn.guidance == sim::backup_gn::Guidance::voice_pad) {
        const auto& p = csm.cmc.programs;
        a.check_struct(sim.csm.enabled && csm.cmc.enabled && std::find(p.begin(), p.end(), "cmc_backup_targeting") != p.end(),
                       "lem.backup_gn.guidance voice_pad: the pad is the CMC's: fly csm.cmc with program cmc_backup_targeting");
        if (csm.cmc.enabled)
          a.check_struct(csm.cmc.backup_targeting.t1_s - csm.cmc.backup_targeting.lead_s < duration_s,
                         "csm.cmc.backup_targeting.t1_s: the pad (t1_s - lead_s) is computed after duration_s");
      }
    }
    a.list("crew", crew);  // the LEM crew's abort actions (crew_config.hpp)
    a.check_struct(crew.empty() || sim.lem.enabled, "crew: the crew is the LEM's: the scenario has no LEM");
  }

  // Every vehicle's units, LEM first: the runner builds the components from this list alone.
  std::array<VehicleUnits, 2> vehicles() const { return {lem.units(), csm.units()}; }

  // The effector channels some component publishes each frame (the truth waits for them).
  std::vector<std::string> commanded_channels() const {
    std::vector<std::string> out;
    for (const VehicleUnits& v : vehicles()) {
      bool cmd = v.has_computer() && v.computer->bus.publish_effectors;
      if (std::string_view(v.key) == "lem") cmd = cmd || lem.backup_gn.enabled;
      for (const auto& s : sequence) cmd = cmd || cfg::name_of(s.vehicle) == v.key;
      if (cmd) out.push_back(std::string(v.prefix) + "_EFFECTORS");
    }
    return out;
  }

  sim::time_ns frame_ns() const { return static_cast<sim::time_ns>(frame_ms * 1e6); }
  std::int64_t frames() const {
    return static_cast<std::int64_t>(sim::from_seconds(duration_s) / frame_ns()) + 1;
  }
};

// Loads a scenario file, applying `key.path=value` overrides first. Throws cfg::Error naming
// the file, the key path and the reason.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets);
// Parses YAML text (for tests and for a resolved scenario handed to a child process).
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name,
                        const std::vector<std::string>& sets = {});
std::string dump_scenario(Scenario& s);

}  // namespace bench
