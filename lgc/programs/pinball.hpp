#pragma once
// PINBALL: the LGC's verb-noun executive (Luminary 099 PINBALL_GAME_BUTTONS_AND_LIGHTS, KEYRUPT,
// T4RUPT's DSPOUT). Program `pinball` (program_table.cpp), config `lem.lgc.dsky`
// (DskyConfig), wiring `lem.lgc.bus.dsky`. docs/lgc-dsky.md.
//
// How it runs, all inside the emulated computer and charging its MCTs:
//   KEYRUPT1   reads the key code from channel 15 and NOVACs CHARIN (priority 30, Luminary's
//              CHRPRIO) with it: one job per keystroke, so keystrokes queue as jobs (a 1202
//              loses the ones waiting, as in flight).
//   CHARIN     the keystroke: VERB, NOUN, digits, +/-, CLR, ENTR, RSET, KEY REL; on ENTR the verb
//              runs in the same job (display conversion, loads, V37's program change).
//   T4RUPT     every 120 ms, or 20 ms while relay words wait: the alarm scan (FAILREG and the PROG
//              lamp), the PRO button (channel 32 bit 14, answered as V33), MODREG into the PROG
//              digits, and DSPOUT: one DSPTAB word out on channel 10.
//   MONITOR    V16's Waitlist task every second, NOVACing the display job again.
//
// The display lives in DSPTAB (12 words of erasable, the relay rows; bit 15 set = waiting for
// DSPOUT), so a restart keeps it; channel 11 carries KEY REL, V/N flash, OPR ERR.
//
// Programs ask the crew through request(): a flashing verb-noun, answered by PRO / V33 (proceed),
// V34 (terminate), V32 (recycle) or ENTR (enter, after a load), and they may start by V37 through
// add_v37().
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lgc/exec/computer.hpp"
#include "lgc/programs/program_registry.hpp"
#include "sim/core/config.hpp"

namespace lgc::programs {

struct DskyConfig {
  int charin_priority = 30;      // CHARIN's and the display jobs' priority (Luminary CHRPRIO)
  int t4rupt_period_cs = 12;     // T4RUPT when no relay word waits (Luminary 120MRUPT)
  int t4rupt_quick_cs = 2;       // T4RUPT while relay words wait (Luminary 20MRUPT)
  int monitor_period_cs = 100;   // V16's refresh (Luminary: once a second)
  int lamp_test_cs = 500;        // V35's lamp test duration
  // Programs in lgc.programs that start when the crew keys V37 E nn E instead of at power-up
  // (p12 as 12, p20 as 20: the table's major mode). Empty: all start at power-up.
  std::vector<std::string> v37;
  bool p12_go_no_go = false;     // P12 asks the crew's go before ignition (flashing V99 N33)
  double go_no_go_lead_s = 5.0;  // how long before the ignition time it asks

  template <class A>
  void visit(A& a) {
    a.field("charin_priority", charin_priority, "CHARIN and display job priority [-]");
    a.check(charin_priority >= 1 && charin_priority <= 40, "must be within 1..40");
    a.field("t4rupt_period_cs", t4rupt_period_cs, "T4RUPT period with no display output waiting [cs]");
    a.check(t4rupt_period_cs >= 1 && t4rupt_period_cs <= 100, "must be within 1..100 cs");
    a.field("t4rupt_quick_cs", t4rupt_quick_cs, "T4RUPT period while relay words wait [cs]");
    a.check(t4rupt_quick_cs >= 1 && t4rupt_quick_cs <= t4rupt_period_cs, "must be within 1..t4rupt_period_cs");
    a.field("monitor_period_cs", monitor_period_cs, "V16 monitor refresh [cs]");
    a.check(monitor_period_cs >= 10 && monitor_period_cs <= 1000, "must be within 10..1000 cs");
    a.field("lamp_test_cs", lamp_test_cs, "V35 lamp test duration [cs]");
    a.check(lamp_test_cs >= 10 && lamp_test_cs <= 3000, "must be within 10..3000 cs");
    a.field("v37", v37, "programs started by V37 E nn E instead of at power-up [-]");
    a.field("p12_go_no_go", p12_go_no_go, "P12 asks for the crew's go (V99 N33, PRO / V34) before ignition [-]");
    a.field("go_no_go_lead_s", go_no_go_lead_s, "the go is asked this long before the ignition time [s]");
    a.check(go_no_go_lead_s >= 0.0 && go_no_go_lead_s <= 600.0, "must be within 0..600 s");
  }
};

enum class Response : std::uint8_t { proceed, terminate, recycle, enter };
using ResponseFn = std::function<void(Context&, Response)>;

// What PINBALL did, for tests and the summary.
struct PinballCounts {
  int keys = 0;          // keystrokes CHARIN processed
  int opr_errors = 0;    // OPR ERR lit
  int displays = 0;      // noun displays formed
  int relay_words = 0;   // words DSPOUT sent to channel 10
  int responses = 0;     // flashing requests answered
  int v37 = 0;           // programs started by V37
};

class Pinball {
 public:
  Pinball(Computer& c, const DskyConfig& cfg);
  ~Pinball();
  // Installs KEYRUPT1 and T4RUPT, blanks the display.
  void start();

  // ---- the programs' side
  // A flashing display asking the crew; `fn` runs in the job that takes the answer. A request
  // while the crew holds the display (a V06 of their own) waits, with KEY REL lit.
  void request(Context& ctx, int verb, int noun, ResponseFn fn);
  // A program that starts by V37 E nn E: `start` runs at the release of the job that took the ENTR.
  void add_v37(int program, std::function<void()> start);

  // ---- decoded, for tests
  int verb() const;
  int noun() const;
  bool flashing() const;
  bool opr_err() const;
  const PinballCounts& counts() const { return counts_; }
  // The relay row words as DSPTAB holds them (bit 15 = waiting for DSPOUT), rows 1..12.
  std::uint16_t dsptab(int row) const;

 private:
  struct Impl;
  Computer& c_;
  DskyConfig cfg_;
  std::unique_ptr<Impl> impl_;
  PinballCounts counts_;
};

// The registry's start: PINBALL on the computer, and the V37 programs deferred to it.
std::unique_ptr<Started> start_pinball(StartContext& ctx);

}  // namespace lgc::programs
