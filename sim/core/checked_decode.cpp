#include "sim/core/checked_decode.hpp"

namespace bus {
namespace {

// Minimum wire bytes of one element (LCM: big-endian scalars; a string is its int32 length,
// strlen + 1, then its bytes and the NUL).
constexpr std::int64_t kInt32 = 4, kInt64 = 8, kDouble = 8, kString = 5;
constexpr std::int64_t kHash = 8;  // the type fingerprint before every message

// A read-only walk over LCM bytes: skips fields, reads counts, and goes bad at the first
// field the bytes do not hold.
class Wire {
 public:
  Wire(const std::uint8_t* data, int size) : data_(data), left_(size < 0 ? 0 : size) {}

  bool skip(std::int64_t bytes) {
    if (bytes < 0 || bytes > left_) return false;
    data_ += bytes;
    left_ -= bytes;
    return true;
  }
  bool skip_string() {
    std::int32_t length = 0;
    return read_int32(length) && length >= 1 && skip(length);
  }
  bool read_int32(std::int32_t& v) {
    if (left_ < kInt32) return false;
    const std::uint32_t u = (std::uint32_t{data_[0]} << 24) | (std::uint32_t{data_[1]} << 16) |
                            (std::uint32_t{data_[2]} << 8) | std::uint32_t{data_[3]};
    v = static_cast<std::int32_t>(u);
    return skip(kInt32);
  }
  // A count of elements of at least element_bytes each, read and checked against what is left.
  bool read_count(AnnouncedCounts& out, std::int64_t element_bytes) {
    std::int32_t n = 0;
    if (!read_int32(n)) return false;
    out.counts[static_cast<std::size_t>(out.n_read++)] = n;
    return n >= 0 && n * element_bytes <= left_;
  }

 private:
  const std::uint8_t* data_;
  std::int64_t left_;
};

}  // namespace

AnnouncedCounts announced_counts(const lgcb::lgc_downlink_t*, const std::uint8_t* data, int size) {
  AnnouncedCounts out;
  Wire w(data, size);
  // t_ns, frame, erasable_t_ns; program, alarm_count, last_alarm_code; last_alarm_t_ns.
  if (!w.skip(kHash + 3 * kInt64 + 3 * kInt32 + kInt64)) return out;
  if (!w.read_count(out, kInt32 + kInt64)) return out;
  const std::int64_t n_new_alarms = out.counts[0];
  // new_alarm_codes, new_alarm_t_ns; restarts_software, restarts_hardware; duty_last,
  // duty_average, duty_mean, duty_max, stolen_mean; core_sets_in_use, vac_areas_in_use,
  // waitlist_tasks.
  if (!w.skip(n_new_alarms * (kInt32 + kInt64) + 2 * kInt32 + 5 * kDouble + 3 * kInt32)) return out;
  // names, values, units.
  out.fit = w.read_count(out, kString + kDouble + kString);
  return out;
}

AnnouncedCounts announced_counts(const lgcb::frame_ack_t*, const std::uint8_t* data, int size) {
  AnnouncedCounts out;
  Wire w(data, size);
  // t_ns, frame; node; kind.
  if (!w.skip(kHash + 2 * kInt64) || !w.skip_string() || !w.skip(1)) return out;
  out.fit = w.read_count(out, kString);  // channels
  return out;
}

}  // namespace bus
