#pragma once
// A step's outputs, held until the emulated time its computation completes.
//
// Erasable writes are recorded by the Erasable journal; every other output (channel write, new
// job, Waitlist call, alarm, callback) is an Effect that remembers how many erasable writes came
// before it, so that release replays everything in program order. If one effect fails (no core
// set, no VAC area, Waitlist full), what came before it has happened and what came after has not:
// BAILOUT does not return.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lgc/erasable/erasable.hpp"
#include "lgc/exec/job.hpp"
#include "sim/core/time.hpp"

namespace lgc {

struct Effect {
  enum class Kind : std::uint8_t { kChannel, kSpawn, kWaitlist, kAlarm, kBailout, kCall, kPriority };
  Kind kind = Kind::kCall;
  std::size_t journal_mark = 0;  // erasable writes [.., journal_mark) precede this effect
  std::uint8_t channel = 0;
  std::uint16_t mask = 0;
  std::uint16_t value = 0;
  int number = 0;       // alarm code, new priority, or Waitlist delay [cs]
  std::int64_t due_tick = -1;  // kWaitlist by absolute time: the TIME3 tick (else -1: use number)
  JobSpec job;          // kSpawn
  std::string name;     // kWaitlist
  TaskFn task;          // kWaitlist
  std::function<void(sim::time_ns)> call;  // kCall: runs with the release time
};

struct EffectBatch {
  std::vector<Effect> effects;
  Erasable::Journal journal;
  void clear() {
    effects.clear();
    journal.writes.clear();
  }
};

}  // namespace lgc
