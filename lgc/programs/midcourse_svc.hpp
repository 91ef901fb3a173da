#pragma once
// The midcourse decision of P20 on the LGC's words (R-446 7.2.4.1, Figs. 7.11-7.13): what the
// decision carries from mark time to mark time, and the arithmetic of one decision. The
// statistical velocity correction (SVC) test of lgc/rendezvous/word_svc.hpp on the flight
// navigator's W (E_LEM = W W^T), X (word_xmatrix.hpp) and C* (word_cstar.hpp's rows carried
// along the original reference trajectory); the band and Lambert (lgc/rendezvous/midcourse.hpp's
// in_band, lambert_correction) on the words; the final-range crossing by the LGC's Kepler.
// midcourse_correction.hpp runs these in jobs of their own below SERVICER's priority.
//
// Erasable block (the target load, written at P20's start):
//   name     words  scale        what
//   RREF0    DP x3  B27 m        (R_LEM)_0: the original reference trajectory at TINJMC
//   VREF0    DP x3  B7 m/cs      (V_LEM)_0
//   TINJMC   DP     B28 cs       its time (the injection)
//   RAIMMC   DP x3  B27 m        the aim point R_CM(T_A)
//   TARRMC   DP     B28 cs       T_A
//   RATIO2   DP     B0           RATIO^2 (Fig. 7.27's 0.3 squared: the test is DELU < RATIO^2 DELV)
//   MCDELU   DP     B3, MCDELUX SP: DELU = MCDELU 2^(2 MCDELUX) (m/cs)^2 (the last decision's)
//   MCDELV   DP     B1, MCDELVX SP: DELV = MCDELV 2^(2 MCDELVX - 3) (m/cs)^2
// X (21 distinct DP words and two exponents), the C* rows (18 DP words, d, T_A - t) and the
// reference and estimated states they are carried along are held in this object (`SvcCore`, about
// 95 words) and committed at the completion of the step that changed them, as the navigator's W
// is (rendezvous_navigation.hpp): a restart leaves them as the last completed step left them.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/rendezvous_config.hpp"
#include "lgc/rendezvous/midcourse.hpp"
#include "lgc/rendezvous/terminal_word_ops.hpp"
#include "lgc/rendezvous/word_cstar.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_svc.hpp"
#include "lgc/rendezvous/word_xmatrix.hpp"

namespace lgc::programs::p20 {

namespace wd = rv::word;

// What a decision reads of the navigation after a mark cycle's marks: W and the estimate.
template <class A>
struct MarkedEstimate {
  rv::WsMat<A> w{};
  wd::Scales sc{};
  wd::Pos<A> r{};
  wd::Vel<A> v{};
  std::int32_t t_cs = 0;
};

// One decision's outcome (the downlink's words and what the correction needs).
template <class A>
struct SvcOutcome {
  bool apply = false;
  rv::CorrectionKind kind = rv::CorrectionKind::none;
  const char* held = "";
  wd::SvcWords<A> svc{};
  lo::Vel<A> dv{};  // Delta-V-hat, B7 m/cs (reference axes)
};

// The target load as words (the decision's erasable, or the twin's copy of it).
template <class A>
struct SvcTarget {
  lo::Pos<A> rref0{};  // (R_LEM)_0, B27 m
  lo::Vel<A> vref0{};  // (V_LEM)_0, B7 m/cs
  std::int32_t tinj_cs = 0, tarr_cs = 0;
  typename A::template Q<0> ratio2{};
  wd::Mu<A> mu{};
};

// What the decision carries between mark times (about 95 words: see the header).
template <class A>
struct SvcCore {
  wd::XMat<A> x{};
  std::int32_t t_x_cs = 0;
  wd::Pos<A> r_x{};  // the estimate X's Phi runs along, at t_x_cs
  wd::Vel<A> v_x{};
  wd::CStarRows<A> rows{};
  std::int32_t t_rows_cs = 0;
  bool rows_ready = false, reseeded = false;
  bool loaded = false;  // the target load and X_0 are in
};

// The SVC part of one decision: C* and the test.
template <class A>
struct SvcStep {
  const char* held = "";  // why no test was made
  wd::CStar<A> cs{};
  wd::SvcWords<A> svc{};
  bool tested = false;
};

// The original reference state at t_cs: Kepler from (R_LEM)_0 at the injection each time, so
// that the Average-G drift of the rows' own state (309 m over 3000 s) does not accumulate.
template <class A>
std::pair<wd::Pos<A>, wd::Vel<A>> reference_at(const SvcTarget<A>& tg, std::int32_t t_cs) {
  const std::int32_t dt = t_cs - tg.tinj_cs;
  if (dt == 0) return {fx::rescale<24>(tg.rref0), tg.vref0};
  const auto k = lo::kepler<A>(tg.rref0, tg.vref0, wd::count_word<A, 28, fx::dim::Cs>(dt), tg.mu);
  if (k.status != lo::Status::ok) throw std::runtime_error("P20: Kepler failed");
  return {fx::rescale<24>(k.r), k.v};
}

// The C* rows seeded by the direct integration of Phi(T_A, t)'s columns (word_cstar.hpp).
template <class A>
bool seed_rows(SvcCore<A>& c, const SvcTarget<A>& tg, std::int32_t t_cs) {
  const std::int32_t t_go = tg.tarr_cs - t_cs;
  if (t_go <= 0 || t_go > wd::kMaxTimeToGoCs) return false;  // no C* past T_A, or beyond the word's time to go
  const auto [r, v] = reference_at<A>(tg, t_cs);
  c.rows = wd::c_star_rows<A>(wd::phi_columns<A>(r, v, t_go, tg.mu), t_go);
  c.t_rows_cs = t_cs;
  c.rows_ready = true;
  c.reseeded = false;
  return true;
}

template <class A>
void carry_x(SvcCore<A>& c, std::int32_t t_cs, wd::Mu<A> mu) {
  if (t_cs > c.t_x_cs) wd::extrapolate_x_over<A>(c.x, c.r_x, c.v_x, t_cs - c.t_x_cs, mu);
  c.t_x_cs = t_cs;
}

// The rows from their time to t_cs in pieces of at most 60 s (a column grows by less than 2 in
// one: word_cstar.hpp), each along the reference state at its start; seeded again once from the
// direct integration when the time to go falls to reseed_cs. False at or past T_A.
template <class A>
bool carry_rows(SvcCore<A>& c, const SvcTarget<A>& tg, std::int32_t t_cs, std::int32_t reseed_cs) {
  while (t_cs > c.t_rows_cs) {
    const std::int32_t dt = std::min<std::int32_t>(t_cs - c.t_rows_cs, wd::kMaxXIntervalCs);
    if (dt >= c.rows.t_go_cs) return false;
    const auto [r, v] = reference_at<A>(tg, c.t_rows_cs);
    wd::advance<A>(c.rows, r, v, dt, tg.mu);
    c.t_rows_cs += dt;
  }
  if (c.rows.t_go_cs <= 0) return false;
  if (!c.reseeded && c.rows.t_go_cs <= reseed_cs) {
    const auto [r, v] = reference_at<A>(tg, c.t_rows_cs);
    wd::reseed<A>(c.rows, c.reseeded, reseed_cs, r, v, tg.mu);
  }
  return true;
}

// X and the rows to the mark's time, C*, the SVC test (Fig. 7.13) on W after the marks; X's state
// becomes the estimate after the marks.
template <class A>
SvcStep<A> svc_step(SvcCore<A>& c, const SvcTarget<A>& tg, const MarkedEstimate<A>& m, std::int32_t reseed_cs) {
  SvcStep<A> out;
  if (!c.rows_ready) {
    out.held = "C* not yet seeded";
    return out;
  }
  carry_x<A>(c, m.t_cs, tg.mu);
  c.r_x = m.r;
  c.v_x = m.v;
  if (!carry_rows<A>(c, tg, m.t_cs, reseed_cs)) {
    out.held = "past T_A";
    return out;
  }
  out.cs = wd::c_star_from_columns<A>(wd::columns<A>(c.rows));
  if (!out.cs.ok) {
    out.held = "C* singular";
    return out;
  }
  out.svc = wd::svc_decide<A>(out.cs, m.w, m.sc, c.x, tg.ratio2);
  out.tested = true;
  return out;
}

// X after a correction (Fig. 7.11): X and the rows to the ignition, W (E') there, C* there; the
// state X runs along takes the measured change.
template <class A>
void correct_x(SvcCore<A>& c, const SvcTarget<A>& tg, std::int32_t t_ign_cs, const rv::WsMat<A>& w_ign, const wd::Scales& sc,
               const wd::Pos<A>& r_ign, const wd::Vel<A>& v_after, std::int32_t reseed_cs) {
  if (!c.rows_ready) return;
  carry_x<A>(c, t_ign_cs, tg.mu);
  if (carry_rows<A>(c, tg, t_ign_cs, reseed_cs)) {
    const wd::CStar<A> cs = wd::c_star_from_columns<A>(wd::columns<A>(c.rows));
    if (cs.ok) wd::update_x_after_correction<A>(c.x, w_ign, sc, cs);
  }
  c.r_x = r_ign;
  c.v_x = v_after;
}

template <class A>
class MidcourseSvc {
 public:
  MidcourseSvc(P20Common<A>& p, const rv::MidcourseConfig& logic)
      : p_(p), logic_(logic), rref0_(alloc("RREF0", 6, 27, "m")), vref0_(alloc("VREF0", 6, 7, "m/cs")),
        tinj_(alloc("TINJMC", 2, 28, "cs")), raim_(alloc("RAIMMC", 6, 27, "m")), tarr_(alloc("TARRMC", 2, 28, "cs")),
        ratio2_(alloc("RATIO2", 2, 0, "")), delu_(alloc("MCDELU", 2, 3, "")), delux_(alloc("MCDELUX", 1, 14, "")),
        delv_(alloc("MCDELV", 2, 1, "")), delvx_(alloc("MCDELVX", 1, 14, "")) {
    // The fixed-time schedule (7.5.3) as the pad load's whole centiseconds from injection.
    for (double m : logic.fixed_times_min) fixed_cs_.push_back(std::llround(m * 6000.0));
    repeat_cs_ = std::llround(logic.repeat_interval_min * 6000.0);
  }

  // P20's start: the target load (the reference state at injection, T_A, the aim point) and
  // X_0 = (E_LEM)_0 from the navigator's W_0 at t0_cs along its state; with `seed`, the C* rows.
  void begin(Context& ctx, const lo::Pos<A>& rref0, const lo::Vel<A>& vref0, std::int32_t tinj_cs, const lo::Pos<A>& r_aim,
             std::int32_t tarr_cs, const wd::WordNavigator<A>& nav, std::int32_t t0_cs, bool seed) {
    Erasable& e = ctx.erasable();
    putv<A>(e, rref0_, rref0);
    putv<A>(e, vref0_, vref0);
    put<A>(e, tinj_, rv::terminal::time_word<A>(tinj_cs));
    putv<A>(e, raim_, r_aim);
    put<A>(e, tarr_, rv::terminal::time_word<A>(tarr_cs));
    put<A>(e, ratio2_, A::template q<0>(logic_.ratio * logic_.ratio));
    SvcCore<A> c;
    c.x = wd::x_from_w<A>(nav.root_scaled(), nav.scales());
    c.t_x_cs = t0_cs;
    c.r_x = nav.r();
    c.v_x = nav.v();
    c.loaded = true;
    if (seed) seed_rows<A>(c, target(e), static_cast<std::int32_t>(ctx.time3_tick()));
    commit(ctx, c);
  }

  bool loaded() const { return core_.loaded; }
  bool rows_ready() const { return core_.rows_ready; }
  const SvcCore<A>& core() const { return core_; }
  std::int32_t t_arrival_cs(const Erasable& e) const {
    return static_cast<std::int32_t>(rv::terminal::centiseconds(get<A, 28, fx::dim::Cs>(e, tarr_)));
  }
  std::int32_t t_injection_cs(const Erasable& e) const {
    return static_cast<std::int32_t>(rv::terminal::centiseconds(get<A, 28, fx::dim::Cs>(e, tinj_)));
  }
  lo::Pos<A> aim_point(const Erasable& e) const { return getv<A, 27, fx::dim::M>(e, raim_); }
  // The target load from its words.
  SvcTarget<A> target(const Erasable& e) const {
    return SvcTarget<A>{getv<A, 27, fx::dim::M>(e, rref0_), getv<A, 7, fx::dim::MPerCs>(e, vref0_), t_injection_cs(e),
                        t_arrival_cs(e), get<A, 0>(e, ratio2_), p_.mu_word()};
  }

  // The C* rows seeded by the direct integration along the reference state at t_cs (5.0M MCT at
  // 3000 s to go: its own low-priority job, word_cstar.hpp).
  void seed(Context& ctx, std::int32_t t_cs) {
    SvcCore<A> c = core_;
    if (seed_rows<A>(c, target(ctx.erasable()), t_cs)) commit(ctx, c);
  }

  // One decision after the marks of m.t_cs (Fig. 7.12): the SVC test, or the fixed-time schedule
  // (7.5.3), then the band and Lambert. X and the rows are carried to the mark's time first.
  SvcOutcome<A> decide(Context& ctx, const MarkedEstimate<A>& m, std::int32_t reseed_cs) {
    Erasable& e = ctx.erasable();
    SvcOutcome<A> out;
    if (logic_.svc()) {
      SvcCore<A> c = core_;
      const SvcStep<A> st = svc_step<A>(c, target(e), m, reseed_cs);
      if (c.rows_ready) commit(ctx, c);
      last_ = st;
      if (!st.tested) {
        out.held = st.held;
        return out;
      }
      out.svc = st.svc;
      put<A>(e, delu_, out.svc.delu);
      write_sp(e, delux_, out.svc.exp_u);
      put<A>(e, delv_, out.svc.delv);
      write_sp(e, delvx_, out.svc.exp_v);
      if (!out.svc.apply) return out;
      out.kind = rv::CorrectionKind::svc;
    } else {
      bool due = false;
      const std::int64_t t_from_inj_cs = m.t_cs - t_injection_cs(e);
      for (std::int64_t ts = scheduled_cs(next_); ts >= 0 && ts <= t_from_inj_cs; ts = scheduled_cs(++next_))
        due = true;  // a scheduled time at or before now (missed ones are not made up twice)
      if (!due) return out;
      out.kind = rv::CorrectionKind::scheduled;
    }
    correction(e, m.t_cs, fx::rescale<27>(m.r), m.v, out);
    return out;
  }
  // The last decision's SVC step (the bench's twin compares it).
  const SvcStep<A>& last_step() const { return last_; }

  // The last midcourse correction at the final range (always computed; applied unless Lambert
  // fails), from the LEM state (r, v) at t_cs.
  SvcOutcome<A> final_correction(const Erasable& e, std::int32_t t_cs, const wd::Pos<A>& r, const wd::Vel<A>& v) {
    SvcOutcome<A> out;
    out.kind = rv::CorrectionKind::final_range;
    correction(e, t_cs, fx::rescale<27>(r), v, out);
    return out;
  }

  // Delta-V-hat again from the state (r, v) at t_cs (the ignition, Fig. 7.12); status ok or not.
  bool resolve(const Erasable& e, std::int32_t t_cs, const wd::Pos<A>& r, const wd::Vel<A>& v, lo::Vel<A>& dv) const {
    const std::int32_t t_go = t_arrival_cs(e) - t_cs;
    if (t_go <= 100) return false;
    const auto lc = lambert(e, fx::rescale<27>(r), v, t_go);
    if (lc.status != lo::Status::ok) return false;
    dv = lc.dv;
    return true;
  }

  // The same in double from the same words (the bench's twin of the ignition's Lambert).
  bool resolve_twin(const Erasable& e, std::int32_t t_cs, const fx::Vec3<double>& r, const fx::Vec3<double>& v,
                    fx::Vec3<double>& dv) const {
    const std::int32_t t_go = t_arrival_cs(e) - t_cs;
    if (t_go <= 100) return false;
    const auto lc = lambert_on<Ref>(e, r, v, t_go);
    if (lc.status != lo::Status::ok) return false;
    dv = lc.dv;
    return true;
  }

  // X after a correction (Fig. 7.11), W carried to the ignition given, and the measured change.
  void correct(Context& ctx, std::int32_t t_ign_cs, const wd::WordNavigator<A>& nav_at_ign, const wd::Vel<A>& dv_meas,
               std::int32_t reseed_cs) {
    if (!logic_.svc() || !core_.rows_ready) return;
    SvcCore<A> c = core_;
    correct_x<A>(c, target(ctx.erasable()), t_ign_cs, nav_at_ign.root_scaled(), nav_at_ign.scales(), nav_at_ign.r(),
                 nav_at_ign.v() + dv_meas, reseed_cs);
    commit(ctx, c);
  }

  // The time in (0, dt_max_cs] after t_cs at which the estimated range |R_CM - R-hat_LEM| reaches
  // the final range (25 nm, 7.2.4.1), both on conics by the LGC's Kepler: a bisection to 1 cs
  // (13 halvings of a 60 s interval, two Keplers each; the first two Keplers, at dt_max, end most
  // cycles). Negative when the range stays above it.
  std::int32_t final_range_crossing_cs(const Erasable& e, std::int32_t t_cs, const wd::Pos<A>& r, const wd::Vel<A>& v,
                                       std::int32_t dt_max_cs) const {
    const auto target_m = A::template q<27, fx::dim::M>(logic_.final_range_nm * sim::units::kNmToM);
    const lo::Pos<A> r27 = fx::rescale<27>(r);
    auto above = [&](std::int32_t dt) {
      const auto [rc, vc] = p_.csm_words(e, t_cs + dt);
      lo::Pos<A> rl = r27;
      if (dt > 0) {
        const auto k = lo::kepler<A>(r27, v, wd::count_word<A, 28, fx::dim::Cs>(dt), p_.mu_word());
        if (k.status != lo::Status::ok) throw std::runtime_error("P20: Kepler failed");
        rl = k.r;
      }
      return fx::abval(fx::rescale<27>(rc) - rl) > target_m;
    };
    if (!above(0)) return 1;  // already inside: now
    if (above(dt_max_cs)) return -1;
    std::int32_t lo_cs = 0, hi_cs = dt_max_cs;  // above at lo, not above at hi: the range closes here
    while (hi_cs - lo_cs > 1) {
      const std::int32_t mid = (lo_cs + hi_cs) / 2;
      (above(mid) ? lo_cs : hi_cs) = mid;
    }
    return hi_cs;
  }

 private:
  const ErasableVar& alloc(const char* n, int words, int scale, const char* unit) {
    return p_.computer().registry().allocate(n, words, scale, unit);
  }

  void commit(Context& ctx, const SvcCore<A>& c) {
    ctx.at_completion([this, c](sim::time_ns) { core_ = c; });
  }

  rv::LambertCorrection<A> lambert(const Erasable& e, const lo::Pos<A>& r_hat, const lo::Vel<A>& v_hat,
                                   std::int32_t t_go_cs) const {
    return lambert_on<A>(e, r_hat, v_hat, t_go_cs);
  }
  // On arithmetic T from the same words: A's, or the twin's doubles (T = Ref reads each word's value).
  template <class T>
  rv::LambertCorrection<T> lambert_on(const Erasable& e, const lo::Pos<T>& r_hat, const lo::Vel<T>& v_hat,
                                      std::int32_t t_go_cs) const {
    const auto n = fx::unit(fx::cross(getv<T, 27, fx::dim::M>(e, rref0_), getv<T, 7, fx::dim::MPerCs>(e, vref0_)));
    return rv::lambert_correction<T>(r_hat, v_hat, getv<T, 27, fx::dim::M>(e, raim_), wd::count_word<T, 28, fx::dim::Cs>(t_go_cs),
                                     T::template q<30, lo::MuDim>(p_.mu() * 1e-4), n, logic_.project_in_band(),
                                     T::template q<0, fx::dim::Rev>(logic_.band_deg / 360.0));
  }
  typename A::template Q<0, fx::dim::Rev> band() const {
    return A::template q<0, fx::dim::Rev>(logic_.band_deg / 360.0);
  }

  // Band, Lambert, threshold (Fig. 7.12, 7.2.4.1, 7.5.2-7.5.3); fills out.dv and out.apply.
  void correction(const Erasable& e, std::int32_t t_cs, const lo::Pos<A>& r_hat, const lo::Vel<A>& v_hat,
                  SvcOutcome<A>& out) const {
    const bool project = logic_.project_in_band();
    if (rv::in_band<A>(r_hat, aim_point(e), band()) && !project && out.kind != rv::CorrectionKind::final_range) {
      out.held = "inside the 180 deg band (7.2.4.1)";
      return;
    }
    const std::int32_t t_go = t_arrival_cs(e) - t_cs;
    if (t_go <= 0) {
      out.held = "past the arrival time";
      return;
    }
    const auto lc = lambert(e, r_hat, v_hat, t_go);
    if (lc.status != lo::Status::ok) {
      out.held = "Lambert failed";
      return;
    }
    out.dv = lc.dv;
    const auto threshold = A::template q<7, fx::dim::MPerCs>(logic_.threshold_fps() * kFtToM / 100.0);
    if (out.kind != rv::CorrectionKind::final_range && fx::abval(lc.dv) < threshold) {
      out.held = "below the Delta-V threshold (7.5.3)";
      return;
    }
    out.apply = true;
  }

  P20Common<A>& p_;
  rv::MidcourseConfig logic_;
  const ErasableVar &rref0_, &vref0_, &tinj_, &raim_, &tarr_, &ratio2_, &delu_, &delux_, &delv_, &delvx_;
  SvcCore<A> core_;
  SvcStep<A> last_;
  int next_ = 0;  // the next scheduled time (fixed-time schedule)
  std::vector<std::int64_t> fixed_cs_;
  std::int64_t repeat_cs_ = 0;
  // The n-th scheduled time from injection (rv::MidcourseConfig::scheduled_time_s's rule), -1 if none.
  std::int64_t scheduled_cs(int n) const {
    const int k = static_cast<int>(fixed_cs_.size());
    if (n < k) return fixed_cs_[static_cast<std::size_t>(n)];
    if (k == 0 || repeat_cs_ <= 0) return -1;
    return fixed_cs_.back() + repeat_cs_ * (n - k + 1);
  }
};

}  // namespace lgc::programs::p20
