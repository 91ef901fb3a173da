#pragma once
// The DSKY's wiring, as the computer sees it: the key codes of channel 15 and the relay words of
// channel 10 (OUT0). Both sides use it: PINBALL (lgc/programs/pinball*) forms the words, the bus
// adapter decodes them for lcmtypes/dsky_display_t's tool fields.
//
// Channel 10 word: bits 15-12 the relay word select AAAA (1..12), bit 11 B, bits 10-6 the digit
// code C, bits 5-1 the digit code D. Rows 1-11 carry the digits and the signs, row 12 the
// indicator lamps. The digit codes are Luminary's RELTAB (T4RUPT_PROGRAM, lower 5 bits of each
// entry): 0 -> 25, 1 -> 3, 2 -> 31, 3 -> 33, 4 -> 17, 5 -> 36, 6 -> 34, 7 -> 23, 8 -> 35, 9 -> 37
// (octal); 0 is a blank digit.
#include <array>
#include <cstdint>
#include <string>

#include "lgc/io/channel_bits.hpp"

namespace lgc::io::dsky {

inline constexpr std::uint16_t kDigitCode[10] = {025, 03, 031, 033, 017, 036, 034, 023, 035, 037};
inline constexpr std::uint16_t kBlank = 0;
inline constexpr int kRows = 12;      // relay word selects 1..12
inline constexpr int kLampRow = 12;   // the indicator lamps
inline constexpr std::uint16_t kBBit = 1u << 10;

constexpr std::uint16_t relay_word(int select, std::uint16_t bits11) {
  return static_cast<std::uint16_t>(((select & 017) << 11) | (bits11 & 03777));
}
constexpr int select_of(std::uint16_t w) { return (w >> 11) & 017; }
constexpr std::uint16_t c_of(std::uint16_t w) { return (w >> 5) & 037; }
constexpr std::uint16_t d_of(std::uint16_t w) { return w & 037; }

// ' ' for a blank, '0'-'9', '?' for a code the DSKY would show as a broken digit.
constexpr char digit_char(std::uint16_t code) {
  if (code == kBlank) return ' ';
  for (int i = 0; i < 10; ++i)
    if (kDigitCode[i] == code) return static_cast<char>('0' + i);
  return '?';
}

// Where each digit sits: its row and whether it is the C (high) or D (low) half.
struct DigitPos {
  std::int8_t row;
  bool c;
};
// Displays: 0 PROG, 1 VERB, 2 NOUN (2 digits each); 3 R1, 4 R2, 5 R3 (5 digits each).
inline constexpr DigitPos kProg[2] = {{11, true}, {11, false}};
inline constexpr DigitPos kVerb[2] = {{10, true}, {10, false}};
inline constexpr DigitPos kNoun[2] = {{9, true}, {9, false}};
inline constexpr DigitPos kReg[3][5] = {
    {{8, false}, {7, true}, {7, false}, {6, true}, {6, false}},
    {{5, true}, {5, false}, {4, true}, {4, false}, {3, true}},
    {{3, false}, {2, true}, {2, false}, {1, true}, {1, false}},
};
// The sign relays (B bits): + and - of R1, R2, R3.
inline constexpr std::int8_t kPlusRow[3] = {7, 5, 2};
inline constexpr std::int8_t kMinusRow[3] = {6, 4, 1};

// Row 12's lamp bits (1..11).
namespace lamp {
inline constexpr int kPrioDisp = 1, kNoDap = 2, kVel = 3, kNoAtt = 4, kAlt = 5, kGimbalLock = 6, kTracker = 8,
                     kProg = 9;
constexpr std::uint16_t mask(int bit) { return static_cast<std::uint16_t>(1u << (bit - 1)); }
}  // namespace lamp

// PRO: channel 32 bit 14, active low (T4RUPT samples it; Luminary PROCEEDE).
inline constexpr ChannelBit kProceed{032, 14, true};

// Key codes of channel 15 (lcmtypes/dsky_keys_t.lcm).
namespace key {
inline constexpr std::uint16_t k0 = 16, kVerb = 17, kRset = 18, kKeyRel = 25, kPlus = 26, kMinus = 27,
                               kEntr = 28, kClr = 30, kNoun = 31;
constexpr bool valid(int code) {
  return (code >= 1 && code <= 9) || code == k0 || code == kVerb || code == kRset || code == kKeyRel ||
         code == kPlus || code == kMinus || code == kEntr || code == kClr || code == kNoun;
}
// The digit of a digit key, or -1.
constexpr int digit(int code) { return code == k0 ? 0 : (code >= 1 && code <= 9 ? code : -1); }
}  // namespace key

// The display decoded from the last relay word of each row (rows 1..12 at index 0..11).
struct Decoded {
  std::string prog, verb, noun, r1, r2, r3;
  bool prog_lamp = false, gimbal_lock = false, no_att = false, tracker = false, alt = false, vel = false;
};

inline char digit_at(const std::array<std::uint16_t, kRows>& relay, DigitPos p) {
  const std::uint16_t w = relay[static_cast<std::size_t>(p.row - 1)];
  return digit_char(p.c ? c_of(w) : d_of(w));
}

inline Decoded decode(const std::array<std::uint16_t, kRows>& relay) {
  Decoded d;
  for (const auto& p : kProg) d.prog += digit_at(relay, p);
  for (const auto& p : kVerb) d.verb += digit_at(relay, p);
  for (const auto& p : kNoun) d.noun += digit_at(relay, p);
  std::string* regs[3] = {&d.r1, &d.r2, &d.r3};
  for (int r = 0; r < 3; ++r) {
    const bool plus = relay[static_cast<std::size_t>(kPlusRow[r] - 1)] & kBBit;
    const bool minus = relay[static_cast<std::size_t>(kMinusRow[r] - 1)] & kBBit;
    *regs[r] = plus && !minus ? "+" : (minus && !plus ? "-" : " ");
    for (const auto& p : kReg[r]) *regs[r] += digit_at(relay, p);
  }
  const std::uint16_t l = relay[kLampRow - 1];
  d.prog_lamp = l & lamp::mask(lamp::kProg);
  d.gimbal_lock = l & lamp::mask(lamp::kGimbalLock);
  d.no_att = l & lamp::mask(lamp::kNoAtt);
  d.tracker = l & lamp::mask(lamp::kTracker);
  d.alt = l & lamp::mask(lamp::kAlt);
  d.vel = l & lamp::mask(lamp::kVel);
  return d;
}

}  // namespace lgc::io::dsky
