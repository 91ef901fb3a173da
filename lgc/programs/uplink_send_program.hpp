#pragma once
// The data link's sender (program `uplink_send`, csm.cmc.uplink_send, docs/csm-computer.md): the
// CMC's to the LEM, or the LGC's back to the CSM. At each configured time a job (UPSEND) composes
// a V71 block (lgc/uplink/uplink_format.hpp) from the computer's own erasable words (its state
// vectors of both vehicles, its target and maneuver pad),
// with its sequence number and checksum, into UPOUT; a Waitlist task (UPCHAR) then sends one
// character every char_interval_cs as an INLINK word on channel 34 (the downlink word register,
// DNTM1, standing for the computer's side of the data link), which the bus adapter publishes on
// <V>_UPLINK_TX. A block composed while the previous is still going out waits for it.
// Restart group 4 (phase 1 from power-up): a restart drops the block in flight and sets the loads'
// times again (uplink_send_program.cpp). The state words it sends are found by name when a program listed before holds them (SERVICER's
// RLEM ... TCSM); only the ones it allocates itself are written from the load at power-up.
//
// Erasable block:
//   name      words  scale  what
//   UPOUT     SP x20 B14    the block being sent (N, type, sequence, payload, checksum)
//   UPOCHR    SP     B14    the next character's index in the block
//   UPOBUSY   SP     B14    1 while a block is going out
//   UPOSEQ    SP     B14    the highest sequence number sent
//   UPOSENT   SP     B14    blocks sent whole
// Its state and pad words (RLEM, VLEM, TLEM, RCSM, VCSM, TCSM, UPTARR, UPRAIM, UPDELV, UPTIG)
// are the load's (lgc/uplink/destinations.hpp); the pad's are written at power-up from the config.
//
// burn_reports (the LGC's, docs/csm-computer.md "The LEM's burns reported to the CMC"): a Waitlist
// task (UPSBURN, every poll_s) looks at P20's MCCNT; a correction completed and not yet sent whole
// (no correction in progress) starts UPSEND for a maneuver load, whose step first writes the pad
// from P20's words: UPDELV = DVMEAS (the PIPA-sensed change, reference axes, B7 m/cs, the same
// words), UPTIG = (TIGNMC + TCUTMC) / 2, the burn's mid time (B28 cs). Its words:
//   UPOBFLG   SP     B14    1 the report's job started, 2 its block in flight
//   UPOBREP   SP     B14    corrections reported (their blocks sent whole)
//   UPOBPND   SP     B14    the correction count of the block in flight
// A restart (group 4) drops a report in flight with its block; UPOBREP still says it was not
// sent, so the next poll sends it again with a new sequence number (the CMC takes a burn once, by
// its TIG).
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/programs/program_registry.hpp"

namespace lgc::programs {

struct UplinkSendReadout {
  int sent = 0, last_sequence = 0;
  bool busy = false;
};

class UplinkSendProgram {
 public:
  virtual ~UplinkSendProgram() = default;
  virtual void start() = 0;
  virtual UplinkSendReadout readout() const = 0;
};

std::unique_ptr<UplinkSendProgram> make_uplink_send_program(Computer& c, const LgcConfig& cfg);
std::unique_ptr<Started> start_uplink_send(StartContext& ctx);

}  // namespace lgc::programs
