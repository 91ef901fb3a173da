#include "lgc/programs/cmc_backup_targeting_program.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/exec/computer.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/orbit/orbit.hpp"
#include "lgc/programs/cmc_backup_targeting_config.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/targeting/abort_aimpoint.hpp"

namespace lgc::programs {
namespace {

namespace lt = lgc::targeting;
namespace dim = fx::dim;
namespace fl = backup_targeting_flag;

// Flag tests and the moves around the conics: about 60 basic instructions (an estimate, as the
// abort program's setup, abort_program.cpp).
constexpr mct_t kSetupMct = 60 * fx::cost_basis::kTwo;

// R-446 Fig. 5.7's two vertical lines (the phi_2 families): above 180 deg, walked down from 340,
// and below it, walked up from 10 (the double harness's, test_backup_abort_fig9_3.cpp).
constexpr double kFamilies[2][2] = {{340.0, 185.0}, {10.0, 175.0}};

template <class A>
class BackupTargeting {
 public:
  using Clock = typename A::template Q<28, dim::Cs>;

  BackupTargeting(Computer& c, const LgcConfig& cfg) : c_(c), cfg_(cfg.backup_targeting), mu_(cfg.moon.mu_m3ps2) {
    ErasableRegistry& reg = c.registry();
    const auto alloc = [&](const char* n, int w, int s, const char* u) { return &reg.allocate(n, w, s, u); };
    const auto need = [&](const char* n) {
      const ErasableVar* v = reg.find(n);
      if (v == nullptr) throw std::logic_error(std::string("cmc_backup_targeting needs ") + n + " (list cmc_monitor before it)");
      return v;
    };
    flag_ = alloc("BGFLAG", 1, 14, "");
    seq_ = alloc("BGSEQ", 1, 14, "");
    tig_ = alloc("BGTIG", 2, 28, "cs");
    delv_ = alloc("BGDELV", 6, 7, "m/cs");
    dv1_ = alloc("BGDV1", 2, 7, "m/cs");
    dv2_ = alloc("BGDV2", 2, 7, "m/cs");
    dvt_ = alloc("BGDVT", 2, 7, "m/cs");
    tarr_ = alloc("BGTARR", 2, 28, "cs");
    phi2_ = alloc("BGPHI2", 2, 0, "rev");
    tnav_ = alloc("BGTNAV", 2, 28, "cs");
    trials_ = alloc("BGTRIAL", 1, 14, "");
    r1_ = alloc("BGR1", 6, 27, "m");
    v1_ = alloc("BGV1", 6, 7, "m/cs");
    sigp_ = alloc("BGSIGP", 2, 24, "m");
    sigv_ = alloc("BGSIGV", 2, 7, "m/cs");
    cmsigp_ = need("CMSIGP");
    cmsigv_ = need("CMSIGV");
    rlem_ = need("CMRLEM");
    vlem_ = need("CMVLEM");
    tmark_ = need("CMTMARK");
    rcsm_ = need("RCSM");
    vcsm_ = need("VCSM");
    tcsm_ = need("TCSM");
    Erasable& e = c.erasable();
    for (const ErasableVar* v : {flag_, seq_, trials_}) write_sp(e, *v, 0.0);
    write_dp(e, *tig_, -1.0);
    write_dp(e, *tarr_, -1.0);
    write_dp(e, *tnav_, -1.0);
  }

  void start() {
    write_sp(c_.erasable(), *flag_, fl::kScheduled);
    const sim::time_ns t_pad = sim::from_seconds(cfg_.t1_s - cfg_.lead_s);
    c_.schedule_task_at(std::min(t_pad, kHopNs), "BGWAIT", [this, t_pad](Context& ctx) { wait(ctx, t_pad); });
  }

 private:
  // TIME3 holds at most 163.83 s (Waitlist::kMaxDelayCs): a longer wait is a chain of tasks.
  static constexpr sim::time_ns kHopNs = 150'000'000'000;
  void wait(Context& ctx, sim::time_ns t_pad) {
    mct::charge(10 * fx::cost_basis::kTwo);
    if (ctx.time() + sim::from_seconds(0.005) < t_pad) {
      ctx.waitlist_at(std::min(t_pad, ctx.time() + kHopNs), "BGWAIT", [this, t_pad](Context& c2) { wait(c2, t_pad); });
      return;
    }
    ctx.novac("BGTARG", cfg_.priority, [this](Context& c2) { return c2.step() == 0 ? first(c2) : second(c2); });
  }

  // The problem at t1 from the CMC's words: the LEM's estimate and the CSM's own state.
  std::optional<lt::AbortAimProblem<A>> problem(Context& ctx) {
    Erasable& e = ctx.erasable();
    const Clock t_nav = get<A, 28, dim::Cs>(e, *tmark_);
    if (t_nav < Clock{}) return std::nullopt;  // the monitor has no marks yet
    const Clock t1 = A::template q<28, dim::Cs>(std::round(cfg_.t1_s * 100.0));
    const auto mu = lgc::orbit::mu_m3ps2<A>(mu_);
    const auto r = getv<A, 24, dim::M>(e, *rlem_);
    const auto v = getv<A, 7, dim::MPerCs>(e, *vlem_);
    const auto lem = lgc::orbit::kepler<A>(fx::rescale<27>(r), v, t1 - t_nav, mu);
    if (lem.status != lgc::orbit::Status::ok) return std::nullopt;
    lt::AbortAimProblem<A> p = lt::scale_abort_limits<A>(cfg_.aim, cfg_.moon_radius_m, mu_);
    p.r1 = lem.r;
    p.v_before = lem.v;
    p.r_csm = getv<A, 27, dim::M>(e, *rcsm_);
    p.v_csm = fx::rescale<7>(getv<A, 5, dim::MPerCs>(e, *vcsm_));
    p.dt_csm = t1 - get<A, 28, dim::Cs>(e, *tcsm_);
    t_nav_ = t_nav;
    t1_ = t1;
    // What the pad was computed from, for the downlink: the LEM at t1 and the filter's sigmas.
    putv<A>(e, *r1_, lem.r);
    putv<A>(e, *v1_, lem.v);
    put<A>(e, *sigp_, get<A, 24, dim::M>(e, *cmsigp_));
    put<A>(e, *sigv_, get<A, 7, dim::MPerCs>(e, *cmsigv_));
    return p;
  }

  lt::AbortAimOutcome<A> walk(lt::AbortAimProblem<A> p, int family) {
    p.phi_start = lt::scale_angle<A>(kFamilies[family][0]);
    p.phi_stop = lt::scale_angle<A>(kFamilies[family][1]);
    return lt::find_abort_aimpoint<A>(p);
  }

  static bool found(const lt::AbortAimOutcome<A>& o) {
    return o.status == lt::AbortAimStatus::ok || o.status == lt::AbortAimStatus::constrained;
  }

  // Step 0: the estimate carried to t1; the first family's walk.
  Step first(Context& ctx) {
    mct::charge(kSetupMct);
    Erasable& e = ctx.erasable();
    problem_ = problem(ctx);
    if (!problem_) {
      write_sp(e, *flag_, fl::kNoEstimate);
      ctx.alarm(backup_targeting_alarm::kNoEstimate);
      return Step::done();
    }
    write_sp(e, *flag_, fl::kSearching);
    best_ = walk(*problem_, 0);
    return Step::next(1);
  }

  // Step 1: the second family; the lower Delta V_T is the pad.
  Step second(Context& ctx) {
    mct::charge(kSetupMct);
    Erasable& e = ctx.erasable();
    const lt::AbortAimOutcome<A> o = walk(*problem_, 1);
    const int trials = best_.trials + o.trials;
    if (found(o) && (!found(best_) || o.aim.dvt < best_.aim.dvt)) best_ = o;
    write_sp(e, *trials_, trials);
    put<A>(e, *tnav_, t_nav_);
    if (!found(best_)) {
      write_sp(e, *flag_, fl::kNoAimPoint);
      ctx.alarm(backup_targeting_alarm::kNoAimPoint);
      return Step::done();
    }
    const lt::Candidate<A>& c = best_.aim;
    put<A>(e, *tig_, t1_);
    putv<A>(e, *delv_, best_.dv1);
    put<A>(e, *dv1_, c.dv1);
    put<A>(e, *dv2_, c.dv2);
    put<A>(e, *dvt_, c.dvt);
    put<A>(e, *tarr_, t1_ + c.t_a);
    put<A>(e, *phi2_, c.phi);
    write_sp(e, *seq_, read_sp(e, *seq_) + 1);
    write_sp(e, *flag_, fl::kPadReady);
    return Step::done();
  }

  Computer& c_;
  BackupTargetingConfig cfg_;
  double mu_;
  const ErasableVar *flag_, *seq_, *tig_, *delv_, *dv1_, *dv2_, *dvt_, *tarr_, *phi2_, *tnav_, *trials_;
  const ErasableVar *rlem_, *vlem_, *tmark_, *rcsm_, *vcsm_, *tcsm_, *r1_, *v1_, *sigp_, *sigv_, *cmsigp_, *cmsigv_;
  std::optional<lt::AbortAimProblem<A>> problem_;
  lt::AbortAimOutcome<A> best_;
  Clock t_nav_{}, t1_{};
};

template <class A>
std::unique_ptr<Started> start_on(StartContext& ctx) {
  auto p = std::make_unique<BackupTargeting<A>>(ctx.computer, ctx.cfg);
  p->start();
  return hold(std::move(p));
}

}  // namespace

std::unique_ptr<Started> start_cmc_backup_targeting(StartContext& ctx) {
  std::unique_ptr<Started> s = ctx.cfg.backup_targeting.arithmetic == Arithmetic::reference
                                   ? start_on<fx::RefArith>(ctx)
                                   : start_on<fx::FlightArith>(ctx);
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"BGFLAG", "BGFLAG", 0, false, 1.0, "-"});
  list.add(reg, {"BGSEQ", "BGSEQ", 0, false, 1.0, "-"});
  list.add(reg, {"BGTIG", "BGTIG", 0, true, downlink::kSPerCs, "s"});
  list.add_vector(reg, "BGDELV", downlink::kFpsPerMPerCs, "fps");
  list.add(reg, {"BGDV1", "BGDV1", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"BGDV2", "BGDV2", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"BGDVT", "BGDVT", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"BGTARR", "BGTARR", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"BGPHI2", "BGPHI2", 0, true, 360.0, "deg"});
  list.add(reg, {"BGTNAV", "BGTNAV", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"BGTRIAL", "BGTRIAL", 0, false, 1.0, "-"});
  list.add_vector(reg, "BGR1", downlink::kFtPerM, "ft");
  list.add_vector(reg, "BGV1", downlink::kFpsPerMPerCs, "fps");
  list.add(reg, {"BGSIGP", "BGSIGP", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"BGSIGV", "BGSIGV", 0, true, downlink::kFpsPerMPerCs, "fps"});
  return s;
}

}  // namespace lgc::programs
