#pragma once
// P20's rendezvous-radar acquisition, one look at a time (R-446 Vol. II 7.4: "the LGC will command
// the rendezvous radar through the radar CDU's to point along the computed line of sight to the
// CSM ... radar lock-on is automatic. If radar tracking acquisition is not established after
// directing the antenna along the computed line of sight, the LGC generates a spiral type search
// pattern about this position to achieve lock-on"; and after a midcourse correction's attitude
// took the line of sight out of gimbal coverage, "reacquisition in these cases is the same
// procedure").
//
// The mark job looks every 2 s until the RR reports data good (channel 33) or the cycle ends.
// Each look is one of (channel 12: E = RR error counters enabled, A = autotrack enable; the bus
// adapter's RR mode in brackets):
//   track      data good: E off, A on [2]; the program then requests the reading.
//   designate  E on, A off [1]: the error counters drive the antenna to the computed line of sight
//              (2 s at the RR's 10 deg/s covers 20 deg). RNDRRC is re-read from OPTX/OPTY first:
//              E's rising edge starts the CDU's command from the antenna's angles.
//   autotrack  E off, A on [2] at the designated angles: locks if the CSM is in the beam.
//   search     E on, A on [3]: the radar's spiral about the designated angles. Started when an
//              autotrack look did not lock although the LEM held the commanded attitude at that
//              look and at the designation before it (the line of sight is known worse than the
//              half beam); while the LEM is still turning the old designate/autotrack pair
//              repeats instead, since a designation through an attitude not yet reached is not
//              along the line of sight. Each later look re-drives the centre by the difference
//              from RNDRRC alone: E stays on, so the CDU's command is still the centre, not the
//              antenna's place on the spiral (re-reading OPTX/OPTY here would move the centre by
//              the spiral's offset every look: the search never locked that way, docs/lgc-
//              rendezvous.md). The search runs on between mark cycles until lock.
// Loss of lock: no data good at a look although the last look tracked (e.g. a correction's thrust
// attitude took the CSM out of the gimbal limits and the antenna stopped at them). The look then
// designates again, and searches if that does not lock; the lock after a search or a loss is a
// reacquisition. Losses are seen at the looks only (every mark cycle, every 2 s while acquiring):
// a drop that relocks by itself between looks is not counted. All of this is our choice where
// R-446 is silent (the flown Luminary routines are not in our sources).
//
// Erasable (RRFLAG's RR bits: 4 error counters ours, 256 the LEM held its attitude at the
// designation, 512 an autotrack look at a held designation did not lock, 1024 searching, 2048
// tracking at the last look, 4096 the next lock is a reacquisition):
//   RRSRCH   SP  B14     searches started
//   RRLOSS   SP  B14     losses of lock seen
//   RRACQ    SP  B14     reacquisitions (locks after a search or a loss)
//   TRRSRCH  DP  B28 cs  time of the look that started the last search
//   TRRLOSS  DP  B28 cs  time of the look that saw the last loss
//   TRRACQ   DP  B28 cs  time of the look that saw the last reacquisition
#include <cstdint>
#include <cstdlib>

#include "lgc/erasable/layout.hpp"
#include "lgc/erasable/registry.hpp"
#include "lgc/exec/context.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/programs/cdu_angles.hpp"

namespace lgc::programs {

class RrAcquisition {
 public:
  static constexpr addr::address_t kOpt[2] = {addr::kOptX, addr::kOptY};  // RNDRRC's order: shaft, trunnion
  static constexpr int kOurs = 4, kHeld = 256, kLooked = 512, kSearch = 1024, kTracking = 2048, kReacq = 4096;
  // What describes channel 12's RR bits and the looks made with them (a restart clears them).
  static constexpr int kChannel12Bits = kOurs | kHeld | kLooked | kSearch;
  enum class Look { kTrack, kDesignate, kAutoTrack, kSearch };

  explicit RrAcquisition(ErasableRegistry& reg)
      : srch_(reg.allocate("RRSRCH", 1, 14, "")),
        loss_(reg.allocate("RRLOSS", 1, 14, "")),
        acq_(reg.allocate("RRACQ", 1, 14, "")),
        tsrch_(reg.allocate("TRRSRCH", 2, 28, "cs")),
        tloss_(reg.allocate("TRRLOSS", 2, 28, "cs")),
        tacq_(reg.allocate("TRRACQ", 2, 28, "cs")) {}

  void init(Erasable& e) const {
    for (const ErasableVar* v : {&srch_, &loss_, &acq_}) write_sp(e, *v, 0.0);
    for (const ErasableVar* v : {&tsrch_, &tloss_, &tacq_}) write_dp(e, *v, -1.0);
  }

  // One look. f: RRFLAG (updated); good: channel 33 RR data good; held: the LEM's CDUs read the
  // commanded attitude (the one the designation is computed through) to within held_counts;
  // want: the designated shaft, trunnion [counts]; rrc: RNDRRC. Sets channel 12 and returns the
  // look and, in drive, the counts for the OPTX/OPTY error counters.
  Look look(Context& ctx, int& f, bool good, bool held, std::int32_t held_counts, const std::int32_t want[2],
            const ErasableVar& rrc, std::int32_t drive[2]) const {
    Erasable& e = ctx.erasable();
    const double t_cs = static_cast<double>(ctx.time3_tick());
    drive[0] = drive[1] = 0;
    if (good) {
      if (f & kReacq) count(e, acq_, tacq_, t_cs);
      if (f & kOurs) ctx.set_channel(io::chan::kEnableRrErrorCounters, false);
      ctx.set_channel(io::chan::kRrAutotrackEnable, true);
      f = (f & ~(kOurs | kHeld | kLooked | kSearch | kReacq)) | kTracking;
      return Look::kTrack;
    }
    if (f & kTracking) {  // data good dropped since the last look
      count(e, loss_, tloss_, t_cs);
      f = (f & ~kTracking) | kReacq;
    }
    if (f & kSearch) {  // E stays on: RNDRRC is still the centre the CDU commands
      drive_centre(e, rrc, want, drive);
      return Look::kSearch;
    }
    if (!(f & kOurs) && (f & kLooked) && held) {
      count(e, srch_, tsrch_, t_cs);
      take_counters(ctx, rrc);
      ctx.set_channel(io::chan::kRrAutotrackEnable, true);
      f = (f & ~(kHeld | kLooked)) | kOurs | kSearch | kReacq;
      drive_centre(e, rrc, want, drive);
      return Look::kSearch;
    }
    if (!(f & kOurs)) {
      take_counters(ctx, rrc);
      ctx.set_channel(io::chan::kRrAutotrackEnable, false);
      f = (f & ~(kHeld | kLooked)) | kOurs | (held ? kHeld : 0);
      drive_centre(e, rrc, want, drive);
      return Look::kDesignate;
    }
    // Autotrack where the antenna was designated. The look counts towards a search only if the
    // antenna reached the designation (OPTX/OPTY read RNDRRC) with the attitude held throughout.
    bool there = true;
    for (int i = 0; i < 2; ++i)
      there = there && std::abs(wrap_counts(io::cdu_count(e.read(kOpt[i])) -
                                            get_cdu(e, static_cast<addr::address_t>(rrc.address + i)))) <= held_counts;
    ctx.set_channel(io::chan::kEnableRrErrorCounters, false);
    ctx.set_channel(io::chan::kRrAutotrackEnable, true);
    f = (f & ~(kOurs | kHeld)) | ((f & kHeld) && held && there ? kLooked : 0);
    return Look::kAutoTrack;
  }

  int searches(const Erasable& e) const { return static_cast<int>(read_sp(e, srch_)); }
  int losses(const Erasable& e) const { return static_cast<int>(read_sp(e, loss_)); }
  int reacquisitions(const Erasable& e) const { return static_cast<int>(read_sp(e, acq_)); }

 private:
  static void count(Erasable& e, const ErasableVar& n, const ErasableVar& t, double t_cs) {
    write_sp(e, n, read_sp(e, n) + 1);
    write_dp(e, t, t_cs);
  }
  // E on; the CDU starts its command from the antenna's angles at the rising edge, so RNDRRC does.
  static void take_counters(Context& ctx, const ErasableVar& rrc) {
    Erasable& e = ctx.erasable();
    ctx.set_channel(io::chan::kEnableRrErrorCounters, true);
    for (int i = 0; i < 2; ++i)
      put_cdu(e, static_cast<addr::address_t>(rrc.address + i), io::cdu_count(e.read(kOpt[i])));
  }
  static void drive_centre(Erasable& e, const ErasableVar& rrc, const std::int32_t want[2], std::int32_t drive[2]) {
    for (int i = 0; i < 2; ++i) {
      const auto a = static_cast<addr::address_t>(rrc.address + i);
      drive[i] = wrap_counts(want[i] - get_cdu(e, a));
      put_cdu(e, a, want[i]);
    }
  }

  const ErasableVar &srch_, &loss_, &acq_, &tsrch_, &tloss_, &tacq_;
};

}  // namespace lgc::programs
