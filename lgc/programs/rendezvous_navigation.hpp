#pragma once
// P20's rendezvous navigation (R-446 Vol. II 7.2.2-7.2.3): the mark cycle's reading
// (mark_cycle.hpp) incorporated in the rendezvous navigator on the LGC's words
// (lgc/rendezvous/word_navigator.hpp: state, W, its extrapolation, the mark geometry and the
// b-vectors all on the policy's arithmetic, their MCTs the operations' own), the
// range rate (range in the terminal phase, 7.2.4.2) and the two RR angles one at a time, the
// angles taken to R-446's beta, theta on measurement axes i along the estimated line of sight, j
// toward the CSM orbit normal, k = i x j, through the IMU gimbals and REFSMMAT. The state change
// is left for SERVICER: its guidance step adds it to RN, VN (and RLEM, VLEM) in the same job as
// Average-G (apply_mark_update), so no SERVICER cycle overwrites it. In the terminal phase the
// navigation freezes the biases, inflates W and takes range (terminal_nav.hpp).
//
// Erasable block:
//   name       words  scale        what
//   MARKCNT    SP     B14          mark cycles incorporated
//   DELRN      DP x3  B24 m        position change of the last mark cycle, at TMARK
//   DELVN      DP x3  B7 m/cs      velocity change
//   TMARK      DP     B28 cs       time of DELRN, DELVN (the mark's time)
//   RNMARK     DP x3  B24 m        the LEM estimate after the last mark cycle, at TMARK
//   VNMARK     DP x3  B7 m/cs
//   SIGPOS     DP     B24 m        the filter's position sigma sqrt(trace E_rr) after the marks
//   SIGVEL     DP     B7 m/cs      velocity sigma sqrt(trace E_vv)
//   EIGMIN, EIGMINT, TW*: the bench instruments' (rendezvous_instruments.hpp)
// The covariance (W, 9x9, with its state groups' exponents) and the bias estimates are the
// navigator's, held in this object and committed at the completion of the step that changed them
// (like P12's Core). What still leaves the words here, as doubles: the range handed to the
// terminal phase's TerminalNav (terminal_nav.hpp) and the bench instruments.
// Flag bits (RRFLAG, RendezvousNavigation::kBits): 32 a state change waiting for SERVICER.
// While the terminal phase skips the mark cycles, a job below SERVICER (P20CARRY, carry())
// carries W and the estimate to each skipped cycle's time.
// No restart group: a restart leaves the state change whole in erasable (its flag bit stays) and
// the navigator as the last completed step left it (a carry in flight is dropped).
#include <algorithm>
#include <cmath>
#include <optional>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_load.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/programs/rendezvous_instruments.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_readout.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"

namespace lgc::programs::p20 {

// A reading of the mark cycle, from its words (TRADAR, RDOTWORD, MARKCDU, RRFLAG's range bits).
struct RadarReading {
  std::int32_t t_cs = 0;          // TRADAR (TIME3 cs)
  std::int32_t word = 0;          // RDOTWORD (RNRAD, 15 bits)
  std::int32_t cdu[5] = {0, 0, 0, 0, 0};  // OPTX, OPTY, CDUX, CDUY, CDUZ
  bool range = false, high_scale = false;
};

template <class A>
class RendezvousNavigation {
 public:
  using Nav = rv::word::WordNavigator<A>;
  static constexpr int kUpdate = 32;
  static constexpr int kBits = kUpdate;

  RendezvousNavigation(P20Common<A>& p, P20Links& links, const RendezvousConfig& cfg)
      : p_(p), links_(links), cfg_(cfg), markcnt_(alloc("MARKCNT", 1, 14, "")), delrn_(alloc("DELRN", 6, 24, "m")),
        delvn_(alloc("DELVN", 6, 7, "m/cs")), tmark_(alloc("TMARK", 2, 28, "cs")), rnmark_(alloc("RNMARK", 6, 24, "m")),
        vnmark_(alloc("VNMARK", 6, 7, "m/cs")), sigpos_(alloc("SIGPOS", 2, 24, "m")), sigvel_(alloc("SIGVEL", 2, 7, "m/cs")),
        inst_(p.computer().registry()),
        inflate_pos_(TerminalNavPort::factor(cfg.terminal.program.nav.inflate_pos_factor)),
        inflate_vel_(TerminalNavPort::factor(cfg.terminal.program.nav.inflate_vel_factor)) {}

  void init(Erasable& e) const {
    write_sp(e, markcnt_, 0.0);
    write_dp(e, tmark_, -1.0);
  }

  // W_0's load (word_navigator.hpp's InitialW): per local axis the Cholesky factor of Fig. 7.27's
  // 2x2 block, scaled to the navigator's initial groups (the erasable load, computed from the
  // configuration as the ground computes a load).
  template <class B>
  rv::word::InitialW<B> initial_w() const { return initial_w_load<B>(cfg_); }
  // The mark noise's load (R-446 Fig. 7.27's alpha^2).
  template <class B>
  rv::word::Noise<B> noise() const { return noise_load<B>(cfg_); }

  // P20's start: the navigator on SERVICER's state (RN, VN at PIPTIME) with W_0.
  void begin(const Erasable& e, bool terminal) {
    core_.t_nav_cs = static_cast<std::int32_t>(std::lround(read_dp(e, *p_.sv.piptime)));
    core_.nav.emplace(p_.mu_word(), getv<A, 24, fx::dim::M>(e, *p_.sv.rn), getv<A, 7, fx::dim::MPerCs>(e, *p_.sv.vn),
                      initial_w<A>());
    noise_ = noise<A>();
    if (terminal) core_.tnav.emplace(cfg_.terminal.program.nav);
    inst_.begin(cfg_.twin, *core_.nav, p_.mu() * 1e-4, initial_w<Ref>(), core_.t_nav_cs);
    pending_ = core_;
  }

  // The terminal phase's range marks have begun (7.2.4.2).
  bool range_marks() const { return core_.tnav && core_.tnav->terminal(); }

  // The mark cycle's step 2: the marks of this time, one at a time (R-446 7.2.2), and the state
  // change for SERVICER.
  Step incorporate(Context& ctx, const RadarReading& rd) {
    namespace wd = rv::word;
    using fx::dim::M;
    using fx::dim::MPerCs;
    Erasable& e = ctx.erasable();
    const ServicerWords& sv = p_.sv;
    mct::charge(kBookkeepingMct);
    pending_ = core_;
    Core& k = pending_;
    Nav& nav = *k.nav;
    const std::int32_t t_mark_cs = rd.t_cs;
    const auto [rl, vl] = p_.lem_words(e, t_mark_cs);
    const auto [rc, vc] = p_.csm_words(e, t_mark_cs);
    if (t_mark_cs > k.t_nav_cs) nav.extrapolate(t_mark_cs - k.t_nav_cs);
    k.t_nav_cs = t_mark_cs;
    nav.set_state(rl, vl);
    const wd::Pos<A> r_cl = rc - rl;
    if (k.tnav) {
      // The terminal phase's navigation changes at their ranges (7.2.4.2), and from the first of
      // them the W's block scaling (word_navigator.hpp), which the short ranges need.
      TerminalNavPort port{nav, inflate_pos_, inflate_vel_};
      k.tnav->update(port, fx::abval(r_cl));
      if ((k.tnav->inflated() || k.tnav->terminal()) && !nav.block_scaling()) nav.set_block_scaling(true);
    }
    // Measurement axes: i along the estimated line of sight, j toward the CSM orbit normal, k = i x j.
    const wd::Frame<A> frame = wd::mark_frame<A>(r_cl, rc, vc);
    // The measured line of sight: RR angles -> nav base (= body) -> SM (the IMU gimbals) ->
    // reference (REFSMMAT transposed); its angles on the axes (Fig. 7.9).
    const wd::Angles<A> ang = wd::angles<A>(wd::measured_los<A>(rd.cdu, read_refsmmat_a<A>(e, *sv.refsmmat)), frame);
    wd::Measured<A> q_rdot, q_beta, q_theta;
    q_rdot.type = rd.range ? rv::Meas::Range : rv::Meas::RangeRate;
    if (rd.range) {
      // 9.38 ft per bit on the low scale, 8x on the high (docs/sensors-radar.md).
      const auto per_bit = A::template q<5, M>((rd.high_scale ? kRangeHighFtPerBit : kRangeLowFtPerBit) * kFtToM);
      q_rdot.range = fx::rescale<24>(wd::count_word<A, 15>(rd.word) * per_bit);
    } else {
      // Luminary's RDOTBIAS and RDOTCONV: rdot = (17000 - word) x 0.6278 fps.
      q_rdot.rdot = wd::count_word<A, 15>(kRdotBiasCounts - rd.word) * A::template q<-8, MPerCs>(kRdotConvFps * kFtToM / 100.0);
    }
    q_beta.type = rv::Meas::Beta;
    q_beta.angle = ang.beta;
    q_theta.type = rv::Meas::Theta;
    q_theta.angle = ang.theta;
    const bool twin = inst_.twin_on() && !(k.tnav && (k.tnav->inflated() || k.tnav->terminal()));
    if (twin) {
      // The double twin (bench instrument): the same marks from the same words, over the midcourse
      // phase (the terminal phase's inflation, freeze and range marks are not mirrored on it).
      inst_.cycle_begin(t_mark_cs, to_ref(rl), to_ref(vl), nav);
      const auto nr = noise<Ref>();
      const auto rcr = to_ref(rc);
      const auto vcr = to_ref(vc);
      const wd::Frame<Ref> fr{to_ref(frame.i), to_ref(frame.j), to_ref(frame.k)};
      inst_.mark(to_ref(q_rdot), nr, rcr, vcr, fr);
      inst_.mark(to_ref(q_beta), nr, rcr, vcr, fr);
      inst_.mark(to_ref(q_theta), nr, rcr, vcr, fr);
    }
    k.residual[0] = residual_si(nav.mark(q_rdot, noise_, rc, vc, frame), rd.range ? 1.0 : 100.0);
    k.residual[1] = residual_si(nav.mark(q_beta, noise_, rc, vc, frame), 1.0);
    k.residual[2] = residual_si(nav.mark(q_theta, noise_, rc, vc, frame), 1.0);
    links_.after_marks(ctx);
    putv<A>(e, delrn_, nav.r() - rl);
    putv<A>(e, delvn_, nav.v() - vl);
    write_dp(e, tmark_, static_cast<double>(t_mark_cs));
    putv<A>(e, rnmark_, nav.r());
    putv<A>(e, vnmark_, nav.v());
    put<A>(e, sigpos_, nav.sigma_pos());
    put<A>(e, sigvel_, nav.sigma_vel());
    inst_.record(e, nav);
    write_sp(e, markcnt_, read_sp(e, markcnt_) + 1);
    set_flags(e, *p_.rrflag, flags(e, *p_.rrflag) | kUpdate);
    ctx.at_completion([this](sim::time_ns) { core_ = pending_; });
    return Step::done();
  }

  // A mark cycle skipped (the terminal phase holds the attitude, 7.2.4.1): W and
  // the estimate carried to the cycle's time in a job below SERVICER (carry_priority). Without it
  // the first mark after the hold extrapolates the whole gap in the mark job, above SERVICER: a
  // 240 s gap is about 0.6M MCT (7 s of the CPU), SERVICER's jobs queue behind it, and the VAC
  // areas run out (1201). One carry at a time; its result is committed at its completion only if
  // no mark cycle has moved the navigator since it began (a mark's own extrapolation then stands).
  void carry(Context& ctx) {
    const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
    if (carrying_ || !core_.nav || t_cs <= core_.t_nav_cs) return;
    carrying_ = true;
    ctx.novac("P20CARRY", cfg_.carry_priority, [this, t_cs](Context& c2) { return carry_job(c2, t_cs); });
  }
  // A restart dropped the jobs, a carry with them.
  void restart() { carrying_ = false; }

  // In SERVICER's guidance step: the mark cycle's state change, carried from TMARK to PIPTIME on
  // the straight line (2 s at most: the gravity gradient's part is below a millimetre).
  void apply_mark_update(Context& ctx) {
    using fx::dim::Cs;
    using fx::dim::M;
    using fx::dim::MPerCs;
    Erasable& e = ctx.erasable();
    const int f = flags(e, *p_.rrflag);
    if (!(f & kUpdate)) return;
    const ServicerWords& sv = p_.sv;
    mct::charge(4 * fx::cost_basis::kTwo);  // the flag's test and clear
    const auto dt = rv::word::count_word<A, 10, Cs>(
        static_cast<std::int32_t>(std::lround(read_dp(e, *sv.piptime) - read_dp(e, tmark_))));
    const auto dv = getv<A, 7, MPerCs>(e, delvn_);
    const auto r = getv<A, 24, M>(e, *sv.rn) + getv<A, 24, M>(e, delrn_) + fx::rescale<24>(dv * dt);
    const auto v = getv<A, 7, MPerCs>(e, *sv.vn) + dv;
    putv<A>(e, *sv.rn, r);
    putv<A>(e, *sv.vn, v);
    putv<A>(e, *sv.rlem, fx::rescale<27>(r));
    putv<A>(e, *sv.vlem, fx::rescale<5>(v));
    set_flags(e, *p_.rrflag, f & ~kUpdate);
  }

  // The readout's part (tests and reports).
  int marks(const Erasable& e) const { return static_cast<int>(read_sp(e, markcnt_)); }
  double t_mark_s(const Erasable& e) const { return read_dp(e, tmark_) / 100.0; }
  double sigma_pos_m(const Erasable& e) const { return read_dp(e, sigpos_); }
  double sigma_vel_mps(const Erasable& e) const { return read_dp(e, sigvel_) * 100.0; }
  const Nav* navigator() const { return core_.nav ? &*core_.nav : nullptr; }
  std::int32_t t_nav_cs() const { return core_.t_nav_cs; }
  // In the mark job, after this cycle's marks (before the step's completion commits them): W
  // and the estimate the midcourse decision takes.
  template <class M>
  M marked() const {
    const Nav& n = *pending_.nav;
    return M{n.root_scaled(), n.scales(), n.r(), n.v(), pending_.t_nav_cs};
  }
  const double* last_residual() const { return core_.residual; }

 private:
  static constexpr std::int32_t kRdotBiasCounts = 17000;
  static constexpr double kRdotConvFps = 0.6278;
  static constexpr double kRangeLowFtPerBit = 9.38, kRangeHighFtPerBit = 75.04;

  // What TerminalNav (terminal_nav.hpp) asks of a navigator, on the words: the inflation factors
  // are the load's (Factor words, made with the program from the configured factors; the
  // configured doubles TerminalNav passes are not used).
  struct TerminalNavPort {
    Nav& nav;
    const rv::word::Factor<A>& pos;
    const rv::word::Factor<A>& vel;
    void inflate(double, double) { nav.inflate(pos, vel); }
    void freeze_biases() { nav.freeze_biases(); }
    static rv::word::Factor<A> factor(double f) {
      rv::word::Factor<A> w;
      while (std::ldexp(1.0, w.k) < f) ++w.k;
      w.frac = A::template q<0>(f / std::ldexp(1.0, w.k) * 0.5);  // in (1/4, 1/2]
      return w;
    }
  };

  struct Core {
    std::optional<Nav> nav;
    std::int32_t t_nav_cs = 0;  // time of the navigator's state and W
    double residual[3] = {0, 0, 0};
    // The terminal phase's navigation changes (bias freeze, E inflation, range marks).
    std::optional<rv::terminal::TerminalNavOn<A>> tnav;
  };

  template <class T>
  static fx::Vec3<double> to_ref(const fx::Vec3<T>& v) {
    return {{A::value(v[0]), A::value(v[1]), A::value(v[2])}};
  }
  static rv::word::Measured<Ref> to_ref(const rv::word::Measured<A>& q) {
    rv::word::Measured<Ref> r;
    r.type = q.type;
    r.range = A::value(q.range);
    r.rdot = A::value(q.rdot);
    r.angle = A::value(q.angle);
    return r;
  }
  static double residual_si(const rv::word::MarkOut<A>& m, double unit) {
    return A::value(m.residual) * std::ldexp(1.0, m.eq) * unit;
  }

  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit) {
    return p_.computer().registry().allocate(n, words, scale, unit);
  }

  Step carry_job(Context& ctx, std::int32_t t_cs) {
    mct::charge(kBookkeepingMct);
    const std::int32_t from_cs = core_.t_nav_cs;
    if (t_cs <= from_cs) {  // a mark cycle got there first
      carrying_ = false;
      return Step::done();
    }
    carried_ = core_;
    carried_.nav->extrapolate(t_cs - from_cs);
    carried_.t_nav_cs = t_cs;
    ctx.at_completion([this, from_cs](sim::time_ns) {
      carrying_ = false;
      if (core_.t_nav_cs != from_cs) return;
      core_ = carried_;
      inst_.carry(core_.t_nav_cs);
    });
    return Step::done();
  }

  P20Common<A>& p_;
  P20Links& links_;
  const RendezvousConfig& cfg_;
  const ErasableVar &markcnt_, &delrn_, &delvn_, &tmark_, &rnmark_, &vnmark_, &sigpos_, &sigvel_;
  RendezvousInstruments inst_;  // EIGMIN and the double twin (bench instruments, not charged)
  rv::word::Noise<A> noise_{};
  rv::word::Factor<A> inflate_pos_{}, inflate_vel_{};
  Core core_;
  Core pending_;
  Core carried_;          // the carry job's (carry)
  bool carrying_ = false;
};

}  // namespace lgc::programs::p20
