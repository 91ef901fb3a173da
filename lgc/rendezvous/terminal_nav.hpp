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

#include "lgc/fixed/arith.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/terminal_config.hpp"

namespace lgc::rendezvous::terminal {

// TerminalNavOn<A> tests the range on the words: the estimated range at RN's scale (B24 m) against
// the two ranges of the load on the same scale (25 nm and 5 nm fit: the scale holds 16,777 km).
// TerminalNav is its reference instance (the harness asks it with the range in metres).
template <class A>
class TerminalNavOn {
 public:
  using Range = typename A::template Q<24, lgc::fixed::dim::M>;

  explicit TerminalNavOn(const TerminalNavConfig& c)
      : c_(c),
        inflate_at_(A::template q<24, lgc::fixed::dim::M>(c.inflate_range_nm * kNmToM)),
        start_at_(A::template q<24, lgc::fixed::dim::M>(c.start_range_nm * kNmToM)) {}

  // Applies whichever change the range has reached. Returns true when the terminal phase (bias
  // freeze, range marks) starts at this call.
  // N: Navigator<A> (the harness) or P20's port to its WordNavigator: both have inflate and
  // freeze_biases (P20's applies its own factor words and ignores the configured doubles).
  template <class N>
  bool update(N& nav, Range range) {
    if (!inflated_ && range <= inflate_at_) {
      nav.inflate(c_.inflate_pos_factor, c_.inflate_vel_factor);
      inflated_ = true;
    }
    if (!terminal_ && range <= start_at_) {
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
  Range inflate_at_, start_at_;
  bool inflated_ = false, terminal_ = false;
};
using TerminalNav = TerminalNavOn<lgc::fixed::RefArith>;

}  // namespace lgc::rendezvous::terminal
