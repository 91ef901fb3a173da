#pragma once
// P20's terminal rendezvous phase in the emulated LGC (R-446 Vol. II 7.2.4.2, 7.6): from the
// start range (5 nm) to the docking range (500 ft at -5 +/- 1 fps), each 2 s guidance cycle in
// SERVICER's guidance step runs lgc::rendezvous::terminal::TerminalProgramOn<A> (the R-Rdot
// criterion, the aim point from T_GO = R / Rdot_d and Lambert, the engine choice of Fig. 7.45, the
// thrust period and its cutoff) on the LGC's own words: SERVICER's RN (B24 m) and VN (B7 m/cs), the
// CSM ephemeris from Kepler, the PIPA counts of the cycle (DELVNAV through REFSMMAT^T) and the
// attitude from the IMU CDUs through REFSMMAT. In flight (A = FlightArith) every operation is the
// flight arithmetic's and charges its own MCTs. This class turns the program's thrust axis and
// direction into CALCGA's inputs and its thruster into jets or the ascent engine; P20's terminal
// room drives the counters and channels (terminal_thrusting.hpp). The navigation changes of the
// phase (bias freeze, E inflation, range marks) are P20's navigation's (rendezvous_navigation.hpp)
// with terminal_nav.hpp.
//
// Erasable:
//   name     words  scale       what
//   TRMFLAG  SP     B14         1 started, 2 orienting, 4 thrusting, 8 ended (docking range)
//   TRMCNT   SP     B14         thrust periods started (a switched correction's second engine too)
//   TRMTCALL DP     B28 cs      the last thrust point: the PIPTIME its criterion was met (the
//                               orientation to its thrust direction runs from here to TRMTIG)
//   TRMTIG   DP     B28 cs      ignition of the last thrust period (when the thruster was turned on)
//   TRMTCUT  DP     B28 cs      its cutoff (-1 cs: none yet)
//   TRMDV    DP     B7 m/cs     its sensed velocity change (PIPAs), magnitude
//   TRMMASS  DP     B16 kg      the LGC's mass estimate (follows the sensed velocity, rocket equation)
//   TRMKIND  SP     B14         the thruster of the last period (1 rcs_2z, 2 rcs_4x, 3 ascent)
//   TRMTSTRT DP     B28 cs      start of the phase
//   TRMMCT   DP     B28 MCT     instrument: the MCTs the last guidance cycle of the phase counted
//                               (terminal_thrusting.hpp; not the LGC's work, like the TW* words)
// The program's records (each thrust period, each aim point) are kept in the object, not
// restart-protected, like the midcourse logic.
#include <cstdint>
#include <optional>

#include "lgc/erasable/registry.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/terminal_phase_config.hpp"
#include "lgc/rendezvous/terminal_program.hpp"
#include "lgc/rendezvous/terminal_word_ops.hpp"

namespace lgc::programs {

// The guidance cycle's inputs, from the LGC's words (reference axes).
template <class A>
struct TerminalCycleIn {
  using W = rendezvous::terminal::Words<A>;
  typename W::Time t{};                 // PIPTIME
  typename W::Pos r_lem{};              // SERVICER's RN
  typename W::Vel v_lem{};              // VN
  typename W::OrbitPos r_cm{};          // the CSM ephemeris at t (Kepler)
  typename W::Vel v_cm{};
  typename W::Vel dv{};                 // DELVNAV through REFSMMAT^T: the PIPA counts of the cycle
  typename A::template M<1> refsmmat{};
  typename A::template Q<0, fx::dim::Rev> cdu[3]{};  // CDUX, CDUY, CDUZ (outer, inner, middle)
};

// What P20 then does with the counters and channels.
template <class A>
struct TerminalCycleOut {
  bool point = false;  // CALCGA: body +X along body_x_ref, +Y along -(plane normal)
  typename A::template V<1> body_x_ref{}, normal_ref{};
  int jets = 0;                // RCS jets to fire from now on (channels 5, 6)
  bool ascent_engine = false;  // ascent engine on (channel 11)
  bool ignite = false;         // the thruster above starts now (at the step's completion) ...
  bool ignite_ahead = false;   // ... or at t_ignition, a later PIPTIME (a Waitlist task)
  typename rendezvous::terminal::Words<A>::Time t_ignition{};
  bool cutoff = false;         // everything off at t_cutoff (a Waitlist task)
  typename rendezvous::terminal::Words<A>::Time t_cutoff{};
  bool ended = false;          // the docking range was reached this cycle
  // What the program took and gave this cycle, and its mass before it (for the bench's double
  // twin, terminal_twin.hpp); ran is false when the phase had not started or had ended.
  bool ran = false;
  rendezvous::terminal::ProgramInputOn<A> program_in{};
  rendezvous::terminal::ProgramOutputOn<A> program_out{};
  typename rendezvous::terminal::Words<A>::Mass mass_before{};
};

// A body axis (index 0-2, sign +-1) in reference axes at the attitude the CDUs read:
// C_body_to_sm = Ry(inner) Rz(middle) Rx(outer) (imu_model/gimbal.hpp), three plane rotations,
// then REFSMMAT^T (VXM).
template <class A>
typename A::template V<1> body_axis_ref(int index, int sign, const typename A::template M<1>& refsmmat,
                                        const typename A::template Q<0, fx::dim::Rev> (&cdu)[3]) {
  using Q1 = typename A::template Q<1>;
  const auto rotate = [](Q1& a, Q1& b, typename A::template Q<0, fx::dim::Rev> angle) {
    const Q1 c = fx::cos(angle), s = fx::sin(angle);
    const Q1 a2 = fx::rescale<1>(c * a - s * b);
    const Q1 b2 = fx::rescale<1>(s * a + c * b);
    a = a2;
    b = b2;
  };
  typename A::template V<1> b{};
  b[index] = A::template q<1>(sign);
  rotate(b[1], b[2], cdu[0]);  // Rx, outer: (y, z)
  rotate(b[0], b[1], cdu[2]);  // Rz, middle: (x, y)
  rotate(b[2], b[0], cdu[1]);  // Ry, inner: (z, x)
  return fx::rescale<1>(fx::vxm(b, refsmmat));  // B2 -> B1
}

template <class A>
class TerminalPhase {
 public:
  static constexpr int kStarted = 1, kOrienting = 2, kThrusting = 4, kEnded = 8;
  using W = rendezvous::terminal::Words<A>;
  using Program = rendezvous::terminal::TerminalProgramOn<A>;

  // cfg.program.mu_m3ps2 is the LGC's mu (the caller sets it from P20's).
  TerminalPhase(const TerminalExecConfig& cfg, ErasableRegistry& reg);

  void begin(Erasable& e, typename W::Time t, typename W::Mass mass);
  TerminalCycleOut<A> cycle(Erasable& e, const TerminalCycleIn<A>& in);
  // The time P20 actually turned the thruster on (the guidance step runs after PIPTIME, later
  // when the computer is busy): TRMTIG.
  void note_ignition(Erasable& e, std::int64_t t_cs) { put<A>(e, *tig_, rendezvous::terminal::time_word<A>(t_cs)); }

  // The instrument word TRMMCT (uncharged: it measures the LGC, it is not its work).
  void note_cycle_mct(Erasable& e, std::int64_t mct) const { e.set_dp(mct_->dp(0), dp_raw(mct)); }

  bool started() const { return program_.has_value(); }
  // Orienting or thrusting (TRMFLAG): the program owns the attitude, P20's marks wait.
  bool holds_attitude(const Erasable& e) const {
    return started() && (static_cast<int>(read_sp(e, *flag_)) & (kOrienting | kThrusting)) != 0;
  }
  const Program* program() const { return program_ ? &*program_ : nullptr; }
  const TerminalExecConfig& config() const { return cfg_; }
  // The thruster's thrust axis in reference axes at the attitude the CDUs read.
  typename A::template V<1> thrust_axis_ref(rendezvous::terminal::ThrusterKind k, const TerminalCycleIn<A>& in) const;

 private:
  int jets_for(rendezvous::terminal::ThrusterKind k) const;

  TerminalExecConfig cfg_;
  const ErasableVar *flag_, *cnt_, *tcall_, *tig_, *tcut_, *dv_, *mass_, *kind_, *tstart_, *mct_;
  std::optional<Program> program_;
  bool firing_ = false, cut_set_ = false;
};

// ---- definitions (in the header, so that the flight-path compile test instantiates them) ----

template <class A>
TerminalPhase<A>::TerminalPhase(const TerminalExecConfig& cfg, ErasableRegistry& reg) : cfg_(cfg) {
  flag_ = &reg.allocate("TRMFLAG", 1, 14, "");
  cnt_ = &reg.allocate("TRMCNT", 1, 14, "");
  tcall_ = &reg.allocate("TRMTCALL", 2, 28, "cs");
  tig_ = &reg.allocate("TRMTIG", 2, 28, "cs");
  tcut_ = &reg.allocate("TRMTCUT", 2, 28, "cs");
  dv_ = &reg.allocate("TRMDV", 2, 7, "m/cs");
  mass_ = &reg.allocate("TRMMASS", 2, 16, "kg");
  kind_ = &reg.allocate("TRMKIND", 1, 14, "");
  tstart_ = &reg.allocate("TRMTSTRT", 2, 28, "cs");
  mct_ = &reg.allocate("TRMMCT", 2, 28, "MCT");
}

template <class A>
void TerminalPhase<A>::begin(Erasable& e, typename W::Time t, typename W::Mass mass) {
  program_.emplace(cfg_.program, mass);
  firing_ = false;
  write_sp(e, *flag_, kStarted);
  write_sp(e, *cnt_, 0);
  put<A>(e, *tcall_, rendezvous::terminal::time_word<A>(-1));
  put<A>(e, *tig_, rendezvous::terminal::time_word<A>(-1));
  put<A>(e, *tcut_, rendezvous::terminal::time_word<A>(-1));
  put<A>(e, *dv_, typename W::Speed{});
  put<A>(e, *mass_, mass);
  write_sp(e, *kind_, 0);
  put<A>(e, *tstart_, t);
}

template <class A>
int TerminalPhase<A>::jets_for(rendezvous::terminal::ThrusterKind k) const {
  switch (k) {
    case rendezvous::terminal::ThrusterKind::rcs_2z: return cfg_.jets_2z;
    case rendezvous::terminal::ThrusterKind::rcs_4x: return cfg_.jets_4x;
    default: return 0;
  }
}

// The thruster's thrust axis in reference axes at the attitude the CDUs read. Asked only while the
// program orients.
template <class A>
typename A::template V<1> TerminalPhase<A>::thrust_axis_ref(rendezvous::terminal::ThrusterKind k, const TerminalCycleIn<A>& in) const {
  return body_axis_ref<A>(rendezvous::terminal::body_axis_index(k), rendezvous::terminal::body_axis_sign(k), in.refsmmat, in.cdu);
}

template <class A>
TerminalCycleOut<A> TerminalPhase<A>::cycle(Erasable& e, const TerminalCycleIn<A>& in) {
  TerminalCycleOut<A> out;
  if (!program_ || program_->ended()) return out;
  rendezvous::terminal::ProgramInputOn<A> pi;
  pi.t = in.t;
  pi.r_lem = in.r_lem;
  pi.v_lem = in.v_lem;
  pi.r_cm = in.r_cm;
  pi.v_cm = in.v_cm;
  pi.dv_sensed = in.dv;
  const int periods_before = program_->thrust_periods();
  out.mass_before = program_->mass();
  const rendezvous::terminal::ProgramOutputOn<A> po =
      program_->cycle(pi, [&](rendezvous::terminal::ThrusterKind k) { return thrust_axis_ref(k, in); });
  out.ran = true;
  out.program_in = pi;
  out.program_out = po;

  if (po.attitude_valid) {
    // The thruster's body axis along the commanded direction, body +Y along minus the LEM's orbit
    // normal as far as that allows (P12's and P20's convention), given to CALCGA as body +X and
    // the normal that makes its +Y come out as ours.
    const typename A::template V<1> d = po.thrust_dir;
    const typename A::template V<1> n = fx::unit(fx::cross(in.r_lem, in.v_lem));
    if (rendezvous::terminal::body_axis_index(po.axis) == 0) {
      out.body_x_ref = d;
      out.normal_ref = n;
    } else {
      const typename A::template V<1> z = -d;  // the thrust is along body -Z for the +Z axis jets
      const typename A::template V<1> y = -fx::unit(n - fx::rescale<1>(z * fx::dot(n, z)));
      out.body_x_ref = fx::rescale<1>(fx::cross(y, z));
      out.normal_ref = -y;
    }
    out.point = true;
  }
  // A thruster fires from its ignition to its cutoff; the program repeats a cutoff it set ahead
  // (BurnConfig::cutoff_window_s) until it has passed, and P20 sets it once.
  const bool thrusting = po.engine_on && !(po.cutoff && po.t_cutoff <= in.t);
  if (po.ignite_ahead || (thrusting && !firing_)) {
    out.ignite = true;
    out.ignite_ahead = po.ignite_ahead;
    out.t_ignition = po.t_ignition;
    firing_ = true;
    cut_set_ = false;
  }
  if (thrusting || po.ignite_ahead) {
    out.jets = jets_for(po.thruster);
    out.ascent_engine = po.thruster == rendezvous::terminal::ThrusterKind::ascent;
  }
  if (po.cutoff && !cut_set_) {
    out.cutoff = true;
    out.t_cutoff = po.t_cutoff;
    cut_set_ = true;
  }
  if (!thrusting && !po.ignite_ahead) firing_ = false;

  int f = kStarted;
  if (po.mode == rendezvous::terminal::Mode::orienting) f |= kOrienting;
  if (po.mode == rendezvous::terminal::Mode::thrusting) f |= kThrusting;
  if (program_->ended()) {
    f |= kEnded;
    out.ended = true;
  }
  write_sp(e, *flag_, f);
  const int n = program_->thrust_periods();
  write_sp(e, *cnt_, n);
  if (n > 0) {
    const rendezvous::terminal::ThrustPeriodOn<A>& p = program_->thrust_period(n - 1);
    if (n != periods_before) put<A>(e, *tig_, p.t_ignition);
    put<A>(e, *tcall_, p.t_call);
    put<A>(e, *tcut_, p.cut ? p.t_cutoff : rendezvous::terminal::time_word<A>(-1));
    put<A>(e, *dv_, p.dv_sensed);
    write_sp(e, *kind_, static_cast<int>(p.thruster));
  }
  put<A>(e, *mass_, program_->mass());
  return out;
}

extern template class TerminalPhase<fx::FlightArith>;
extern template class TerminalPhase<fx::RefArith>;

}  // namespace lgc::programs
