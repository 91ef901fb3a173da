#pragma once
// The prelaunch aim point program as an LGC Executive job (lgc/exec, docs/lgc-executive.md): it
// runs in the computer's fixed point, its cost is the MCTs it charges, and its result is released
// at the emulated time the computation completes, like any job's output. R-446 computes the aim
// point and timing "during the next two hours prior to launch" (Sec. 5.2), so it is a low-priority
// background job that anything more urgent pre-empts. One step per family (above 180 deg, then
// below), so that a restart can resume at the second family.
//
// The prelaunch load is captured when the job is made (what the uplink or the surface navigation
// stored); reading it from named erasable is for when that load lives there.
#include <functional>

#include "lgc/exec/job.hpp"
#include "lgc/targeting/aimpoint.hpp"
#include "sim/core/time.hpp"

namespace lgc::targeting {

using AimpointDone = std::function<void(const AimpointResult&, sim::time_ns release)>;

JobSpec make_aimpoint_job(const AimpointInputs& in, const AimpointConfig& cfg, AimpointDone on_done,
                          int priority = 5);

}  // namespace lgc::targeting
