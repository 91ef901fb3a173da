#pragma once
// The alarm and restart logs: what the DSKY's PROG and RESTART lights and the downlink report.
//
// Alarm codes are kept as the DSKY shows them (octal digits read as a decimal number: 1202 means
// the display "01202").
#include <cstdint>
#include <vector>

#include "sim/core/time.hpp"

namespace lgc {

namespace alarm_code {
inline constexpr int kNoVacAreas = 1201;   // FINDVAC found no free VAC area
inline constexpr int kNoCoreSets = 1202;   // NOVAC/FINDVAC found no free core set
inline constexpr int kWaitlistFull = 1203; // WAITLIST called with 9 tasks already waiting
}  // namespace alarm_code

struct AlarmRecord {
  int code;
  sim::time_ns t_ns;
  bool bailout;  // followed by a software restart
};

enum class RestartKind : std::uint8_t { kSoftware, kHardware };

struct RestartRecord {
  sim::time_ns t_ns;
  RestartKind kind;
  int cause;  // alarm code of a software restart; 0 for a hardware restart
  int jobs_lost;
  int tasks_lost;
};

struct RestartCounts {
  int software = 0;
  int hardware = 0;
  int total() const { return software + hardware; }
};

}  // namespace lgc
