#pragma once
// The LGC's uplink receiver (program `uplink`, docs/csm-computer.md): the data link's words from
// the CMC arrive one a frame in INLINK with UPRUPT (lgc/io/bus_adapter.cpp). UPRUPT tests each
// word's triple redundancy as Luminary 099's UPRUPT did (KEYRUPT_UPRUPT: UPRPT1, UPTEST) and
// turns the UPLINK ACTY light on; a bad word locks the uplink out (UPLOCK) until an ERROR RESET
// (RSET) arrives, and the block it was in is refused. A good character goes to the character job
// (UPCHARIN, priority 30, Luminary's CHRPRIO), which assembles the V71 block into UPBUFF and, at
// V33 E, checks it whole (lgc/uplink/uplink_format.hpp): the count, the load type and its length,
// the checksum and the sequence number; only a block that passes every check is copied into its
// destination words, all in that one job step, whose writes the Executive releases together at
// its completion (a restart before then drops them all): a load is applied whole or not at all.
//
// Erasable block:
//   name      words  scale  what
//   UPSTATE   SP     B14    the block assembly's state (idle, verb, data, verb in a block)
//   UPWORD    SP     B14    the word (or verb) being keyed in
//   UPDIGIT   SP     B14    its digits so far
//   UPCOUNT   SP     B14    UPBUFF words so far
//   UPBUFF    SP x20 B14    the block's words (N, type, sequence, payload, checksum)
//   UPLOCK    SP     B14    1: locked out by a bad word, until RSET (FLAGWRD7 bit 4 in Luminary)
//   UPSEQ     SP     B14    the last applied load's sequence number
//   UPACC     SP     B14    loads applied
//   UPLAST    SP     B14    the last applied load's type
//   TUPLAST   DP     B28 cs the time it was applied
//   UPRJCCC, UPRJFMT, UPRJTRN, UPRJSUM, UPRJSEQ  SP B14: blocks refused, by the first check failed
//                           (triple redundancy, format, truncated, checksum, sequence)
// Destinations (by name; allocated here when no program listed before holds them): RLEM, VLEM,
// TLEM and RCSM, VCSM, TCSM (SERVICER's), UPTARR, UPRAIM (the target), UPDELV, UPTIG (the
// maneuver). No restart group: the assembly's state is whole in erasable after every step, and a
// character lost to a restart leaves its block short, so it is refused.
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/programs/program_registry.hpp"

namespace lgc::programs {

struct UplinkReadout {
  int applied = 0, last_sequence = 0, last_type = 0;
  int rejected[6] = {0, 0, 0, 0, 0, 0};  // by lgc::uplink::Reject
  bool locked = false;
};

class UplinkProgram {
 public:
  virtual ~UplinkProgram() = default;
  virtual void start() = 0;
  virtual UplinkReadout readout() const = 0;
};

std::unique_ptr<UplinkProgram> make_uplink_program(Computer& c);
std::unique_ptr<Started> start_uplink(StartContext& ctx);

}  // namespace lgc::programs
