#pragma once
// PINBALL's conversions between erasable words and the display's digits (Luminary's DSPDECVN,
// DSPOCTWD, the SF routines of the noun table), on the flight arithmetic: the scale factor is a DP
// constant (as SFOUTAB's) applied by DMP, the digits come out by whole-number steps charged as
// the basic instructions that form them. And the preparation of the nouns whose words the bench's
// programs do not keep (pinball_nouns.hpp), written into PINBALL's own display words.
#include <cstdint>

#include "lgc/erasable/registry.hpp"
#include "lgc/programs/pinball_nouns.hpp"

namespace lgc::programs::pinball {

// One register's digits: sign +1 / -1, 0 for no sign; digit -1 for a blank.
struct Register {
  int sign = 0;
  std::int8_t digit[5] = {-1, -1, -1, -1, -1};
};

// The word a component shows ("A|B": the first that is allocated), or null.
const ErasableVar* find_word(const ErasableRegistry& reg, const char* name);

// Forms register `r` (0..2) of noun `n` from its word; `octal_verb` for V01-V05. `missing`: the
// word is not allocated in this computer (its program is not running; the register is blank);
// `refused`: the noun's class refuses the verb (decimal-only with an octal verb, octal-only with a
// decimal verb): OPR ERR.
enum class Formed : std::uint8_t { ok, missing, refused };
Formed format(const Erasable& e, const ErasableRegistry& reg, const Noun& n, int r, bool octal_verb, Register& out);

// The display value of component c as the flown conversion would show it, as a signed whole
// number of its last digit (XXXX.X ft/s: tenths of ft/s), and in double from the same word
// (read_dp: the second method the tests compare against).
std::int64_t display_count(const Erasable& e, const ErasableVar& v, const Component& c);

// Loads: an octal component from its entry, an HMS noun from three entries (h, min, s x 100).
// False when the entry does not fit (OPR ERR).
bool load_octal(Erasable& e, const ErasableVar& v, const Component& c, std::int32_t octal_value);
bool load_hms(Erasable& e, const ErasableVar& v, std::int32_t hours, std::int32_t minutes, std::int32_t centiseconds);

// The prepared nouns' words (N54, N62, N65, N68, N76, N77), from the words the programs keep, on the
// flight arithmetic. False when a word it needs is not in this computer (the program is not
// running): OPR ERR.
bool prepare(const Noun& n, Erasable& e, const ErasableRegistry& reg);

// PINBALL's display words (allocated by Pinball).
void allocate_display_words(ErasableRegistry& reg);

}  // namespace lgc::programs::pinball
