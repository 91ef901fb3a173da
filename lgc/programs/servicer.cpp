#include "lgc/programs/servicer.hpp"

#include <cmath>
#include <stdexcept>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/io/counters.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/servicer_cycle.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {
namespace {

using F = fx::FlightArith;
using Rf = fx::RefArith;

constexpr double kPi = 3.14159265358979323846;
constexpr int kServicerPriority = 20;  // Luminary (field notes)
constexpr int kGroupReadaccs = 1;
constexpr int kGroupServicer = 2;

// READACCS body: read and zero three PIPAs, copy three CDUs, the time, PHASCHNG and the calls
// (their own costs are charged by the Context): about 40 basic instructions at 2 MCT.
constexpr mct_t kReadaccsMct = 40 * fx::cost_basis::kTwo;

// Pre-launch load (no meter installed: the ground's work, not the LGC's).
void put(Erasable& e, const ErasableVar& v, double value, int i = 0) { write_dp(e, v, value, i); }

// REFSMMAT rows from the SM -> MCI quaternion: REFSMMAT = C_sm_to_mci^T (reference -> SM).
void refsmmat_from_quaternion(const std::array<double, 4>& q_in, double m[3][3]) {
  double n = std::sqrt(q_in[0] * q_in[0] + q_in[1] * q_in[1] + q_in[2] * q_in[2] + q_in[3] * q_in[3]);
  if (!(n > 0)) throw std::invalid_argument("lgc.load.q_sm_to_mci: zero quaternion");
  const double w = q_in[0] / n, x = q_in[1] / n, y = q_in[2] / n, z = q_in[3] / n;
  const double c[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = c[j][i];
}

}  // namespace

Servicer::Servicer(Computer& c, const LgcConfig& cfg)
    : c_(c), period_cs_(cfg.servicer.period_cs), start_s_(cfg.servicer.start_s),
      shadow_on_(cfg.servicer.reference_shadow) {
  ErasableRegistry& reg = c_.registry();
  piptime_ = &reg.allocate("PIPTIME", 2, 28, "cs");
  rn_ = &reg.allocate("RN", 6, 24, "m");
  vn_ = &reg.allocate("VN", 6, 7, "m/cs");
  gdt2_ = &reg.allocate("GDT/2", 6, 7, "m/cs");
  piptime1_ = &reg.allocate("PIPTIME1", 2, 28, "cs");
  delv_ = &reg.allocate("DELV", 3, 14, "cm/s");
  delvnav_ = &reg.allocate("DELVNAV", 3, 14, "cm/s");
  cdutemp_ = &reg.allocate("CDUTEMP", 3, -1, "rev");
  unitx_ = &reg.allocate("UNITX", 6, 1, "");
  delvsurf_ = &reg.allocate("DELVSURF", 6, 7, "m/cs");
  surfflag_ = &reg.allocate("SURFFLAG", 1, 14, "");
  tliftoff_ = &reg.allocate("TLIFTOFF", 2, 28, "cs");
  rls_ = &reg.allocate("RLS", 6, 24, "m");
  lunrotr_ = &reg.allocate("LUNROTR", 2, -27, "rev/cs");
  lunrot_ = &reg.allocate("LUNROT", 2, -25, "rad/cs");
  mum_ = &reg.allocate("MUM", 2, 36, "m^3/cs^2");
  refsmmat_ = &reg.allocate("REFSMMAT", 18, 1, "");
  rlem_ = &reg.allocate("RLEM", 6, 27, "m");
  vlem_ = &reg.allocate("VLEM", 6, 5, "m/cs");
  tlem_ = &reg.allocate("TLEM", 2, 28, "cs");
  rcsm_ = &reg.allocate("RCSM", 6, 27, "m");
  vcsm_ = &reg.allocate("VCSM", 6, 5, "m/cs");
  tcsm_ = &reg.allocate("TCSM", 2, 28, "cs");
  load(cfg);
}

void Servicer::load(const LgcConfig& cfg) {
  Erasable& e = c_.erasable();
  const PrelaunchLoad& L = cfg.load;
  const bool surface = L.lem_initial == LemLoad::surface;
  const double t_start_cs = std::round(start_s_ * 100.0);
  // The epoch of RN, VN is the first READACCS: that reading only zeroes the PIPAs.
  put(e, *piptime_, t_start_cs);
  put(e, *piptime1_, t_start_cs);
  // The navigated vehicle's own state (ServicerConfig::vehicle): the LEM's in the LGC, the CSM's
  // in the CMC.
  const bool csm = cfg.servicer.vehicle == OwnVehicle::csm;
  const StateVectorLoad& own = csm ? L.csm : L.lem;
  for (int i = 0; i < 3; ++i) {
    put(e, *rn_, own.r_mci_m[i], i);
    put(e, *vn_, own.v_mci_mps[i] / 100.0, i);
    put(e, *rlem_, L.lem.r_mci_m[i], i);
    put(e, *vlem_, L.lem.v_mci_mps[i] / 100.0, i);
    put(e, *rcsm_, L.csm.r_mci_m[i], i);
    put(e, *vcsm_, L.csm.v_mci_mps[i] / 100.0, i);
    put(e, *rls_, L.site_fixed_m[i], i);
  }
  put(e, *tlem_, csm ? std::round(L.lem.epoch_s * 100.0) : t_start_cs);
  put(e, *tcsm_, csm ? t_start_cs : std::round(L.csm.epoch_s * 100.0));
  if (csm && surface) throw std::invalid_argument("lgc.servicer.vehicle: csm navigates the CSM in orbit: set load.lem_initial orbit");
  if (!surface && std::fabs(own.epoch_s - start_s_) > 1e-9)
    throw std::invalid_argument(std::string(csm ? "lgc.load.csm.epoch_s" : "lgc.load.lem.epoch_s") +
                                ": must equal lgc.servicer.start_s (the state vector is "
                                "navigated from the first READACCS; no conic extrapolation here)");
  stored_r_ = csm ? rcsm_ : rlem_;
  stored_v_ = csm ? vcsm_ : vlem_;
  stored_t_ = csm ? tcsm_ : tlem_;
  write_sp(e, *surfflag_, surface ? 1.0 : 0.0);
  put(e, *tliftoff_, cfg.servicer.liftoff_s >= 0 ? std::round(cfg.servicer.liftoff_s * 100.0) : -1.0);
  put(e, *lunrotr_, cfg.moon.rotation_rate_radps / (2.0 * kPi) / 100.0);
  put(e, *lunrot_, cfg.moon.rotation_rate_radps / 100.0);
  put(e, *mum_, cfg.moon.mu_m3ps2 / 1e4);
  double m[3][3];
  refsmmat_from_quaternion(L.q_sm_to_mci, m);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      put(e, *refsmmat_, m[i][j], 3 * i + j);
      refsmmat_double_.a[i][j] = m[i][j];
    }
  mu_double_ = cfg.moon.mu_m3ps2 / 1e4;
  omega_rad_double_ = cfg.moon.rotation_rate_radps / 100.0;
  for (int i = 0; i < 3; ++i) site_double_[i] = L.site_fixed_m[i];

  // The double instance starts from the same load, in its exact (unrounded) values.
  shadow_ = ReferenceNav{};
  for (int i = 0; i < 3; ++i) {
    shadow_.s.r[i] = own.r_mci_m[i];
    shadow_.s.v[i] = own.v_mci_mps[i] / 100.0;
  }
  shadow_.piptime_cs = t_start_cs;
  shadow_.on_surface = surface;
  // GDT/2 for the first interval, in both instances (the flight one in its own arithmetic).
  {
    const double dt = period_cs_;
    const double mu = cfg.moon.mu_m3ps2 / 1e4;
    if (surface) {
      fx::Vec3<double> site{{L.site_fixed_m[0], L.site_fixed_m[1], L.site_fixed_m[2]}};
      const double ang = cfg.moon.rotation_rate_radps / (2.0 * kPi) / 100.0 * t_start_cs;
      shadow_.s = AverageG<Rf>::surface(site, ang, cfg.moon.rotation_rate_radps / 100.0);
      for (int i = 0; i < 3; ++i) {
        put(e, *rn_, shadow_.s.r[i], i);
        put(e, *vn_, shadow_.s.v[i], i);
      }
    }
    shadow_.s.gdt2 = AverageG<Rf>::gdt_half(shadow_.s.r, mu, dt);
    const auto r = ldv<24, dim::M>(e, *rn_);
    const auto g = AverageG<F>::gdt_half(r, ld<36, DimMu>(e, *mum_), F::q<10, dim::Cs>(dt));
    stv(e, *gdt2_, g);
  }
}

void Servicer::start() {
  RestartTable& rt = c_.restart_table();
  rt.define_task(kGroupReadaccs, 1, period_cs_, "READACCS", [this](Context& ctx) { readaccs(ctx); });
  rt.define_job(kGroupServicer, 1,
                JobSpec{"SERVICER", kServicerPriority, true, [this](Context& ctx) { return servicer_job(ctx); }, 0});
  rt.define_job(kGroupServicer, 2,
                JobSpec{"SERVICER", kServicerPriority, true, [this](Context& ctx) { return servicer_job(ctx); }, 1});
  c_.phase_change(kGroupReadaccs, 1);
  c_.schedule_task_at(sim::from_seconds(start_s_), "READACCS", [this](Context& ctx) {
    // The first reading only zeroes the PIPAs: RN, VN are the load at this time.
    Erasable& e = ctx.erasable();
    mct::charge(kReadaccsMct);
    for (int i = 0; i < 3; ++i) e.write(static_cast<addr::address_t>(addr::kPipaX + i), kPlusZero);
    ctx.waitlist(period_cs_, "READACCS", [this](Context& c2) { readaccs(c2); });
  });
}

void Servicer::readaccs(Context& ctx) {
  mct::charge(kReadaccsMct);
  Erasable& e = ctx.erasable();
  for (int i = 0; i < 3; ++i) {
    const auto pipa = static_cast<addr::address_t>(addr::kPipaX + i);
    e.write(static_cast<addr::address_t>(delv_->address + i), sp_raw(sp_value(e.read(pipa))));
    e.write(pipa, kPlusZero);
    const std::int32_t cdu = io::cdu_count(e.read(static_cast<addr::address_t>(addr::kCduX + i)));
    e.write(static_cast<addr::address_t>(cdutemp_->address + i), sp_raw(cdu));
  }
  // TIME3 tick k is at k centiseconds: the reading's time.
  e.set_dp(piptime1_->dp(), dp_raw(ctx.time3_tick()));
  ctx.phase_change(kGroupServicer, 1);
  ctx.findvac("SERVICER", kServicerPriority, [this](Context& c) { return servicer_job(c); });
  ctx.waitlist(period_cs_, "READACCS", [this](Context& c) { readaccs(c); });
  for (const TaskFn& t : cycle_tasks_) t(ctx);
}

Step Servicer::servicer_job(Context& ctx) { return ctx.step() == 0 ? navigation(ctx) : guidance_step(ctx); }

// Job steps 1.. are the guidance's steps 0..; its last step ends restart group 2.
Step Servicer::guidance_step(Context& ctx) {
  if (!guidance_) {
    ctx.phase_change(kGroupServicer, 0);
    return Step::done();
  }
  const Step g = guidance_(ctx, ctx.step() - 1);
  if (g.is_done()) {
    ctx.phase_change(kGroupServicer, 0);
    return Step::done();
  }
  return g.delay_cs() > 0 ? Step::delay(g.next_step() + 1, g.delay_cs()) : Step::next(g.next_step() + 1);
}

Step Servicer::navigation(Context& ctx) {
  Erasable& e = ctx.erasable();
  CycleInputs<F> in;
  in.s.r = ldv<24, dim::M>(e, *rn_);
  in.s.v = ldv<7, dim::MPerCs>(e, *vn_);
  in.s.gdt2 = ldv<7, dim::MPerCs>(e, *gdt2_);
  in.t0 = ld<28, dim::Cs>(e, *piptime_);
  in.t1 = ld<28, dim::Cs>(e, *piptime1_);
  for (int i = 0; i < 3; ++i) {
    in.counts[i] = sp_value(e.read(static_cast<addr::address_t>(delv_->address + i)));
    e.write(static_cast<addr::address_t>(delvnav_->address + i), sp_raw(in.counts[i]));
  }
  mct::charge(9 * kDpMoveMct);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const DpWords w = e.get_dp(refsmmat_->dp(3 * i + j));
      in.refsmmat.a[i][j] = {fx::DP{fx::SP::from_bits(w.high), fx::SP::from_bits(w.low)}};
    }
  in.mu = ld<36, DimMu>(e, *mum_);
  in.nominal_dt = F::q<10, dim::Cs>(period_cs_);
  in.on_surface = sp_value(e.read(surfflag_->address)) != 0;
  if (in.on_surface) {
    in.tliftoff = ld<28, dim::Cs>(e, *tliftoff_);
    in.liftoff_set = in.tliftoff.lsbs() >= 0;
    in.delv_surface = ldv<7, dim::MPerCs>(e, *delvsurf_);
    in.site_fixed = ldv<24, dim::M>(e, *rls_);
    in.omega_rev = ld<-27, dim::RevPerCs>(e, *lunrotr_);
    in.omega_rad = ld<-25, DimPerCs>(e, *lunrot_);
  }
  CycleOutputs<F> out = servicer_cycle<F>(in);
  if (update_ && !out.on_surface) update_(ctx, in, out.s);

  // The thrust axis at the reading, from the CDUs (2^15 counts per revolution = 2^13 LSB of B0).
  const auto cdu_angle = [&](int i) {
    return fx::Angle::from_lsb(static_cast<std::int64_t>(sp_value(e.read(static_cast<addr::address_t>(cdutemp_->address + i)))) * 8192);
  };
  const auto ux = AverageG<F>::body_x(cdu_angle(1), cdu_angle(2), in.refsmmat);

  stv(e, *rn_, out.s.r);
  stv(e, *vn_, out.s.v);
  stv(e, *gdt2_, out.s.gdt2);
  st(e, *piptime_, in.t1);
  stv(e, *unitx_, ux);
  if (in.on_surface) {
    stv(e, *delvsurf_, out.delv_surface);
    if (!out.on_surface) e.write(surfflag_->address, sp_raw(0));
  }
  // The stored state vector at the permanent scales (B27 m, B5 m/cs).
  stv(e, *stored_r_, fx::rescale<27>(out.s.r));
  stv(e, *stored_v_, fx::rescale<5>(out.s.v));
  st(e, *stored_t_, in.t1);

  if (shadow_on_) {
    // The double instance on the same readings: exact constants, its own state. Committed at
    // completion, so a restart that drops this step drops it from both instances.
    CycleInputs<Rf> r;
    r.s = shadow_.s;
    r.t0 = shadow_.piptime_cs;
    r.t1 = in.t1.to_double();
    for (int i = 0; i < 3; ++i) r.counts[i] = in.counts[i];
    r.refsmmat = refsmmat_double_;
    r.mu = mu_double_;
    r.nominal_dt = period_cs_;
    r.on_surface = shadow_.on_surface;
    r.liftoff_set = in.liftoff_set;
    r.tliftoff = in.liftoff_set ? in.tliftoff.to_double() : -1.0;
    r.delv_surface = shadow_.delv_surface;
    r.site_fixed = site_double_;
    r.omega_rev = omega_rad_double_ / (2.0 * kPi);
    r.omega_rad = omega_rad_double_;
    const CycleOutputs<Rf> ro = servicer_cycle<Rf>(r);
    ReferenceNav next{ro.s, r.t1, ro.on_surface, ro.delv_surface};
    ctx.at_completion([this, next](sim::time_ns) {
      shadow_ = next;
      ++cycles_;
    });
  } else {
    ctx.at_completion([this](sim::time_ns) { ++cycles_; });
  }
  if (guidance_) {
    ctx.phase_change(kGroupServicer, 2);  // navigation done: a restart re-enters the guidance
    return Step::next(1);
  }
  ctx.phase_change(kGroupServicer, 0);
  return Step::done();
}

NavReadout Servicer::state() const {
  const Erasable& e = c_.erasable();
  NavReadout o;
  o.t_s = read_dp(e, *piptime_) / 100.0;
  for (int i = 0; i < 3; ++i) {
    o.r_mci_m[i] = read_dp(e, *rn_, i);
    o.v_mci_mps[i] = read_dp(e, *vn_, i) * 100.0;
  }
  o.on_surface = read_sp(e, *surfflag_) != 0;
  return o;
}

std::optional<NavReadout> Servicer::reference() const {
  if (!shadow_on_) return std::nullopt;
  NavReadout o;
  o.t_s = shadow_.piptime_cs / 100.0;
  for (int i = 0; i < 3; ++i) {
    o.r_mci_m[i] = shadow_.s.r[i];
    o.v_mci_mps[i] = shadow_.s.v[i] * 100.0;
  }
  o.on_surface = shadow_.on_surface;
  return o;
}

std::unique_ptr<Started> start_servicer(StartContext& ctx) {
  auto s = std::make_unique<Servicer>(ctx.computer, ctx.cfg);
  s->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"PIPTIME", "PIPTIME", 0, true, downlink::kSPerCs, "s"});
  list.add_vector(reg, "RN", downlink::kFtPerM, "ft");
  list.add_vector(reg, "VN", downlink::kFpsPerMPerCs, "fps");
  for (int i = 0; i < 3; ++i)
    list.add(reg, {std::string("DELV.") + "xyz"[i], "DELV", i, false, 0.01 / sim::units::kFtToM, "fps"});
  for (int i = 0; i < 3; ++i)
    list.add(reg, {std::string("CDUTEMP.") + "xyz"[i], "CDUTEMP", i, false, downlink::kDegPerRev, "deg"});
  list.add_vector(reg, "UNITX", 1.0, "-");
  list.add(reg, {"SURFFLAG", "SURFFLAG", 0, false, 1.0, "-"});
  list.add_vector(reg, "RCSM", downlink::kFtPerM, "ft");
  list.add_vector(reg, "VCSM", downlink::kFpsPerMPerCs, "fps");
  list.add(reg, {"TCSM", "TCSM", 0, true, downlink::kSPerCs, "s"});
  return hold(std::move(s));
}

}  // namespace lgc::programs
