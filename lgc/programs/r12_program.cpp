#include "lgc/programs/r12_program.hpp"

#include <stdexcept>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/lr_beams.hpp"
#include "lgc/programs/rendezvous_program.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {
namespace {

using F = fx::FlightArith;
using Lr = LrUpdate<F>;
using sim::units::kFtToM;

constexpr int kLrhLeadCs = 10;      // LRHTASK: the altitude request this long before READACCS
constexpr int kLrvDelayCs = 5;      // LRVJOB: the velocity request this long after the pass
constexpr int kStaleCs = 50;        // an altitude word farther than this from PIPTIME is not used
constexpr int kRepositionCs = 2200;  // HIGATJOB: alarm 523 if position 2 takes longer (22 s)
constexpr int kAlarmNotInPosition = 511, kAlarmRepositionFailed = 523;  // as the DSKY shows them
// Bookkeeping at interpretive/basic level (flag tests, counters, the task set-up), estimates in
// the cost basis's units as the other programs charge theirs.
constexpr mct_t kPassMct = 30 * fx::cost_basis::kTwo;
constexpr mct_t kRadaruptMct = 30 * fx::cost_basis::kTwo;
constexpr mct_t kRequestMct = 12 * fx::cost_basis::kTwo;
constexpr mct_t kCountMct = 4 * fx::cost_basis::kTwo;

int bits(const Erasable& e, const ErasableVar& v) { return static_cast<int>(read_sp(e, v)); }
void set_bits(Erasable& e, const ErasableVar& v, int f) { write_sp(e, v, f); }
void bump(Erasable& e, const ErasableVar& v) {
  mct::charge(kCountMct);
  write_sp(e, v, read_sp(e, v) + 1);
}
fx::Angle cdu_angle(const Erasable& e, const ErasableVar& v, int i) {
  mct::charge(fx::cost_basis::kTwo);
  return fx::Angle::from_lsb(static_cast<std::int64_t>(sp_value(e.read(static_cast<addr::address_t>(v.address + i)))) * 8192);
}
// HFAIL / VFAIL as coded: with R the count at the last failure (0: none yet) and L the count now,
// a failure with L - R < 4 sets the flash flag; R = L.
bool tracker_fail(Erasable& e, const ErasableVar& l, const ErasableVar& r) {
  mct::charge(kCountMct);
  const int nl = static_cast<int>(read_sp(e, l)), nr = static_cast<int>(read_sp(e, r));
  write_sp(e, r, nl);
  return nr != 0 && nl - nr < 4;
}

}  // namespace

const ErasableVar& R12::alloc(const char* n, int words, int scale, const char* unit) {
  return c_.registry().allocate(n, words, scale, unit);
}

R12::R12(Computer& c, const LgcConfig& cfg)
    : c_(c), cfg_(cfg.lr_update), period_cs_(cfg.servicer.period_cs), lrstat_(alloc("LRSTAT", 1, 14, "")),
      lrmode_(alloc("LRMODE", 1, 14, "")), hmeas_(alloc("HMEAS", 1, 14, "count")), vmeas_(alloc("VMEAS", 1, 14, "count")),
      mktime_(alloc("MKTIME", 2, 28, "cs")), lrvtime_(alloc("LRVTIME", 2, 28, "cs")), lrcdu_(alloc("LRCDU", 3, -1, "rev")),
      piptem_(alloc("PIPTEM", 3, 14, "cm/s")), vselect_(alloc("VSELECT", 1, 14, "")), vselread_(alloc("VSELREAD", 1, 14, "")),
      stilbadh_(alloc("STILBADH", 1, 14, "")), stilbadv_(alloc("STILBADV", 1, 14, "")), lrlctr_(alloc("LRLCTR", 1, 14, "")),
      lrrctr_(alloc("LRRCTR", 1, 14, "")), lrmctr_(alloc("LRMCTR", 1, 14, "")), lrsctr_(alloc("LRSCTR", 1, 14, "")),
      hbeam_(alloc("HBEAMNB", 6, 1, "")), vxbeam_(alloc("VXBEAMNB", 6, 1, "")), vybeam_(alloc("VYBEAMNB", 6, 1, "")),
      vzbeam_(alloc("VZBEAMNB", 6, 1, "")), deltah_(alloc("DELTAH", 2, 24, "m")), hcalc_(alloc("HCALC", 2, 24, "m")),
      deltav_(alloc("DELTAV", 2, 7, "m/cs")), hread_(alloc("LRHREAD", 1, 14, "")), hbad_(alloc("LRHBAD", 1, 14, "")),
      hrej_(alloc("LRHREJ", 1, 14, "")), hacc_(alloc("LRHACC", 1, 14, "")), vread_(alloc("LRVREAD", 1, 14, "")),
      vbad_(alloc("LRVBAD", 1, 14, "")), vrej_(alloc("LRVREJ", 1, 14, "")), vacc_(alloc("LRVACC", 1, 14, "")),
      lrwh_(alloc("LRWH", 2, 0, "")), lrhmax_(alloc("LRHMAX", 2, 24, "m")), delqfix_(alloc("DELQFIX", 2, 24, "m")),
      lrvmax_(alloc("LRVMAX", 2, 7, "m/cs")), lrvf_(alloc("LRVF", 2, 7, "m/cs")), lrwv_(alloc("LRWV", 2, 0, "")),
      lrwvf_(alloc("LRWVF", 2, 0, "")), lrwvff_(alloc("LRWVFF", 2, 0, "")), thigate_(alloc("THIGATE", 2, 28, "cs")),
      cdutemp_(c.registry().at("CDUTEMP")), rls_(c.registry().at("RLS")), lunrot_(c.registry().at("LUNROT")),
      piptime_(c.registry().at("PIPTIME")) {
  if (period_cs_ < 4 * kLrhLeadCs)
    throw std::invalid_argument("lgc.servicer.period_cs: r12 needs a SERVICER period of at least 40 cs (its altitude "
                                "request goes 10 cs before READACCS)");
  // The pre-launch load (no meter: the ground's work). SETPOS1: position-1 beams, STILBAD = 2.
  Erasable& e = c_.erasable();
  set_bits(e, lrmode_, cfg_.enabled ? 0 : kBypass);
  if (!cfg_.incorporate) set_bits(e, lrmode_, bits(e, lrmode_) | kInhibit);
  write_sp(e, stilbadh_, 2);
  write_sp(e, stilbadv_, 2);
  write_dp(e, thigate_, -1.0);
  write_dp(e, lrwh_, cfg_.wh);
  write_dp(e, lrhmax_, cfg_.lrhmax_ft * kFtToM);
  write_dp(e, delqfix_, cfg_.delqfix_ft * kFtToM);
  write_dp(e, lrvmax_, cfg_.lrvmax_fps * kFtToM / 100.0);
  write_dp(e, lrvf_, cfg_.lrvf_fps * kFtToM / 100.0);
  write_dp(e, lrwv_, cfg_.lrwv);
  write_dp(e, lrwvf_, cfg_.lrwvf);
  write_dp(e, lrwvff_, cfg_.lrwvff);
  setpos(e, 1);
}

void R12::start(Servicer& s) {
  c_.set_interrupt_handler(Interrupt::kRadarRupt, [this](Context& ctx) { radarupt(ctx); });
  s.set_update([this](Context& ctx, const CycleInputs<F>& in, NavState<F>& st) { update(ctx, in, st); });
}

// SETPOS1 / SETPOS2: the beams of an antenna position from the rope into erasable.
void R12::setpos(Erasable& e, int position) {
  const LrBeamSet& b = kLrBeams[position == 2 ? 1 : 0];
  mct::charge(4 * kVecMoveMct);
  for (int i = 0; i < 3; ++i) {
    write_dp(e, hbeam_, b.hbeam[static_cast<std::size_t>(i)], i);
    write_dp(e, vxbeam_, b.vx[static_cast<std::size_t>(i)], i);
    write_dp(e, vybeam_, b.vy[static_cast<std::size_t>(i)], i);
    write_dp(e, vzbeam_, b.vz[static_cast<std::size_t>(i)], i);
  }
  beams_pos_ = position == 2 ? 2 : 1;
}

LrWeights<F> R12::weights(const Erasable& e) const {
  LrWeights<F> w;
  w.wh = ld<0, fx::dim::None>(e, lrwh_);
  w.lrhmax = ld<24, fx::dim::M>(e, lrhmax_);
  w.delqfix = ld<24, fx::dim::M>(e, delqfix_);
  w.lrvmax = ld<7, fx::dim::MPerCs>(e, lrvmax_);
  w.lrvf = ld<7, fx::dim::MPerCs>(e, lrvf_);
  w.lrwv = ld<0, fx::dim::None>(e, lrwv_);
  w.lrwvf = ld<0, fx::dim::None>(e, lrwvf_);
  w.lrwvff = ld<0, fx::dim::None>(e, lrwvff_);
  return w;
}

void R12::high_gate(Context& ctx) {
  mct::charge(kRequestMct);
  Erasable& e = ctx.erasable();
  const int f = bits(e, lrstat_);
  if (f & kPastHighGate) return;
  set_bits(e, lrstat_, f | kPastHighGate | kNoLrRead);
  write_dp(e, thigate_, static_cast<double>(ctx.time3_tick()));
  ctx.set_channel(io::chan::kLrPosition2Command, true);
}

void R12::set_bypass(Context& ctx, bool on) {
  mct::charge(kCountMct);
  Erasable& e = ctx.erasable();
  const int m = bits(e, lrmode_);
  set_bits(e, lrmode_, on ? (m | kBypass) : (m & ~kBypass));
  if (on) {
    set_bits(e, lrstat_, bits(e, lrstat_) & ~(kHReq | kVReq | kHIn | kVIn));
    ctx.set_channel(io::chan::kRadarActivity, false);
  }
}

void R12::set_final_phases(Context& ctx, bool on) {
  mct::charge(kCountMct);
  Erasable& e = ctx.erasable();
  const int m = bits(e, lrmode_);
  set_bits(e, lrmode_, on ? (m | kFinal) : (m & ~kFinal));
}

// LRHTASK / LRVJOB: one read request (channel 13 select code and the radar activity bit; the bus
// adapter starts the reading on the bit's rising edge, RADARUPT drops it).
void R12::request(Context& ctx, bool altitude) {
  mct::charge(kRequestMct);
  Erasable& e = ctx.erasable();
  const int f = bits(e, lrstat_);
  const int m = bits(e, lrmode_);
  if ((m & kBypass) || !(f & kReadLr) || (f & kNoLrRead) || (f & (kHReq | kVReq))) return;
  if (!altitude && !(f & kReadVel)) return;
  int code = io::chan::kRadarSelectLrAltitude;
  if (!altitude) {
    const int axis = static_cast<int>(read_sp(e, vselect_));
    code = axis == kAxisZ ? io::chan::kRadarSelectLrVz : axis == kAxisY ? io::chan::kRadarSelectLrVy : io::chan::kRadarSelectLrVx;
  }
  ctx.write_channel_masked(io::chan::kChan13, io::chan::kRadarSelectMask | io::chan::kRadarActivity.mask(),
                           static_cast<std::uint16_t>(code | io::chan::kRadarActivity.mask()));
  set_bits(e, lrstat_, f | (altitude ? kHReq : kVReq));
}

// RADARUPT (LRHJOB / LRVJOB's good and bad ends, RDGIMS): the word, with its time and, for a
// velocity word, the CDUs and the PIPA counters at it.
void R12::radarupt(Context& ctx) {
  mct::charge(kRadaruptMct);
  Erasable& e = ctx.erasable();
  int f = bits(e, lrstat_);
  if (!(f & (kHReq | kVReq))) return;  // not a reading R12 asked for
  ctx.set_channel(io::chan::kRadarActivity, false);
  const io::Channels& ch = ctx.channels();
  if (f & kHReq) {
    f &= ~kHReq;
    if (!ch.test(io::chan::kLrRangeDataGood)) {
      write_sp(e, stilbadh_, 2);  // HBAD: wait 4 s after data good returns
      bump(e, hbad_);
    } else if (read_sp(e, stilbadh_) > 0) {
      write_sp(e, stilbadh_, read_sp(e, stilbadh_) - 1);  // HSTILBAD: just good, not used
    } else {
      e.write(hmeas_.address, e.read(addr::kRnrad));
      write_dp(e, mktime_, static_cast<double>(ctx.time3_tick()));
      f = ch.test(io::chan::kLrRangeLowScale) ? (f & ~kHighScale) : (f | kHighScale);
      f |= kHIn;
      bump(e, hread_);
    }
  } else {
    f &= ~kVReq;
    const int axis = static_cast<int>(read_sp(e, vselect_));
    if (!ch.test(io::chan::kLrVelocityDataGood)) {
      write_sp(e, stilbadv_, 2);
      bump(e, vbad_);
    } else if (read_sp(e, stilbadv_) > 0) {
      write_sp(e, stilbadv_, read_sp(e, stilbadv_) - 1);
    } else {
      e.write(vmeas_.address, e.read(addr::kRnrad));
      write_dp(e, lrvtime_, static_cast<double>(ctx.time3_tick()));
      for (int i = 0; i < 3; ++i) {
        const std::int32_t cdu = io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i)));
        e.write(static_cast<addr::address_t>(lrcdu_.address + i), sp_raw(cdu));
        e.write(static_cast<addr::address_t>(piptem_.address + i), e.read(static_cast<addr::address_t>(addr::kPipaX + i)));
      }
      write_sp(e, vselread_, axis);
      f |= kVIn;
      bump(e, vread_);
    }
    write_sp(e, vselect_, (axis + 1) % 3);  // ENDLRV: the next axis, good reading or bad
  }
  set_bits(e, lrstat_, f);
}

// The pass: MUNRETRN's LR chain, between Average-G and the guidance.
void R12::update(Context& ctx, const CycleInputs<F>& in, NavState<F>& s) {
  mct::charge(kPassMct);
  Erasable& e = ctx.erasable();
  int f = bits(e, lrstat_);
  const int m = bits(e, lrmode_);
  const auto finish = [&] { set_bits(e, lrstat_, f & ~(kHIn | kVIn)); };  // CONTSERV
  if (m & kBypass) return finish();
  if (f & (kHReq | kVReq)) {  // a request of the last interval never answered: give it up
    f &= ~(kHReq | kVReq);
    ctx.set_channel(io::chan::kRadarActivity, false);
  }
  const io::Channels& ch = ctx.channels();
  const double t1_cs = in.t1.to_double();
  const auto schedule = [&](bool velocity) {
    ctx.waitlist_at(sim::from_seconds((t1_cs + period_cs_ - kLrhLeadCs) / 100.0), "LRHTASK",
                    [this](Context& c) { request(c, true); });
    if (velocity) ctx.waitlist(kLrvDelayCs, "LRVJOB", [this](Context& c) { request(c, false); });
  };
  if (!(f & kReadLr)) {  // 35KCHK
    const auto hcalc = fx::abval(s.r) - fx::abval(ldv<24, fx::dim::M>(e, rls_));
    if (hcalc < F::q<24, fx::dim::M>(cfg_.read_altitude_ft * kFtToM)) {
      f |= kReadLr;
      schedule(false);
    }
    return finish();
  }
  // POS1CHK / POS2CHK.
  bool ok = false;
  if (f & kPastHighGate) {
    if (ch.test(io::chan::kLrPosition2)) {
      if (f & kNoLrRead) {  // HIGATJOB's good end: SETPOS2, reading enabled again
        setpos(e, 2);
        f &= ~kNoLrRead;
        schedule(false);
        return finish();
      }
      ok = true;
    } else if (ch.test(io::chan::kLrPosition2Command)) {
      const double since_cs = static_cast<double>(ctx.time3_tick()) - read_dp(e, thigate_);
      if (since_cs > kRepositionCs && !(f & kAlarm523)) {
        ctx.alarm(kAlarmRepositionFailed);
        f |= kAlarm523;
      }
      return finish();  // being repositioned
    } else {
      ctx.alarm(kAlarmNotInPosition);
      return finish();
    }
  } else if (ch.test(io::chan::kLrPosition1)) {
    ok = true;
  } else {
    ctx.alarm(kAlarmNotInPosition);
    return finish();
  }
  if (ok && !(f & kNoLrRead)) {
    if (f & kHIn) posupdat(ctx, in, s, f, m);
    if (f & kVIn) velupdat(ctx, in, s, f, m);
    // VALTCHK: the velocity beams from the first pass below read_speed_fps.
    if (!(f & kReadVel) && fx::abval(s.v) < F::q<7, fx::dim::MPerCs>(cfg_.read_speed_fps * kFtToM / 100.0)) f |= kReadVel;
    schedule((f & kReadVel) != 0);
  }
  finish();
}

void R12::posupdat(Context& ctx, const CycleInputs<F>& in, NavState<F>& s, int& f, int mode) {
  Erasable& e = ctx.erasable();
  // A word from another interval (the SERVICER job ran late) does not belong to this R.
  const double off_cs = read_dp(e, mktime_) - in.t1.to_double();
  if (off_cs > kStaleCs || off_cs < -kStaleCs) {
    bump(e, hbad_);
    return;
  }
  const auto refsmmat = in.refsmmat;
  const Lr::U hbeam = Lr::nb_to_reference(ldv<1, fx::dim::None>(e, hbeam_), cdu_angle(e, cdutemp_, 0),
                                        cdu_angle(e, cdutemp_, 1), cdu_angle(e, cdutemp_, 2), refsmmat);
  const auto rland = fx::abval(ldv<24, fx::dim::M>(e, rls_));
  const bool test = (f & kPastHighGate) != 0;
  const LrWeights<F> w = weights(e);
  const auto alt = Lr::posupdat(s.r, hbeam, e.read(hmeas_.address) & 077777, (f & kHighScale) != 0, rland, test,
                               !(mode & kInhibit), w);
  st(e, deltah_, alt.deltah);
  st(e, hcalc_, alt.hcalc);
  if (test) {
    bump(e, lrlctr_);
    if (!alt.reasonable) {
      bump(e, hrej_);
      if (tracker_fail(e, lrlctr_, lrrctr_)) f |= kHFlash;
      return;
    }
    f &= ~kHFlash;
  }
  if (!alt.weighted || (mode & kInhibit)) return;
  s.r = alt.r;
  s.gdt2 = AverageG<F>::gdt_half(s.r, in.mu, in.nominal_dt);  // MUNGRAV at the new R
  bump(e, hacc_);
}

void R12::velupdat(Context& ctx, const CycleInputs<F>& in, NavState<F>& s, int& f, int mode) {
  Erasable& e = ctx.erasable();
  const auto tu = ld<28, fx::dim::Cs>(e, lrvtime_);
  const auto zero_cs = F::q<28, fx::dim::Cs>(0.0);
  const auto since = tu - in.t0, interval = in.t1 - in.t0;  // B28 cs
  if (since < zero_cs || !(since < interval)) {  // not a reading of this interval
    bump(e, vbad_);
    return;
  }
  const auto dtu = fx::rescale<10>(since), dt = fx::rescale<10>(interval);
  int pipa[3];
  for (int i = 0; i < 3; ++i) pipa[i] = sp_value(e.read(static_cast<addr::address_t>(piptem_.address + i)));
  const auto dv = AverageG<F>::pipa_to_reference(pipa, in.refsmmat);
  const auto omega = ld<-25, DimPerCs>(e, lunrot_);
  const Lr::Vel vu = Lr::velocity_at_reading(in.s.v, in.s.gdt2, dv, dtu, dt, s.r, omega);
  const int axis = static_cast<int>(read_sp(e, vselread_));
  const ErasableVar& beam_nb = axis == kAxisZ ? vzbeam_ : axis == kAxisY ? vybeam_ : vxbeam_;
  const Lr::U beam = Lr::nb_to_reference(ldv<1, fx::dim::None>(e, beam_nb), cdu_angle(e, lrcdu_, 0),
                                       cdu_angle(e, lrcdu_, 1), cdu_angle(e, lrcdu_, 2), in.refsmmat);
  const int scal = axis == kAxisZ ? 2 : axis == kAxisY ? 1 : 0;  // V?SCAL's index: X, Y, Z
  // A Z failure inhibits the next X (cross-lobe lock suspected): VXINH.
  const bool skip_x = (f & kVxInh) && axis == kAxisX;
  const LrWeights<F> w = weights(e);
  const auto vel = Lr::velupdat(vu, beam, e.read(vmeas_.address) & 077777, scal, s.v,
                               !(mode & kInhibit) && !skip_x, (mode & kFinal) != 0, w);
  st(e, deltav_, vel.deltav);
  bump(e, lrmctr_);
  if (!vel.reasonable) {
    bump(e, vrej_);
    if (tracker_fail(e, lrmctr_, lrsctr_)) f |= kVFlash;
    if (axis == kAxisZ) f |= kVxInh;
    return;
  }
  f &= ~kVFlash;
  if (f & kVxInh) f &= ~kVxInh;
  if (skip_x || (mode & kInhibit)) return;
  s.v = vel.v;
  bump(e, vacc_);
}

LrCounts R12::counts() const {
  const Erasable& e = c_.erasable();
  LrCounts k;
  const auto n = [&](const ErasableVar& v) { return static_cast<int>(read_sp(e, v)); };
  k.h_read = n(hread_);
  k.h_bad = n(hbad_);
  k.h_rejected = n(hrej_);
  k.h_accepted = n(hacc_);
  k.v_read = n(vread_);
  k.v_bad = n(vbad_);
  k.v_rejected = n(vrej_);
  k.v_accepted = n(vacc_);
  k.deltah_m = read_dp(e, deltah_);
  k.hcalc_m = read_dp(e, hcalc_);
  k.deltav_mps = read_dp(e, deltav_) * 100.0;
  k.lrstat = n(lrstat_);
  k.lrmode = n(lrmode_);
  return k;
}

std::unique_ptr<Started> start_r12(StartContext& ctx) {
  Servicer* s = ctx.started.find<Servicer>();
  if (s == nullptr) throw std::logic_error("r12 runs in servicer (the program list's check)");
  // RADARUPT has one handler: P20's marks (RR) and R12's readings (LR) cannot share it.
  if (ctx.started.find<RendezvousProgram>() != nullptr)
    throw std::invalid_argument("lgc.programs: r12 and p20 both take RADARUPT; list one of them");
  auto r = std::make_unique<R12>(ctx.computer, ctx.cfg);
  r->start(*s);
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  for (const char* n : {"LRHREAD", "LRHBAD", "LRHREJ", "LRHACC", "LRVREAD", "LRVBAD", "LRVREJ", "LRVACC", "LRSTAT"})
    list.add(reg, {n, n, 0, false, 1.0, "-"});
  list.add(reg, {"DELTAH", "DELTAH", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"HCALC", "HCALC", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"DELTAV", "DELTAV", 0, true, downlink::kFpsPerMPerCs, "fps"});
  return hold(std::move(r));
}

}  // namespace lgc::programs
