#pragma once
// Emulated CPU time in whole Memory Cycle Times ("slots"), and its exact relation to sim time.
//
// One MCT is 11.71875 us = 46875/4 ns exactly, so slot m begins at m * 46875 / 4 ns. A sim time t
// maps to the first slot that begins at or after it: slot_ceil(t) = ceil(t * 4 / 46875). A 10 ms
// frame therefore holds 853 or 854 slots (853 1/3 on average: 854, 853, 853, ...), and no
// fraction of a cycle is ever lost between frames.
#include "lgc/mct.hpp"
#include "sim/core/time.hpp"

namespace lgc {

inline constexpr std::int64_t kMctNsNum = 46875;  // one MCT = 46875 / 4 ns
inline constexpr std::int64_t kMctNsDen = 4;

// Valid for t >= 0 (sim time starts at scenario start).
constexpr mct_t slot_ceil(sim::time_ns t) { return (t * kMctNsDen + kMctNsNum - 1) / kMctNsNum; }
// Sim time at which slot m begins, rounded up to the next whole nanosecond.
constexpr sim::time_ns slot_time(mct_t m) { return (m * kMctNsNum + kMctNsDen - 1) / kMctNsDen; }

static_assert(slot_ceil(sim::kNsPerCentisecond) == 854);
static_assert(slot_ceil(3 * sim::kNsPerCentisecond) == 2560);  // exactly 3 x 853 1/3
static_assert(slot_time(2560) == 3 * sim::kNsPerCentisecond);

}  // namespace lgc
