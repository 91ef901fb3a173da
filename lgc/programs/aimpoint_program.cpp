#include "lgc/programs/aimpoint_program.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lgc/exec/context.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/servicer_avg.hpp"
#include "lgc/targeting/aimpoint_job.hpp"
#include "lgc/targeting/aimpoint_orbit.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {
namespace {

namespace lt = lgc::targeting;
namespace dim = fx::dim;
using F = fx::FlightArith;

constexpr int kGroupAimpoint = 4;  // SERVICER has 1 (READACCS) and 2 (its job)
constexpr int kFlagInputs = 1, kFlagDone = 2, kFlagAbove = 4, kFlagBelow = 8, kFlagRefused = 16;
constexpr int kSelAbove = 1, kSelBelow = 2;
// Steps 0 and 1 are make_aimpoint_job's (the two families); this one stores the result.
constexpr int kStoreStep = 2;
using sim::units::kFtToM;
// Flag tests and the t_ref and family choices around the loads and stores (whose moves are
// charged by erasable_access): about 20 basic instructions per step.
constexpr mct_t kBookkeepingMct = 20 * fx::cost_basis::kTwo;

// One family's result table (the header's RAIMx .. TLPOx).
struct FamilyVars {
  const ErasableVar *raim, *tarr, *tinj, *phi, *th0, *th0min, *th0max, *v1, *dv2, *dvt, *hper, *tndl, *tldl, *tlpo;

  FamilyVars(ErasableRegistry& reg, const std::string& x) {
    raim = &reg.allocate("RAIM" + x, 6, 27, "m");
    tarr = &reg.allocate("TARR" + x, 2, 28, "cs");
    tinj = &reg.allocate("TINJ" + x, 2, 28, "cs");
    phi = &reg.allocate("PHI" + x, 2, 0, "rev");
    th0 = &reg.allocate("TH0" + x, 2, 0, "rev");
    th0min = &reg.allocate("TH0MIN" + x, 2, 0, "rev");
    th0max = &reg.allocate("TH0MAX" + x, 2, 0, "rev");
    v1 = &reg.allocate("V1" + x, 2, 7, "m/cs");
    dv2 = &reg.allocate("DV2" + x, 2, 7, "m/cs");
    dvt = &reg.allocate("DVT" + x, 2, 7, "m/cs");
    hper = &reg.allocate("HPER" + x, 2, 22, "m");
    tndl = &reg.allocate("TNDL" + x, 2, 28, "cs");
    tldl = &reg.allocate("TLDL" + x, 2, 28, "cs");
    tlpo = &reg.allocate("TLPO" + x, 2, 28, "cs");
  }
};

void set_sp(Erasable& e, const ErasableVar& v, int value) {
  mct::charge(fx::cost_basis::kTwo);  // TS
  e.write(v.address, sp_raw(value));
}

// The search reports R-446 units (lgc/targeting/aimpoint_result.hpp); each quantity was computed
// at the scale of its word, so converting back and rounding to the word gives the search's own LSBs.
fx::Q<28, dim::Cs> cs_of(double t_s) { return F::q<28, dim::Cs>(t_s * 100.0); }
fx::Q<0, dim::Rev> rev_of(double deg) { return F::q<0, dim::Rev>(deg / 360.0); }
fx::Q<7, dim::MPerCs> mpcs_of(double fps) { return F::q<7, dim::MPerCs>(fps * kFtToM / 100.0); }

void store_family(Erasable& e, const FamilyVars& v, const lt::FamilyResult& f) {
  const auto& p = f.aim_point_mci_ft;
  stv(e, *v.raim, F::v<27, dim::M>(p[0] * kFtToM, p[1] * kFtToM, p[2] * kFtToM));
  st(e, *v.tarr, cs_of(f.t_arrival_s));
  st(e, *v.tinj, cs_of(f.t_injection_s));
  st(e, *v.phi, rev_of(f.aim.phi_deg));
  st(e, *v.th0, rev_of(f.aim.theta0_deg));
  st(e, *v.th0min, rev_of(f.theta0_min_deg));
  st(e, *v.th0max, rev_of(f.theta0_max_deg));
  st(e, *v.v1, mpcs_of(f.aim.v1_fps));
  st(e, *v.dv2, mpcs_of(f.aim.dv2_fps));
  st(e, *v.dvt, mpcs_of(f.aim.dvt_fps));
  st(e, *v.hper, F::q<22, dim::M>(f.aim.perilune_ft * kFtToM));
  st(e, *v.tndl, cs_of(f.t_ndl_s));
  st(e, *v.tldl, cs_of(f.t_ldl_s));
  st(e, *v.tlpo, cs_of(f.t_lpo_s));
}

}  // namespace

struct AimpointProgram::Impl {
  Computer& c;
  AimpointProgramConfig cfg;
  const ErasableVar *aimflag, *aimsel, *taimstrt, *taimdone, *trefaim, *rcsmaim, *vcsmaim, *rlsaim;
  FamilyVars above, below;
  const ErasableVar *rcsm, *vcsm, *tcsm, *rls, *lunrotr, *lunrot, *mum;  // SERVICER's load
  AimpointReadout ro;
  // The search's result, handed over at the release of its last step (make_aimpoint_job's
  // on_done) and stored by the store step.
  lt::AimpointResult pending;
  bool have_pending = false;
  sim::time_ns pending_t = -1;

  Impl(Computer& comp, const LgcConfig& lgc)
      : c(comp), cfg(lgc.aimpoint), aimflag(&comp.registry().allocate("AIMFLAG", 1, 14, "")),
        aimsel(&comp.registry().allocate("AIMSEL", 1, 14, "")),
        taimstrt(&comp.registry().allocate("TAIMSTRT", 2, 28, "cs")),
        taimdone(&comp.registry().allocate("TAIMDONE", 2, 28, "cs")),
        trefaim(&comp.registry().allocate("TREFAIM", 2, 28, "cs")),
        rcsmaim(&comp.registry().allocate("RCSMAIM", 6, 27, "m")),
        vcsmaim(&comp.registry().allocate("VCSMAIM", 6, 7, "m/cs")),
        rlsaim(&comp.registry().allocate("RLSAIM", 6, 27, "m")), above(comp.registry(), "A"),
        below(comp.registry(), "B") {
    const ErasableRegistry& reg = comp.registry();
    rcsm = &reg.at("RCSM");
    vcsm = &reg.at("VCSM");
    tcsm = &reg.at("TCSM");
    rls = &reg.at("RLS");
    lunrotr = &reg.at("LUNROTR");
    lunrot = &reg.at("LUNROT");
    mum = &reg.at("MUM");
  }

  JobSpec setup_spec() {
    return JobSpec{"AIMSETUP", cfg.priority, false, [this](Context& ctx) { return counted(ctx, setup(ctx)); }, 0};
  }

  // Adds the step's charges to the readout when the step completes.
  Step counted(Context& ctx, Step s) {
    const mct_t used = mct::current != nullptr ? mct::current->used() : 0;
    ctx.at_completion([this, used](sim::time_ns) { ro.mct += used; });
    return s;
  }

  Step refuse(Context& ctx, int flags) {
    set_sp(ctx.erasable(), *aimflag, flags | kFlagRefused);
    ctx.phase_change(kGroupAimpoint, 0);
    ctx.at_completion([this](sim::time_ns) { ro.refused = true; });
    return Step::done();
  }

  // AIMSETUP: the program's inputs from the pre-launch load, at the search's scales.
  Step setup(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    have_pending = false;
    st(e, *taimstrt, fx::Q<28, dim::Cs>::from_lsb(ctx.time3_tick()));  // TIME3 tick k is k cs
    set_sp(e, *aimflag, 0);
    set_sp(e, *aimsel, 0);
    const auto r0 = ldv<27, dim::M>(e, *rcsm);
    const auto v0 = fx::rescale<7>(ldv<5, dim::MPerCs>(e, *vcsm));  // B5 -> the search's B7
    const auto t_csm = ld<28, dim::Cs>(e, *tcsm);
    const auto mu = fx::rescale<30>(ld<36, DimMu>(e, *mum));        // B36 -> lgc/orbit's B30
    const auto t_ref = cfg.t_ref_s < 0.0 ? t_csm : F::q<28, dim::Cs>(std::round(cfg.t_ref_s * 100.0));
    auto r = r0;
    auto v = v0;
    if ((t_ref - t_csm).lsbs() != 0) {
      // The CSM state at t_ref: the same Kepler the search uses (R-446 Fig. 5.6's "Kepler").
      const auto k = lt::OrbitCalls<F>::kepler(r0, v0, t_ref - t_csm, mu);
      if (!k.ok) return refuse(ctx, 0);
      r = k.r;
      v = k.v;
    }
    // R_LEM at t_ref: the Moon-fixed site turned by the lunar rotation, as SERVICER places the
    // LEM standing on the surface (servicer_avg.hpp, AverageG::surface).
    const auto site = AverageG<F>::surface(ldv<24, dim::M>(e, *rls), ld<-27, dim::RevPerCs>(e, *lunrotr) * t_ref,
                                           ld<-25, DimPerCs>(e, *lunrot))
                          .r;
    st(e, *trefaim, t_ref);
    stv(e, *rcsmaim, r);
    stv(e, *vcsmaim, v);
    stv(e, *rlsaim, fx::rescale<27>(site));  // B24 -> the search's B27

    // The search is handed exactly these words (lgc/targeting scales them on entry, losslessly).
    lt::AimpointInputs in;
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      in.r_csm_mci_m[k] = read_dp(e, *rcsmaim, i);
      in.v_csm_mci_mps[k] = read_dp(e, *vcsmaim, i) * 100.0;
      in.r_site_mci_m[k] = read_dp(e, *rlsaim, i);
    }
    in.t_ref_s = read_dp(e, *trefaim) / 100.0;
    in.mu_m3ps2 = F::value(mu) * 1e4;
    in.moon_radius_m = cfg.moon_radius_m;
    JobSpec spec = lt::make_aimpoint_job(
        in, cfg.search,
        [this](const lt::AimpointResult& res, sim::time_ns t) {
          pending = res;
          have_pending = true;
          pending_t = t;
        },
        cfg.priority);
    JobFn inner = std::move(spec.fn);
    JobFn fn = [this, inner](Context& c2) { return counted(c2, search_step(c2, inner)); };
    if (spec.vac) {
      ctx.findvac(spec.name, spec.priority, std::move(fn));
    } else {
      ctx.novac(spec.name, spec.priority, std::move(fn));
    }
    set_sp(e, *aimflag, kFlagInputs);
    const sim::time_ns t0 = ctx.time();
    ctx.at_completion([this, t0](sim::time_ns) {
      ro = AimpointReadout{};
      ro.inputs_stored = true;
      ro.t_start_s = sim::to_seconds(t0);
    });
    return Step::done();
  }

  // AIMPOINT: make_aimpoint_job's steps, then the store.
  Step search_step(Context& ctx, const JobFn& inner) {
    if (ctx.step() == kStoreStep) return store(ctx);
    Step s = Step::done();
    try {
      s = inner(ctx);
    } catch (const std::invalid_argument&) {
      // lgc/targeting's check of the load (no CSM orbit, a site off the Moon): nothing to search.
      return refuse(ctx, kFlagInputs);
    }
    return s.is_done() ? Step::next(kStoreStep) : s;
  }

  Step store(Context& ctx) {
    Erasable& e = ctx.erasable();
    mct::charge(kBookkeepingMct);
    if (!have_pending) return refuse(ctx, kFlagInputs);
    const lt::AimpointResult& r = pending;
    int flags = kFlagInputs | kFlagDone;
    if (r.above.found) {
      store_family(e, above, r.above);
      flags |= kFlagAbove;
    }
    if (r.below.found) {
      store_family(e, below, r.below);
      flags |= kFlagBelow;
    }
    int sel = 0;
    if (r.above.found && r.below.found) {
      if (cfg.choose == AimpointChoice::above) sel = kSelAbove;
      else if (cfg.choose == AimpointChoice::below) sel = kSelBelow;
      else sel = r.above.aim.dvt_fps <= r.below.aim.dvt_fps ? kSelAbove : kSelBelow;
    } else if (r.above.found) {
      sel = kSelAbove;
    } else if (r.below.found) {
      sel = kSelBelow;
    }
    st(e, *taimdone, F::q<28, dim::Cs>(static_cast<double>(pending_t) * 1e-7));
    set_sp(e, *aimsel, sel);
    set_sp(e, *aimflag, flags);
    ctx.phase_change(kGroupAimpoint, 0);
    const double t_done = sim::to_seconds(pending_t);
    ctx.at_completion([this, sel, t_done](sim::time_ns) {
      ro.done = true;
      ro.chosen = sel;
      ro.t_done_s = t_done;
      ro.result = pending;
    });
    return Step::done();
  }
};

AimpointProgram::AimpointProgram(Computer& c, const LgcConfig& cfg) : impl_(std::make_unique<Impl>(c, cfg)) {}
AimpointProgram::~AimpointProgram() = default;

void AimpointProgram::start() {
  impl_->c.restart_table().define_job(kGroupAimpoint, 1, impl_->setup_spec());
  impl_->c.phase_change(kGroupAimpoint, 1);
  impl_->c.start_job(impl_->setup_spec());
}

const AimpointReadout& AimpointProgram::readout() const { return impl_->ro; }

void add_aimpoint_downlink(downlink::List& list, const ErasableRegistry& reg) {
  namespace dl = downlink;
  const auto time = [&](const std::string& v) { list.add(reg, {v, v, 0, true, dl::kSPerCs, "s"}); };
  const auto deg = [&](const std::string& v) { list.add(reg, {v, v, 0, true, dl::kDegPerRev, "deg"}); };
  const auto fps = [&](const std::string& v) { list.add(reg, {v, v, 0, true, dl::kFpsPerMPerCs, "fps"}); };
  list.add(reg, {"AIMFLAG", "AIMFLAG", 0, false, 1.0, "-"});
  list.add(reg, {"AIMSEL", "AIMSEL", 0, false, 1.0, "-"});
  time("TAIMSTRT");
  time("TAIMDONE");
  time("TREFAIM");
  list.add_vector(reg, "RCSMAIM", dl::kFtPerM, "ft");
  list.add_vector(reg, "VCSMAIM", dl::kFpsPerMPerCs, "fps");
  list.add_vector(reg, "RLSAIM", dl::kFtPerM, "ft");
  for (const std::string x : {"A", "B"}) {
    list.add_vector(reg, "RAIM" + x, dl::kFtPerM, "ft");
    time("TARR" + x);
    time("TINJ" + x);
    deg("PHI" + x);
    deg("TH0" + x);
    deg("TH0MIN" + x);
    deg("TH0MAX" + x);
    fps("V1" + x);
    fps("DV2" + x);
    fps("DVT" + x);
    list.add(reg, {"HPER" + x, "HPER" + x, 0, true, dl::kFtPerM, "ft"});
    time("TNDL" + x);
    time("TLDL" + x);
    time("TLPO" + x);
  }
}

std::unique_ptr<Started> start_aimpoint(StartContext& ctx) {
  auto p = std::make_unique<AimpointProgram>(ctx.computer, ctx.cfg);
  p->start();
  add_aimpoint_downlink(ctx.downlink, ctx.computer.registry());
  return hold(std::move(p));
}

}  // namespace lgc::programs
