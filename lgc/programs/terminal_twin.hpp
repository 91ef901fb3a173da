#pragma once
// The terminal phase's double twin over the chain (lem.lgc.rendezvous.twin; issue 13): each
// guidance cycle, the same TerminalProgramOn template on RefArith takes the values of the words
// the flight program took (SERVICER's state, the CSM ephemeris, DELVNAV) and, as its attitude,
// the flight's thrust axes from the CDUs. The two programs' decisions are compared cycle for
// cycle (mode, engine on, cutoff) and each cutoff against its allowance: the flight aim point's
// Delta-V-hat error, 0.015 m/s (RndzTermAimPoint.FlightAgreesWithReference), over the thruster's
// a_T, plus the 1 cs of the B28 cs time word. The harness's FlightTwin does the same open loop
// (tests/acceptance/test_rndz_term_support.hpp); this one rides the chain closed loop, behind the
// flight program that flies.
//
// A decision at a threshold can fall a cycle apart when the twin stands within the words'
// allowance of it (the harness's list): a schedule or docking range within 0.5 m, the ignition
// attitude within 0.02 deg of its limit, T_go within 0.05 s of the cutoff window. Those count as
// straddles, the others as mismatches; after a straddle other than the cutoff window's the two
// programs fly different thrust periods and the comparison stops.
//
// Instrument words (bench instruments in double, not the LGC's work: no cycles charged):
//   TWTCYC   SP  B14        cycles compared
//   TWTMIS   SP  B14        cycles whose decisions differed (not at a threshold); TWTMIST the first, B28 cs
//   TWTSTR   SP  B14        decisions a cycle apart at a threshold
//   TWTSTOP  DP  B28 cs     where the comparison stopped (-1: it did not)
//   TWTCUT   DP  B14 cs     worst |cutoff flight - twin|
//   TWTCUTA  DP  B7         worst |cutoff flight - twin| over its allowance
#include <algorithm>
#include <cmath>
#include <optional>

#include "lgc/erasable/registry.hpp"
#include "lgc/mct.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/terminal_phase.hpp"
#include "lgc/rendezvous/terminal_reference.hpp"

namespace lgc::programs {

template <class A>
class TerminalTwin {
 public:
  using Ref = lgc::fixed::RefArith;
  using Program = rendezvous::terminal::TerminalProgramOn<Ref>;

  TerminalTwin(const TerminalExecConfig& cfg, ErasableRegistry& reg)
      : cfg_(cfg), cyc_(reg.allocate("TWTCYC", 1, 14, "")), mis_(reg.allocate("TWTMIS", 1, 14, "")),
        mist_(reg.allocate("TWTMIST", 2, 28, "cs")), str_(reg.allocate("TWTSTR", 1, 14, "")),
        stop_(reg.allocate("TWTSTOP", 2, 28, "cs")), cut_(reg.allocate("TWTCUT", 2, 14, "cs")),
        cuta_(reg.allocate("TWTCUTA", 2, 7, "")) {}

  // The phase's start, with the flight's mass word.
  void begin(Erasable& e, double mass_kg) {
    prog_.emplace(cfg_.program, mass_kg);
    stopped_ = false;
    write_sp(e, cyc_, 0);
    write_sp(e, mis_, 0);
    write_sp(e, str_, 0);
    write_dp(e, mist_, -1.0);
    write_dp(e, stop_, -1.0);
    write_dp(e, cut_, 0.0);
    write_dp(e, cuta_, 0.0);
  }

  // One guidance cycle: the flight program's input and output, its mass before the cycle, and
  // its thrust axis for a thruster (the CDUs through REFSMMAT, on the words).
  template <class AxisOf>
  void cycle(Erasable& e, const rendezvous::terminal::ProgramInputOn<A>& fi,
             const rendezvous::terminal::ProgramOutputOn<A>& fo, double mass_before_kg, AxisOf&& flight_axis) {
    namespace term = rendezvous::terminal;
    if (!prog_ || stopped_ || prog_->ended()) return;
    // An instrument: the flight axes it asks for are computed on the words but charge nothing.
    struct Uncharged {
      CycleMeter* saved = mct::current;
      Uncharged() { mct::current = nullptr; }
      ~Uncharged() { mct::current = saved; }
    } uncharged;
    term::ProgramInputOn<Ref> in;
    in.t = A::value(fi.t);
    in.r_lem = ref(fi.r_lem);
    in.v_lem = ref(fi.v_lem);
    in.r_cm = ref(fi.r_cm);
    in.v_cm = ref(fi.v_cm);
    in.dv_sensed = ref(fi.dv_sensed);
    const term::ProgramOutputOn<Ref> out = prog_->cycle(in, [&](term::ThrusterKind k) { return ref(flight_axis(k)); });
    write_sp(e, cyc_, read_sp(e, cyc_) + 1);
    const double t_cs = in.t;
    const double fo_cut_cs = A::value(fo.t_cutoff);
    const bool differ = fo.mode != out.mode || fo.engine_on != out.engine_on || fo.cutoff != out.cutoff;
    if (differ) {
      // The twin's margins to its thresholds at this cycle (the harness's).
      const term::V3 los{in.r_cm[0] - in.r_lem[0], in.r_cm[1] - in.r_lem[1], in.r_cm[2] - in.r_lem[2]};
      const term::V3 vrel{in.v_cm[0] - in.v_lem[0], in.v_cm[1] - in.v_lem[1], in.v_cm[2] - in.v_lem[2]};
      const double range_m = lgc::fixed::abval(los);
      const double rdot_mpcs = lgc::fixed::dot(los, vrel) / range_m;
      const double cycle_cs = cfg_.program.burn.cycle_s * 100.0;
      const double range_ahead_m = range_m + (cfg_.program.burn.thrust_point_ahead ? rdot_mpcs * cycle_cs : 0.0);
      double range_margin_m = std::fabs(range_m - cfg_.program.criteria.dock_range_ft * term::kFtToM);
      for (double r_nm : cfg_.program.criteria.schedule_range_nm)
        range_margin_m = std::min(range_margin_m, std::fabs(range_ahead_m - r_nm * term::kNmToM));
      double ignition_margin_deg = 1e9;
      if (out.attitude_valid && out.thruster != term::ThrusterKind::none) {
        const auto a = ref(flight_axis(out.thruster));
        const double c = std::clamp(lgc::fixed::dot(a, out.thrust_dir), -1.0, 1.0);
        ignition_margin_deg = std::fabs(std::acos(c) * 180.0 / M_PI - cfg_.program.burn.ignition_attitude_deg);
      }
      const auto window_margin_s = [&](bool cut, double t_cut_cs) {
        return cut ? std::fabs((t_cut_cs - t_cs) * 0.01 - cfg_.program.burn.cutoff_window_s) : 1e9;
      };
      const bool cut_only = fo.mode == out.mode && fo.engine_on == out.engine_on;
      const bool benign_cut = cut_only && std::min(window_margin_s(out.cutoff, out.t_cutoff), window_margin_s(fo.cutoff, fo_cut_cs)) < 0.05;
      if (benign_cut || range_margin_m < 0.5 || ignition_margin_deg < 0.02) {
        write_sp(e, str_, read_sp(e, str_) + 1);
        if (!benign_cut) {
          stopped_ = true;
          write_dp(e, stop_, t_cs);
        }
      } else {
        if (read_sp(e, mis_) == 0) write_dp(e, mist_, t_cs);
        write_sp(e, mis_, read_sp(e, mis_) + 1);
      }
    }
    if (fo.cutoff && out.cutoff) {
      const term::ThrusterSpec th = term::thruster_spec(out.thruster, cfg_.program.engines);
      const double allow_cs = (0.015 / (th.thrust_n / mass_before_kg) + 0.01) * 100.0;
      const double d_cs = std::fabs(fo_cut_cs - out.t_cutoff);
      if (d_cs > read_dp(e, cut_)) write_dp(e, cut_, d_cs);
      if (d_cs / allow_cs > read_dp(e, cuta_)) write_dp(e, cuta_, std::min(d_cs / allow_cs, 127.0));
    }
  }

 private:
  template <class T>
  static lgc::fixed::Vec3<double> ref(const lgc::fixed::Vec3<T>& v) {
    return {{A::value(v[0]), A::value(v[1]), A::value(v[2])}};
  }

  TerminalExecConfig cfg_;
  const ErasableVar &cyc_, &mis_, &mist_, &str_, &stop_, &cut_, &cuta_;
  std::optional<Program> prog_;
  bool stopped_ = false;
};

}  // namespace lgc::programs
