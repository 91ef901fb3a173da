#pragma once
// What the truth simulation reports from one advance: exact event times, fixed capacity (no
// heap in the frame loop).
#include <array>
#include <cstdint>

#include "sim/core/time.hpp"

namespace sim {

enum class Vehicle : std::uint8_t { lem, csm };

enum class Engine : std::uint8_t { ascent, descent, sps, rcs };

enum class EventKind : std::uint8_t {
  engine_on,            // engine: which one
  engine_off,           // engine; value = thrust-termination impulse applied [m/s]
  propellant_depleted,  // engine stopped because its tank ran dry
  staged,               // value = mass jettisoned with the descent stage [kg]
  liftoff,              // LEM thrust exceeded its weight on the surface
  impact,               // reached the surface in flight; value = speed [m/s]; the run ends
  touchdown,            // LEM landed (contact within sim.lem.touchdown's limits); value = sink
                        // rate relative to the surface [m/s, > 0 descending]; the run goes on
};

// A landing, as the truth saw it (VehicleTruth::touchdown()): the contact and, once the crew's
// engine stop has come (at contact unless sim.lem.touchdown.engine_stop_delay_s), what is left.
// Velocities are relative to the rotating surface, split along the local vertical at contact.
struct Touchdown {
  time_ns t_ns = 0;                    // contact (the exact root, rounded to the ns)
  std::array<double, 3> r_mci_m{};     // position at contact
  std::array<double, 3> v_mci_mps{};   // inertial velocity at contact
  double vertical_mps = 0.0;           // up positive: a landing sinks, so it is < 0
  double horizontal_mps = 0.0;         // magnitude of the horizontal part
  bool engine_stopped = false;         // the crew's engine stop has come
  time_ns engine_stop_t_ns = 0;        // when (valid if engine_stopped)
  double mass_kg = 0.0;                // at the engine stop (at contact until then)
  double descent_propellant_kg = 0.0;  // left in the descent tank, likewise
};

struct Event {
  time_ns t_ns = 0;  // exact event time (rounded to the ns for events inside a frame)
  Vehicle vehicle = Vehicle::lem;
  EventKind kind = EventKind::engine_on;
  Engine engine = Engine::ascent;
  double value = 0.0;
};

struct AdvanceResult {
  static constexpr int kMaxEvents = 16;
  std::array<Event, kMaxEvents> events{};
  int count = 0;
  int dropped = 0;     // events beyond kMaxEvents (counted, not stored)
  bool ended = false;  // a vehicle hit the surface: the run ends (not a touchdown)
  void add(const Event& e) {
    if (e.kind == EventKind::impact) ended = true;
    if (count < kMaxEvents) events[static_cast<std::size_t>(count++)] = e;
    else ++dropped;
  }
};

}  // namespace sim
