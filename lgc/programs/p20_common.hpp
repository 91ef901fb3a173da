#pragma once
// What P20's rooms (rendezvous_program.cpp) share: SERVICER's words they read, P20's own block
// (RRFLAG's P20 bits, RNDCDUC: the IMU error counters P20 drives), the arithmetic around the
// words (Kepler, the CSM ephemeris, REFSMMAT, CALCGA through the counters, the jets), and
// P20Links, what a room asks of the others, answered by P20.
//
// P20's own erasable block (the rooms' blocks are in their headers):
//   name     words  scale      what
//   RRFLAG   SP     B14        P20's bits here (1 started, 2 IMU error counters ours); the mark
//                              cycle's and the navigation's bits are theirs (mark_cycle.hpp,
//                              rendezvous_navigation.hpp); one word, so the downlink keeps one RRFLAG
//   RNDCDUC  SP x3  B-1 rev    the angles the IMU CDU error counters have been driven to (the
//                              mark cycle's attitude, a correction's, the terminal phase's)
//
// Restart groups: SERVICER has 1 and 2, P12 3 (phase 1), the aim point program 4. P20's rooms
// take 5 (P20's start and the mark cycle), 6 (midcourse correction) and 3 at phase 2 (terminal
// thrusting: P12 frees group 3 at its cutoff, and P20 starts only after that). The navigation has
// none: what it leaves between jobs is whole in erasable (DELRN, DELVN, TMARK and RRFLAG's update
// bit) or committed at a step's completion (the navigator's W and estimate), so a restart loses
// nothing of it (Luminary has six groups: docs/ARCHITECTURE.md).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "lgc/erasable/layout.hpp"
#include "lgc/exec/computer.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/orbit/kepler.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_angles.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/word_extrapolation.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs::p20 {

namespace rv = lgc::rendezvous;
namespace lo = lgc::orbit;
using Ref = fx::RefArith;

using sim::units::kFtToM;
constexpr double kTwoPi = 6.28318530717958647692;
constexpr int kCountsPerRev = kCduCountsPerRev;
// Flag tests, the CDU differences and the channel writes around the arithmetic: an estimate.
constexpr mct_t kBookkeepingMct = 80 * fx::cost_basis::kTwo;
constexpr mct_t kApplyMct = 6 * kDpMoveMct + 12 * fx::cost_basis::kTwo;
constexpr int kRestartPriority = 30;

// RRFLAG's P20 bits (the others: MarkCycle::kBits, RendezvousNavigation::kBits).
struct P20Bits {
  static constexpr int kStarted = 1, kImuOurs = 2;
  static constexpr int kAll = kStarted | kImuOurs;
};

// The restart groups (see the header).
constexpr int kGroupMarkCycle = 5, kGroupMidcourse = 6, kGroupTerminal = 3, kPhaseTerminal = 2;

inline int flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
inline void set_flags(Erasable& e, const ErasableVar& v, int f) { e.write(v.address, sp_raw(f)); }
inline addr::address_t at(const ErasableVar& v, int i) { return static_cast<addr::address_t>(v.address + i); }
inline addr::address_t cdu_reg(int i) { return static_cast<addr::address_t>(addr::kCduX + i); }

// REFSMMAT (reference to stable member, rows the SM axes) on the policy.
template <class A>
typename A::template M<1> read_refsmmat_a(const Erasable& e, const ErasableVar& v) {
  typename A::template M<1> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.a[i][j] = get<A, 1>(e, v, 3 * i + j);
  return m;
}


// A CDU counter (CDUX, CDUY, CDUZ) as an angle word (2^15 counts per revolution, B0 rev).
template <class A>
typename A::template Q<0, fx::dim::Rev> cdu_angle_word(const Erasable& e, int i) {
  mct::charge(fx::cost_basis::kTwo);
  const std::int32_t c = wrap_counts(io::cdu_count(e.read(cdu_reg(i))));
  if constexpr (A::kFlight) {
    return fx::Angle::from_lsb(static_cast<std::int64_t>(c) * 8192);
  } else {
    return c / 32768.0;
  }
}
// Adds `want` (counts) to the CDU error counter at cmd_addr, tracking what was sent in `sent`.
inline std::int32_t drive_to(Erasable& e, addr::address_t sent, std::int32_t want) {
  const std::int32_t d = wrap_counts(want - get_cdu(e, sent));
  put_cdu(e, sent, want);
  return d;
}

// A Waitlist time for t_cs (sim centiseconds), not before the next 10 ms.
inline sim::time_ns not_before_next_tick(const Context& ctx, double t_cs) {
  return std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(std::llround(t_cs * 1e7)));
}
// The same for a time word's whole centiseconds.
inline sim::time_ns not_before_next_tick(const Context& ctx, std::int64_t t_cs) {
  return std::max(ctx.time() + sim::from_seconds(0.01), static_cast<sim::time_ns>(t_cs) * 10'000'000);
}

// Channels 5 and 6: the RCS jets, effector bit i = jet i (sim/truth/rcs.hpp).
inline void set_jet_mask(Context& ctx, int m) {
  ctx.write_channel_masked(05, 0377, static_cast<std::uint16_t>(m & 0377));
  ctx.write_channel_masked(06, 0377, static_cast<std::uint16_t>((m >> 8) & 0377));
}

// SERVICER's words P20 reads and writes (and P12's, if it flies).
struct ServicerWords {
  const ErasableVar *piptime, *rn, *vn, *rlem, *vlem, *tlem, *rcsm, *vcsm, *tcsm, *refsmmat, *delvnav;
  const ErasableVar *ascflag = nullptr, *p12_cduc = nullptr;
  const ErasableVar *abtflag = nullptr;  // the abort's (P70/P71), when it is listed before P20

  explicit ServicerWords(const ErasableRegistry& reg) {
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("P20 needs SERVICER's ") + n);
      return v;
    };
    piptime = need("PIPTIME");
    rn = need("RN");
    vn = need("VN");
    rlem = need("RLEM");
    vlem = need("VLEM");
    tlem = need("TLEM");
    rcsm = need("RCSM");
    vcsm = need("VCSM");
    tcsm = need("TCSM");
    refsmmat = need("REFSMMAT");
    delvnav = need("DELVNAV");
    ascflag = reg.find("ASCFLAG");
    abtflag = reg.find("ABTFLAG");
    p12_cduc = reg.find("CDUC");
  }
};

// What a room asks of the others; P20 (rendezvous_program.cpp) answers.
class P20Links {
 public:
  virtual ~P20Links() = default;
  // A midcourse correction (orienting, burning, cut off) or the terminal phase (orienting,
  // thrusting) holds the attitude: the mark cycle takes no marks.
  virtual bool correction_holds_attitude(const Erasable& e) const = 0;
  virtual bool terminal_holds_attitude(const Erasable& e) const = 0;
  virtual bool terminal_started() const = 0;
  // MCSKIP: a mark cycle skipped while a correction held the attitude.
  virtual void note_mark_skipped(Erasable& e) = 0;
  // The navigation has taken this cycle's marks (the midcourse decision reads its W and estimate).
  virtual void after_marks(Context& ctx) = 0;
};

// P20's block and the arithmetic the rooms share.
template <class A>
class P20Common {
 public:
  P20Common(Computer& c, double mu, double period_cs)
      : c_(c), mu_(mu), period_cs_(period_cs), sv(c.registry()),
        rrflag(&c.registry().allocate("RRFLAG", 1, 14, "")),
        cduc(&c.registry().allocate("RNDCDUC", 3, -1, "rev")) {}

  Computer& computer() const { return c_; }
  double mu() const { return mu_; }
  double period_cs() const { return period_cs_; }

  // DELVNAV (SERVICER's PIPA counts of the cycle, SM axes, 1 count = 1 cm/s = 1e-4 m/cs) in
  // reference axes through REFSMMAT^T, B7 m/cs (as e_guidance_nav.hpp reads it, at B1, then B7).
  typename A::template V<7, fx::dim::MPerCs> delvnav_ref(const Erasable& e, const typename A::template M<1>& refsmmat) const {
    typename A::template V<1, fx::dim::MPerCs> dv_sm;
    for (int i = 0; i < 3; ++i) {
      const std::int32_t n = sp_value(e.read(at(*sv.delvnav, i)));
      if constexpr (A::kFlight) {
        dv_sm[i] = fx::rescale<1>(fx::Q<14>::from_lsb(static_cast<std::int64_t>(n) << 14) *
                                  A::template q<-13, fx::dim::MPerCs>(1e-4));
      } else {
        dv_sm[i] = n * 1e-4;
      }
    }
    return fx::rescale<7>(fx::vxm(dv_sm, refsmmat));  // B2 -> B7
  }

  // mu on the conic routines' scale (B30 m^3/cs^2).
  lo::Mu<A> mu_word() const { return A::template q<30, lo::MuDim>(mu_ * 1e-4); }
  // The LGC's LEM state at t_cs (TIME3 cs) on the words: SERVICER's RN, VN at PIPTIME, carried
  // by one Average-G step when the mark is within 4 s of PIPTIME (it is within a SERVICER
  // period), else by Kepler (whose B27 m output would cost RN's three low bits).
  std::pair<rv::word::Pos<A>, rv::word::Vel<A>> lem_words(const Erasable& e, std::int32_t t_cs) const {
    namespace wd = rv::word;
    auto r = getv<A, 24, fx::dim::M>(e, *sv.rn);
    auto v = getv<A, 7, fx::dim::MPerCs>(e, *sv.vn);
    const std::int32_t dt = t_cs - static_cast<std::int32_t>(std::lround(read_dp(e, *sv.piptime)));
    if (dt == 0) return {r, v};
    if (std::abs(dt) <= 400) {
      const auto g0 = wd::gravity<A>(r, mu_word());
      wd::Gravity<A> g1;
      wd::state_step<A>(r, v, g0.g, g1, wd::count_word<A, 11, fx::dim::Cs>(dt), mu_word());
      return {r, v};
    }
    const auto k = lo::kepler<A>(fx::rescale<27>(r), v, wd::count_word<A, 28, fx::dim::Cs>(dt), mu_word());
    if (k.status != lo::Status::ok) throw std::runtime_error("P20: Kepler failed");
    return {fx::rescale<24>(k.r), k.v};
  }
  // The CSM ephemeris at t_cs on the words: Kepler from RCSM (B27 m), VCSM (B5 m/cs) at TCSM.
  std::pair<rv::word::Pos<A>, rv::word::Vel<A>> csm_words(const Erasable& e, std::int32_t t_cs) const {
    namespace wd = rv::word;
    const auto r = getv<A, 27, fx::dim::M>(e, *sv.rcsm);
    const auto v = fx::rescale<7>(getv<A, 5, fx::dim::MPerCs>(e, *sv.vcsm));
    const std::int32_t dt = t_cs - static_cast<std::int32_t>(std::lround(read_dp(e, *sv.tcsm)));
    if (dt == 0) return {fx::rescale<24>(r), v};
    const auto k = lo::kepler<A>(r, v, wd::count_word<A, 28, fx::dim::Cs>(dt), mu_word());
    if (k.status != lo::Status::ok) throw std::runtime_error("P20: Kepler failed");
    return {fx::rescale<24>(k.r), k.v};
  }
  // The IMU error counters given up (the CMC's retrieval hands the attitude back to the
  // monitoring): the next take_imu_counters reads the CDUs again.
  void release_imu_counters(Erasable& e) const { set_flags(e, *rrflag, flags(e, *rrflag) & ~P20Bits::kImuOurs); }

  // The IMU error counters: P20's from here on (their commanded angles from the CDUs now).
  void take_imu_counters(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int f = flags(e, *rrflag);
    if (f & P20Bits::kImuOurs) return;
    ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
    for (int i = 0; i < 3; ++i) put_cdu(e, at(*cduc, i), io::cdu_count(e.read(cdu_reg(i))));
    set_flags(e, *rrflag, f | P20Bits::kImuOurs);
  }

  // The IMU CDU error counters driven by `drive` when the step completes (Luminary's CDU drive
  // through the counters: the counts go out with the step's channel writes).
  void drive_imu_at_completion(Context& ctx, const std::int32_t* d) {
    ctx.at_completion([this, d](sim::time_ns) {
      Erasable& m = c_.erasable();
      for (int i = 0; i < 3; ++i) {
        const auto a = static_cast<addr::address_t>(addr::kCduXCmd + i);
        m.write(a, sp_raw(sp_value(m.read(a)) + d[i]));
      }
    });
  }

  // CALCGA for body +X along x_ref, +Y along minus the part of the unit normal n_ref across it,
  // through the IMU CDU error counters (as P12 steers); `drive` holds the counts until the step
  // completes. A midcourse correction's orientation and the terminal phase's attitude.
  void point_body(Context& ctx, const typename A::template V<1>& x_ref, const typename A::template V<1>& n_ref,
                  std::int32_t (&drive)[3]) {
    Erasable& e = ctx.erasable();
    const auto refsmmat = read_refsmmat_a<A>(e, *sv.refsmmat);
    const GimbalCommand<A> g = calcga<A>(x_ref, n_ref, refsmmat);
    const std::int32_t want[3] = {cdu_counts_of<A>(g.outer), cdu_counts_of<A>(g.inner), cdu_counts_of<A>(g.middle)};
    take_imu_counters(ctx);
    for (int i = 0; i < 3; ++i) drive[i] = drive_to(e, at(*cduc, i), want[i]);
    drive_imu_at_completion(ctx, drive);
    ctx.set_channel(io::chan::kDriveCduX, true);
    ctx.set_channel(io::chan::kDriveCduY, true);
    ctx.set_channel(io::chan::kDriveCduZ, true);
  }

 private:
  Computer& c_;
  double mu_, period_cs_;

 public:
  const ServicerWords sv;
  const ErasableVar* rrflag;
  const ErasableVar* cduc;
};

}  // namespace lgc::programs::p20
