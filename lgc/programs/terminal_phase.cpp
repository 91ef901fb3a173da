#include "lgc/programs/terminal_phase.hpp"

#include <cmath>

namespace lgc::programs {

namespace term = rendezvous::terminal;
using V3 = Eigen::Vector3d;

namespace {
term::V3 tv(const V3& a) { return {{a[0], a[1], a[2]}}; }
V3 ev(const term::V3& a) { return {a[0], a[1], a[2]}; }
}  // namespace

TerminalPhase::TerminalPhase(const TerminalExecConfig& cfg, double mu_m3ps2, ErasableRegistry& reg) : cfg_(cfg) {
  cfg_.program.mu_m3ps2 = mu_m3ps2;
  flag_ = &reg.allocate("TRMFLAG", 1, 14, "");
  cnt_ = &reg.allocate("TRMCNT", 1, 14, "");
  tig_ = &reg.allocate("TRMTIG", 2, 28, "cs");
  tcut_ = &reg.allocate("TRMTCUT", 2, 28, "cs");
  dv_ = &reg.allocate("TRMDV", 2, 7, "m/cs");
  mass_ = &reg.allocate("TRMMASS", 2, 16, "kg");
  kind_ = &reg.allocate("TRMKIND", 1, 14, "");
  tstart_ = &reg.allocate("TRMTSTRT", 2, 28, "cs");
}

void TerminalPhase::begin(Erasable& e, double t_cs, double mass_kg) {
  program_.emplace(cfg_.program, mass_kg);
  firing_ = false;
  write_sp(e, *flag_, kStarted);
  write_sp(e, *cnt_, 0);
  write_dp(e, *tig_, -1.0);
  write_dp(e, *tcut_, -1.0);
  write_dp(e, *dv_, 0.0);
  write_dp(e, *mass_, mass_kg);
  write_sp(e, *kind_, 0);
  write_dp(e, *tstart_, t_cs);
}

int TerminalPhase::jets_for(term::ThrusterKind k) const {
  switch (k) {
    case term::ThrusterKind::rcs_2z: return cfg_.jets_2z;
    case term::ThrusterKind::rcs_4x: return cfg_.jets_4x;
    default: return 0;
  }
}

TerminalCycleOut TerminalPhase::cycle(Erasable& e, const TerminalCycleIn& in) {
  TerminalCycleOut out;
  if (!program_ || program_->ended()) return out;
  term::ProgramInput pi;
  pi.t_s = in.t_cs / 100.0;
  pi.r_lem_m = tv(in.r_lem_m);
  pi.v_lem_mps = tv(in.v_lem_mps);
  pi.r_cm_m = tv(in.r_cm_m);
  pi.v_cm_mps = tv(in.v_cm_mps);
  pi.dv_sensed_mps = tv(in.dv_mps);
  pi.body_x = tv(in.body_to_ref.col(0));
  pi.body_y = tv(in.body_to_ref.col(1));
  pi.body_z = tv(in.body_to_ref.col(2));
  const int periods_before = program_->thrust_periods();
  const term::ProgramOutput po = program_->cycle(pi);

  if (po.attitude_valid) {
    // The thruster's body axis along the commanded direction, body +Y along minus the LEM's orbit
    // normal as far as that allows (P12's and P20's convention), given to CALCGA as body +X and
    // the normal that makes its +Y come out as ours.
    const V3 d = ev(po.thrust_dir).normalized();
    const V3 a = ev(po.thruster_body_axis);
    const V3 n = in.r_lem_m.cross(in.v_lem_mps).normalized();
    if (std::fabs(a[0]) > 0.5) {
      out.body_x_ref = a[0] > 0 ? d : V3(-d);
      out.normal_ref = n;
    } else {
      const V3 z = a[2] < 0 ? V3(-d) : d;  // the thrust is along body -Z for the +Z axis jets
      const V3 y = -(n - z * n.dot(z)).normalized();
      out.body_x_ref = y.cross(z);
      out.normal_ref = -y;
    }
    out.point = true;
  }
  const bool thrusting = po.engine_on && !(po.cutoff && po.t_cutoff_s * 100.0 <= in.t_cs);
  if (thrusting && !firing_) {
    out.ignite = true;
    firing_ = true;
  }
  if (thrusting) {
    out.jets = jets_for(po.thruster);
    out.ascent_engine = po.thruster == term::ThrusterKind::ascent;
  }
  if (po.cutoff) {
    out.cutoff = true;
    out.t_cutoff_cs = po.t_cutoff_s * 100.0;
    firing_ = false;
  }

  int f = kStarted;
  if (po.mode == term::Mode::orienting) f |= kOrienting;
  if (po.mode == term::Mode::thrusting) f |= kThrusting;
  if (program_->ended()) {
    f |= kEnded;
    out.ended = true;
  }
  write_sp(e, *flag_, f);
  const int n = program_->thrust_periods();
  write_sp(e, *cnt_, n);
  if (n > 0) {
    const term::ThrustPeriod& p = program_->thrust_period(n - 1);
    if (n != periods_before) write_dp(e, *tig_, p.t_ignition_s * 100.0);
    write_dp(e, *tcut_, p.t_cutoff_s > 0 ? p.t_cutoff_s * 100.0 : -1.0);
    write_dp(e, *dv_, p.dv_sensed_mps / 100.0);
    write_sp(e, *kind_, static_cast<int>(p.thruster));
  }
  write_dp(e, *mass_, program_->mass_kg());
  return out;
}

}  // namespace lgc::programs
