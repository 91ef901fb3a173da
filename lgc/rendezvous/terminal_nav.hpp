#pragma once
// The navigation changes of the terminal phase (R-446 7.2.4.2): "The navigation scheme used during
// the midcourse phase continues right into the terminal rendezvous phase", with
//   - the bias estimates fixed at their present values (Fig. 7.14 item 2),
//   - range marks replacing range-rate marks ("relative range is changing rapidly and
//     measurements of this parameter improve the estimate of position and velocity"),
//   - E_LEM inflated, position x100, velocity x9, cross terms x30, "at the start of the terminal
//     phase (or possibly earlier when the range = 25 nm)".
// The caller (P20) asks `update` with the estimated range before each mark cycle and takes the
// mark types from `marks`.
#include <array>

#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/terminal_config.hpp"

namespace lgc::rendezvous::terminal {

class TerminalNav {
 public:
  explicit TerminalNav(const TerminalNavConfig& c) : c_(c) {}

  // Applies whichever change the range has reached. Returns true when the terminal phase (bias
  // freeze, range marks) starts at this call.
  // N: Navigator<A> (the harness) or ScaledNavigator<A> (P20 in the LGC): both have inflate and
  // freeze_biases.
  template <class N>
  bool update(N& nav, double range_m) {
    if (!inflated_ && range_m <= c_.inflate_range_nm * kNmToM) {
      nav.inflate(c_.inflate_pos_factor, c_.inflate_vel_factor);
      inflated_ = true;
    }
    if (!terminal_ && range_m <= c_.start_range_nm * kNmToM) {
      nav.freeze_biases();
      terminal_ = true;
      return true;
    }
    return false;
  }

  bool terminal() const { return terminal_; }
  bool inflated() const { return inflated_; }
  // The marks of one cycle: range rate (midcourse) or range (terminal), and the two angles
  // (7.2.2, 7.2.4.2). The range-rate bias is slot 0 (Fig. 7.8); range has none.
  std::array<Meas, 3> marks() const {
    return {terminal_ ? Meas::Range : Meas::RangeRate, Meas::Beta, Meas::Theta};
  }
  static int bias_slot(Meas m) {
    switch (m) {
      case Meas::RangeRate: return 0;
      case Meas::Beta: return 1;
      case Meas::Theta: return 2;
      default: return -1;
    }
  }

 private:
  TerminalNavConfig c_;
  bool inflated_ = false, terminal_ = false;
};

}  // namespace lgc::rendezvous::terminal
