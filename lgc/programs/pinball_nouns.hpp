#pragma once
// PINBALL's noun table (Luminary 099 PINBALL_NOUN_TABLES: NNADTAB, NNTYPTAB, IDADDTAB, RUTMXTAB):
// for each noun, its components, the erasable word each shows and the scale-factor class that
// turns the word into the display's digits and unit. The words are the bench's own (docs/lgc-dsky.md
// has the table against Luminary's); a noun whose words the bench has no program for computes
// them in a preparation step (pinball_prep.cpp) into PINBALL's display words, as the flown
// programs' display routines did (ABVEL, XRANGE, RANGE/RRATE/RTHETA...).
#include <cstdint>
#include <span>

namespace lgc::programs::pinball {

// The SF routine (Luminary's RUTMXTAB/NNTYPTAB codes, by name).
enum class Fmt : std::uint8_t {
  none,      // spare component: blank register
  octal,     // OCTAL ONLY: 5 octal digits of the SP word
  cdu_deg,   // CDU DEGREES XXX.XX: a CDU counter (15-bit two's complement, 2^15 counts a revolution)
  deg360,    // DP/SP DEGREES (360) XXX.XX: a fraction of a revolution shown 0..359.99
  hms,       // HOURS, MINUTES, SECONDS: the one word shown as 00XXX h, 000XX min, 0XX.XX s
  min_sec,   // MINUTES (MOD 60) D1D2, D3 blank, SECONDS D4D5, limited to 59b59
  decimal,   // an ARITH DP class: sign and 5 digits, `decimals` of them after the point
};

// One component: the word shown and its scale-factor class.
struct Component {
  const char* word = "";    // erasable name ("" for a spare component); "TIME2" is the DP TIME2/TIME1
  std::int8_t index = 0;    // element of the word: SP offset or DP index
  bool dp = true;           // a DP word (else SP)
  Fmt fmt = Fmt::none;
  double per_unit = 1.0;    // display unit per the word's own unit (m/cs -> ft/s: 100/0.3048)
  std::int8_t decimals = 0; // digits after the point (XXXX.X: 1)
  const char* sf = "";      // Luminary's SF constant name (VELOCITY3, POSITION5, ...)
  const char* unit = "";    // the display's unit
};

struct Noun {
  int number;
  const char* name;  // Luminary's noun name
  int components;
  Component c[3];
  bool no_load;      // Luminary's "NO LOAD" bit
  bool prepared;     // its words are computed by pinball_prep before each display
};

std::span<const Noun> noun_table();
const Noun* find_noun(int number);

}  // namespace lgc::programs::pinball
