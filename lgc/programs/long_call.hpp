#pragma once
// LONGCALL (Luminary): a Waitlist task at a time however far ahead. The Waitlist holds 162.5 s
// (TIME3's 16,250 cs; lgc::Computer clamps a longer delay), so a later time is reached in hops of
// 160 s, each a task of its own (a restart clears them: the program's restart job arms again).
#include <string>
#include <utility>

#include "lgc/exec/computer.hpp"

namespace lgc::programs {

inline constexpr sim::time_ns kLongCallHopNs = 160 * sim::kNsPerSecond;

inline void long_call(Context& ctx, sim::time_ns t, std::string name, TaskFn fn) {
  if (t - ctx.time() > kLongCallHopNs) {
    ctx.waitlist_at(ctx.time() + kLongCallHopNs, "LONGCALL",
                    [t, name = std::move(name), fn = std::move(fn)](Context& c2) { long_call(c2, t, name, fn); });
  } else {
    ctx.waitlist_at(t, std::move(name), std::move(fn));
  }
}

// The same from power-up (no running task yet): the first hop is scheduled on the computer.
inline void long_call(Computer& c, sim::time_ns t, std::string name, TaskFn fn) {
  if (t > kLongCallHopNs) {
    c.schedule_task_at(kLongCallHopNs, "LONGCALL",
                       [t, name = std::move(name), fn = std::move(fn)](Context& c2) { long_call(c2, t, name, fn); });
  } else {
    c.schedule_task_at(t, std::move(name), std::move(fn));
  }
}

}  // namespace lgc::programs
