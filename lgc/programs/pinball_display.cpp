#include "lgc/programs/pinball_display.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "lgc/erasable/layout.hpp"
#include "lgc/fixed/fixed.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/mct.hpp"
#include "lgc/orbit/orbit.hpp"
#include "lgc/programs/erasable_access.hpp"

namespace lgc::programs::pinball {
namespace {

namespace fx = lgc::fixed;
namespace dim = fx::dim;
namespace cb = fx::cost_basis;
using fx::DP;

// A whole-number result of the conversion fits 5 digits: the fraction N / 2^17 (Luminary's
// DSPDECVN works on a fraction of 10^5 the same way).
constexpr int kDigitsBits = 17;
constexpr std::int64_t kMaxShown = 99999;

// Forming 5 digits: per digit a multiply by ten, the carry out and its store (MP, TS, AD).
constexpr mct_t kDigitsMct = 5 * (cb::kThree + 2 * cb::kTwo);
// An SF routine's setup: noun table fetch, the component's address, the sign (about 12 basic
// instructions, as LODNNTAB and DSPDECVN's entry).
constexpr mct_t kSetupMct = 12 * cb::kTwo;

// The word's raw DP value (LSB 2^-28 of its fraction); an SP word as the high part.
std::int64_t raw_value(const Erasable& e, const ErasableVar& v, const Component& c) {
  if (std::strcmp(c.word, "TIME2") == 0) {  // TIME2/TIME1: the mission clock as one DP of cs
    const DP t{fx::SP::from_bits(e.read(addr::kTime2)), fx::SP::from_bits(e.read(addr::kTime1))};
    return t.value();
  }
  if (!c.dp) return static_cast<std::int64_t>(sp_value(e.read(static_cast<addr::address_t>(v.address + c.index)))) * 16384;
  const DpWords w = e.get_dp(v.dp(c.index));
  return DP{fx::SP::from_bits(w.high), fx::SP::from_bits(w.low)}.value();
}
int scale_of(const ErasableVar& v, const Component& c) { return std::strcmp(c.word, "TIME2") == 0 ? 28 : v.scale_b; }

// Centiseconds of a time word (B scale in cs): the raw value times 2^(B-28), truncated.
std::int64_t centiseconds(std::int64_t raw, int b) {
  mct::charge(cb::kThree + cb::kTwo);  // the shift (MP by 2^n) and its store
  if (b >= 28) return raw * (std::int64_t{1} << (b - 28));
  const std::int64_t m = raw < 0 ? -raw : raw;
  const std::int64_t s = m >> (28 - b);
  return raw < 0 ? -s : s;
}

void digits_of(std::int64_t n, Register& out) {
  mct::charge(kDigitsMct);
  for (int i = 4; i >= 0; --i) {
    out.digit[i] = static_cast<std::int8_t>(n % 10);
    n /= 10;
  }
}

// The SF constant of a decimal class: K = 2^B * per_unit * 10^dec / 2^17, kept as a DP fraction
// and a left shift (SFOUTAB's entries, "point between bits" included).
struct SfConst {
  DP k;
  int shift;
};
SfConst sf_const(int b, const Component& c) {
  double k = std::ldexp(c.per_unit * std::pow(10.0, c.decimals), b - kDigitsBits);
  int s = 0;
  while (std::fabs(k) >= 1.0) {
    k /= 2.0;
    ++s;
  }
  return {DP::from_value(std::llround(std::ldexp(k, 28))), s};
}

}  // namespace

const ErasableVar* find_word(const ErasableRegistry& reg, const char* name) {
  if (std::strcmp(name, "TIME2") == 0) return reg.find("TIME2");
  std::string s(name);
  std::size_t from = 0;
  while (from <= s.size()) {
    const std::size_t bar = s.find('|', from);
    const std::string one = s.substr(from, bar == std::string::npos ? std::string::npos : bar - from);
    if (const ErasableVar* v = reg.find(one)) return v;
    if (bar == std::string::npos) break;
    from = bar + 1;
  }
  return nullptr;
}

std::int64_t display_count(const Erasable& e, const ErasableVar& v, const Component& c) {
  const std::int64_t raw = raw_value(e, v, c);
  switch (c.fmt) {
    case Fmt::cdu_deg: {
      // A CDU counter: 2^15 counts a revolution, two's complement; XXX.XX degrees, 0..359.99.
      mct::charge(cb::kThree + cb::kDV + cb::kTwo);
      const std::int64_t counts = io::cdu_count(e.read(v.address)) & 077777;
      return counts * 36000 / 32768;
    }
    case Fmt::decimal:
    case Fmt::deg360: {
      const SfConst k = sf_const(scale_of(v, c), c);
      const DP x = DP::from_value(raw);
      const DP r = fx::dmp(x, k.k);
      std::int64_t m = r.value();
      if (k.shift > 0) {
        mct::charge(fx::cost(fx::Op::SL));
        m *= (std::int64_t{1} << k.shift);
      }
      const bool neg = m < 0;
      std::int64_t n = (neg ? -m : m) >> (28 - kDigitsBits);
      if (c.fmt == Fmt::deg360 && neg) {
        // 0..359.99: a negative angle shows as 360 deg less its magnitude (DEGOUTSF).
        mct::charge(cb::kTwo * 2);
        const std::int64_t full = 360 * static_cast<std::int64_t>(std::llround(std::pow(10.0, c.decimals)));
        return full - n;
      }
      return neg ? -n : n;
    }
    case Fmt::hms:
    case Fmt::min_sec: return centiseconds(raw, scale_of(v, c));
    case Fmt::octal: return (c.dp ? e.get_dp(v.dp(c.index)).low : e.read(static_cast<addr::address_t>(v.address + c.index))) & 077777;
    case Fmt::none: return 0;
  }
  return 0;
}

Formed format(const Erasable& e, const ErasableRegistry& reg, const Noun& n, int r, bool octal_verb, Register& out) {
  out = Register{};
  const Component& c = n.c[r];
  if (r >= n.components || c.fmt == Fmt::none) return Formed::ok;  // a spare component: blank
  const ErasableVar* v = find_word(reg, c.word);
  if (v == nullptr) return Formed::missing;
  mct::charge(kSetupMct);
  if (c.fmt == Fmt::octal) {
    if (!octal_verb) return Formed::refused;  // OCTAL ONLY
    std::int64_t w = display_count(e, *v, c);
    mct::charge(5 * (cb::kThree + cb::kTwo));
    for (int i = 4; i >= 0; --i) {
      out.digit[i] = static_cast<std::int8_t>(w & 07);
      w >>= 3;
    }
    return Formed::ok;
  }
  if (octal_verb) return Formed::refused;  // the bench's other nouns are DEC ONLY (NNTYPTAB bit 4)
  const std::int64_t count = display_count(e, *v, c);
  const std::int64_t m = count < 0 ? -count : count;
  out.sign = count < 0 ? -1 : 1;
  switch (c.fmt) {
    case Fmt::hms: {
      // R1 whole hours, R2 minutes mod 60, R3 seconds mod 60 as 0XX.XX (three DVs).
      mct::charge(3 * (cb::kDV + cb::kTwo));
      const std::int64_t part[3] = {m / 360000, (m / 6000) % 60, m % 6000};
      digits_of(part[r], out);
      return Formed::ok;
    }
    case Fmt::min_sec: {
      // MMbSS, limited to 59b59.
      mct::charge(2 * (cb::kDV + cb::kTwo));
      std::int64_t s = m / 100;
      if (s > 59 * 60 + 59) s = 59 * 60 + 59;
      Register t;
      digits_of((s / 60) * 100 + (s % 60), t);
      out.digit[0] = t.digit[1];
      out.digit[1] = t.digit[2];
      out.digit[2] = -1;
      out.digit[3] = t.digit[3];
      out.digit[4] = t.digit[4];
      return Formed::ok;
    }
    default:
      digits_of(m > kMaxShown ? kMaxShown : m, out);
      return Formed::ok;
  }
}

bool load_octal(Erasable& e, const ErasableVar& v, const Component& c, std::int32_t octal_value) {
  if (c.fmt != Fmt::octal || octal_value < 0 || octal_value > 077777) return false;
  mct::charge(4 * cb::kTwo);
  e.write(static_cast<addr::address_t>(v.address + c.index), static_cast<word_t>(octal_value));
  return true;
}

bool load_hms(Erasable& e, const ErasableVar& v, std::int32_t hours, std::int32_t minutes, std::int32_t centiseconds) {
  if (hours < 0 || minutes < 0 || minutes > 59 || centiseconds < 0 || centiseconds > 5999) return false;
  // h x 360000 + min x 6000 + cs, in DP (two MPs and DAS each).
  mct::charge(2 * (2 * cb::kThree + cb::kThree));
  const std::int64_t cs = static_cast<std::int64_t>(hours) * 360000 + static_cast<std::int64_t>(minutes) * 6000 + centiseconds;
  const std::int64_t raw = cs * (std::int64_t{1} << 28) >> v.scale_b;  // cs at the word's scale
  if (raw > fx::kDpMax) return false;
  const DP d = DP::from_value(raw);
  e.set_dp(v.dp(0), DpWords{d.hi.bits, d.lo.bits});
  return true;
}

void allocate_display_words(ErasableRegistry& reg) {
  reg.allocate("FAILREG", 3, 14, "");       // the alarm codes (N09): first, second, last
  reg.allocate("DSPTEM1", 2, 28, "cs");     // time of event (N34)
  reg.allocate("SAMPTIME", 2, 28, "cs");    // sampled AGC time (N65)
  reg.allocate("RANGE", 2, 27, "m");        // N54
  reg.allocate("RRATE", 2, 7, "m/cs");
  reg.allocate("RTHETA", 2, 0, "rev");
  reg.allocate("RANGEDSP", 2, 24, "m");     // N68
  reg.allocate("TTFDISP", 2, 17, "cs");
  reg.allocate("XRANGE", 2, 24, "m");       // N76
  reg.allocate("YDOT", 2, 7, "m/cs");       // N77
  reg.allocate("VMAGDSP", 2, 7, "m/cs");    // N62
  reg.allocate("HDOTDSP", 2, 7, "m/cs");
  reg.allocate("HPADDSP", 2, 24, "m");
}

namespace {

template <int B, class D>
using Q = fx::Q<B, D>;
using fx::rescale;

const ErasableVar* need(const ErasableRegistry& reg, const char* n) { return reg.find(n); }

bool prep_n54(Erasable& e, const ErasableRegistry& reg) {
  const ErasableVar *rn = need(reg, "RN"), *vn = need(reg, "VN"), *pt = need(reg, "PIPTIME"), *rc = need(reg, "RCSM"),
                    *vc = need(reg, "VCSM"), *tc = need(reg, "TCSM"), *mum = need(reg, "MUM");
  if (!rn || !vn || !pt || !rc || !vc || !tc || !mum) return false;
  // The CSM's stored state brought to SERVICER's time by Kepler (lgc/orbit, flight arithmetic),
  // as P20's own use of RCSM/VCSM/TCSM does.
  const auto dt = ld<28, dim::Cs>(e, *pt) - ld<28, dim::Cs>(e, *tc);
  const auto r_c0 = ldv<27, dim::M>(e, *rc);
  const auto v_c0 = ldv<5, dim::MPerCs>(e, *vc);
  fx::Vec3<Q<7, dim::MPerCs>> v_c07;
  for (int i = 0; i < 3; ++i) v_c07[i] = rescale<7>(v_c0[i]);
  const auto mu = rescale<30>(ld<36, orbit::MuDim>(e, *mum));
  orbit::KeplerResult<fx::FlightArith> k{orbit::Status::ok, r_c0, v_c07, 0};
  if (dt.lsbs() != 0) {  // the same time: the stored state as it is (P20's csm_at does the same)
    k = orbit::kepler<fx::FlightArith>(r_c0, v_c07, dt, mu);
    if (k.status != orbit::Status::ok) return false;
  }
  const auto r_l = ldv<24, dim::M>(e, *rn);
  const auto v_l = ldv<7, dim::MPerCs>(e, *vn);
  fx::Vec3<Q<27, dim::M>> rel;
  fx::Vec3<Q<7, dim::MPerCs>> vrel;
  for (int i = 0; i < 3; ++i) {
    rel[i] = k.r[i] - rescale<27>(r_l[i]);
    vrel[i] = k.v[i] - v_l[i];
  }
  const auto range = fx::abval(rel);
  const auto los = fx::unit(rel);
  const auto rdot = fx::dot(vrel, los);  // B8 m/cs
  // THETA: the line of sight's elevation above the LEM's local horizontal (R-446 7.4's angle),
  // 0..360 deg.
  const auto up = fx::unit(r_l);
  const auto sin_el = fx::dot(los, up);  // B2
  const auto el = fx::arcsin(rescale<1>(sin_el));
  st(e, *reg.find("RANGE"), range);
  st(e, *reg.find("RRATE"), rescale<7>(rdot));
  st(e, *reg.find("RTHETA"), el);
  return true;
}

bool prep_n62(Erasable& e, const ErasableRegistry& reg) {
  const ErasableVar *rn = need(reg, "RN"), *vn = need(reg, "VN"), *rls = need(reg, "RLS");
  if (!rn || !vn || !rls) return false;
  // SERVICER's state at PIPTIME: the speed, its component along the radius (the altitude rate),
  // and the height above the pad's radius |RLS| (the Moon-fixed site the LEM lifted off from).
  const auto r = ldv<24, dim::M>(e, *rn);
  const auto v = ldv<7, dim::MPerCs>(e, *vn);
  st(e, *reg.find("VMAGDSP"), fx::abval(v));
  st(e, *reg.find("HDOTDSP"), rescale<7>(fx::dot(v, fx::unit(r))));
  st(e, *reg.find("HPADDSP"), fx::abval(r) - fx::abval(ldv<24, dim::M>(e, *rls)));
  return true;
}

bool prep_n65(Erasable& e, const ErasableRegistry& reg) {
  // Sampled in the display job (Luminary fetched SAMPTIME in an interrupt: INHINT around the
  // TIME2/TIME1 pair; a step's reads are one instant here).
  mct::charge(cb::kThree * 2);
  const ErasableVar& s = *reg.find("SAMPTIME");
  e.set_dp(s.dp(0), DpWords{e.read(addr::kTime2), e.read(addr::kTime1)});
  return true;
}

bool prep_n68(Erasable& e, const ErasableRegistry& reg) {
  const ErasableVar *rgu = need(reg, "RGU"), *ttf = need(reg, "TTF/8");
  if (!rgu || !ttf) return false;
  // RGU is the LEM's position from the landing site in guidance axes: its length is the slant
  // range. TTF/8 at B14 cs is TTF at B17: the same fraction.
  st(e, *reg.find("RANGEDSP"), fx::abval(ldv<24, dim::M>(e, *rgu)));
  const auto t = ld<14, dim::Cs>(e, *ttf);
  st(e, *reg.find("TTFDISP"), Q<17, dim::Cs>{t.x});
  return true;
}

bool prep_plane(Erasable& e, const ErasableRegistry& reg, bool position) {
  const ErasableVar *rn = need(reg, "RN"), *vn = need(reg, "VN"), *un = need(reg, "UNPLANE");
  if (!rn || !vn || !un) return false;
  const auto n = ldv<1, dim::None>(e, *un);
  if (position) {
    st(e, *reg.find("XRANGE"), rescale<24>(fx::dot(ldv<24, dim::M>(e, *rn), n)));  // out of the target plane
  } else {
    st(e, *reg.find("YDOT"), rescale<7>(fx::dot(ldv<7, dim::MPerCs>(e, *vn), n)));
  }
  return true;
}

}  // namespace

bool prepare(const Noun& n, Erasable& e, const ErasableRegistry& reg) {
  switch (n.number) {
    case 54: return prep_n54(e, reg);
    case 62: return prep_n62(e, reg);
    case 65: return prep_n65(e, reg);
    case 68: return prep_n68(e, reg);
    case 76: return prep_plane(e, reg, true);
    case 77: return prep_plane(e, reg, false);
    default: return true;
  }
}

}  // namespace lgc::programs::pinball
