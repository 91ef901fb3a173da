#pragma once
// The data link's format (docs/csm-computer.md, "The message"), shared by the CMC's sender
// (lgc/programs/uplink_send_program.cpp) and the LGC's receiver (lgc/programs/uplink_program.cpp):
// what one INLINK word is, which characters a block is made of, the block's words and its checks.
//
// One INLINK word carries one DSKY key code c (5 bits) three times, as the flown uplink did
// (Luminary 099 KEYRUPT_UPRUPT, UPRPT1/UPTEST): bits 15-11 c, bits 10-6 the complement of c,
// bits 5-1 c. A word whose three copies disagree fails the triple-redundancy test.
//
// A block is a V71 contiguous block load, as the ground's uplink (and R-446 9.2's CSM) sent one:
//   RSET, V 7 1 E, then each word of UPBUFF as five octal digits and E, then V 3 3 E.
// RSET first clears a lock-out left by a bad word (the flown ERROR RESET, code 22 octal) and ends
// any block a link outage cut short. UPBUFF's words (the bench's layout; P27's UPBUFF held 20):
//   0        N: the number of words after it (type, sequence, payload, checksum)
//   1        the load's type (LoadType: 1 LEM state, 2 CSM state, 3 target, 4 maneuver,
//            5 the LGC's LEM report, 6 the CMC's disagreement flag)
//   2        its sequence number (1, 2, ...: a load with a number not above the last applied is
//            refused: a replay or an old load)
//   3..N-1   the payload: the destination's erasable words, as they are in the sender's erasable
//   N        the checksum: the ones-complement sum of words 0..N-1 (end-around carry), negated,
//            so that words 0..N sum to -0 (the AGC's SUMCHECK form). The flown ground checked a
//            load on the downlink before it sent V33; the checksum stands for that check.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace lgc::uplink {

// DSKY key codes (5 bits), the set an uplink sends.
namespace key {
inline constexpr std::uint16_t kZero = 020, kVerb = 021, kRset = 022, kEntr = 034;
inline constexpr std::uint16_t digit(int d) { return d == 0 ? kZero : static_cast<std::uint16_t>(d); }
// The digit 0..9 of a key code, or -1.
inline constexpr int digit_of(std::uint16_t c) { return c == kZero ? 0 : (c >= 1 && c <= 9 ? c : -1); }
}  // namespace key

// One character as its INLINK word (c, ~c, c).
inline constexpr std::uint16_t inlink_word(std::uint16_t c) {
  c &= 037;
  return static_cast<std::uint16_t>((c << 10) | ((~c & 037) << 5) | c);
}
// The character of an INLINK word, or nothing when its three copies disagree (UPTEST).
inline constexpr std::optional<std::uint16_t> inlink_char(std::uint16_t w) {
  const std::uint16_t lo = w & 037, mid = (w >> 5) & 037, hi = (w >> 10) & 037;
  if (mid != (~lo & 037) || hi != lo) return std::nullopt;
  return lo;
}

// What a load carries and where it lands in the receiver's erasable (by name: the receiver finds
// each destination in its registry, or allocates it when no program of its own holds it).
enum class LoadType : std::uint16_t { lem_state = 1, csm_state = 2, target = 3, maneuver = 4, lem_report = 5, monitor_flag = 6 };
struct Destination {
  const char* name;
  int words;
  int scale_b;       // the word's scale (B), as the registry keeps it
  const char* unit;
};
struct LoadLayout {
  LoadType type;
  const char* what;
  std::array<Destination, 4> dest;  // in payload order; words 0 ends the list
  int payload_words() const {
    int n = 0;
    for (const auto& d : dest) n += d.words;
    return n;
  }
};
// The LEM's and CSM's states as SERVICER keeps them (RLEM B27 m, VLEM B5 m/cs, TLEM B28 cs);
// the target: T_A (B28 cs) and R_CM(T_A) (B27 m); the maneuver: Delta-V (B7 m/cs, reference axes)
// and its TIG (B28 cs). The monitoring's two (docs/csm-computer.md, "The disagreement flag"): the
// LGC's report of its LEM state with its navigation sigma (P20's SIGPOS, B24 m), 20 words, all of
// UPBUFF; and the CMC's judgement sent back: the flag, the distance between the two estimates
// (B24 m) and the time it was judged at (B28 cs).
inline constexpr Destination kNone{"", 0, 0, ""};
inline constexpr LoadLayout kLayouts[] = {
    {LoadType::lem_state, "LEM state vector", {{{"RLEM", 6, 27, "m"}, {"VLEM", 6, 5, "m/cs"}, {"TLEM", 2, 28, "cs"}, kNone}}},
    {LoadType::csm_state, "CSM state vector", {{{"RCSM", 6, 27, "m"}, {"VCSM", 6, 5, "m/cs"}, {"TCSM", 2, 28, "cs"}, kNone}}},
    {LoadType::target, "rendezvous target", {{{"UPTARR", 2, 28, "cs"}, {"UPRAIM", 6, 27, "m"}, kNone, kNone}}},
    {LoadType::maneuver, "maneuver command", {{{"UPDELV", 6, 7, "m/cs"}, {"UPTIG", 2, 28, "cs"}, kNone, kNone}}},
    {LoadType::lem_report,
     "the LGC's LEM state and sigma",
     {{{"RLEM", 6, 27, "m"}, {"VLEM", 6, 5, "m/cs"}, {"TLEM", 2, 28, "cs"}, {"SIGPOS", 2, 24, "m"}}}},
    {LoadType::monitor_flag,
     "the CMC's disagreement flag",
     {{{"MONFLAG", 1, 14, ""}, {"MONDIST", 2, 24, "m"}, {"TMONFLAG", 2, 28, "cs"}, kNone}}},
};
inline const LoadLayout* layout_of(std::uint16_t type) {
  for (const auto& l : kLayouts)
    if (static_cast<std::uint16_t>(l.type) == type) return &l;
  return nullptr;
}
inline constexpr int kHeaderWords = 3;        // N, type, sequence
inline constexpr int kBufferWords = 20;       // UPBUFF
inline constexpr std::uint16_t kMinusZero = 077777;

// Ones-complement sum with end-around carry (the AGC's adder).
inline constexpr std::uint16_t ones_add(std::uint16_t a, std::uint16_t b) {
  std::uint32_t s = static_cast<std::uint32_t>(a) + b;
  if (s > 077777) s = (s & 077777) + 1;
  return static_cast<std::uint16_t>(s & 077777);
}
inline std::uint16_t checksum_of(std::span<const std::uint16_t> words) {
  std::uint16_t s = 0;
  for (std::uint16_t w : words) s = ones_add(s, static_cast<std::uint16_t>(w & 077777));
  return static_cast<std::uint16_t>(~s & 077777);
}

// The block's UPBUFF words for a payload (N, type, sequence, payload, checksum).
inline std::vector<std::uint16_t> block_words(LoadType type, std::uint16_t seq, std::span<const std::uint16_t> payload) {
  std::vector<std::uint16_t> w;
  w.push_back(static_cast<std::uint16_t>(kHeaderWords - 1 + payload.size() + 1));
  w.push_back(static_cast<std::uint16_t>(type));
  w.push_back(static_cast<std::uint16_t>(seq & 077777));
  for (std::uint16_t p : payload) w.push_back(static_cast<std::uint16_t>(p & 077777));
  w.push_back(checksum_of(w));
  return w;
}

// The block's characters: RSET, V71E, each word as five octal digits and E, V33E.
inline std::vector<std::uint16_t> block_chars(std::span<const std::uint16_t> words) {
  std::vector<std::uint16_t> c{key::kRset, key::kVerb, key::digit(7), key::digit(1), key::kEntr};
  for (std::uint16_t w : words) {
    for (int sh = 12; sh >= 0; sh -= 3) c.push_back(key::digit((w >> sh) & 7));
    c.push_back(key::kEntr);
  }
  for (std::uint16_t k : {key::kVerb, key::digit(3), key::digit(3), key::kEntr}) c.push_back(k);
  return c;
}

// Why a block is refused (the receiver's counters, in this order on its downlink).
enum class Reject : int { none = 0, triple_redundancy, format, truncated, checksum, sequence };
inline constexpr std::string_view kRejectNames[] = {"", "UPRJCCC", "UPRJFMT", "UPRJTRN", "UPRJSUM", "UPRJSEQ"};

}  // namespace lgc::uplink
