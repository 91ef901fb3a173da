#pragma once
// One emulated LGC on the bus, as a lockstep component (library lgcb::lgc_node): an
// lgc::Computer, its bus adapter (the only path between the computer and the world), the
// programs started at power-up (built through the program registry, lgc/programs/program_registry.hpp;
// none is P00), and the telemetry downlink.
//
//   in   FRAME_CLOCK, <V>_IMU (PIPA pulses), <V>_CDU (CDU pulses), <V>_RR_DATA, <V>_LR_DATA
//   out  <V>_CDU_DRIVE every frame; <V>_EFFECTORS every frame if lgc.bus.publish_effectors;
//        <V>_DOWNLINK (lgc_downlink_t) every lgc.downlink.period_cs
//
// It never subscribes to *_TRUTH: everything the LGC knows about the vehicles it computes from
// counters, channels and its pre-launch load (NodeTruthIsolation in tests/lgc/test_node_downlink.cpp).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include <lgcb/frame_clock_t.hpp>
#include <lgcb/lgc_downlink_t.hpp>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/exec/computer.hpp"
#include "lgc/io/bus_adapter.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/programs/servicer.hpp"
#include "sim/core/bus.hpp"
#include "sim/core/lockstep.hpp"

namespace lgc {

class LgcComponent final : public sim::Component {
 public:
  // The vehicle prefix is cfg.bus.vehicle ("LEM"). Starts cfg.programs in order through the
  // registry. Throws std::invalid_argument on a bad load or program list.
  LgcComponent(bus::Bus& b, const LgcConfig& cfg);
  std::string_view name() const override { return adapter_.name(); }
  bool ready(std::int64_t frame) const override { return adapter_.ready(frame); }
  void step(std::int64_t frame) override;

  Computer& computer() { return computer_; }
  const Computer& computer() const { return computer_; }
  // A started program by its type (programs::AscentProgram, programs::RendezvousProgram, ...),
  // or null if it was not listed.
  template <class P>
  const P* program() const { return programs_.find<P>(); }
  // SERVICER, if started (else null).
  const programs::Servicer* servicer() const { return programs_.find<programs::Servicer>(); }
  programs::Servicer* servicer() { return programs_.find<programs::Servicer>(); }  // e.g. to install the guidance
  downlink::List& downlink_list() { return list_; }
  double duty_max() const { return duty_max_; }
  const std::string& downlink_channel() const { return ch_downlink_; }

 private:
  void publish_downlink(const lgcb::frame_clock_t& clock);
  void apply_state_fault();
  void size_downlink_message();
  bool downlink_decodes_to_itself() const;

  bus::Bus& bus_;
  LgcConfig cfg_;
  Computer computer_;
  io::BusAdapter adapter_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  programs::StartedPrograms programs_;
  const ErasableVar* modreg_ = nullptr;
  downlink::List list_;
  std::string ch_downlink_;
  sim::time_ns downlink_period_ns_;
  double duty_max_ = 0;
  std::size_t alarms_sent_ = 0;
  std::size_t next_gojam_ = 0;  // index into cfg_.gojam_at_s
  bool state_fault_done_ = false;
  lgcb::lgc_downlink_t msg_{};
  bool names_hold_no_nul_ = false;  // the name and unit strings LCM writes whole (size_downlink_message)
};

// The defaults (LgcConfig{}: SERVICER, a frame waits for FRAME_CLOCK, <V>_CDU and <V>_IMU).
inline LgcConfig default_lgc_config() { return LgcConfig{}; }

}  // namespace lgc
