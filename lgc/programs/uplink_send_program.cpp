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

class UplinkSend final : public UplinkSendProgram {
 public:
  UplinkSend(Computer& c, const LgcConfig& cfg) : c_(c), cfg_(cfg.uplink_send) {
    ErasableRegistry& reg = c.registry();
    out_ = &reg.allocate("UPOUT", ul::kBufferWords, 14, "");
    chr_ = &reg.allocate("UPOCHR", 1, 14, "");
    busy_ = &reg.allocate("UPOBUSY", 1, 14, "");
    seq_ = &reg.allocate("UPOSEQ", 1, 14, "");
    sent_ = &reg.allocate("UPOSENT", 1, 14, "");
    const bool held = reg.find("RLEM") != nullptr;  // SERVICER's, listed before: its words are the state
    dest_ = ul::destinations(reg);
    Erasable& e = c.erasable();
    for (const ErasableVar* v : {chr_, busy_, seq_, sent_}) write_sp(e, *v, 0.0);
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
    ctx.novac("UPSEND", kSendPriority, [this, item](Context& c2) { return compose(c2, item); });
    if (item.repeat_s > 0)
      ctx.waitlist(static_cast<int>(std::lround(item.repeat_s * 100.0)), "UPSEND", [this, item](Context& c2) { fire(c2, item); });
  }

  // UPSEND: the block from the computer's words (its payload read as the words are, not recomputed).
  Step compose(Context& ctx, const UplinkSendItem& item) {
    Erasable& e = ctx.erasable();
    if (sp(e, *busy_) != 0) {
      mct::charge(5 * cb::kTwo);
      return Step::delay(0, kBusyRetryCs);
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
  return hold(std::move(p));
}

}  // namespace lgc::programs
