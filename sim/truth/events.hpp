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
  bool ended = false;  // a vehicle hit the surface: the run ends
  void add(const Event& e) {
    if (e.kind == EventKind::impact) ended = true;
    if (count < kMaxEvents) events[static_cast<std::size_t>(count++)] = e;
    else ++dropped;
  }
};

}  // namespace sim
