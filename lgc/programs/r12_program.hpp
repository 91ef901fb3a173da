#pragma once
// R12, the landing radar in the loop, LGC side (Luminary 099 SERVICER's LR chain, MUNRETRN ...
// VELUPDAT, LRHTASK, LRHJOB, LRVJOB, HIGATASK, SETPOS1/2; docs/descent-guidance.md 11.2-11.5).
// Program `r12` (program_table.cpp): needs the LR (bus.publish_lr_cmd, lem.lr), runs in SERVICER;
// its pad load is `lem.lgc.lr_update` (lr_update_config.hpp). The LGC sees only the LR words,
// channel 33's discretes, the PIPAs and the CDUs.
//
// Each SERVICER pass, after Average-G and before the guidance (Servicer::set_update):
//   - READLR is set on the first pass with HCALC = |R| - |RLS| below read_altitude_ft (35,000 ft);
//     from the next interval one altitude reading per pass is requested 10 cs before READACCS
//     (a Waitlist task, LRHTASK: the bench's LR answers 80 ms after the request, so the word is
//     taken at about PIPTIME, as Luminary's 50 ms-early LRHJOB was).
//   - READVEL is set below read_speed_fps (2,000 fps); then one velocity axis per pass, Z, Y, X
//     in turn (VSELECT), requested 5 cs after the pass (LRVJOB). RADARUPT keeps the time, the
//     CDUs and the PIPA counters at the word (RDGIMS), so the estimate is formed at the reading.
//   - The antenna position is checked (POS1CHK / POS2CHK): before high gate channel 33 must say
//     position 1, after it position 2 (while channel 12 bit 13 is set and the antenna has not
//     arrived, no update; 22 s without arriving: alarm 523); otherwise alarm 511 and no update.
//   - A reading taken in the last interval is incorporated (lr_update.hpp): POSUPDAT moves R by
//     WH (1 - H/LRHMAX) DELTAH along unit(R) and recomputes GDT/2 (MUNGRAV); VELUPDAT moves V by
//     W DELTAV along the beam. The reasonableness tests: the altitude's after high gate only, the
//     velocity's always; a failure within four readings of the last one sets the ALT / VEL
//     flash flag (HFAIL / VFAIL as coded), a pass clears it; a failed Z inhibits the next X.
//   - Data good: a reading without it (channel 33 LR range / velocity data good) is not used and
//     sets STILBADH / STILBADV to 2; the next two good readings are discarded (4 s: the wait
//     after data good returns). An altitude word more than 50 cs from PIPTIME (the SERVICER job
//     ran late and the word belongs to another interval) is not used (ours).
//
// The landing program's calls (from its guidance in the SERVICER job, or any job or task):
//   high_gate(ctx)              HIGATASK: past high gate, LR reading inhibited, antenna to
//                               position 2 (channel 12 bit 13); when channel 33 reports
//                               position 2, SETPOS2 takes the position-2 beams and reading resumes.
//   set_bypass(ctx, on)         LRBYPASS: no reading at all while on.
//   set_final_phases(ctx, on)   P65-P67: the velocity weight is LRWVFF.
//
// Erasable (Luminary's names where it had the word; LRSTAT/LRMODE bits and the counters ours):
//   LRSTAT    SP  B14      1 READLR, 2 READVEL, 4 altitude read requested, 8 velocity requested,
//                          16 altitude reading in (RNGEDBIT), 32 velocity reading in (VELDABIT),
//                          64 HMEAS on the high scale, 128 past high gate (PSTHIGAT), 256 NOLRREAD,
//                          512 HFLSHFLG, 1024 VFLSHFLG, 2048 VXINH, 4096 alarm 523 given
//   LRMODE    SP  B14      1 LRBYPASS, 2 LRINH (read and test, do not incorporate), 4 P65-P67
//   HMEAS, VMEAS  SP       the words (RNRAD, 15 bits)
//   MKTIME, LRVTIME DP B28 cs   their times
//   LRCDU     SP x3 B-1 rev    CDUX, CDUY, CDUZ at the velocity word;  PIPTEM SP x3 B14: the PIPAs
//   VSELECT, VSELREAD SP B14   the next axis, the axis of VMEAS (0 Z, 1 Y, 2 X)
//   STILBADH, STILBADV SP B14; LRLCTR, LRRCTR, LRMCTR, LRSCTR SP B14 (the tracker-fail counters)
//   HBEAMNB, VXBEAMNB, VYBEAMNB, VZBEAMNB  DP x3 B1  the beams in use (lr_beams.hpp)
//   DELTAH, HCALC DP B24 m;  DELTAV DP B7 m/cs (the last ones formed)
//   LRHREAD, LRHBAD, LRHREJ, LRHACC  SP B14   altitude readings taken (data good), returned
//                          without data good (or unusable), failed the test, incorporated;
//                          LRVREAD, LRVBAD, LRVREJ, LRVACC the same for velocity
//   LRWH, LRHMAX, DELQFIX, LRVMAX, LRVF, LRWV, LRWVF, LRWVFF  DP  the pad load (B0, B24 m, B7 m/cs)
//   THIGATE   DP  B28 cs   time of high_gate()
// Not done here (docs/descent-guidance.md 11): LR restarts (a restart drops a reading in flight
// and the next pass asks again), the double instance of SERVICER (reference_shadow) is not
// updated, the R10/R12 lights on the DSKY.
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/lr_update.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/programs/servicer.hpp"

namespace lgc::programs {

// The counters and last values, decoded (tests, summaries).
struct LrCounts {
  int h_read = 0, h_bad = 0, h_rejected = 0, h_accepted = 0;
  int v_read = 0, v_bad = 0, v_rejected = 0, v_accepted = 0;
  double deltah_m = 0, hcalc_m = 0, deltav_mps = 0;
  int lrstat = 0, lrmode = 0;
};

class R12 {
 public:
  static constexpr int kReadLr = 1, kReadVel = 2, kHReq = 4, kVReq = 8, kHIn = 16, kVIn = 32, kHighScale = 64,
                       kPastHighGate = 128, kNoLrRead = 256, kHFlash = 512, kVFlash = 1024, kVxInh = 2048,
                       kAlarm523 = 4096;
  static constexpr int kBypass = 1, kInhibit = 2, kFinal = 4;
  static constexpr int kAxisZ = 0, kAxisY = 1, kAxisX = 2;  // VSELECT's order

  // Allocates the erasable above and loads the pad values (the pre-launch load).
  R12(Computer& c, const LgcConfig& cfg);
  // Installs RADARUPT's handler and the SERVICER update.
  void start(Servicer& s);

  void high_gate(Context& ctx);
  void set_bypass(Context& ctx, bool on);
  void set_final_phases(Context& ctx, bool on);

  LrCounts counts() const;
  bool high_gate_reached() const { return (counts().lrstat & kPastHighGate) != 0; }
  // The beams in use: 1 until SETPOS2 ran, then 2.
  int beam_position() const { return beams_pos_; }

  // The SERVICER update (public for tests that drive it without a READACCS).
  void update(Context& ctx, const CycleInputs<fx::FlightArith>& in, NavState<fx::FlightArith>& s);
  void radarupt(Context& ctx);

 private:
  using F = fx::FlightArith;
  void request(Context& ctx, bool altitude);
  void setpos(Erasable& e, int position);
  void posupdat(Context& ctx, const CycleInputs<F>& in, NavState<F>& s, int& f, int mode);
  void velupdat(Context& ctx, const CycleInputs<F>& in, NavState<F>& s, int& f, int mode);
  LrWeights<F> weights(const Erasable& e) const;
  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit);

  Computer& c_;
  LrUpdateConfig cfg_;
  int period_cs_;
  int beams_pos_ = 1;
  const ErasableVar &lrstat_, &lrmode_, &hmeas_, &vmeas_, &mktime_, &lrvtime_, &lrcdu_, &piptem_, &vselect_,
      &vselread_, &stilbadh_, &stilbadv_, &lrlctr_, &lrrctr_, &lrmctr_, &lrsctr_, &hbeam_, &vxbeam_, &vybeam_,
      &vzbeam_, &deltah_, &hcalc_, &deltav_, &hread_, &hbad_, &hrej_, &hacc_, &vread_, &vbad_, &vrej_, &vacc_,
      &lrwh_, &lrhmax_, &delqfix_, &lrvmax_, &lrvf_, &lrwv_, &lrwvf_, &lrwvff_, &thigate_;
  // SERVICER's words R12 reads.
  const ErasableVar &cdutemp_, &rls_, &lunrot_, &piptime_;
};

// The registry's start (program_table.cpp): R12 on SERVICER, its counters and last DELTAH,
// DELTAV, HCALC on the downlink.
std::unique_ptr<Started> start_r12(StartContext& ctx);

}  // namespace lgc::programs
