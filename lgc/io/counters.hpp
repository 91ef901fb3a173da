#pragma once
// Counter increments: the hardware's PINC/MINC (ones' complement), PCDU/MCDU (two's complement,
// the CDU angle counters), and DINC (drive toward zero, emitting a pulse). Each is one "unprogrammed
// sequence" that takes a whole MCT from whatever program is running (cycle stealing); the caller
// (lgc::Computer) counts them.
//
// Which counter uses which sequence:
//   TIME1..TIME5, PIPAX/Y/Z, RHC, INLINK    PINC / MINC (15-bit ones' complement)
//   CDUX/Y/Z, OPTX/OPTY                      PCDU / MCDU (15-bit two's complement: 2^15 counts per
//                                            revolution, 39.55 arcsec per count)
//   TIME6, CDUXCMD..OPTXCMD, GYROCMD, THRUST DINC (count toward +-0, one output pulse per step)
#include <cstdint>

#include "lgc/erasable/erasable.hpp"

namespace lgc::io {

enum class Counter : std::uint8_t {
  kTime1, kTime3, kTime4, kTime5, kTime6,
  kCduX, kCduY, kCduZ, kOptX, kOptY,
  kPipaX, kPipaY, kPipaZ,
  kCduXCmd, kCduYCmd, kCduZCmd, kOptXCmd, kOptYCmd, kGyroCmd,
  kThrust,  // the descent engine's throttle command (Luminary THROTTLE: PIF pulses to the DECA)
};
inline constexpr int kCounterCount = 20;

addr::address_t counter_address(Counter c);
const char* counter_name(Counter c);
// True for the CDU angle counters (two's complement, PCDU/MCDU).
bool is_cdu_counter(Counter c);

// PINC: +1 in ones' complement. Returns true on overflow (37777 -> +0); the overflow is what
// carries TIME1 into TIME2 and what raises T3RUPT/T4RUPT/T5RUPT from TIME3/4/5. Inline: the
// timers take four of these every 10 ms, idle or not.
inline bool pinc(Erasable& e, addr::address_t a) {
  const word_t w = e.read(a);
  if (w == static_cast<word_t>(kSpMax)) {  // 37777 + 1 overflows to +0
    e.write(a, kPlusZero);
    return true;
  }
  if (w < static_cast<word_t>(kSpMax)) {  // positive: plain +1
    e.write(a, static_cast<word_t>(w + 1));
    return false;
  }
  // Negative: like the ones' complement adder, -1 + 1 gives -0 and -0 + 1 gives +1.
  if (w == kMinusZero) {
    e.write(a, 1);
    return false;
  }
  e.write(a, static_cast<word_t>(w + 1));  // complement of a magnitude one smaller
  return false;
}
// MINC: -1 in ones' complement. Returns true on overflow (40000 -> -0).
bool minc(Erasable& e, addr::address_t a);
// n PINCs (n > 0) or -n MINCs (n < 0) in one write, for |n| < 16384: the word the sequence of
// single increments leaves, its overflow included. A PIPA takes tens of pulses a frame in powered
// flight, and its counter is a word, not a loop (tests/lgc/test_exec_io.cpp holds this to the
// sequence for every word).
void count_ones_complement(Erasable& e, addr::address_t a, int n);
// PCDU/MCDU: +-1 modulo 2^15 (no overflow signal: the angle wraps).
void pcdu(Erasable& e, addr::address_t a);
void mcdu(Erasable& e, addr::address_t a);
// DINC: moves the counter one count toward zero. Returns the pulse emitted: +1 (POUT) for a
// positive count, -1 (MOUT) for a negative one, 0 (ZOUT, counter already +-0).
int dinc(Erasable& e, addr::address_t a);

// The value a CDU counter represents, as a signed count in -16384..16383.
std::int32_t cdu_count(word_t raw);

}  // namespace lgc::io
