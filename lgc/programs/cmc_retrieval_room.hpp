#pragma once
// The inside of program `cmc_retrieval` (cmc_retrieval_program.hpp says what it flies, its
// erasable block and its restart groups): the Retrieval room's declaration, shared by the files
// that define it, one job each:
//   cmc_retrieval_program.cpp    the start, the midcourse room (RTLOAD, RTSVC, the burn room
//                                RTBURN/RTSPSON/RTSPSOFF, RTXUPD), SERVICER's guidance step, the
//                                terminal phase, the program's registration;
//   cmc_retrieval_aim_room.cpp   the CSM's own aim point (R-446 9.3.2 Fig. 9.9, 9.3.3.1 Fig. 9.11):
//                                the RTAIM search, Delta V1's scheduling, its restarts, RTRETGT.
// Not for use outside those files.
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/programs/cmc_monitor_program.hpp"
#include "lgc/programs/cmc_retrieval_aim.hpp"
#include "lgc/programs/midcourse_burn.hpp"
#include "lgc/programs/midcourse_svc.hpp"
#include "lgc/programs/p20_common.hpp"
#include "lgc/programs/servicer.hpp"
#include "lgc/programs/terminal_thrusting.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"

namespace lgc::programs::retrieval_room {

using A = fx::FlightArith;  // the retrieval flies on the flight words only
namespace rv = lgc::rendezvous;
namespace wd = rv::word;
namespace lo = lgc::orbit;
namespace cb = lgc::fixed::cost_basis;
using W = rv::terminal::Words<A>;
using p20::flags;
using p20::set_flags;

constexpr int kStarted = 1, kHold = kRetrievalHolds, kLoaded = 4, kDeciding = 8, kOrienting = 16, kSpsOn = 32,
              kTail = 64, kMidOver = 128, kTermStarted = 256, kAimSearch = 512, kAimBurn = 1024, kAimDone = 2048,
              kFinalArmed = 4096, kAimFailed = 8192;
// The aim-point room's restart group (the CMC has no P20 midcourse to share it with; the monitoring
// has group 5, the terminal room group 3) and its phases: the search, Delta V1 pending (oriented or
// not), the SPS on, the retarget.
constexpr int kGroupAim = p20::kGroupMidcourse, kPhaseSearch = 1, kPhaseAimBurn = 2, kPhaseAimSps = 3, kPhaseRetarget = 4;
// The midcourse room's restart group: 4, free on the CMC (SERVICER has 1 and 2, the terminal
// room 3, the monitoring 5, the aim-point room 6; the LGC's aim point, abort and landing programs'
// 4 never run on the CMC, and uplink_send's 4 with cmc_retrieval is refused by the restart
// table's duplicate check). Its phases: between corrections (decisions, X's update, the rest of a
// cut-short correction), a correction pending (oriented or not), the SPS on.
constexpr int kGroupMid = 4, kPhaseMidWait = 1, kPhaseMidBurn = 2, kPhaseMidSps = 3;
// RTFLAG2, the retrieval's second flag word (RTFLAG's 14 bits are taken): 1 X's update pending, 2 the rest
// of a correction a restart cut short pending.
constexpr int kMcXUpdate = 1, kMcRest = 2;
// RTFLAG2's catch-up bits (R-446 9.3.3.1 Fig. 9.12, cmc_retrieval_catch_up.cpp): 4 the burn is the
// catch-up injection, 8 the catch-up injection done, 16 its rest to burn after a restart cut it
// short (once the tail is measured). Its restart phases are the aim-point room's
// group's (the catch-up precedes the search): 5 the injection pending (oriented or not), 6 the SPS
// on; then phase 1, the search's wait.
constexpr int kCuBurn = 4, kCuDone = 8, kCuRest = 16, kPhaseCuBurn = 5, kPhaseCuSps = 6;
// TIME3 holds at most 163.83 s (Waitlist::kMaxDelayCs): a longer wait is a chain of tasks.
constexpr sim::time_ns kHopNs = 150'000'000'000;
namespace lt = lgc::targeting;
using R = fx::RefArith;
constexpr int kSettleCheckCs = 50, kMaxRepoints = 3;
constexpr mct_t kBookkeepingMct = 80 * cb::kTwo;

inline std::int64_t cs_of(const Erasable& e, const ErasableVar& v) { return std::llround(read_dp(e, v)); }
inline void put_cs(Erasable& e, const ErasableVar& v, std::int64_t cs) { put<A>(e, v, rv::terminal::time_word<A>(cs)); }

class Retrieval {
 public:
  Retrieval(Computer& c, Servicer& s, CmcMonitorProgram& mon, const LgcConfig& cfg);
  void start();

 private:
  Erasable& e() const { return c_.erasable(); }
  std::int32_t reseed_cs() const { return static_cast<std::int32_t>(std::lround(cfg_.midcourse.cstar_reseed_s * 100.0)); }

  void hand_back(Erasable& m) const;
  bool lem_at(const Erasable& m, const W::Time& t, W::OrbitPos& r, W::Vel& v) const;
  std::pair<wd::Pos<A>, wd::Vel<A>> lem_words(const Erasable& m, std::int32_t t_cs) const;
  const ErasableVar* cmtmark() const { return c_.registry().find("CMTMARK"); }
  const ErasableVar* cmrlem() const { return c_.registry().find("CMRLEM"); }
  const ErasableVar* cmvlem() const { return c_.registry().find("CMVLEM"); }

  // ---- the midcourse room (cmc_retrieval_program.cpp) ----
  sim::time_ns t_load() const;
  void load_task(Context& ctx);
  Step load(Context& ctx);
  void after_marks(Context& ctx, const FlightNavigator& nav, std::int32_t t_mark);
  Step decision(Context& ctx, const p20::MarkedEstimate<A>& est);
  void note_decision(Erasable& m, std::int32_t t_cs, const p20::SvcOutcome<A>& d);
  void consider(Context& ctx, const p20::SvcOutcome<A>& d, std::int32_t t_not_before_cs);
  Step burn_job(Context& ctx);
  Step orient(Context& ctx);
  Step settle(Context& ctx);
  Step ignite(Context& ctx);
  void sps_on(Context& ctx);
  Step guidance(Context& ctx, int);
  void finish(Context& ctx);
  Step x_update(Context& ctx);
  Step rest(Context& ctx);
  Step restart_mid_wait(Context& ctx);
  Step restart_mid_burn(Context& ctx);
  Step restart_mid_sps(Context& ctx);

  // ---- the CSM's own aim point (R-446 9.3.2 Fig. 9.9, 8.2; cmc_retrieval_aim.hpp):
  // cmc_retrieval_aim_room.cpp ----

  std::int32_t aim_t1_cs() const { return static_cast<std::int32_t>(std::llround(acfg_.t_ignition_s * 100.0)); }

  // A Waitlist wait to t in hops of at most kHopNs, then `then` in the last task.
  template <class F>
  void hop(Context& ctx, sim::time_ns t, const char* name, F then) {
    mct::charge(10 * cb::kTwo);
    if (ctx.time() + sim::from_seconds(0.005) < t) {
      ctx.waitlist_at(std::min(t, ctx.time() + kHopNs), name, [this, t, name, then](Context& c2) { hop(c2, t, name, then); });
      return;
    }
    then(ctx);
  }

  void start_aim_point();
  sim::time_ns t_search() const { return sim::from_seconds(acfg_.t_ignition_s - acfg_.lead_s); }
  void wait_for_search(Context& ctx);
  Step aim_job(Context& ctx);

  template <class T>
  Step aim_step(Context& ctx, std::optional<lt::AbortAimProblem<T>>& prob, lt::AbortAimOutcome<T>& best);
  Step aim_failed(Context& ctx, int code);
  void schedule_aim_burn(Context& ctx);
  Step restart_aim_burn(Context& ctx);
  Step restart_aim_sps(Context& ctx);
  bool resolve_aim(const Erasable& m, std::int32_t t_cs, lo::Vel<A>& dv_lem_sense) const;
  void finish_aim_burn(Context& ctx);
  Step retarget(Context& ctx);
  // ---- the catch-up orbit (R-446 9.3.3.1 Fig. 9.12): cmc_retrieval_catch_up.cpp ----
  bool catch_up_burn(const Erasable& m) const { return (flags(m, *flag2_) & kCuBurn) != 0; }
  std::int32_t cu_t1_cs() const { return static_cast<std::int32_t>(std::llround(ucfg_.t_ignition_s * 100.0)); }
  sim::time_ns t_cu_orient() const { return sim::from_seconds(ucfg_.t_ignition_s - acfg_.orient_lead_s); }
  void start_catch_up();
  void schedule_catch_up(Context& ctx);
  void go_catch_up(Context& ctx);
  bool resolve_catch_up(const Erasable& m, std::int32_t t_cs, lo::Vel<A>& dv_lem_sense) const;
  void finish_catch_up(Context& ctx);
  void rewait_search(Context& ctx);
  Step restart_cu_burn(Context& ctx);
  Step restart_cu_sps(Context& ctx);

  // ---- the terminal phase ----
  void terminal(Context& ctx);
  bool next_point_near(const Erasable& m) const;

  Computer& c_;
  Servicer& servicer_;
  CmcMonitorProgram& mon_;
  RendezvousConfig cfg_;
  RetrievalConfig rcfg_;
  RetrievalAimPointConfig acfg_;
  RetrievalCatchUpConfig ucfg_;
  double mu_m3ps2_;
  p20::P20Common<A> p_;
  p20::MidcourseSvc<A> svc_;
  p20::TerminalThrusting<A> term_;
  rv::terminal::ThrusterOn<A> sps_;
  W::Speed min_dv_;
  W::Cosine cos_repoint_;
  std::int32_t settle_counts_;
  typename A::template Q<17, fx::dim::Cs> lead_;
  const ErasableVar *flag_, *skip_, *deccnt_, *mccnt_, *held_, *tdec_, *kind_, *tign_, *tcut_, *dvcmd_, *dvmeas_, *dvsum_,
      *mass_, *lastdv_, *flag2_, *tnb_;
  retrieval_aim::Words aw_{};
  const ErasableVar *aign_ = nullptr, *advc_ = nullptr, *advm_ = nullptr, *adone_ = nullptr;
  const ErasableVar *cutig_ = nullptr, *cuign_ = nullptr, *cudvc_ = nullptr, *cudvm_ = nullptr;  // the catch-up's
  std::optional<lt::AbortAimProblem<A>> prob_flt_;
  lt::AbortAimOutcome<A> best_flt_;
  std::optional<lt::AbortAimProblem<R>> prob_ref_;
  lt::AbortAimOutcome<R> best_ref_;
  int trials_ = 0;
  lo::Vel<A> burn_dv_{};
  int repoints_ = 0;
  std::int64_t settle_waited_cs_ = 0, t_not_before_cs_ = 0;
  std::int32_t drive_[3] = {0, 0, 0};
};

}  // namespace lgc::programs::retrieval_room
