#pragma once
// The stamp a framed (udpm) bus appends to every LCM payload it sends, after the payload, so an
// LCM decoder (lcm-spy, liblcm, the Python types) reads the message and ignores it. 32 bytes,
// big-endian like LCM:
//   u64 run_id     the run (isolation: a receiver drops another run's messages as foreign)
//   i64 frame      the lockstep frame of the step that published it
//   u16 node       the sending process (a process ignores its own looped-back datagrams)
//   u16 publisher  the component's index in the run's lockstep order (kControl: hello, end)
//   u32 seq        its index among the messages of that step (a marker: the step's count)
//   u32 crc        CRC-32 (IEEE 802.3) of the payload: a changed byte is detected
//   u32 magic      "LGCB"
#include <array>
#include <cstddef>
#include <cstdint>

namespace bus {

struct Stamp {
  std::uint64_t run_id = 0;
  std::int64_t frame = 0;
  std::uint16_t node = 0;
  std::uint16_t publisher = 0;
  std::uint32_t seq = 0;
  std::uint32_t crc = 0;
};

constexpr int kStampSize = 32;
constexpr std::uint32_t kStampMagic = 0x4C474342u;  // "LGCB"
constexpr std::uint16_t kControl = 0xFFFF;

namespace stamp_detail {
inline void put(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = n - 1; i >= 0; --i, v >>= 8) p[i] = static_cast<std::uint8_t>(v & 0xFF);
}
inline std::uint64_t get(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}
inline const std::array<std::uint32_t, 256>& crc_table() {
  static const std::array<std::uint32_t, 256> t = [] {
    std::array<std::uint32_t, 256> r{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      r[i] = c;
    }
    return r;
  }();
  return t;
}
}  // namespace stamp_detail

// CRC-32 as in zlib and Ethernet (reflected polynomial 0xEDB88320).
inline std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  const auto& t = stamp_detail::crc_table();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = t[(c ^ data[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

inline void write_stamp(std::uint8_t* p, const Stamp& s) {
  using stamp_detail::put;
  put(p, s.run_id, 8);
  put(p + 8, static_cast<std::uint64_t>(s.frame), 8);
  put(p + 16, s.node, 2);
  put(p + 18, s.publisher, 2);
  put(p + 20, s.seq, 4);
  put(p + 24, s.crc, 4);
  put(p + 28, kStampMagic, 4);
}

// Reads the stamp at the end of `size` bytes; false if there is none (not a bench datagram).
inline bool read_stamp(const std::uint8_t* data, int size, Stamp& s) {
  using stamp_detail::get;
  if (size < kStampSize) return false;
  const std::uint8_t* p = data + size - kStampSize;
  if (get(p + 28, 4) != kStampMagic) return false;
  s.run_id = get(p, 8);
  s.frame = static_cast<std::int64_t>(get(p + 8, 8));
  s.node = static_cast<std::uint16_t>(get(p + 16, 2));
  s.publisher = static_cast<std::uint16_t>(get(p + 18, 2));
  s.seq = static_cast<std::uint32_t>(get(p + 20, 4));
  s.crc = static_cast<std::uint32_t>(get(p + 24, 4));
  return true;
}

}  // namespace bus
