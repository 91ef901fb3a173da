#include "lgc/programs/pinball_nouns.hpp"

namespace lgc::programs::pinball {
namespace {

constexpr double kFpsPerMpcs = 100.0 / 0.3048;  // m/cs -> ft/s
constexpr double kNmPerM = 1.0 / 1852.0;
constexpr double kFtPerM = 1.0 / 0.3048;
constexpr double kDegPerRev = 360.0;

// Luminary's SF classes, on the bench's words (pinball_nouns.hpp).
constexpr Component vel3(const char* w, int i = 0) { return {w, static_cast<std::int8_t>(i), true, Fmt::decimal, kFpsPerMpcs, 1, "VELOCITY3", "ft/s"}; }
constexpr Component pos5(const char* w) { return {w, 0, true, Fmt::decimal, kNmPerM, 2, "POSITION5", "nm"}; }
constexpr Component pos4(const char* w) { return {w, 0, true, Fmt::decimal, kNmPerM, 1, "POSITION4", "nm"}; }
constexpr Component pos7(const char* w) { return {w, 0, true, Fmt::decimal, kNmPerM, 1, "POSITION7", "nm"}; }
constexpr Component comp_alt(const char* w) { return {w, 0, true, Fmt::decimal, kFtPerM, 0, "COMPUTED ALTITUDE", "ft"}; }
constexpr Component dpdeg360(const char* w) { return {w, 0, true, Fmt::deg360, kDegPerRev, 2, "DP DEGREES (360)", "deg"}; }
constexpr Component spdeg(const char* w, int i) { return {w, static_cast<std::int8_t>(i), false, Fmt::deg360, kDegPerRev, 2, "CDU DEGREES", "deg"}; }
constexpr Component cdu(const char* w) { return {w, 0, false, Fmt::cdu_deg, 1.0, 2, "CDU DEGREES", "deg"}; }
constexpr Component octal(const char* w, int i) { return {w, static_cast<std::int8_t>(i), false, Fmt::octal, 1.0, 0, "OCTAL ONLY", ""}; }
constexpr Component hms(const char* w) { return {w, 0, true, Fmt::hms, 1.0, 2, "HMS", "h, min, s"}; }
constexpr Component min_sec(const char* w) { return {w, 0, true, Fmt::min_sec, 1.0, 0, "MIN/SEC", "min, s"}; }
constexpr Component spare() { return {}; }

// clang-format off
constexpr Noun kNouns[] = {
  // nn  Luminary's name                                  comps  components                                          no load  prepared
  {9,  "ALARM CODES",                                       3, {octal("FAILREG", 0), octal("FAILREG", 1), octal("FAILREG", 2)}, false, false},
  {18, "AUTO MANEUVER BALL ANGLES (the desired CDUs)",      3, {spdeg("CDUD", 0), spdeg("CDUD", 1), spdeg("CDUD", 2)},   true,  false},
  {20, "ICDU ANGLES",                                       3, {cdu("CDUX"), cdu("CDUY"), cdu("CDUZ")},                  true,  false},
  {33, "TIME OF IGNITION",                                  3, {hms("TIG|TLIFTOFF"), hms("TIG|TLIFTOFF"), hms("TIG|TLIFTOFF")}, false, false},
  {34, "TIME OF EVENT",                                     3, {hms("DSPTEM1"), hms("DSPTEM1"), hms("DSPTEM1")},        false, false},
  {36, "TIME OF AGC CLOCK",                                 3, {hms("TIME2"), hms("TIME2"), hms("TIME2")},              true,  false},
  {54, "RANGE, RANGE RATE, THETA",                          3, {pos5("RANGE"), vel3("RRATE"), dpdeg360("RTHETA")},      true,  true},
  {62, "ABSOLUTE VALUE OF VELOCITY, ALTITUDE RATE, ALTITUDE ABOVE PAD (the bench's ascent monitor)", 3,
       {vel3("VMAGDSP"), vel3("HDOTDSP"), comp_alt("HPADDSP")},                                  true,  true},
  {65, "SAMPLED AGC TIME",                                  3, {hms("SAMPTIME"), hms("SAMPTIME"), hms("SAMPTIME")},     true,  true},
  {68, "SLANT RANGE TO SITE, TIME TO GO, DELTA H",          3, {pos7("RANGEDSP"), min_sec("TTFDISP"), comp_alt("DELTAH")}, true, true},
  {76, "DESIRED HORIZ VEL, DESIRED RADIAL VEL, CROSS-RANGE", 3, {vel3("VTHETAD"), vel3("RDOTD"), pos4("XRANGE")},        true,  true},
  {77, "TIME TO ENGINE CUTOFF, VEL NORMAL TO CSM PLANE",    2, {min_sec("TGO"), vel3("YDOT"), spare()},                 true,  true},
};
// clang-format on

}  // namespace

std::span<const Noun> noun_table() { return kNouns; }

const Noun* find_noun(int number) {
  for (const auto& n : kNouns)
    if (n.number == number) return &n;
  return nullptr;
}

}  // namespace lgc::programs::pinball
