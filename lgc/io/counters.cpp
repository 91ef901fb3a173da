#include "lgc/io/counters.hpp"

namespace lgc::io {
namespace {
struct CounterInfo {
  addr::address_t address;
  const char* name;
};
constexpr CounterInfo kInfo[kCounterCount] = {
    {addr::kTime1, "TIME1"},     {addr::kTime3, "TIME3"},     {addr::kTime4, "TIME4"},
    {addr::kTime5, "TIME5"},     {addr::kTime6, "TIME6"},     {addr::kCduX, "CDUX"},
    {addr::kCduY, "CDUY"},       {addr::kCduZ, "CDUZ"},       {addr::kOptX, "OPTX"},
    {addr::kOptY, "OPTY"},       {addr::kPipaX, "PIPAX"},     {addr::kPipaY, "PIPAY"},
    {addr::kPipaZ, "PIPAZ"},     {addr::kCduXCmd, "CDUXCMD"}, {addr::kCduYCmd, "CDUYCMD"},
    {addr::kCduZCmd, "CDUZCMD"}, {addr::kOptXCmd, "OPTXCMD"}, {addr::kOptYCmd, "OPTYCMD"},
    {addr::kGyroCmd, "GYROCMD"},  {addr::kThrust, "THRUST"},
};
}  // namespace

addr::address_t counter_address(Counter c) { return kInfo[static_cast<int>(c)].address; }
const char* counter_name(Counter c) { return kInfo[static_cast<int>(c)].name; }
bool is_cdu_counter(Counter c) {
  return c == Counter::kCduX || c == Counter::kCduY || c == Counter::kCduZ || c == Counter::kOptX ||
         c == Counter::kOptY;
}

bool minc(Erasable& e, addr::address_t a) {
  const word_t w = e.read(a);
  if (w == kSignBit) {  // 40000 (-16383) - 1 overflows to -0
    e.write(a, kMinusZero);
    return true;
  }
  if (w == kPlusZero) {  // +0 - 1 = -1
    e.write(a, sp_raw(-1));
    return false;
  }
  // Like the ones' complement adder: +1 - 1 gives -0.
  e.write(a, sp_raw(sp_value(w) - 1, sp_value(w) - 1 == 0));
  return false;
}

void count_ones_complement(Erasable& e, addr::address_t a, int n) {
  if (n == 0) return;
  // Each PINC adds one to the value and each MINC takes one away (-0 and +0 both read 0); a zero
  // reached by counting is -0 (-1 + 1 and +1 - 1, as the adder gives), except the overflow of
  // 37777 + 1, which is +0. Past an overflow the value goes on from zero in the same direction.
  std::int32_t r = sp_value(e.read(a)) + n;
  bool plus_zero_overflow = false;
  if (r > kSpMax) {
    r -= kSpMax + 1;
    plus_zero_overflow = true;
  } else if (r < -kSpMax) {
    r += kSpMax + 1;
  }
  e.write(a, sp_raw(r, !plus_zero_overflow));
}

void pcdu(Erasable& e, addr::address_t a) { e.write(a, static_cast<word_t>((e.read(a) + 1) & kWordMask)); }
void mcdu(Erasable& e, addr::address_t a) { e.write(a, static_cast<word_t>((e.read(a) + kWordMask) & kWordMask)); }

int dinc(Erasable& e, addr::address_t a) {
  const word_t w = e.read(a);
  if (w == kPlusZero || w == kMinusZero) return 0;
  const std::int32_t v = sp_value(w);
  // Reaching zero from the negative side leaves -0, as the hardware does.
  e.write(a, v > 0 ? sp_raw(v - 1) : sp_raw(v + 1, v + 1 == 0));
  return v > 0 ? 1 : -1;
}

std::int32_t cdu_count(word_t raw) {
  raw &= kWordMask;
  return raw & kSignBit ? static_cast<std::int32_t>(raw) - 32768 : static_cast<std::int32_t>(raw);
}

}  // namespace lgc::io
