#pragma once
// The LEM crew's abort actions (scenario key `crew`, a list): which pushbutton they press and on
// what cue. The crew sees the world (the truth: the clock, the weight on the propellant gauges,
// the engine's chamber pressure, the tapemeters and the window), never the LGC's words; what
// they press reaches the LGC only as channel 30's discretes (lgcb::panel_t, crew.hpp).
//
//   cue                 the crew presses `delay_s` after
//   time                sim time at_s
//   landing_ignition    the landing's TIG, from the crew's pad (lem.lgc.landing.t_ignition_s, which the
//                       descent_case fills): an abort "at 300 s" of R-446 is cue landing_ignition, delay_s 300
//   weight_below        the LEM's weight falls to weight_lb (R-446 8.3.2: "Descent engine is shut off
//                       and the stage jettisoned immediately ... when the LEM weight reaches 11,000 pounds")
//   hover               the LEM's speed relative to the surface falls below hover_speed_fps under
//                       hover_below_ft above the site (R-446 Fig. 8.3's "after 60 seconds of hover":
//                       cue hover, delay_s 60)
//   descent_engine_out  the descent engine stops while it was firing, before any touchdown (a
//                       failure, or its tank run dry)
//   display             the DSKY shows verb `verb` and noun `noun` (flashing, if `flashing`): the
//                       crew reads the DSKY (LEM_DSKY_DISPLAY), as they read the panel
//
// The DSKY (lem.lgc.bus.dsky, program pinball): button `keys` keys `keys`, a string of DSKY keys
// (V VERB, N NOUN, E ENTR, R RSET, K KEY REL, C CLR, + and -, digits 0-9: "V37E12E"); button `pro`
// holds PRO for pro_hold_s. Keys go out one a frame at the keyboard's pace.
#include <cstdint>
#include <string>

#include <vector>

#include "sim/core/config.hpp"

namespace bench {

enum class CrewButton : std::int8_t { abort, abort_stage, keys, pro };
constexpr auto enum_names(CrewButton) { return cfg::names("abort", "abort_stage", "keys", "pro"); }
enum class CrewCue : std::int8_t { time, weight_below, hover, descent_engine_out, landing_ignition, display };
constexpr auto enum_names(CrewCue) {
  return cfg::names("time", "weight_below", "hover", "descent_engine_out", "landing_ignition", "display");
}

// The DSKY key codes of a key string (crew_config.hpp's letters), or the reason it is not one.
std::string dsky_key_codes(const std::string& keys, std::vector<std::int8_t>& codes);

struct CrewAction {
  CrewButton button = CrewButton::abort;
  CrewCue cue = CrewCue::time;
  double at_s = 0.0;
  double weight_lb = 11000.0;
  double hover_speed_fps = 1.0;
  double hover_below_ft = 500.0;
  double delay_s = 0.0;
  std::string keys{};       // button keys: the key string
  double pro_hold_s = 0.3;  // button pro: how long PRO is held
  int verb = 0, noun = 0;   // cue display: the verb and noun shown
  bool flashing = true;     // cue display: only while they flash (the computer asks)

  template <class A>
  void visit(A& a) {
    a.field("button", button, "abort (P70, the descent engine) | abort_stage (stage, P71) [-]");
    a.field("cue", cue, "time | weight_below | hover | descent_engine_out | landing_ignition [-]");
    a.field("at_s", at_s, "cue time: the sim time to press [s]");
    a.check(at_s >= 0.0, "must not be negative");
    a.field("weight_lb", weight_lb, "cue weight_below: the LEM weight to press at [lb] (R-446 8.3.2: 11,000)");
    a.check(weight_lb > 0.0, "must be positive");
    a.field("hover_speed_fps", hover_speed_fps, "cue hover: speed relative to the surface below which the LEM hovers [fps]");
    a.check(hover_speed_fps > 0.0 && hover_speed_fps <= 10.0, "must be within 0..10 fps");
    a.field("hover_below_ft", hover_below_ft, "cue hover: only below this height above the site [ft]");
    a.check(hover_below_ft > 0.0, "must be positive");
    a.field("delay_s", delay_s, "the press comes this long after the cue [s]");
    a.check(delay_s >= 0.0 && delay_s <= 3600.0, "must be within 0..3600 s");
    a.field("keys", keys, "button keys: DSKY keys, V N E R K C + - 0-9 (\"V37E12E\") [-]");
    std::vector<std::int8_t> codes;
    const std::string bad = dsky_key_codes(keys, codes);
    a.check(bad.empty(), bad);
    a.check(button != CrewButton::keys || !keys.empty(), "button keys needs a key string");
    a.field("pro_hold_s", pro_hold_s, "button pro: PRO held this long [s]");
    a.check(pro_hold_s >= 0.01 && pro_hold_s <= 10.0, "must be within 0.01..10 s");
    a.field("verb", verb, "cue display: the verb shown [-]");
    a.check(verb >= 0 && verb <= 99, "must be within 0..99");
    a.field("noun", noun, "cue display: the noun shown [-]");
    a.check(noun >= 0 && noun <= 99, "must be within 0..99");
    a.field("flashing", flashing, "cue display: only while verb and noun flash [-]");
  }
};

}  // namespace bench
