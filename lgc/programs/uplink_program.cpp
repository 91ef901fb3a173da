#include "lgc/programs/uplink_program.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/erasable/layout.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/programs/servicer.hpp"
#include "lgc/uplink/destinations.hpp"
#include "lgc/uplink/uplink_format.hpp"

namespace lgc::programs {
namespace {

namespace cb = lgc::fixed::cost_basis;
namespace ul = lgc::uplink;
using ul::Reject;

// The assembly's states (UPSTATE).
enum State : int { kIdle = 0, kVerb = 1, kData = 2, kVerbInBlock = 3 };

// Costs, as the basic instructions of the flown routines they stand for (estimates, 2 MCT each):
// UPRUPT's path from the entry to RESUME through UPTEST twice (the listing's ~30 instructions),
// the character job's dispatch and store, and V33's checks and copy per UPBUFF word.
constexpr mct_t kUpruptMct = 30 * cb::kTwo;
constexpr mct_t kCharMct = 25 * cb::kTwo;
constexpr mct_t kVerifyMct = 30 * cb::kTwo;
constexpr mct_t kPerWordMct = 5 * cb::kTwo;  // the checksum's add and the copy's CA, TS
constexpr int kCharPriority = 30;            // Luminary CHRPRIO

class Uplink final : public UplinkProgram {
 public:
  explicit Uplink(Computer& c) : c_(c) {
    ErasableRegistry& reg = c.registry();
    const auto sp = [&](const char* n, int w = 1) { return &reg.allocate(n, w, 14, ""); };
    state_ = sp("UPSTATE");
    word_ = sp("UPWORD");
    digit_ = sp("UPDIGIT");
    count_ = sp("UPCOUNT");
    buff_ = sp("UPBUFF", ul::kBufferWords);
    lock_ = sp("UPLOCK");
    seq_ = sp("UPSEQ");
    acc_ = sp("UPACC");
    last_ = sp("UPLAST");
    tlast_ = &reg.allocate("TUPLAST", 2, 28, "cs");
    for (int i = 1; i <= 5; ++i) rej_[i] = sp(std::string(ul::kRejectNames[i]).c_str());
    dest_ = ul::destinations(reg);
    Erasable& e = c.erasable();
    for (const ErasableVar* v : {state_, word_, digit_, count_, lock_, seq_, acc_, last_}) write_sp(e, *v, 0.0);
    for (int i = 1; i <= 5; ++i) write_sp(e, *rej_[i], 0.0);
    write_dp(e, *tlast_, -1.0);
  }

  void start() override {
    c_.set_interrupt_handler(Interrupt::kUpRupt, [this](Context& ctx) { uprupt(ctx); });
  }

  UplinkReadout readout() const override {
    const Erasable& e = c_.erasable();
    UplinkReadout r;
    r.applied = static_cast<int>(read_sp(e, *acc_));
    r.last_sequence = static_cast<int>(read_sp(e, *seq_));
    r.last_type = static_cast<int>(read_sp(e, *last_));
    for (int i = 1; i <= 5; ++i) r.rejected[i] = static_cast<int>(read_sp(e, *rej_[i]));
    r.locked = read_sp(e, *lock_) != 0;
    return r;
  }

 private:
  static int sp(const Erasable& e, const ErasableVar& v, int i = 0) { return sp_value(e.read(static_cast<addr::address_t>(v.address + i))); }
  static void put(Erasable& e, const ErasableVar& v, int x, int i = 0) { e.write(static_cast<addr::address_t>(v.address + i), sp_raw(x)); }
  // UPWORD and UPBUFF hold 15-bit words as keyed (five octal digits), not signed numbers.
  static int raw(const Erasable& e, const ErasableVar& v, int i = 0) { return e.read(static_cast<addr::address_t>(v.address + i)) & 077777; }
  static void put_raw(Erasable& e, const ErasableVar& v, int x, int i = 0) {
    e.write(static_cast<addr::address_t>(v.address + i), static_cast<word_t>(x & 077777));
  }

  // UPRUPT (Luminary 099 KEYRUPT_UPRUPT): INLINK read and cleared, UPLINK ACTY on, the triple
  // redundancy tested; a bad word locks the uplink out until RSET, a good one goes to UPCHARIN.
  void uprupt(Context& ctx) {
    mct::charge(kUpruptMct);
    Erasable& e = ctx.erasable();
    const std::uint16_t w = static_cast<std::uint16_t>(e.read(addr::kInlink) & 077777);
    e.write(addr::kInlink, kPlusZero);
    ctx.set_channel(io::chan::kUplinkActivity, true);
    const auto ch = ul::inlink_char(w);
    const bool locked = sp(e, *lock_) != 0;
    if (!ch) {
      if (!locked) {
        put(e, *lock_, 1);
        refuse(e, Reject::triple_redundancy);  // the block it was in cannot be whole
      }
      return;
    }
    if (locked) {
      if (*ch != ul::key::kRset) return;  // locked out until ERROR RESET
      put(e, *lock_, 0);
    }
    const std::uint16_t k = *ch;
    ctx.novac("UPCHARIN", kCharPriority, [this, k](Context& c2) { return charin(c2, k); });
  }

  // The block ends refused: counted by its reason, the assembly back to idle.
  void refuse(Erasable& e, Reject why) {
    const ErasableVar& r = *rej_[static_cast<int>(why)];
    put(e, r, sp(e, r) + 1);
    reset(e);
  }
  void reset(Erasable& e) {
    put(e, *state_, kIdle);
    put(e, *word_, 0);
    put(e, *digit_, 0);
    put(e, *count_, 0);
  }
  bool in_block(const Erasable& e) const {
    const int s = sp(e, *state_);
    return s == kData || s == kVerbInBlock;
  }

  Step charin(Context& ctx, std::uint16_t k) {
    mct::charge(kCharMct);
    Erasable& e = ctx.erasable();
    const int state = sp(e, *state_);
    if (k == ul::key::kRset) {  // ERROR RESET: a block not yet verified ends here
      if (in_block(e)) refuse(e, Reject::truncated);
      reset(e);
      ctx.set_channel(io::chan::kUplinkActivity, false);
      return Step::done();
    }
    if (k == ul::key::kVerb) {
      put(e, *state_, state == kData || state == kVerbInBlock ? kVerbInBlock : kVerb);
      put(e, *word_, 0);
      put(e, *digit_, 0);
      return Step::done();
    }
    const int d = ul::key::digit_of(k);
    if (d >= 0) {
      const int n = sp(e, *digit_);
      if (state == kVerb || state == kVerbInBlock) {  // a verb: two decimal digits
        if (n >= 2) return bad(e, state);
        put_raw(e, *word_, raw(e, *word_) * 10 + d);
      } else if (state == kData) {  // a word: five octal digits
        if (d > 7 || n >= 5) return bad(e, state);
        put_raw(e, *word_, raw(e, *word_) * 8 + d);
      } else {
        return Step::done();  // a digit outside a block: nothing to key it into
      }
      put(e, *digit_, n + 1);
      return Step::done();
    }
    if (k != ul::key::kEntr) return bad(e, state);
    const int n = sp(e, *digit_), x = raw(e, *word_);
    if (state == kVerb) {  // V71 E opens a block; another verb is not the uplink's
      reset(e);
      if (n == 2 && x == 71) put(e, *state_, kData);
      return Step::done();
    }
    if (state == kVerbInBlock) {
      if (n == 2 && x == 33) return verify(ctx);
      if (n == 2 && x == 71) {  // a new block before this one was verified
        refuse(e, Reject::truncated);
        put(e, *state_, kData);
        return Step::done();
      }
      return bad(e, state);
    }
    if (state == kData) {
      const int count = sp(e, *count_);
      if (n == 0 || count >= ul::kBufferWords) return bad(e, state);
      put_raw(e, *buff_, x, count);
      put(e, *count_, count + 1);
      put(e, *word_, 0);
      put(e, *digit_, 0);
    }
    return Step::done();
  }

  Step bad(Erasable& e, int state) {
    if (state == kData || state == kVerbInBlock) refuse(e, Reject::format);
    else reset(e);
    return Step::done();
  }

  // V33 E: the block checked whole, then applied whole (this step's writes are released together).
  Step verify(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int count = sp(e, *count_);
    mct::charge(kVerifyMct + count * kPerWordMct);
    std::vector<std::uint16_t> w(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) w[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(e.read(static_cast<addr::address_t>(buff_->address + i)) & 077777);
    const auto fail = [&](Reject r) {
      refuse(e, r);
      return Step::done();
    };
    if (count < 1 || count - 1 < static_cast<int>(w[0])) return fail(Reject::truncated);
    if (count - 1 > static_cast<int>(w[0]) || count < ul::kHeaderWords + 1) return fail(Reject::format);
    const ul::LoadLayout* layout = ul::layout_of(w[1]);
    if (layout == nullptr || count != ul::kHeaderWords + layout->payload_words() + 1) return fail(Reject::format);
    if (ul::checksum_of(w) != 0) return fail(Reject::checksum);  // words 0..N sum to -0
    const int seq = static_cast<int>(w[2]);
    if (seq <= sp(e, *seq_)) return fail(Reject::sequence);
    const auto& dest = dest_[static_cast<std::size_t>(w[1] - 1)];
    int at = ul::kHeaderWords;
    for (const ErasableVar* v : dest)
      for (int i = 0; i < v->words; ++i) e.write(static_cast<addr::address_t>(v->address + i), w[static_cast<std::size_t>(at++)]);
    put(e, *seq_, seq);
    put(e, *acc_, sp(e, *acc_) + 1);
    put(e, *last_, static_cast<int>(w[1]));
    write_dp(e, *tlast_, static_cast<double>(ctx.time3_tick()));
    reset(e);
    ctx.set_channel(io::chan::kUplinkActivity, false);
    return Step::done();
  }

  Computer& c_;
  const ErasableVar *state_, *word_, *digit_, *count_, *buff_, *lock_, *seq_, *acc_, *last_, *tlast_;
  const ErasableVar* rej_[6] = {};
  std::vector<std::vector<const ErasableVar*>> dest_;
};

}  // namespace

std::unique_ptr<UplinkProgram> make_uplink_program(Computer& c) { return std::make_unique<Uplink>(c); }

std::unique_ptr<Started> start_uplink(StartContext& ctx) {
  // SERVICER, P20 and the monitoring hold some of the destination words: they allocate them first.
  const std::string order = ul::owners_listed_before(ctx.cfg.programs, "uplink");
  if (!order.empty()) throw std::invalid_argument(order);
  std::unique_ptr<UplinkProgram> u = make_uplink_program(ctx.computer);
  u->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  for (const char* n : {"UPACC", "UPSEQ", "UPLAST", "UPLOCK", "UPRJCCC", "UPRJFMT", "UPRJTRN", "UPRJSUM", "UPRJSEQ"})
    ctx.downlink.add(reg, {n, n, 0, false, 1.0, "-"});
  ctx.downlink.add(reg, {"TUPLAST", "TUPLAST", 0, true, downlink::kSPerCs, "s"});
  // The monitoring's flag as the CMC last sent it (docs/csm-computer.md, "The disagreement flag").
  ul::add_once(ctx.downlink, reg, downlink::Entry{"MONFLAG", "MONFLAG", 0, false, 1.0, "-"});
  ul::add_once(ctx.downlink, reg, downlink::Entry{"MONDIST", "MONDIST", 0, true, downlink::kFtPerM, "ft"});
  ul::add_once(ctx.downlink, reg, downlink::Entry{"TMONFLAG", "TMONFLAG", 0, true, downlink::kSPerCs, "s"});
  return hold(std::move(u));
}

}  // namespace lgc::programs
