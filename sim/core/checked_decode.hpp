#pragma once
// A received message decoded without trusting its bytes: what every reader of bus bytes calls
// instead of lcm-gen's decode (the typed subscriptions, bus.hpp; FRAME_ACK, bus.cpp; the
// browser DSKY's keys, crew.cpp).
//
// lcm-gen's C++ decode throws on some malformed messages where it should return -1: a string
// of length 0 (LCM writes strlen + 1, so 0 is never sent) is assign(p, -1), std::length_error;
// a negative array count is a resize past max_size(), std::length_error too (fuzz_decode,
// 2026-12-24). Both are a failed decode here.
//
// lcm-gen's C++ decode resizes each variable-length array to its count before it reads a byte
// of it. One stray LEM_DOWNLINK message of 1,384 bytes announcing n_values = 50,331,648 made it
// allocate 1.86 GB (fuzz_decode, tests/fuzz/corpus/decode/regress-downlink-count-oom). On the
// wire every element takes at least a fixed number of bytes (an int32 4, a double 8, a string 5:
// its int32 length and its NUL), so a count that the bytes after it could not hold is refused
// here and the message is undecodable: what a decode then allocates is a small multiple of the
// message's own size.
//
// Only lgc_downlink_t and frame_ack_t have int32 counts. dsky_keys_t and uplink_words_t count in
// int16, at most 32,767 one- or two-byte elements, and every other type is fixed-size: they are
// always accepted (the template below).
#include <array>
#include <cstdint>
#include <new>
#include <stdexcept>

namespace lgcb {
class lgc_downlink_t;
class frame_ack_t;
}  // namespace lgcb

namespace bus {

// What a message's bytes announce: its int32 array counts in the order of the .lcm, as far as
// the bytes could be read, and whether every one fits the bytes after it.
struct AnnouncedCounts {
  std::array<std::int32_t, 2> counts{};
  int n_read = 0;
  bool fit = false;
};

// lgc_downlink_t: n_new_alarms (an int32 and an int64 each), n_values (a string, a double and a
// string each).
AnnouncedCounts announced_counts(const lgcb::lgc_downlink_t*, const std::uint8_t* data, int size);
// frame_ack_t: n_messages (a string each).
AnnouncedCounts announced_counts(const lgcb::frame_ack_t*, const std::uint8_t* data, int size);

template <class M>
bool array_counts_fit(const M*, const std::uint8_t*, int) {
  return true;
}
inline bool array_counts_fit(const lgcb::lgc_downlink_t* tag, const std::uint8_t* data, int size) {
  return announced_counts(tag, data, size).fit;
}
inline bool array_counts_fit(const lgcb::frame_ack_t* tag, const std::uint8_t* data, int size) {
  return announced_counts(tag, data, size).fit;
}

// True if `m` now holds the message in data[0, size); false if the bytes are not one (m is
// then unspecified: a reused message is reset by its caller).
template <class M>
bool checked_decode(M& m, const std::uint8_t* data, int size) {
  if (!array_counts_fit(&m, data, size)) return false;
  try {
    return m.decode(data, 0, size) >= 0;
  } catch (const std::length_error&) {
  } catch (const std::bad_alloc&) {
  }
  return false;
}

}  // namespace bus
