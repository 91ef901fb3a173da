#pragma once
// Bus faults: what a receiver drops and counts, and what a scenario may inject.
//
// Counted on the receiving side, per channel (summary.json `bus.faults`), by each process that
// reads the channel (has a subscriber for it; the main process's logger reads every channel),
// summed over the run's processes:
//   undecodable   the bytes do not decode as the subscriber's type (fingerprint, length)
//   foreign       not from this run: no bench trailer, or another run's id (another run or
//                 program on the same multicast URL)
//   corrupt       the trailer's CRC-32 does not match the payload (bytes changed on the way)
//   stale         from a frame already delivered: a duplicate group, a delayed message, or a
//                 message whose own frame field is older than the frame it is delivered in
//   out_of_range  a frame that cannot be: a trailer frame beyond the run's last frame, more than
//                 kMaxFramesAhead ahead of what the receiver has delivered from that publisher,
//                 or negative; a payload t_ns outside [0, end of the frame it is delivered in);
//                 a payload frame field later than that frame
//   duplicate     a second copy of a (frame, publisher, sequence) already held
//   lost          the group's marker lists it, it never arrived (or arrived corrupt)
//   reordered     arrived after a later message of its group (put back in order, not dropped)
//   bad_value     decodes, but holds a value its reader refuses (bus::BadValue, bad_value.hpp)
// Injected on the sending side of a udpm bus (summary.json `bus.injected`), from the scenario's
// bus.faults: drop, duplicate, delay (by delay_frames), corrupt (flip one payload byte), reorder
// (swap with the next message of the same step).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/core/config.hpp"

namespace bus {

enum class Fault : int { undecodable, foreign, corrupt, stale, out_of_range, duplicate, lost, reordered, bad_value, kCount };

inline const char* fault_name(Fault f) {
  static constexpr const char* kNames[] = {"undecodable", "foreign",   "corrupt", "stale",
                                           "out_of_range", "duplicate", "lost",    "reordered", "bad_value"};
  return kNames[static_cast<int>(f)];
}

// How far behind the others a sink's process (one that only records: the main process of a udpm
// run, with the summary and the logger) may run: the others wait for its step of frame k - 2
// before they go on from frame k (sim/core/lockstep.cpp).
constexpr std::int64_t kSinkLagFrames = 2;
// A trailer frame more than this ahead of the receiver's cursor for its publisher is out of
// range. A process delivers a sink's group kSinkLagFrames behind its own frame, and the sink's
// process may finish the frame the receiver is on before the receiver reaches the sink's place
// in it: one more frame; and one of slack.
constexpr std::int64_t kMaxFramesAhead = kSinkLagFrames + 2;

class FaultCounts {
 public:
  using Row = std::array<std::int64_t, static_cast<std::size_t>(Fault::kCount)>;
  void add(const std::string& channel, Fault f, std::int64_t n = 1) {
    rows_[channel][static_cast<std::size_t>(f)] += n;
  }
  void merge(const FaultCounts& o) {
    for (const auto& [ch, row] : o.rows_)
      for (std::size_t i = 0; i < row.size(); ++i) rows_[ch][i] += row[i];
  }
  const std::map<std::string, Row>& rows() const { return rows_; }
  std::int64_t total() const {
    std::int64_t n = 0;
    for (const auto& [_, row] : rows_)
      for (auto v : row) n += v;
    return n;
  }
  std::int64_t count(const std::string& channel, Fault f) const {
    const auto it = rows_.find(channel);
    return it == rows_.end() ? 0 : it->second[static_cast<std::size_t>(f)];
  }

 private:
  std::map<std::string, Row> rows_;
};

// One injected fault: on messages published on `channel` (an exact name) at frames
// frame, frame + every, ... (count of them), do `kind`.
// What an injected fault does to a message (FaultInjection::kind).
enum class InjectedFault : std::int8_t { drop, duplicate, delay, corrupt, reorder };
constexpr auto enum_names(InjectedFault) { return cfg::names("drop", "duplicate", "delay", "corrupt", "reorder"); }

struct FaultInjection {
  std::string channel;
  InjectedFault kind = InjectedFault::drop;
  std::int64_t frame = 0;
  std::int64_t count = 1;
  std::int64_t every = 1;
  std::int64_t delay_frames = 1;  // delay: sent after the marker of frame + delay_frames
  std::int64_t byte = -1;         // corrupt: payload byte flipped (-1: the middle one)

  bool applies(const std::string& ch, std::int64_t f) const {
    if (ch != channel || f < frame) return false;
    const std::int64_t d = f - frame;
    return d % every == 0 && d / every < count;
  }

  template <class A>
  void visit(A& a) {
    a.field("channel", channel, "channel name the fault acts on (exact)");
    a.check(!channel.empty(), "must name a channel");
    a.field("kind", kind, "drop | duplicate | delay | corrupt | reorder");
    a.field("frame", frame, "first frame it acts on [-]");
    a.check(frame >= 0, "must not be negative");
    a.field("count", count, "number of messages it acts on [-]");
    a.check(count >= 1 && count <= 1'000'000'000, "must be between 1 and 1e9");
    a.field("every", every, "frames between two of them [-]");
    a.check(every >= 1 && every <= 1'000'000'000, "must be between 1 and 1e9");
    a.field("delay_frames", delay_frames, "delay: frames the message is held [-]");
    a.check(delay_frames >= 1 && delay_frames <= 1000, "must be between 1 and 1000");
    a.field("byte", byte, "corrupt: payload byte flipped (-1: the middle one) [-]");
    a.check(byte >= -1 && byte < 65536, "must be -1 or a byte index below 65536");
  }
};

}  // namespace bus
