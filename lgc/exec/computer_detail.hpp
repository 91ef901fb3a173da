#pragma once
// Private to lgc::Computer's sources (computer.cpp: construction, the bench and program sides,
// Executive and Waitlist calls, restarts; computer_frame.cpp: the frame, the bodies and their
// release): timer constants, the drive counters, the erasable journal guard.
#include <cstdint>

#include "lgc/exec/computer.hpp"

namespace lgc::computer_detail {

inline constexpr mct_t kNever = INT64_MAX;
inline constexpr sim::time_ns kTickNs = sim::kNsPerCentisecond;  // TIME1/3/4/5 count centiseconds
inline constexpr sim::time_ns kTime6TickNs = 625'000;            // TIME6 counts at 1600 per second
inline constexpr std::int32_t kTimerOverflow = 16384;            // a PINC from 37777 overflows

constexpr int idx(Interrupt i) { return static_cast<int>(i); }

// The CDU and gyro drive counters and the channel-14 bit that sends each one out.
struct Drive {
  io::Counter counter;
  io::ChannelBit enable;
};
// One uplink word shifted into INLINK: the leading 1 and 15 data bits, a SHINC/SHANC steal each.
inline constexpr mct_t kUplinkShiftSteals = 16;
inline constexpr std::uint16_t kDriveMask = 077010;  // channel 14 bits 10-15 and 4 (THRUST)
inline constexpr Drive kDrives[] = {
    {io::Counter::kCduXCmd, io::chan::kDriveCduX}, {io::Counter::kCduYCmd, io::chan::kDriveCduY},
    {io::Counter::kCduZCmd, io::chan::kDriveCduZ}, {io::Counter::kOptYCmd, io::chan::kDriveOptY},
    {io::Counter::kOptXCmd, io::chan::kDriveOptX}, {io::Counter::kGyroCmd, io::chan::kGyroActivity},
    {io::Counter::kThrust, io::chan::kDriveThrust},
};

// Restores erasable after a body runs, whatever way it leaves (see Erasable's journal).
class JournalGuard {
 public:
  JournalGuard(Erasable& e, Erasable::Journal& j) : e_(e) { e_.begin_journal(j); }
  ~JournalGuard() { e_.end_journal_and_roll_back(); }
  JournalGuard(const JournalGuard&) = delete;
  JournalGuard& operator=(const JournalGuard&) = delete;

 private:
  Erasable& e_;
};

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

}  // namespace lgc::computer_detail
