#include "lgc/programs/uplink_send_program.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/uplink/destinations.hpp"
#include "lgc/uplink/uplink_format.hpp"

namespace lgc::programs {
namespace {

namespace cb = lgc::fixed::cost_basis;
namespace ul = lgc::uplink;

// Costs (estimates, basic instructions at 2 MCT): the block's composition per word (CA, TS, the
// checksum's AD) and its fixed part; one character out (the digit's shift and mask, WRITE 34).
constexpr mct_t kComposeMct = 30 * cb::kTwo;
constexpr mct_t kPerWordMct = 4 * cb::kTwo;
constexpr mct_t kCharOutMct = 15 * cb::kTwo;
constexpr int kSendPriority = 20;
constexpr int kBusyRetryCs = 100;
// Restart group 4 (the aim point program's in the LGC: the two are never listed together, the
// program list's check says so), phase 1 from power-up.
constexpr int kGroup = 4, kRestartPriority = 30;
// The burn report (burn_reports, docs/csm-computer.md "The LEM's burns reported to the CMC"):
// UPOBFLG's bits, and P20's midcourse flags that mean a correction is in progress (MCFLAG's
// orienting, burning, cut off: midcourse_correction.hpp's kBusy).
constexpr int kReportComposing = 1, kReportInFlight = 2;
constexpr int kMidcourseBusy = 1 | 2 | 4;
constexpr mct_t kPollMct = 8 * cb::kTwo;

class UplinkSend final : public UplinkSendProgram {
 public:
  UplinkSend(Computer& c, const LgcConfig& cfg) : c_(c), cfg_(cfg.uplink_send) {
    ErasableRegistry& reg = c.registry();
    out_ = &reg.allocate("UPOUT", ul::kBufferWords, 14, "");
    chr_ = &reg.allocate("UPOCHR", 1, 14, "");
    busy_ = &reg.allocate("UPOBUSY", 1, 14, "");
    seq_ = &reg.allocate("UPOSEQ", 1, 14, "");
    sent_ = &reg.allocate("UPOSENT", 1, 14, "");
    if (cfg_.burn_reports.enabled) {
      // P20's words of its last completed correction (midcourse_correction.hpp), listed before.
      for (const char* n : {"MCCNT", "MCFLAG", "DVMEAS", "TIGNMC", "TCUTMC"})
        if (reg.find(n) == nullptr)
          throw std::invalid_argument(std::string("uplink_send.burn_reports needs P20's ") + n + ": list p20 before uplink_send");
      mccnt_ = reg.find("MCCNT");
      mcflag_ = reg.find("MCFLAG");
      dvmeas_ = reg.find("DVMEAS");
      tign_ = reg.find("TIGNMC");
      tcut_ = reg.find("TCUTMC");
      bflag_ = &reg.allocate("UPOBFLG", 1, 14, "");
      brep_ = &reg.allocate("UPOBREP", 1, 14, "");
      bpnd_ = &reg.allocate("UPOBPND", 1, 14, "");
    }
    const bool held = reg.find("RLEM") != nullptr;  // SERVICER's, listed before: its words are the state
    dest_ = ul::destinations(reg);
    Erasable& e = c.erasable();
    for (const ErasableVar* v : {chr_, busy_, seq_, sent_}) write_sp(e, *v, 0.0);
    if (bflag_ != nullptr)
      for (const ErasableVar* v : {bflag_, brep_, bpnd_}) write_sp(e, *v, 0.0);
    // The computer's own words: its load of both states (as the ground loaded them) unless
    // SERVICER keeps them, and the pad.
    const PrelaunchLoad& L = cfg.load;
    const auto state = [&](const std::vector<const ErasableVar*>& d, const StateVectorLoad& s) {
      for (int i = 0; i < 3; ++i) {
        write_dp(e, *d[0], s.r_mci_m[static_cast<std::size_t>(i)], i);
        write_dp(e, *d[1], s.v_mci_mps[static_cast<std::size_t>(i)] / 100.0, i);
      }
      write_dp(e, *d[2], std::round(s.epoch_s * 100.0));
    };
    if (!held) {
      state(dest_[0], L.lem);
      state(dest_[1], L.csm);
    }
    write_dp(e, *dest_[2][0], std::round(cfg_.t_arrival_s * 100.0));
    for (int i = 0; i < 3; ++i) write_dp(e, *dest_[2][1], cfg_.r_aim_mci_m[static_cast<std::size_t>(i)], i);
    for (int i = 0; i < 3; ++i) write_dp(e, *dest_[3][0], cfg_.delta_v_mci_mps[static_cast<std::size_t>(i)] / 100.0, i);
    write_dp(e, *dest_[3][1], std::round(cfg_.t_ignition_s * 100.0));
  }

  void start() override {
    c_.restart_table().define_job(kGroup, 1, JobSpec{"UPSRSTRT", kRestartPriority, false, [this](Context& ctx) { return restart(ctx); }, 0});
    c_.phase_change(kGroup, 1);
    for (const UplinkSendItem& item : cfg_.loads)
      c_.schedule_task_at(sim::from_seconds(item.at_s), "UPSEND", [this, item](Context& ctx) { fire(ctx, item); });
    if (bflag_ != nullptr) c_.schedule_task_at(sim::from_seconds(cfg_.burn_reports.poll_s), "UPSBURN", [this](Context& ctx) { poll_burn(ctx); });
  }

  UplinkSendReadout readout() const override {
    const Erasable& e = c_.erasable();
    return {static_cast<int>(read_sp(e, *sent_)), static_cast<int>(read_sp(e, *seq_)), read_sp(e, *busy_) != 0};
  }

 private:
  static int sp(const Erasable& e, const ErasableVar& v) { return sp_value(e.read(v.address)); }
  static void put(Erasable& e, const ErasableVar& v, int x) { e.write(v.address, sp_raw(x)); }

  // Restart group 4: the block in flight is dropped (the receiver refuses what it got of it at the
  // next block's RSET) and the loads' times are set again on the Waitlist: each repeated load at
  // its next time, each single load whose time has not come. A single load whose time had come
  // before the restart is not sent again.
  Step restart(Context& ctx) {
    mct::charge(30 * cb::kTwo);
    Erasable& e = ctx.erasable();
    put(e, *busy_, 0);
    put(e, *chr_, 0);
    if (bflag_ != nullptr) {
      // A burn report being composed or in flight is lost with the block: UPOBREP is still the
      // last count sent whole, so the next poll composes it again (a new sequence number; the
      // CMC takes a maneuver once, by its TIG: cmc_monitor_program.cpp).
      put(e, *bflag_, 0);
      put(e, *bpnd_, 0);
      ctx.waitlist(static_cast<int>(std::lround(cfg_.burn_reports.poll_s * 100.0)), "UPSBURN", [this](Context& c2) { poll_burn(c2); });
    }
    const double now_s = sim::to_seconds(ctx.time());
    for (const UplinkSendItem& item : cfg_.loads) {
      double t = item.at_s;
      if (t <= now_s && item.repeat_s > 0) t += std::ceil((now_s - t) / item.repeat_s + 1e-9) * item.repeat_s;
      if (t <= now_s) continue;
      ctx.waitlist_at(sim::from_seconds(t), "UPSEND", [this, item](Context& c2) { fire(c2, item); });
    }
    return Step::done();
  }

  // The load's time: its composition as a job; a repeated load's next time on the Waitlist.
  void fire(Context& ctx, const UplinkSendItem& item) {
    mct::charge(5 * cb::kTwo);
    ctx.novac("UPSEND", kSendPriority, [this, item](Context& c2) { return compose(c2, item, false); });
    if (item.repeat_s > 0)
      ctx.waitlist(static_cast<int>(std::lround(item.repeat_s * 100.0)), "UPSEND", [this, item](Context& c2) { fire(c2, item); });
  }

  // UPSBURN (a Waitlist task every burn_reports.poll_s): a correction completed and not yet sent
  // whole (MCCNT above UPOBREP, no correction in progress) starts UPSEND for its maneuver load.
  void poll_burn(Context& ctx) {
    mct::charge(kPollMct);
    Erasable& e = ctx.erasable();
    if (sp(e, *bflag_) == 0 && sp(e, *mccnt_) > sp(e, *brep_) && !(sp(e, *mcflag_) & kMidcourseBusy)) {
      put(e, *bflag_, kReportComposing);
      UplinkSendItem item;
      item.load = UplinkLoad::maneuver;
      ctx.novac("UPSEND", kSendPriority, [this, item](Context& c2) { return compose(c2, item, true); });
    }
    ctx.waitlist(static_cast<int>(std::lround(cfg_.burn_reports.poll_s * 100.0)), "UPSBURN", [this](Context& c2) { poll_burn(c2); });
  }

  // The maneuver pad from P20's last correction, in the step that composes its block (so a
  // restart before the step's end leaves neither): UPDELV the PIPA-sensed Delta-V (DVMEAS, reference
  // axes, B7 m/cs: the same words), UPTIG the burn's mid time (TIGNMC + TCUTMC) / 2 (B28 cs,
  // whole centiseconds). The mid time, not the ignition: for a burn at constant thrust the state
  // after it is the state of an impulse at its middle (to second order in the burn's length), so
  // the CMC's impulse there carries no position error of the burn's duration (a 5 s burn of 2 fps
  // taken at its TIG would put the LEM 5 ft ahead).
  void burn_pad(Erasable& e) {
    for (int i = 0; i < dvmeas_->words; ++i) e.write(static_cast<addr::address_t>(dest_[3][0]->address + i), e.read(static_cast<addr::address_t>(dvmeas_->address + i)));
    const auto t_ign = static_cast<std::int64_t>(std::llround(read_dp(e, *tign_)));
    const auto t_cut = static_cast<std::int64_t>(std::llround(read_dp(e, *tcut_)));
    write_dp(e, *dest_[3][1], static_cast<double>((t_ign + t_cut) / 2));
    put(e, *bpnd_, sp(e, *mccnt_));
    put(e, *bflag_, kReportInFlight);
  }

  // UPSEND: the block from the computer's words (its payload read as the words are, not recomputed).
  Step compose(Context& ctx, const UplinkSendItem& item, bool burn = false) {
    Erasable& e = ctx.erasable();
    if (sp(e, *busy_) != 0) {
      mct::charge(5 * cb::kTwo);
      return Step::delay(0, kBusyRetryCs);
    }
    if (burn) {
      mct::charge(20 * cb::kTwo);
      burn_pad(e);
    }
    const int type = static_cast<int>(item.load) + 1;  // UplinkLoad's order is LoadType's
    std::vector<std::uint16_t> payload;
    for (const ErasableVar* v : dest_[static_cast<std::size_t>(type - 1)])
      for (int i = 0; i < v->words; ++i) payload.push_back(static_cast<std::uint16_t>(e.read(static_cast<addr::address_t>(v->address + i)) & 077777));
    const int seq = item.sequence > 0 ? item.sequence : sp(e, *seq_) + 1;
    const std::vector<std::uint16_t> w = ul::block_words(static_cast<ul::LoadType>(type), static_cast<std::uint16_t>(seq), payload);
    mct::charge(kComposeMct + static_cast<mct_t>(w.size()) * kPerWordMct);
    for (std::size_t i = 0; i < w.size(); ++i) e.write(static_cast<addr::address_t>(out_->address + i), w[i]);
    put(e, *chr_, 0);
    put(e, *busy_, 1);
    if (seq > sp(e, *seq_)) put(e, *seq_, seq);
    ctx.waitlist(1, "UPCHAR", [this](Context& c2) { send_char(c2); });
    return Step::done();
  }

  // UPCHAR: the next character out on channel 34 (a zero between words marks each as new).
  void send_char(Context& ctx) {
    mct::charge(kCharOutMct);
    Erasable& e = ctx.erasable();
    const int n = (e.read(out_->address) & 077777) + 1;
    std::vector<std::uint16_t> w(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(e.read(static_cast<addr::address_t>(out_->address + i)) & 077777);
    const std::vector<std::uint16_t> chars = ul::block_chars(w);
    const int k = sp(e, *chr_);
    if (k >= static_cast<int>(chars.size())) {
      put(e, *busy_, 0);
      put(e, *sent_, sp(e, *sent_) + 1);
      if (bflag_ != nullptr && sp(e, *bflag_) == kReportInFlight) {  // the burn report sent whole
        put(e, *brep_, sp(e, *bpnd_));
        put(e, *bpnd_, 0);
        put(e, *bflag_, 0);
      }
      return;
    }
    ctx.write_channel(034, 0);
    ctx.write_channel(034, ul::inlink_word(chars[static_cast<std::size_t>(k)]));
    put(e, *chr_, k + 1);
    ctx.waitlist(cfg_.char_interval_cs, "UPCHAR", [this](Context& c2) { send_char(c2); });
  }

  Computer& c_;
  UplinkSendConfig cfg_;
  const ErasableVar *out_, *chr_, *busy_, *seq_, *sent_;
  // burn_reports: P20's words read, and the report's own (UPOBFLG kReport*, UPOBREP the count of
  // corrections sent whole, UPOBPND the count of the one in flight). Null without burn_reports.
  const ErasableVar *mccnt_ = nullptr, *mcflag_ = nullptr, *dvmeas_ = nullptr, *tign_ = nullptr, *tcut_ = nullptr;
  const ErasableVar *bflag_ = nullptr, *brep_ = nullptr, *bpnd_ = nullptr;
  std::vector<std::vector<const ErasableVar*>> dest_;
};

}  // namespace

std::unique_ptr<UplinkSendProgram> make_uplink_send_program(Computer& c, const LgcConfig& cfg) {
  return std::make_unique<UplinkSend>(c, cfg);
}

std::unique_ptr<Started> start_uplink_send(StartContext& ctx) {
  const std::string order = ul::owners_listed_before(ctx.cfg.programs, "uplink_send");
  if (!order.empty()) throw std::invalid_argument(order);
  std::unique_ptr<UplinkSendProgram> p = make_uplink_send_program(ctx.computer, ctx.cfg);
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  for (const char* n : {"UPOSENT", "UPOSEQ", "UPOBUSY"}) ctx.downlink.add(reg, {n, n, 0, false, 1.0, "-"});
  if (ctx.cfg.uplink_send.burn_reports.enabled)
    for (const char* n : {"UPOBREP", "UPOBFLG"}) ctx.downlink.add(reg, {n, n, 0, false, 1.0, "-"});
  return hold(std::move(p));
}

}  // namespace lgc::programs
