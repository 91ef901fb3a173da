#pragma once
// P20's mark cycle (R-446 Vol. II 7.2.2, 7.4): every mark interval a Waitlist task (P20MARK)
// starts the mark job (priority 26), which
//   step 0  points the LEM (CALCGA: body +Z along the line of sight projected into the LEM's
//           orbit plane, +Y along minus the orbit normal, +X up) through the IMU CDU error
//           counters, designates the RR along the line of sight through the OPTX/OPTY error
//           counters, and, until the RR reports data good (channel 33), looks again every 2 s:
//           designate, autotrack, and the spiral search if those do not lock, with loss of lock
//           and reacquisition (rr_acquisition.hpp); once data good it tracks (error counters
//           off) and requests a reading (channel 13 select + radar activity): range rate, or
//           range in the terminal phase (7.2.4.2);
//   RADARUPT stores RNRAD and the OPTX, OPTY, CDUX, CDUY, CDUZ counters and the time (the mark);
//   step 1  waits for the mark (up to 1 s);
//   step 2  hands the reading to the navigation (rendezvous_navigation.hpp).
// A cycle is skipped while a midcourse correction or the terminal phase holds the attitude
// (7.2.4.1: marks resume after it).
//
// Erasable block:
//   name       words  scale        what
//   MARKMISS   SP     B14          mark cycles without a reading (no lock / no answer)
//   TRADAR     DP     B28 cs       time of the last reading (RADARUPT)
//   RDOTWORD   SP     B14          RNRAD of that reading (range-rate or range counts)
//   MARKCDU    SP x5  B-1 rev      OPTX (shaft), OPTY (trunnion), CDUX, CDUY, CDUZ at the reading
//   RNDRRC     SP x2  B-1 rev      the angles the RR CDU error counters have been driven to
//   RRSRCH, RRLOSS, RRACQ, TRRSRCH, TRRLOSS, TRRACQ: the acquisition's (rr_acquisition.hpp)
// Flag bits (RRFLAG, MarkCycle::kBits): 8 reading requested, 16 reading in, 64 range mark, 128
// its high scale; 4, 256..4096 the acquisition's (RrAcquisition).
// Restart group 5 (with P20's start, rendezvous_program.cpp): restart() re-establishes the cycle.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/rendezvous_navigation.hpp"
#include "lgc/programs/rr_acquisition.hpp"
#include "lgc/programs/mark_pointing.hpp"
#include "lgc/rendezvous/terminal_word_ops.hpp"

namespace lgc::programs::p20 {

template <class A>
class MarkCycle {
 public:
  static constexpr int kReadRequested = 8, kReadIn = 16, kRangeMark = 64, kRangeHighScale = 128;
  static constexpr int kAcquisitionBits =
      RrAcquisition::kOurs | RrAcquisition::kHeld | RrAcquisition::kLooked | RrAcquisition::kSearch |
      RrAcquisition::kTracking | RrAcquisition::kReacq;
  static constexpr int kBits = kReadRequested | kReadIn | kRangeMark | kRangeHighScale | kAcquisitionBits;
  // What a restart clears: channel 12's RR bits and a reading in flight (GOJAM resets 11-14).
  static constexpr int kRestartCleared = RrAcquisition::kChannel12Bits | kReadRequested | kReadIn | kRangeMark;

  MarkCycle(P20Common<A>& p, P20Links& links, RendezvousNavigation<A>& nav, const RendezvousConfig& cfg)
      : p_(p), links_(links), nav_(nav), cfg_(cfg), markmiss_(alloc("MARKMISS", 1, 14, "")),
        tradar_(alloc("TRADAR", 2, 28, "cs")), rdotword_(alloc("RDOTWORD", 1, 14, "")),
        markcdu_(alloc("MARKCDU", 5, -1, "rev")), rrc_(alloc("RNDRRC", 2, -1, "rev")), acq_(p.computer().registry()),
        held_counts_(static_cast<std::int32_t>(std::lround(cfg.rr_held_deg / 360.0 * kCountsPerRev))) {}

  void init(Erasable& e) const {
    acq_.init(e);
    write_sp(e, markmiss_, 0.0);
    write_dp(e, tradar_, -1.0);
  }

  void install_radarupt() {
    p_.computer().set_interrupt_handler(Interrupt::kRadarRupt, [this](Context& ctx) { radarupt(ctx); });
  }

  // P20's start: the first cycle after first_mark_s (the slew and the lock-on).
  void begin(Context& ctx) {
    next_mark_ns_ = ctx.time() + sim::from_seconds(cfg_.first_mark_s);
    ctx.waitlist(static_cast<int>(std::lround(cfg_.first_mark_s * 100.0)), "P20MARK", [this](Context& c2) { mark_task(c2); });
  }

  // Restart group 5's part: channels 12-14 were reset, so the RR error counters are off and their
  // commands dropped, and a radar reading in flight is lost; the acquisition starts again with a
  // designation (a track the restart broke is then seen as a loss of lock). The next cycle keeps
  // its time.
  int restart(Context& ctx, int f) {
    Erasable& e = ctx.erasable();
    f &= ~kRestartCleared;
    e.write(addr::kOptXCmd, kPlusZero);
    e.write(addr::kOptYCmd, kPlusZero);
    retrying_ = false;
    nav_.restart();
    ctx.waitlist_at(std::max(ctx.time() + sim::from_seconds(0.01), next_mark_ns_), "P20MARK",
                    [this](Context& c2) { mark_task(c2); });
    return f;
  }

  int misses(const Erasable& e) const { return static_cast<int>(read_sp(e, markmiss_)); }
  const RrAcquisition& acquisition() const { return acq_; }

 private:
  static constexpr mct_t kRadaruptMct = 30 * fx::cost_basis::kTwo;
  static constexpr int kRetryCs = 200;  // search: re-point and look again every 2 s
  static constexpr int kReadWaitCs = 10, kReadTimeoutCs = 100;

  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit) {
    return p_.computer().registry().allocate(n, words, scale, unit);
  }

  void mark_task(Context& ctx) {
    mct::charge(10 * fx::cost_basis::kTwo);
    cycle_start_ns_ = ctx.time();
    Erasable& e = ctx.erasable();
    if (links_.correction_holds_attitude(e) || links_.terminal_holds_attitude(e)) {
      // A correction holds the attitude: no marks this cycle (7.2.4.1: marks resume after it).
      // Between the terminal phase's thrust periods W is carried on below SERVICER meanwhile; not
      // during a midcourse correction, whose X update takes W from the navigator's time to the
      // ignition (midcourse_correction.hpp) and so needs it not carried past it.
      links_.note_mark_skipped(e);
      if (!links_.correction_holds_attitude(e)) nav_.carry(ctx);
    } else {
      ctx.novac("P20", cfg_.priority, [this](Context& c2) { return mark_job(c2); });
    }
    next_mark_ns_ = ctx.time() + sim::from_seconds(cfg_.mark_interval_s);
    ctx.waitlist(static_cast<int>(std::lround(cfg_.mark_interval_s * 100.0)), "P20MARK", [this](Context& c2) { mark_task(c2); });
  }

  Step mark_job(Context& ctx) {
    switch (ctx.step()) {
      case 0: return point(ctx);
      case 1: return wait_reading(ctx);
      default: return mark(ctx);
    }
  }

  // Step 0: point the LEM and the RR at the CSM (designate, autotrack, search: one look of
  // rr_acquisition.hpp); once the RR tracks, request the reading.
  Step point(Context& ctx) {
    Erasable& e = ctx.erasable();
    const ServicerWords& sv = p_.sv;
    mct::charge(kBookkeepingMct);
    if (ctx.step() == 0 && !retrying_) waited_cs_ = 0;
    if (links_.correction_holds_attitude(e)) {  // a correction took the attitude during the search
      retrying_ = false;
      links_.note_mark_skipped(e);
      return Step::done();
    }
    int f = flags(e, *p_.rrflag);
    // On the words (mark_pointing.hpp): SERVICER's RN, VN at PIPTIME and the CSM ephemeris there
    // by the LGC's Kepler.
    const auto t_cs = static_cast<std::int32_t>(rv::terminal::centiseconds(get<A, 28, fx::dim::Cs>(e, *sv.piptime)));
    // In the terminal phase its guidance owns the attitude (the braking attitude between thrust
    // periods keeps body +Z, the radar's face, on the CSM): the RR is designated through the
    // attitude the CDUs read.
    const bool terminal = links_.terminal_started();
    typename A::template Q<0, fx::dim::Rev> cdu[3]{};
    if (terminal)
      for (int i = 0; i < 3; ++i) cdu[i] = cdu_angle_word<A>(e, i);
    const MarkPointing aim = mark_pointing<A>(getv<A, 24, fx::dim::M>(e, *sv.rn), getv<A, 7, fx::dim::MPerCs>(e, *sv.vn),
                                             p_.csm_words(e, t_cs).first, read_refsmmat_a<A>(e, *sv.refsmmat), terminal, cdu);
    if (terminal) {
      for (int i = 0; i < 3; ++i) drive_imu_[i] = 0;
    } else if (!(f & P20Bits::kImuOurs)) {
      ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t now = sv.p12_cduc != nullptr && ctx.channels().test(io::chan::kEnableImuErrorCounters)
                                     ? get_cdu(e, at(*sv.p12_cduc, i))
                                     : io::cdu_count(e.read(cdu_reg(i)));
        put_cdu(e, at(*p_.cduc, i), now);
      }
      f |= P20Bits::kImuOurs;
    }
    if (!terminal)
      for (int i = 0; i < 3; ++i) drive_imu_[i] = drive_to(e, at(*p_.cduc, i), aim.imu_counts[i]);
    const bool good = ctx.channels().test(io::chan::kRrDataGood);
    // The LEM holds the attitude the designation is computed through when its CDUs read the
    // commanded angles (to within rr_held_deg): only then does a designation that does not lock
    // call for the search (rr_acquisition.hpp).
    const std::int32_t held_counts = held_counts_;
    // (In the terminal phase the designation is through the attitude the CDUs read: held.)
    bool held = true;
    for (int i = 0; i < 3 && !terminal; ++i)
      held = held && std::abs(wrap_counts(io::cdu_count(e.read(cdu_reg(i))) - get_cdu(e, at(*p_.cduc, i)))) <= held_counts;
    const std::int32_t (&want_rr)[2] = aim.rr_counts;
    using Look = RrAcquisition::Look;
    const Look look = acq_.look(ctx, f, good, held, held_counts, want_rr, rrc_, drive_rr_);
    if (look == Look::kSearch) mct::charge(20 * fx::cost_basis::kTwo);  // the counts and times kept
    if (look == Look::kTrack) {  // request the reading
      // Range replaces range rate in the terminal phase (R-446 7.2.4.2).
      const bool range = nav_.range_marks();
      ctx.write_channel_masked(io::chan::kChan13, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                               static_cast<std::uint16_t>((range ? io::chan::kRadarSelectRrRange : io::chan::kRadarSelectRrRangeRate) |
                                                          io::chan::kRadarActivity.mask()));
      f = (f | kReadRequested) & ~(kReadIn | kRangeMark);
      if (range) f |= kRangeMark;
    }
    set_flags(e, *p_.rrflag, f);
    drive_imu_and_rr_at_completion(ctx, p_.computer(), drive_imu_, drive_rr_);
    if (good) {
      retrying_ = false;
      waited_cs_ = 0;
      return Step::delay(1, kReadWaitCs * 2);
    }
    // Not tracking yet: look again in 2 s while this cycle lasts.
    const double left_s = sim::to_seconds(cycle_start_ns_ - ctx.time()) + cfg_.mark_interval_s;
    if (left_s > kRetryCs / 100.0 + 3.0) {
      retrying_ = true;
      return Step::delay(0, kRetryCs);
    }
    retrying_ = false;
    write_sp(e, markmiss_, read_sp(e, markmiss_) + 1);
    return Step::done();
  }

  // RADARUPT: the reading and, with it, the angles of the mark.
  void radarupt(Context& ctx) {
    mct::charge(kRadaruptMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *p_.rrflag);
    if (!(f & kReadRequested)) return;
    ctx.set_channel(io::chan::kRadarActivity, false);
    f &= ~kReadRequested;
    if (ctx.channels().test(io::chan::kRrDataGood)) {
      e.write(rdotword_.address, e.read(addr::kRnrad));
      const addr::address_t src[5] = {addr::kOptX, addr::kOptY, addr::kCduX, addr::kCduY, addr::kCduZ};
      for (int i = 0; i < 5; ++i) e.write(at(markcdu_, i), sp_raw(wrap_counts(io::cdu_count(e.read(src[i])))));
      write_dp(e, tradar_, static_cast<double>(ctx.time3_tick()));
      f |= kReadIn;
      f = ctx.channels().test(io::chan::kRrRangeLowScale) ? (f & ~kRangeHighScale) : (f | kRangeHighScale);
    }
    set_flags(e, *p_.rrflag, f);
  }

  // Step 1: wait for the reading.
  Step wait_reading(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(5 * fx::cost_basis::kTwo);
    if (flags(e, *p_.rrflag) & kReadIn) return Step::next(2);
    waited_cs_ += kReadWaitCs;
    if (waited_cs_ < kReadTimeoutCs) return Step::delay(1, kReadWaitCs);
    set_flags(e, *p_.rrflag, flags(e, *p_.rrflag) & ~kReadRequested);
    ctx.set_channel(io::chan::kRadarActivity, false);
    write_sp(e, markmiss_, read_sp(e, markmiss_) + 1);
    return Step::done();
  }

  // Step 2: the mark (the reading's words) to the navigation; the reading is used.
  Step mark(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int f = flags(e, *p_.rrflag);
    RadarReading r;
    r.t_cs = static_cast<std::int32_t>(std::lround(read_dp(e, tradar_)));
    r.word = static_cast<std::int32_t>(e.read(rdotword_.address) & 077777);
    for (int i = 0; i < 5; ++i) r.cdu[i] = sp_value(e.read(at(markcdu_, i)));
    r.range = (f & kRangeMark) != 0;
    r.high_scale = (f & kRangeHighScale) != 0;
    const Step s = nav_.incorporate(ctx, r);
    set_flags(e, *p_.rrflag, flags(e, *p_.rrflag) & ~kReadIn);
    return s;
  }

  P20Common<A>& p_;
  P20Links& links_;
  RendezvousNavigation<A>& nav_;
  const RendezvousConfig& cfg_;
  const ErasableVar &markmiss_, &tradar_, &rdotword_, &markcdu_, &rrc_;
  RrAcquisition acq_;
  std::int32_t held_counts_;  // rr_held_deg in CDU counts (the pad load)
  std::int32_t drive_imu_[3] = {0, 0, 0};
  std::int32_t drive_rr_[2] = {0, 0};
  sim::time_ns cycle_start_ns_ = 0;
  sim::time_ns next_mark_ns_ = 0;  // what the restart re-establishes
  bool retrying_ = false;
  int waited_cs_ = 0;
};

}  // namespace lgc::programs::p20
