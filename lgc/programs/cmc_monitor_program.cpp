#include "lgc/programs/cmc_monitor_program.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/orbit/kepler.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_angles.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/mark_pointing.hpp"
#include "lgc/programs/rendezvous_load.hpp"
#include "lgc/programs/rr_acquisition.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_readout.hpp"
#include "lgc/uplink/destinations.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {
namespace {

namespace cb = lgc::fixed::cost_basis;
namespace wd = lgc::rendezvous::word;
namespace lo = lgc::orbit;
using sim::units::kFtToM;

constexpr double kTwoPi = 6.28318530717958647692;
constexpr int kStarted = 1, kImuOurs = kMonitorImuOurs, kReadRequested = 8, kReadIn = 16;
// cmc_backup_targeting's Delta V1 taken into the navigator (R-446 9.2.3: the CMC knows the
// correction it sent); the marks of the burn's minute dropped.
constexpr int kManeuverTaken = 32;
constexpr int kPadReady = 4;             // BGFLAG's (cmc_backup_targeting_program.hpp)
constexpr std::int32_t kBurnWindowCs = 3000;  // +/- 30 s about t1: the burn (<= 27 s) and its attitude hold
constexpr int kGroup = 5;  // the mark cycle's restart group (the CMC has no P20 to share it with)
constexpr int kPriority = 26, kRestartPriority = 30;
// The estimates of P20's mark cycle (mark_cycle.hpp), for the same work.
constexpr mct_t kBookkeepingMct = 80 * cb::kTwo;
constexpr mct_t kRadaruptMct = 30 * cb::kTwo;
constexpr int kRetryCs = 200, kReadWaitCs = 10, kReadTimeoutCs = 100;
// Luminary's RDOTBIAS and RDOTCONV: rdot = (17000 - word) x 0.6278 fps (the RR model's words).
constexpr std::int32_t kRdotBiasCounts = 17000;
constexpr double kRdotConvFps = 0.6278;

inline addr::address_t at(const ErasableVar& v, int i) { return static_cast<addr::address_t>(v.address + i); }

template <class A>
class CmcMonitor final : public CmcMonitorProgram {
 public:
  using Nav = wd::WordNavigator<A>;

  CmcMonitor(Computer& c, const LgcConfig& cfg)
      : c_(c), cfg_(cfg.rendezvous), mon_(cfg.monitor), mu_(cfg.moon.mu_m3ps2), acq_(c.registry()) {
    ErasableRegistry& reg = c.registry();
    const auto alloc = [&](const char* n, int w, int s, const char* u) { return &reg.allocate(n, w, s, u); };
    flag_ = alloc("CMFLAG", 1, 14, "");
    cduc_ = alloc("CMCDUC", 3, -1, "rev");
    rrc_ = alloc("CMRRC", 2, -1, "rev");
    tradar_ = alloc("CMTRAD", 2, 28, "cs");
    rdot_ = alloc("CMRDOT", 1, 14, "");
    mcdu_ = alloc("CMMCDU", 5, -1, "rev");
    marks_ = alloc("CMMARKS", 1, 14, "");
    miss_ = alloc("CMMISS", 1, 14, "");
    tmark_ = alloc("CMTMARK", 2, 28, "cs");
    rlem_est_ = alloc("CMRLEM", 6, 24, "m");
    vlem_est_ = alloc("CMVLEM", 6, 7, "m/cs");
    sigp_ = alloc("CMSIGP", 2, 24, "m");
    sigv_ = alloc("CMSIGV", 2, 7, "m/cs");
    const auto find_or = [&](const char* n, int w, int s, const char* u) {
      const ErasableVar* v = reg.find(n);
      return v != nullptr ? v : alloc(n, w, s, u);
    };
    rcsm_ = find_or("RCSM", 6, 27, "m");
    vcsm_ = find_or("VCSM", 6, 5, "m/cs");
    tcsm_ = find_or("TCSM", 2, 28, "cs");
    rlem_ = find_or("RLEM", 6, 27, "m");
    vlem_ = find_or("VLEM", 6, 5, "m/cs");
    tlem_ = find_or("TLEM", 2, 28, "cs");
    refsmmat_ = find_or("REFSMMAT", 18, 1, "");
    // The comparison (7.7): the LGC's report lands in RLEM, VLEM, TLEM and SIGPOS (lem_report);
    // the judgement is MONFLAG, MONDIST, TMONFLAG (the monitor_flag load sent back), CMDISTH,
    // CMCMPCNT, CMDISCNT.
    sigpos_ = find_or("SIGPOS", 2, 24, "m");
    monflag_ = find_or("MONFLAG", 1, 14, "");
    mondist_ = find_or("MONDIST", 2, 24, "m");
    tmonflag_ = find_or("TMONFLAG", 2, 28, "cs");
    disth_ = alloc("CMDISTH", 2, 24, "m");
    cmpcnt_ = alloc("CMCMPCNT", 1, 14, "");
    discnt_ = alloc("CMDISCNT", 1, 14, "");
    if (mon_.take_maneuvers) {
      // The LGC's burn reports (a maneuver load, lgc/uplink/uplink_format.hpp: UPDELV B7 m/cs in
      // the reference axes, UPTIG B28 cs) and what the monitoring took of them: CMMTIG the UPTIG
      // last taken, CMMANV the count, CMMUNDO the marks undone (taken between a burn and its report).
      updelv_ = find_or("UPDELV", 6, 7, "m/cs");
      uptig_ = find_or("UPTIG", 2, 28, "cs");
      mtig_ = alloc("CMMTIG", 2, 28, "cs");
      manv_ = alloc("CMMANV", 1, 14, "");
      mundo_ = alloc("CMMUNDO", 1, 14, "");
    }
    Erasable& e = c.erasable();
    for (const ErasableVar* v : {flag_, marks_, miss_, monflag_, cmpcnt_, discnt_}) write_sp(e, *v, 0.0);
    if (mon_.take_maneuvers) {
      write_sp(e, *manv_, 0.0);
      write_sp(e, *mundo_, 0.0);
      write_dp(e, *mtig_, 0.0);
    }
    write_dp(e, *sigpos_, 0.0);  // no report yet
    write_dp(e, *tmonflag_, -1.0);
    write_dp(e, *tradar_, -1.0);
    write_dp(e, *tmark_, -1.0);
    acq_.init(e);
    // The pre-launch load (the ground's work): the CSM's own state, the LEM's, REFSMMAT.
    const PrelaunchLoad& L = cfg.load;
    for (int i = 0; i < 3; ++i) {
      write_dp(e, *rcsm_, L.csm.r_mci_m[static_cast<std::size_t>(i)], i);
      write_dp(e, *vcsm_, L.csm.v_mci_mps[static_cast<std::size_t>(i)] / 100.0, i);
      write_dp(e, *rlem_, L.lem.r_mci_m[static_cast<std::size_t>(i)], i);
      write_dp(e, *vlem_, L.lem.v_mci_mps[static_cast<std::size_t>(i)] / 100.0, i);
    }
    write_dp(e, *tcsm_, std::round(L.csm.epoch_s * 100.0));
    write_dp(e, *tlem_, std::round(L.lem.epoch_s * 100.0));
    const auto& q = L.q_sm_to_mci;
    const Eigen::Matrix3d c_sm_to_mci = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) write_dp(e, *refsmmat_, c_sm_to_mci(j, i), 3 * i + j);  // REFSMMAT = C^T
  }

  void start() override {
    c_.set_interrupt_handler(Interrupt::kRadarRupt, [this](Context& ctx) { radarupt(ctx); });
    c_.restart_table().define_job(kGroup, 1, JobSpec{"CMRSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
    c_.phase_change(kGroup, 1);
    c_.schedule_task_at(sim::from_seconds(read_dp(c_.erasable(), *tlem_) / 100.0), "CMSTART", [this](Context& ctx) { begin(ctx); });
  }

  CmcMonitorReadout readout() const override {
    const Erasable& e = c_.erasable();
    CmcMonitorReadout r;
    r.marks = static_cast<int>(read_sp(e, *marks_));
    r.misses = static_cast<int>(read_sp(e, *miss_));
    r.t_mark_s = read_dp(e, *tmark_) / 100.0;
    for (int i = 0; i < 3; ++i) {
      r.r_lem_m[i] = read_dp(e, *rlem_est_, i);
      r.v_lem_mps[i] = read_dp(e, *vlem_est_, i) * 100.0;
    }
    r.sigma_pos_m = read_dp(e, *sigp_);
    r.sigma_vel_mps = read_dp(e, *sigv_) * 100.0;
    return r;
  }

  void set_mark_listener(MarkListener fn) override { listener_ = std::move(fn); }
  const FlightNavigator* flight_navigator() const override {
    if constexpr (std::is_same_v<A, fx::FlightArith>) {
      return nav_ ? &*nav_ : nullptr;
    } else {
      return nullptr;
    }
  }
  std::int32_t navigator_time_cs() const override { return t_nav_cs_; }

 private:
  static int flags(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
  static void set_flags(Erasable& e, const ErasableVar& v, int f) { e.write(v.address, sp_raw(f)); }

  lo::Mu<A> mu_word() const { return A::template q<30, lo::MuDim>(mu_ * 1e-4); }

  // The retrieval's hold on the CSM (cmc_monitor_program.hpp, kRetrievalHolds): true, and the
  // skipped cycle counted in RTSKIP, while cmc_retrieval orients or thrusts. The IMU error
  // counters are taken again from the CDUs when it ends.
  bool retrieval_holds(Erasable& e) {
    const ErasableVar* hold = c_.registry().find("RTFLAG");
    if (hold == nullptr || !(flags(e, *hold) & kRetrievalHolds)) return false;
    set_flags(e, *flag_, flags(e, *flag_) & ~kImuOurs);
    if (const ErasableVar* skip = c_.registry().find("RTSKIP")) write_sp(e, *skip, read_sp(e, *skip) + 1);
    return true;
  }

  // cmc_backup_targeting's pad, if it is ready and not yet in the navigator: its t1 (cs).
  std::optional<std::int32_t> pending_maneuver(const Erasable& e) const {
    const ErasableVar* flag = c_.registry().find("BGFLAG");
    const ErasableVar* tig = c_.registry().find("BGTIG");
    if (flag == nullptr || tig == nullptr || !(flags(e, *flag) & kPadReady) || (flags(e, *flag_) & kManeuverTaken))
      return std::nullopt;
    return static_cast<std::int32_t>(std::lround(read_dp(e, *tig)));
  }
  // The navigator's state carried from t_from to t_ig and Delta V1 (BGDELV, B7 m/cs) added.
  void take_maneuver(const Erasable& e, Nav& nav, std::int32_t t_from, std::int32_t t_ig) const {
    if (t_ig > t_from) nav.extrapolate(t_ig - t_from);
    nav.set_state(nav.r(), nav.v() + getv<A, 7, fx::dim::MPerCs>(e, *c_.registry().find("BGDELV")));
  }

  // The LGC's last burn report, if it is new (its UPTIG is not the one last taken): its TIG (cs).
  // New by its TIG, not by UPLAST: the lem_report loads that follow it every 20 s overwrite
  // UPLAST, and a report sent again after a restart of the sender (a new sequence number) has the
  // same TIG, so it is taken once.
  std::optional<std::int32_t> reported_maneuver(const Erasable& e) const {
    if (!mon_.take_maneuvers) return std::nullopt;
    const auto tig = static_cast<std::int32_t>(std::lround(read_dp(e, *uptig_)));
    if (tig == static_cast<std::int32_t>(std::lround(read_dp(e, *mtig_)))) return std::nullopt;
    return tig;
  }
  // The reported Delta-V (UPDELV) added to the navigator's state at the burn's time t_ig (the
  // P76 analogue, docs/csm-computer.md): the state carried from t_from to t_ig by the navigator's
  // own extrapolation (its Kepler on the words, W with it) and the impulse added. A report later
  // than the navigator's time (t_ig < t_from: the burn is before the state) is added there with
  // its drift since t_ig, dv (t_from - t_ig) (gravity's change of it over the <= 60 s is below
  // 0.4 %). W is kept: the report is the PIPAs' sensed change, not the commanded one, so Fig.
  // 7.27's 10 mr execution error (R-446 7.4.2: the thrust's pointing against the command) is in it; what is
  // left is the PIPAs' own error and the words' (UPDELV's DP B7 m/cs: 2^-21 m/cs, 5e-5 m/s), as in the LGC's own
  // state after its burns, whose W P20 keeps too (midcourse_correction.hpp).
  void take_report(const Erasable& e, Nav& nav, std::int32_t t_from, std::int32_t t_ig) const {
    mct::charge(kBookkeepingMct);
    const auto dv = getv<A, 7, fx::dim::MPerCs>(e, *updelv_);
    if (t_ig >= t_from) {
      if (t_ig > t_from) nav.extrapolate(t_ig - t_from);
      nav.set_state(nav.r(), nav.v() + dv);
      return;
    }
    wd::Pos<A> drift;
    const auto dt = wd::count_word<A, 17, fx::dim::Cs>(t_from - t_ig);
    for (int i = 0; i < 3; ++i) drift[i] = fx::rescale<24>(dv[i] * dt);
    nav.set_state(nav.r() + drift, nav.v() + dv);
  }

  // A state at t_cs on the words: Kepler from R (B27 m), V (B5 m/cs) at T.
  std::pair<wd::Pos<A>, wd::Vel<A>> conic_words(const Erasable& e, const ErasableVar& rv, const ErasableVar& vv,
                                                const ErasableVar& tv, std::int32_t t_cs) const {
    const auto r = getv<A, 27, fx::dim::M>(e, rv);
    const auto v = fx::rescale<7>(getv<A, 5, fx::dim::MPerCs>(e, vv));
    const std::int32_t dt = t_cs - static_cast<std::int32_t>(std::lround(read_dp(e, tv)));
    if (dt == 0) return {fx::rescale<24>(r), v};
    const auto k = lo::kepler<A>(r, v, wd::count_word<A, 28, fx::dim::Cs>(dt), mu_word());
    if (k.status != lo::Status::ok) throw std::runtime_error("cmc_monitor: Kepler failed");
    return {fx::rescale<24>(k.r), k.v};
  }
  typename A::template M<1> refsmmat(const Erasable& e) const {
    typename A::template M<1> m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m.a[i][j] = get<A, 1>(e, *refsmmat_, 3 * i + j);
    return m;
  }

  // W_0 (R-446 Fig. 7.27's (E_LEM)_0, (E_BIAS)_0 on the LEM state's local axes) and alpha^2, the
  // loads P20's navigation makes from the same configuration (rendezvous_navigation.hpp).
  wd::InitialW<A> initial_w() const { return initial_w_load<A>(cfg_); }
  wd::Noise<A> noise() const { return noise_load<A>(cfg_); }

  // The start: the navigator on the LEM's loaded state with W_0; the first mark cycle.
  void begin(Context& ctx) {
    mct::charge(20 * cb::kTwo);
    Erasable& e = ctx.erasable();
    t_nav_cs_ = static_cast<std::int32_t>(std::lround(read_dp(e, *tlem_)));
    const auto [r, v] = conic_words(e, *rlem_, *vlem_, *tlem_, t_nav_cs_);
    nav_.emplace(mu_word(), r, v, initial_w());
    // The CMC's own maneuver pad, if any (uplink_send's, written at power-up), is not a LEM burn.
    if (mon_.take_maneuvers) write_dp(e, *mtig_, read_dp(e, *uptig_));
    noise_ = noise();
    set_flags(e, *flag_, flags(e, *flag_) | kStarted);
    next_mark_ns_ = ctx.time() + sim::from_seconds(cfg_.first_mark_s);
    ctx.waitlist(static_cast<int>(std::lround(cfg_.first_mark_s * 100.0)), "CMMARK", [this](Context& c2) { mark_task(c2); });
  }

  Step restart(Context& ctx) {
    mct::charge(kBookkeepingMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *flag_);
    if (!(f & kStarted)) {
      ctx.waitlist(1, "CMSTART", [this](Context& c2) { begin(c2); });
      return Step::done();
    }
    // Channels 12-14 were reset: the error counters are off, their commands dropped, a reading
    // in flight lost; the acquisition starts again with a designation.
    f &= ~(kImuOurs | RrAcquisition::kChannel12Bits | kReadRequested | kReadIn);
    for (int i = 0; i < 3; ++i) e.write(static_cast<addr::address_t>(addr::kCduXCmd + i), kPlusZero);
    e.write(addr::kOptXCmd, kPlusZero);
    e.write(addr::kOptYCmd, kPlusZero);
    set_flags(e, *flag_, f);
    retrying_ = false;
    ctx.waitlist_at(std::max(ctx.time() + sim::from_seconds(0.01), next_mark_ns_), "CMMARK", [this](Context& c2) { mark_task(c2); });
    return Step::done();
  }

  void mark_task(Context& ctx) {
    mct::charge(10 * cb::kTwo);
    cycle_start_ns_ = ctx.time();
    ctx.novac("CMMARK", kPriority, [this](Context& c2) { return mark_job(c2); });
    next_mark_ns_ = ctx.time() + sim::from_seconds(cfg_.mark_interval_s);
    ctx.waitlist(static_cast<int>(std::lround(cfg_.mark_interval_s * 100.0)), "CMMARK", [this](Context& c2) { mark_task(c2); });
  }

  Step mark_job(Context& ctx) {
    switch (ctx.step()) {
      case 0: return point(ctx);
      case 1: return wait_reading(ctx);
      default: return mark(ctx);
    }
  }

  // Step 0: the CSM and its RR pointed at the LEM's estimate (one look of rr_acquisition.hpp).
  Step point(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    if (retrieval_holds(e)) {
      retrying_ = false;
      return Step::done();
    }
    if (!retrying_) waited_cs_ = 0;
    int f = flags(e, *flag_);
    const auto t_cs = static_cast<std::int32_t>(ctx.time3_tick());
    const auto [rcw, vcw] = conic_words(e, *rcsm_, *vcsm_, *tcsm_, t_cs);
    // The LEM's estimate now: the navigator's state on a conic from its time.
    Nav nav = *nav_;
    std::int32_t t_from = t_nav_cs_;
    if (const auto t_ig = pending_maneuver(e); t_ig && t_cs > *t_ig) {
      take_maneuver(e, nav, t_from, *t_ig);
      t_from = *t_ig;
    }
    if (const auto t_ig = reported_maneuver(e); t_ig && t_cs >= *t_ig) {
      take_report(e, nav, t_from, *t_ig);
      t_from = std::max(t_from, *t_ig);
    }
    const auto k = lo::kepler<A>(fx::rescale<27>(nav.r()), nav.v(), wd::count_word<A, 28, fx::dim::Cs>(t_cs - t_from), mu_word());
    if (k.status != lo::Status::ok) throw std::runtime_error("cmc_monitor: Kepler failed");
    // CALCGA: body +X = los x n, +Y = -n, so +Z (the RR's zero-angle boresight) along the line
    // of sight in the orbit plane; the RR designated through that attitude (mark_pointing.hpp, on
    // the words, as P20's).
    const typename A::template Q<0, fx::dim::Rev> no_cdus[3]{};
    const MarkPointing aim = mark_pointing<A>(rcw, vcw, fx::rescale<24>(k.r), refsmmat(e), false, no_cdus);
    const std::int32_t (&want)[3] = aim.imu_counts;
    if (!(f & kImuOurs)) {
      ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
      for (int i = 0; i < 3; ++i) put_cdu(e, at(*cduc_, i), io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i))));
      f |= kImuOurs;
    }
    for (int i = 0; i < 3; ++i) {
      const std::int32_t d = wrap_counts(want[i] - get_cdu(e, at(*cduc_, i)));
      put_cdu(e, at(*cduc_, i), want[i]);
      drive_imu_[i] = d;
    }
    const bool good = ctx.channels().test(io::chan::kRrDataGood);
    const auto held_counts = static_cast<std::int32_t>(std::lround(cfg_.rr_held_deg / 360.0 * kCduCountsPerRev));
    bool held = true;
    for (int i = 0; i < 3; ++i)
      held = held && std::abs(wrap_counts(io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i))) - get_cdu(e, at(*cduc_, i)))) <= held_counts;
    const std::int32_t (&want_rr)[2] = aim.rr_counts;
    const RrAcquisition::Look look = acq_.look(ctx, f, good, held, held_counts, want_rr, *rrc_, drive_rr_);
    if (look == RrAcquisition::Look::kTrack) {
      ctx.write_channel_masked(io::chan::kChan13, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                               static_cast<std::uint16_t>(io::chan::kRadarSelectRrRangeRate | io::chan::kRadarActivity.mask()));
      f = (f | kReadRequested) & ~kReadIn;
    }
    set_flags(e, *flag_, f);
    drive_imu_and_rr_at_completion(ctx, c_, drive_imu_, drive_rr_);
    if (good) {
      retrying_ = false;
      waited_cs_ = 0;
      return Step::delay(1, kReadWaitCs * 2);
    }
    const double left_s = sim::to_seconds(cycle_start_ns_ - ctx.time()) + cfg_.mark_interval_s;
    if (left_s > kRetryCs / 100.0 + 3.0) {
      retrying_ = true;
      return Step::delay(0, kRetryCs);
    }
    retrying_ = false;
    write_sp(e, *miss_, read_sp(e, *miss_) + 1);
    return Step::done();
  }

  void radarupt(Context& ctx) {
    mct::charge(kRadaruptMct);
    Erasable& e = ctx.erasable();
    int f = flags(e, *flag_);
    if (!(f & kReadRequested)) return;
    ctx.set_channel(io::chan::kRadarActivity, false);
    f &= ~kReadRequested;
    if (ctx.channels().test(io::chan::kRrDataGood)) {
      e.write(rdot_->address, e.read(addr::kRnrad));
      const addr::address_t src[5] = {addr::kOptX, addr::kOptY, addr::kCduX, addr::kCduY, addr::kCduZ};
      for (int i = 0; i < 5; ++i) e.write(at(*mcdu_, i), sp_raw(wrap_counts(io::cdu_count(e.read(src[i])))));
      write_dp(e, *tradar_, static_cast<double>(ctx.time3_tick()));
      f |= kReadIn;
    }
    set_flags(e, *flag_, f);
  }

  Step wait_reading(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(5 * cb::kTwo);
    if (flags(e, *flag_) & kReadIn) return Step::next(2);
    waited_cs_ += kReadWaitCs;
    if (waited_cs_ < kReadTimeoutCs) return Step::delay(1, kReadWaitCs);
    set_flags(e, *flag_, flags(e, *flag_) & ~kReadRequested);
    ctx.set_channel(io::chan::kRadarActivity, false);
    write_sp(e, *miss_, read_sp(e, *miss_) + 1);
    return Step::done();
  }

  // Step 2: the marks (R-446 7.2.2, one at a time) on the LEM's navigator, the roles swapped.
  Step mark(Context& ctx) {
    using fx::dim::MPerCs;
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    const auto t_mark = static_cast<std::int32_t>(std::lround(read_dp(e, *tradar_)));
    const std::int32_t word = e.read(rdot_->address) & 077777;
    std::int32_t cdu[5];
    for (int i = 0; i < 5; ++i) cdu[i] = sp_value(e.read(at(*mcdu_, i)));
    set_flags(e, *flag_, flags(e, *flag_) & ~kReadIn);
    if (retrieval_holds(e)) return Step::done();  // the reading straddles a CSM burn's start
    Nav nav = *nav_;  // committed at the step's completion
    std::int32_t t_from = t_nav_cs_;
    if (const auto t_ig = pending_maneuver(e); t_ig && t_mark > *t_ig - kBurnWindowCs) {
      // A mark within the burn's window is not taken (the LEM thrusts; the navigator models an
      // impulse); after it the navigator takes Delta V1 at t1 first.
      if (t_mark < *t_ig + kBurnWindowCs) {
        write_sp(e, *miss_, read_sp(e, *miss_) + 1);
        return Step::done();
      }
      take_maneuver(e, nav, t_from, *t_ig);
      t_from = *t_ig;
      set_flags(e, *flag_, flags(e, *flag_) | kManeuverTaken);
    }
    // The LGC's burn report (docs/csm-computer.md, "The LEM's burns reported to the CMC"), taken
    // at the first mark after its TIG. A mark taken between the burn and the report's arrival saw
    // a LEM the navigator did not model: it is undone (the navigator before it, kept as prev_),
    // when that navigator is from before the burn; else the burn is added at the navigator's time.
    const Nav* base = &*nav_;
    std::int32_t t_base = t_nav_cs_;
    if (const auto t_ig = reported_maneuver(e); t_ig && *t_ig <= t_mark) {
      if (*t_ig < t_from && prev_ && t_prev_cs_ <= *t_ig) {
        nav = *prev_;
        t_from = t_prev_cs_;
        base = &*prev_;
        t_base = t_prev_cs_;
        write_sp(e, *mundo_, read_sp(e, *mundo_) + 1);
      }
      take_report(e, nav, t_from, *t_ig);
      t_from = std::max(t_from, *t_ig);
      write_dp(e, *mtig_, static_cast<double>(*t_ig));
      write_sp(e, *manv_, read_sp(e, *manv_) + 1);
    }
    if (t_mark > t_from) nav.extrapolate(t_mark - t_from);
    const auto [rc, vc] = conic_words(e, *rcsm_, *vcsm_, *tcsm_, t_mark);
    const wd::Pos<A> r_cl = rc - nav.r();  // LEM -> CSM: the navigator's line of sight
    const wd::Frame<A> frame = wd::mark_frame<A>(r_cl, rc, vc);
    // The CSM's RR sees CSM -> LEM: negated, the line of sight the navigator's geometry takes.
    const wd::Unit<A> l_cm = wd::measured_los<A>(cdu, refsmmat(e));
    const wd::Angles<A> ang = wd::angles<A>(-l_cm, frame);
    wd::Measured<A> q_rdot, q_beta, q_theta;
    q_rdot.type = rendezvous::Meas::RangeRate;
    q_rdot.rdot = wd::count_word<A, 15>(kRdotBiasCounts - word) * A::template q<-8, MPerCs>(kRdotConvFps * kFtToM / 100.0);
    q_beta.type = rendezvous::Meas::Beta;
    q_beta.angle = ang.beta;
    q_theta.type = rendezvous::Meas::Theta;
    q_theta.angle = ang.theta;
    nav.mark(q_rdot, noise_, rc, vc, frame);
    nav.mark(q_beta, noise_, rc, vc, frame);
    nav.mark(q_theta, noise_, rc, vc, frame);
    putv<A>(e, *rlem_est_, nav.r());
    putv<A>(e, *vlem_est_, nav.v());
    write_dp(e, *tmark_, static_cast<double>(t_mark));
    put<A>(e, *sigp_, nav.sigma_pos());
    put<A>(e, *sigv_, nav.sigma_vel());
    write_sp(e, *marks_, read_sp(e, *marks_) + 1);
    if (mon_.compare) compare(e, nav, t_mark);
    if constexpr (std::is_same_v<A, fx::FlightArith>) {
      if (listener_) listener_(ctx, nav, t_mark);
    }
    pending_.emplace(std::move(nav));
    // The navigator this mark started from, kept for the next report's undo (with take_maneuvers).
    if (mon_.take_maneuvers) pending_prev_.emplace(*base);
    ctx.at_completion([this, t_mark, t_base](sim::time_ns) {
      if (mon_.take_maneuvers) {
        prev_ = std::move(pending_prev_);
        t_prev_cs_ = t_base;
      }
      nav_ = std::move(pending_);
      t_nav_cs_ = t_mark;
    });
    return Step::done();
  }

  // The two solutions compared (R-446 7.7; docs/csm-computer.md, "The disagreement flag"), on the
  // CMC's words, after its marks at t_mark: its LEM estimate (the navigator's, B24 m) against the
  // LGC's last report (RLEM, VLEM at TLEM, B27 m / B5 m/cs) carried to t_mark by Kepler on the
  // words, the threshold k sqrt(SIGP^2 + SIGPOS^2) from the two filters' own sigmas (sqrt trace
  // E_rr each: the difference of two independent estimates has E_CMC + E_LGC). The sigmas are
  // squared at B16 m (both are far below 2^16 m) so that their squares keep their bits at B32.
  void compare(Erasable& e, const Nav& nav, std::int32_t t_mark) {
    using fx::dim::M;
    const auto s_lgc = get<A, 24, M>(e, *sigpos_);
    const std::int32_t t_rep = static_cast<std::int32_t>(std::lround(read_dp(e, *tlem_)));
    mct::charge(kBookkeepingMct);
    if (!(s_lgc > A::template q<24, M>(0.0)) || t_mark - t_rep > std::lround(mon_.report_max_age_s * 100.0)) return;
    const auto [rl, vl] = conic_words(e, *rlem_, *vlem_, *tlem_, t_mark);
    const auto d = fx::abval(nav.r() - rl);
    const auto sc = fx::rescale<16>(nav.sigma_pos()), sl = fx::rescale<16>(s_lgc);
    const auto rss = fx::sqrt(fx::rescale<32>(sc * sc) + fx::rescale<32>(sl * sl));
    const auto thr = fx::rescale<24>(A::template q<4>(mon_.flag_k_sigma) * rss);
    const bool disagree = d > thr;
    write_sp(e, *monflag_, disagree ? 1.0 : 0.0);
    put<A>(e, *mondist_, d);
    write_dp(e, *tmonflag_, static_cast<double>(t_mark));
    put<A>(e, *disth_, thr);
    write_sp(e, *cmpcnt_, read_sp(e, *cmpcnt_) + 1);
    if (disagree) write_sp(e, *discnt_, read_sp(e, *discnt_) + 1);
  }

  Computer& c_;
  RendezvousConfig cfg_;
  MonitorConfig mon_;
  double mu_;
  RrAcquisition acq_;
  const ErasableVar *flag_, *cduc_, *rrc_, *tradar_, *rdot_, *mcdu_, *marks_, *miss_, *tmark_, *rlem_est_, *vlem_est_,
      *sigp_, *sigv_;
  const ErasableVar *rcsm_, *vcsm_, *tcsm_, *rlem_, *vlem_, *tlem_, *refsmmat_;
  const ErasableVar *sigpos_, *monflag_, *mondist_, *tmonflag_, *disth_, *cmpcnt_, *discnt_;
  std::optional<Nav> nav_, pending_;
  // take_maneuvers: the navigator before the last committed mark, and its time (the undo above).
  std::optional<Nav> prev_, pending_prev_;
  std::int32_t t_prev_cs_ = 0;
  const ErasableVar *updelv_ = nullptr, *uptig_ = nullptr, *mtig_ = nullptr, *manv_ = nullptr, *mundo_ = nullptr;
  MarkListener listener_;
  std::int32_t t_nav_cs_ = 0;
  wd::Noise<A> noise_{};
  std::int32_t drive_imu_[3] = {0, 0, 0};
  std::int32_t drive_rr_[2] = {0, 0};
  sim::time_ns cycle_start_ns_ = 0, next_mark_ns_ = 0;
  bool retrying_ = false;
  int waited_cs_ = 0;
};

}  // namespace

std::unique_ptr<CmcMonitorProgram> make_cmc_monitor_program(Computer& c, const LgcConfig& cfg) {
  if (cfg.rendezvous.arithmetic == Arithmetic::reference) return std::make_unique<CmcMonitor<fx::RefArith>>(c, cfg);
  return std::make_unique<CmcMonitor<fx::FlightArith>>(c, cfg);
}

std::unique_ptr<Started> start_cmc_monitor(StartContext& ctx) {
  if (ctx.cfg.monitor.take_maneuvers) {
    const auto& p = ctx.cfg.programs;
    if (std::find(p.begin(), p.end(), "uplink") == p.end())
      throw std::invalid_argument("monitor.take_maneuvers: the LGC's burn reports arrive by the data link: list uplink after cmc_monitor");
  }
  std::unique_ptr<CmcMonitorProgram> p = make_cmc_monitor_program(ctx.computer, ctx.cfg);
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"CMMARKS", "CMMARKS", 0, false, 1.0, "-"});
  list.add(reg, {"CMMISS", "CMMISS", 0, false, 1.0, "-"});
  list.add(reg, {"CMTMARK", "CMTMARK", 0, true, downlink::kSPerCs, "s"});
  list.add_vector(reg, "CMRLEM", downlink::kFtPerM, "ft");
  list.add_vector(reg, "CMVLEM", downlink::kFpsPerMPerCs, "fps");
  list.add(reg, {"CMSIGP", "CMSIGP", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"CMSIGV", "CMSIGV", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"CMFLAG", "CMFLAG", 0, false, 1.0, "-"});
  list.add(reg, {"RRSRCH", "RRSRCH", 0, false, 1.0, "-"});
  list.add(reg, {"RRLOSS", "RRLOSS", 0, false, 1.0, "-"});
  if (ctx.cfg.monitor.compare) {
    namespace ul = lgc::uplink;
    ul::add_once(list, reg, downlink::Entry{"MONFLAG", "MONFLAG", 0, false, 1.0, "-"});
    ul::add_once(list, reg, downlink::Entry{"MONDIST", "MONDIST", 0, true, downlink::kFtPerM, "ft"});
    ul::add_once(list, reg, downlink::Entry{"TMONFLAG", "TMONFLAG", 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"CMDISTH", "CMDISTH", 0, true, downlink::kFtPerM, "ft"});
    list.add(reg, {"CMCMPCNT", "CMCMPCNT", 0, false, 1.0, "-"});
    list.add(reg, {"CMDISCNT", "CMDISCNT", 0, false, 1.0, "-"});
    list.add(reg, {"SIGPOS", "SIGPOS", 0, true, downlink::kFtPerM, "ft"});
    list.add(reg, {"TLEM", "TLEM", 0, true, downlink::kSPerCs, "s"});
  }
  if (ctx.cfg.monitor.take_maneuvers) {
    list.add(reg, {"CMMANV", "CMMANV", 0, false, 1.0, "-"});
    list.add(reg, {"CMMUNDO", "CMMUNDO", 0, false, 1.0, "-"});
    list.add(reg, {"CMMTIG", "CMMTIG", 0, true, downlink::kSPerCs, "s"});
    list.add_vector(reg, "UPDELV", downlink::kFpsPerMPerCs, "fps");
  }
  return hold(std::move(p));
}

}  // namespace lgc::programs
