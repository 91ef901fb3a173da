#include "lgc/programs/pinball.hpp"

#include <algorithm>
#include <stdexcept>

#include "lgc/erasable/layout.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/dsky_relay.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/mct.hpp"
#include "lgc/programs/pinball_display.hpp"
#include "lgc/programs/pinball_nouns.hpp"

namespace lgc::programs {
namespace {

namespace cb = lgc::fixed::cost_basis;
namespace ds = lgc::io::dsky;
using pinball::Register;

// DSPTAB: bits 1-11 a relay row's B, C, D; bit 15 set while the word waits for DSPOUT (Luminary
// kept the word negative for that).
constexpr word_t kPending = 040000;
constexpr word_t kRowBits = 03777;

// Entry modes (ENTMODE): what the next digit goes into.
enum Mode : int { kIdle = 0, kVerbEntry = 1, kNounEntry = 2, kLoadR1 = 3, kLoadR2 = 4, kLoadR3 = 5, kProgEntry = 6 };

// Costs of PINBALL's own bookkeeping, counted as the basic instructions of the flown routines
// they stand for (estimates: the listing's instruction counts, at 2 MCT each).
constexpr mct_t kCharinMct = 40 * cb::kTwo;    // CHARIN's dispatch on the key code, the entry checks
constexpr mct_t kDigitMct = 6 * cb::kTwo;      // one digit into DSPTAB (DSPIN: RELTAB, mask, store)
constexpr mct_t kVerbMct = 30 * cb::kTwo;      // the verb's dispatch (VBFANDIR...)
constexpr mct_t kT4Mct = 12 * cb::kTwo;        // T4RUPT's checks when nothing changed
constexpr mct_t kDspoutMct = 10 * cb::kTwo;    // DSPOUT: the scan, the store, WRITE OUT0

}  // namespace

struct Pinball::Impl {
  Computer& c;
  Pinball& p;
  const ErasableVar *dsptab, *verbreg, *nounreg, *entmode, *digcnt, *insign, *inval, *loadbuf, *loadcnt, *dsplock,
      *monsave, *reqsave, *flashon, *almcnt, *moddisp, *prostate, *lamptst, *t4quick, *failreg, *modreg;
  ResponseFn pending;  // the program's answer routine of the request REQSAVE names
  std::vector<std::pair<int, std::function<void()>>> v37;

  Impl(Computer& comp, Pinball& pin) : c(comp), p(pin) {
    ErasableRegistry& reg = c.registry();
    dsptab = &reg.allocate("DSPTAB", 12, 14, "");
    verbreg = &reg.allocate("VERBREG", 1, 14, "");
    nounreg = &reg.allocate("NOUNREG", 1, 14, "");
    entmode = &reg.allocate("ENTMODE", 1, 14, "");
    digcnt = &reg.allocate("DIGCNT", 1, 14, "");
    insign = &reg.allocate("INSIGN", 1, 14, "");
    inval = &reg.allocate("INVAL", 2, 28, "");
    loadbuf = &reg.allocate("LOADBUF", 6, 28, "");
    loadcnt = &reg.allocate("LOADCNT", 1, 14, "");
    dsplock = &reg.allocate("DSPLOCK", 1, 14, "");
    monsave = &reg.allocate("MONSAVE", 1, 14, "");
    reqsave = &reg.allocate("REQSAVE", 1, 14, "");
    flashon = &reg.allocate("FLASHON", 1, 14, "");
    almcnt = &reg.allocate("ALMCNT", 1, 14, "");
    moddisp = &reg.allocate("MODDISP", 1, 14, "");
    prostate = &reg.allocate("PROSTATE", 1, 14, "");
    lamptst = &reg.allocate("LAMPTST", 1, 14, "");
    t4quick = &reg.allocate("T4QUICK", 1, 14, "");
    pinball::allocate_display_words(reg);
    failreg = reg.find("FAILREG");
    modreg = reg.find("MODREG");
  }

  // ---- erasable helpers
  static int get(const Erasable& e, const ErasableVar& v, int i = 0) {
    return sp_value(e.read(static_cast<addr::address_t>(v.address + i)));
  }
  static void put(Erasable& e, const ErasableVar& v, int value, int i = 0) {
    e.write(static_cast<addr::address_t>(v.address + i), sp_raw(value));
  }
  static std::int64_t get_dp(const Erasable& e, const ErasableVar& v, int i = 0) {
    const DpWords w = e.get_dp(v.dp(i));
    return static_cast<std::int64_t>(sp_value(w.high)) * 16384 + sp_value(w.low);
  }
  static void put_dp(Erasable& e, const ErasableVar& v, std::int64_t value, int i = 0) {
    e.set_dp(v.dp(i), dp_from_value(value));
  }
  static DpWords dp_from_value(std::int64_t v) {
    const bool neg = v < 0;
    const std::int64_t m = neg ? -v : v;
    const int hi = static_cast<int>(m >> 14), lo = static_cast<int>(m & 037777);
    return {sp_raw(neg ? -hi : hi), sp_raw(neg ? -lo : lo)};
  }

  // ---- DSPTAB
  word_t row(const Erasable& e, int r) const { return e.read(static_cast<addr::address_t>(dsptab->address + r - 1)); }
  void set_row(Erasable& e, int r, word_t bits) {
    const word_t old = row(e, r);
    if ((old & kRowBits) == (bits & kRowBits)) return;  // the relays already show it
    e.write(static_cast<addr::address_t>(dsptab->address + r - 1), static_cast<word_t>((bits & kRowBits) | kPending));
  }
  void set_digit(Erasable& e, ds::DigitPos pos, int digit) {
    mct::charge(kDigitMct);
    const word_t code = digit < 0 ? ds::kBlank : ds::kDigitCode[digit];
    word_t w = row(e, pos.row) & kRowBits;
    w = pos.c ? static_cast<word_t>((w & ~(037u << 5)) | (code << 5)) : static_cast<word_t>((w & ~037u) | code);
    set_row(e, pos.row, w);
  }
  void set_b(Erasable& e, int r, bool on) {
    word_t w = row(e, r) & kRowBits;
    w = on ? static_cast<word_t>(w | ds::kBBit) : static_cast<word_t>(w & ~ds::kBBit);
    set_row(e, r, w);
  }
  void show_two(Erasable& e, const ds::DigitPos (&pos)[2], int value) {  // value < 0: blank
    set_digit(e, pos[0], value < 0 ? -1 : value / 10);
    set_digit(e, pos[1], value < 0 ? -1 : value % 10);
  }
  void show_reg(Erasable& e, int r, const Register& x) {
    set_b(e, ds::kPlusRow[r], x.sign > 0);
    set_b(e, ds::kMinusRow[r], x.sign < 0);
    for (int i = 0; i < 5; ++i) set_digit(e, ds::kReg[r][i], x.digit[i]);
  }
  void blank_regs(Erasable& e) {
    for (int r = 0; r < 3; ++r) show_reg(e, r, Register{});
  }
  void set_lamp(Erasable& e, int bit, bool on) {
    word_t w = row(e, ds::kLampRow) & kRowBits;
    w = on ? static_cast<word_t>(w | ds::lamp::mask(bit)) : static_cast<word_t>(w & ~ds::lamp::mask(bit));
    set_row(e, ds::kLampRow, w);
  }

  // ---- lamps on channel 11
  void opr_err(Context& ctx) {
    ctx.set_channel(io::chan::kOperatorError, true);
    ++p.counts_.opr_errors;
  }
  void flash(Context& ctx, bool on) {
    put(ctx.erasable(), *flashon, on ? 1 : 0);
    ctx.set_channel(io::chan::kVerbNounFlash, on);
  }

  // ---- the display of a verb and noun (DSPDECVN / DSPOCTWD through the noun table)
  bool display(Context& ctx, int verb, int noun) {
    Erasable& e = ctx.erasable();
    const pinball::Noun* n = pinball::find_noun(noun);
    if (n == nullptr) return false;
    if (n->prepared && !pinball::prepare(*n, e, c.registry())) return false;
    const bool octal = verb >= 1 && verb <= 5;
    int regs = n->components;
    if (verb == 1) regs = 1;
    if (verb == 2 || verb == 3) regs = 1;
    if (verb == 4) regs = 2;
    Register out[3];
    int shown = 0, missing = 0;
    for (int r = 0; r < 3; ++r) {
      int comp = r;
      if (verb == 2) comp = (r == 0) ? 1 : -1;
      if (verb == 3) comp = (r == 0) ? 2 : -1;
      if (r >= regs || comp < 0 || n->c[comp].fmt == pinball::Fmt::none) continue;
      const pinball::Formed f = pinball::format(e, c.registry(), *n, comp, octal, out[r]);
      if (f == pinball::Formed::refused) return false;
      ++(f == pinball::Formed::missing ? missing : shown);
    }
    if (shown == 0 && missing > 0) return false;  // none of its words is in this computer
    put(e, *verbreg, verb);
    put(e, *nounreg, noun);
    show_two(e, ds::kVerb, verb);
    show_two(e, ds::kNoun, noun);
    for (int r = 0; r < 3; ++r) show_reg(e, r, out[r]);
    ++p.counts_.displays;
    return true;
  }

  // ---- the crew's keys (CHARIN)
  Step charin(Context& ctx, int code) {
    mct::charge(kCharinMct);
    ++p.counts_.keys;
    Erasable& e = ctx.erasable();
    const int mode = get(e, *entmode);
    const int d = ds::key::digit(code);
    if (get(e, *lamptst) != 0 && code != ds::key::kRset) return Step::done();  // keys wait out V35
    switch (code) {
      case ds::key::kVerb:
      case ds::key::kNoun: {
        const bool verb = code == ds::key::kVerb;
        put(e, *entmode, verb ? kVerbEntry : kNounEntry);
        put(e, *digcnt, 0);
        put(e, verb ? *verbreg : *nounreg, 0);
        put(e, *dsplock, 1);  // the crew holds the display now
        show_two(e, verb ? ds::kVerb : ds::kNoun, -1);
        return Step::done();
      }
      case ds::key::kRset:
        ctx.set_channel(io::chan::kOperatorError, false);
        set_lamp(e, ds::lamp::kProg, false);
        return Step::done();
      case ds::key::kKeyRel: {
        put(e, *dsplock, 0);
        ctx.set_channel(io::chan::kKeyRelease, false);
        const int req = get(e, *reqsave);
        if (req != 0) {  // the waiting request comes back
          put(e, *entmode, kIdle);
          if (display(ctx, req / 100, req % 100)) flash(ctx, true);
        }
        return Step::done();
      }
      case ds::key::kClr:
        if (mode == kLoadR1 || mode == kLoadR2 || mode == kLoadR3) {
          put(e, *digcnt, 0);
          put(e, *insign, 0);
          put_dp(e, *inval, 0);
          show_reg(e, mode - kLoadR1, Register{});
        } else if (mode == kVerbEntry || mode == kNounEntry || mode == kProgEntry) {
          put(e, *digcnt, 0);
          show_two(e, mode == kVerbEntry ? ds::kVerb : ds::kNoun, -1);
        }
        return Step::done();
      case ds::key::kPlus:
      case ds::key::kMinus:
        if ((mode < kLoadR1 || mode > kLoadR3) || get(e, *digcnt) != 0 || get(e, *insign) != 0) {
          opr_err(ctx);
          return Step::done();
        }
        put(e, *insign, code == ds::key::kPlus ? 1 : -1);
        {
          Register x;
          x.sign = code == ds::key::kPlus ? 1 : -1;
          show_reg(e, mode - kLoadR1, x);
        }
        return Step::done();
      case ds::key::kEntr: return enter(ctx);
      default: break;
    }
    if (d < 0) {  // not a key code the DSKY sends (the bus adapter refuses those)
      opr_err(ctx);
      return Step::done();
    }
    const int n = get(e, *digcnt);
    if (mode == kVerbEntry || mode == kNounEntry || mode == kProgEntry) {
      if (n >= 2) {
        opr_err(ctx);
        return Step::done();
      }
      const ErasableVar& reg = mode == kVerbEntry ? *verbreg : *nounreg;
      const int v = get(e, reg) * 10 + d;
      put(e, reg, v);
      put(e, *digcnt, n + 1);
      set_digit(e, (mode == kVerbEntry ? ds::kVerb : ds::kNoun)[n], d);
      return Step::done();
    }
    if (mode >= kLoadR1 && mode <= kLoadR3) {
      const bool decimal = get(e, *insign) != 0;
      if (n >= 5 || (!decimal && d > 7)) {
        opr_err(ctx);
        return Step::done();
      }
      put_dp(e, *inval, get_dp(e, *inval) * (decimal ? 10 : 8) + d);
      put(e, *digcnt, n + 1);
      set_digit(e, ds::kReg[mode - kLoadR1][n], d);
      return Step::done();
    }
    opr_err(ctx);  // a digit with no verb, noun or load to take it
    return Step::done();
  }

  // The registers a load verb takes, in order.
  static int load_first(int verb) { return verb == 22 ? 1 : (verb == 23 ? 2 : 0); }
  static int load_count(int verb) { return verb == 24 ? 2 : (verb == 25 ? 3 : 1); }

  Step enter(Context& ctx) {
    Erasable& e = ctx.erasable();
    const int mode = get(e, *entmode);
    if (mode == kProgEntry) return change_program(ctx);
    if (mode >= kLoadR1 && mode <= kLoadR3) return load_register(ctx, mode - kLoadR1);
    if (mode == kIdle) {
      // ENTR on a flashing request with no entry in progress: the crew's "enter" answer.
      if (get(e, *reqsave) != 0 && get(e, *flashon) != 0) return answer(ctx, Response::enter);
      opr_err(ctx);
      return Step::done();
    }
    // Verb (and noun) entered: the verb runs.
    put(e, *entmode, kIdle);
    if (mode == kVerbEntry && get(e, *digcnt) != 2) {
      opr_err(ctx);
      return Step::done();
    }
    return verb(ctx, get(e, *verbreg), get(e, *nounreg));
  }

  Step verb(Context& ctx, int v, int noun) {
    mct::charge(kVerbMct);
    Erasable& e = ctx.erasable();
    if (v != 16 && v != 33 && v != 32) put(e, *monsave, 0);  // a new verb ends V16's monitor
    switch (v) {
      case 1: case 2: case 3: case 4: case 5: case 6:
        if (!display(ctx, v, noun)) opr_err(ctx);
        flash(ctx, false);
        return Step::done();
      case 16:
        if (!display(ctx, v, noun)) {
          opr_err(ctx);
          return Step::done();
        }
        flash(ctx, false);
        put(e, *monsave, noun);
        ctx.waitlist(p.cfg_.monitor_period_cs, "MONREQ", [this, noun](Context& t) { monreq(t, noun); });
        return Step::done();
      case 21: case 22: case 23: case 24: case 25: {
        const pinball::Noun* n = pinball::find_noun(noun);
        if (n == nullptr || n->no_load || (v == 23 && n->components < 3) || (v != 21 && n->components < 2)) {
          opr_err(ctx);
          return Step::done();
        }
        put(e, *loadcnt, 0);
        start_register(ctx, load_first(v));
        show_two(e, ds::kVerb, v);
        show_two(e, ds::kNoun, noun);
        flash(ctx, true);
        return Step::done();
      }
      case 32: return answer(ctx, Response::recycle);
      case 33: return answer(ctx, Response::proceed);
      case 34:
        if (get(e, *monsave) != 0 || get(e, *reqsave) == 0) {  // ends a monitor; else answers
          const bool had = get(e, *monsave) != 0;
          put(e, *monsave, 0);
          if (!had) opr_err(ctx);
          return Step::done();
        }
        return answer(ctx, Response::terminate);
      case 35: return lamp_test(ctx);
      case 37:
        put(e, *entmode, kProgEntry);
        put(e, *digcnt, 0);
        put(e, *nounreg, 0);
        show_two(e, ds::kVerb, 37);
        show_two(e, ds::kNoun, -1);
        flash(ctx, true);
        return Step::done();
      case 50: case 99:
        // The programs' "please perform" and engine-enable requests: keyed by the crew they only
        // display (Luminary would refuse nothing here either).
        if (!display(ctx, v, noun)) opr_err(ctx);
        return Step::done();
      default:
        opr_err(ctx);  // a verb PINBALL does not have
        return Step::done();
    }
  }

  void start_register(Context& ctx, int r) {
    Erasable& e = ctx.erasable();
    put(e, *entmode, kLoadR1 + r);
    put(e, *digcnt, 0);
    put(e, *insign, 0);
    put_dp(e, *inval, 0);
    show_reg(e, r, Register{});
  }

  Step load_register(Context& ctx, int r) {
    Erasable& e = ctx.erasable();
    const int v = get(e, *verbreg), noun = get(e, *nounreg);
    const int k = get(e, *loadcnt);
    put_dp(e, *loadbuf, get(e, *insign) < 0 ? -get_dp(e, *inval) : get_dp(e, *inval), r);
    // LOADCNT: registers taken in bits 1-3, and which of them were keyed in decimal (a sign
    // first) in bits 5-7.
    const int decimal = get(e, *insign) != 0 ? 1 : 0;
    put(e, *loadcnt, ((k & 017) + 1) | (k & ~017) | (decimal << (4 + r)));
    if (((k & 017) + 1) < load_count(v)) {
      start_register(ctx, r + 1);
      return Step::done();
    }
    // All registers in: store them into the noun's words.
    const pinball::Noun& n = *pinball::find_noun(noun);
    const int decimal_bits = get(e, *loadcnt) >> 4;
    bool ok = true;
    if (n.c[0].fmt == pinball::Fmt::hms) {
      ok = v == 25 && decimal_bits == 07;  // all three, in decimal (Luminary alarms otherwise)
      const ErasableVar* w = pinball::find_word(c.registry(), n.c[0].word);
      ok = ok && w != nullptr &&
           pinball::load_hms(e, *w, static_cast<std::int32_t>(get_dp(e, *loadbuf, 0)),
                             static_cast<std::int32_t>(get_dp(e, *loadbuf, 1)), static_cast<std::int32_t>(get_dp(e, *loadbuf, 2)));
    } else {
      for (int i = 0; i < load_count(v) && ok; ++i) {
        const int comp = load_first(v) + i;
        const pinball::Component& cp = n.c[comp];
        const ErasableVar* w = pinball::find_word(c.registry(), cp.word);
        ok = w != nullptr && ((decimal_bits >> comp) & 1) == 0 &&
             pinball::load_octal(e, *w, cp, static_cast<std::int32_t>(get_dp(e, *loadbuf, comp)));
      }
    }
    put(e, *entmode, kIdle);
    flash(ctx, false);
    if (!ok) {
      opr_err(ctx);
      return Step::done();
    }
    if (get(e, *reqsave) == v * 100 + noun) return answer(ctx, Response::enter);  // a program's load
    return Step::done();
  }

  Step change_program(Context& ctx) {
    Erasable& e = ctx.erasable();
    put(e, *entmode, kIdle);
    flash(ctx, false);
    const int prog = get(e, *nounreg);
    const auto it = std::find_if(v37.begin(), v37.end(), [&](const auto& x) { return x.first == prog; });
    if (get(e, *digcnt) != 2 || it == v37.end()) {
      opr_err(ctx);  // a program this computer cannot start
      return Step::done();
    }
    // MODREG takes the new major mode; the program starts when this job's work is released.
    put(e, *modreg, prog);
    put(e, *monsave, 0);
    std::function<void()> start = it->second;
    ctx.at_completion([start](sim::time_ns) { start(); });
    ++p.counts_.v37;
    show_two(e, ds::kVerb, -1);
    show_two(e, ds::kNoun, -1);
    blank_regs(e);
    put(e, *dsplock, 0);
    return Step::done();
  }

  Step answer(Context& ctx, Response r) {
    Erasable& e = ctx.erasable();
    if (get(e, *reqsave) == 0 || !pending) {
      opr_err(ctx);  // nothing is waiting for the answer
      return Step::done();
    }
    ResponseFn fn = std::move(pending);
    pending = nullptr;
    put(e, *reqsave, 0);
    put(e, *dsplock, 0);
    flash(ctx, false);
    ctx.set_channel(io::chan::kKeyRelease, false);
    ++p.counts_.responses;
    fn(ctx, r);
    return Step::done();
  }

  Step lamp_test(Context& ctx) {
    Erasable& e = ctx.erasable();
    put(e, *lamptst, 1);
    for (int r = 1; r <= 11; ++r) set_row(e, r, static_cast<word_t>(ds::kBBit | (ds::kDigitCode[8] << 5) | ds::kDigitCode[8]));
    set_row(e, ds::kLampRow, 0777);
    for (const auto& b : {io::chan::kUplinkActivity, io::chan::kTempCaution, io::chan::kKeyRelease,
                          io::chan::kVerbNounFlash, io::chan::kOperatorError})
      ctx.set_channel(b, true);
    ctx.waitlist(p.cfg_.lamp_test_cs, "LAMPOFF", [this](Context& t) {
      t.novac("LAMPOFF", p.cfg_.charin_priority, [this](Context& j) { return lamp_off(j); });
    });
    return Step::done();
  }
  Step lamp_off(Context& ctx) {
    mct::charge(kVerbMct);
    Erasable& e = ctx.erasable();
    put(e, *lamptst, 0);
    show_two(e, ds::kVerb, -1);
    show_two(e, ds::kNoun, -1);
    blank_regs(e);
    put(e, *moddisp, -1);  // T4RUPT puts the PROG digits back
    set_row(e, ds::kLampRow, 0);
    for (const auto& b : {io::chan::kUplinkActivity, io::chan::kTempCaution, io::chan::kKeyRelease,
                          io::chan::kVerbNounFlash, io::chan::kOperatorError})
      ctx.set_channel(b, false);
    put(e, *almcnt, 0);  // the PROG lamp and FAILREG come back from the alarm log's scan
    return Step::done();
  }

  // ---- V16's monitor: a task each second asks for the display again
  void monreq(Context& t, int noun) {
    mct::charge(4 * cb::kTwo);
    if (get(t.erasable(), *monsave) != noun) return;  // the monitor was ended
    t.novac("MONDO", p.cfg_.charin_priority, [this, noun](Context& j) {
      mct::charge(kVerbMct);
      if (get(j.erasable(), *monsave) != noun) return Step::done();
      if (get(j.erasable(), *dsplock) == 0 || get(j.erasable(), *entmode) == kIdle) display(j, 16, noun);
      return Step::done();
    });
    t.waitlist(p.cfg_.monitor_period_cs, "MONREQ", [this, noun](Context& x) { monreq(x, noun); });
  }

  // ---- T4RUPT: alarms, PRO, the PROG digits, DSPOUT
  void t4rupt(Context& ctx) {
    mct::charge(kT4Mct);
    Erasable& e = ctx.erasable();
    if (get(e, *lamptst) == 0) {
      // The ALARM routine's record: each new alarm into FAILREG (first, second, then the last
      // always in the third word) and the PROG lamp.
      const auto& log = c.alarms();
      int seen = get(e, *almcnt);
      if (seen > static_cast<int>(log.size())) seen = 0;
      while (seen < static_cast<int>(log.size())) {
        mct::charge(10 * cb::kTwo);
        const int code = log[static_cast<std::size_t>(seen)].code;
        int slot = 0;
        while (slot < 2 && get(e, *failreg, slot) != 0) ++slot;
        put(e, *failreg, octal_word(code), slot);
        set_lamp(e, ds::lamp::kProg, true);
        ++seen;
      }
      put(e, *almcnt, seen);
      // MODREG into the PROG digits when it changes.
      const int mode = get(e, *modreg);
      if (mode != get(e, *moddisp)) {
        put(e, *moddisp, mode);
        show_two(e, ds::kProg, mode);
      }
    }
    // PRO (channel 32 bit 14, active low): a press seen since the last T4RUPT is a V33.
    const bool pro = ctx.channels().test(io::dsky::kProceed);
    if (pro != (get(e, *prostate) != 0)) {
      put(e, *prostate, pro ? 1 : 0);
      if (pro)
        ctx.novac("PROCKEY", p.cfg_.charin_priority, [this](Context& j) {
          mct::charge(kCharinMct);
          return verb(j, 33, 0);
        });
    }
    // DSPOUT: one waiting row to channel 10.
    bool quick = false;
    for (int r = 1; r <= ds::kRows; ++r) {
      const word_t w = row(e, r);
      if (!(w & kPending)) continue;
      mct::charge(kDspoutMct);
      e.write(static_cast<addr::address_t>(dsptab->address + r - 1), static_cast<word_t>(w & kRowBits));
      ctx.write_channel(io::chan::kDskyRelay, ds::relay_word(r, w & kRowBits));
      ++p.counts_.relay_words;
      quick = true;
      break;
    }
    // Quick cadence while words wait: TIME4 reloaded for 20 ms (Luminary's QUIKDSP).
    if (quick) e.write(addr::kTime4, sp_raw(16384 - p.cfg_.t4rupt_quick_cs));
  }

  // An alarm code as the DSKY shows it (1202 means octal 01202) into the word's octal digits.
  static int octal_word(int code) {
    int v = 0, mul = 1;
    while (code > 0) {
      v += (code % 10) * mul;
      code /= 10;
      mul *= 8;
    }
    return v;
  }
};

Pinball::Pinball(Computer& c, const DskyConfig& cfg) : c_(c), cfg_(cfg), impl_(std::make_unique<Impl>(c, *this)) {}
Pinball::~Pinball() = default;

void Pinball::start() {
  Impl& m = *impl_;
  Erasable& e = c_.erasable();
  Impl::put(e, *m.moddisp, -1);
  // The PRO button's discrete at rest (channel 32 is active low: a bit left at 0 reads pressed).
  c_.channels().set_input(io::dsky::kProceed, false);
  // Everything blank, each row sent once (bit 15: waiting for DSPOUT).
  for (int r = 1; r <= io::dsky::kRows; ++r)
    e.write(static_cast<addr::address_t>(m.dsptab->address + r - 1), kPending);
  c_.set_interrupt_handler(Interrupt::kKeyRupt1, [this](Context& ctx) {
    // KEYRUPT1: the code from channel 15 goes with the job (Luminary: into MPAC, NOVAC CHARIN).
    mct::charge(4 * cb::kTwo);
    const int code = ctx.channels().read(io::chan::kKeyboard) & 037;
    ctx.novac("CHARIN", cfg_.charin_priority, [this, code](Context& j) { return impl_->charin(j, code); });
  });
  c_.set_interrupt_handler(Interrupt::kT4Rupt, [this](Context& ctx) { impl_->t4rupt(ctx); }, cfg_.t4rupt_period_cs);
  e.write(addr::kTime4, sp_raw(16384 - cfg_.t4rupt_period_cs));
}

void Pinball::request(Context& ctx, int verb, int noun, ResponseFn fn) {
  Impl& m = *impl_;
  Erasable& e = ctx.erasable();
  Impl::put(e, *m.reqsave, verb * 100 + noun);
  m.pending = std::move(fn);
  if (Impl::get(e, *m.dsplock) != 0) {  // the crew holds the display: KEY REL says a request waits
    ctx.set_channel(io::chan::kKeyRelease, true);
    return;
  }
  Impl::put(e, *m.entmode, kIdle);
  if (!m.display(ctx, verb, noun)) {
    m.show_two(e, io::dsky::kVerb, verb);  // a noun the display cannot form: verb and noun only
    m.show_two(e, io::dsky::kNoun, noun);
  }
  m.flash(ctx, true);
}

void Pinball::add_v37(int program, std::function<void()> start) { impl_->v37.emplace_back(program, std::move(start)); }

int Pinball::verb() const { return Impl::get(c_.erasable(), *impl_->verbreg); }
int Pinball::noun() const { return Impl::get(c_.erasable(), *impl_->nounreg); }
bool Pinball::flashing() const { return Impl::get(c_.erasable(), *impl_->flashon) != 0; }
bool Pinball::opr_err() const { return c_.channels().test(io::chan::kOperatorError); }
std::uint16_t Pinball::dsptab(int row) const { return impl_->row(c_.erasable(), row); }

std::unique_ptr<Started> start_pinball(StartContext& ctx) {
  auto p = std::make_unique<Pinball>(ctx.computer, ctx.cfg.dsky);
  p->start();
  return hold(std::move(p));
}

}  // namespace lgc::programs
