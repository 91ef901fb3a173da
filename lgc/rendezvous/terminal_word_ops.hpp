#pragma once
// The terminal phase's time words as whole centiseconds, for both instances: a B28 cs word's LSB
// is 1 cs, so the flight instance reads and builds it from its LSBs; the reference instance
// rounds its value. (A dependency of the flight path, like lgc/fixed: the double overloads live
// here, where the flight instance, whose operands are Q words, cannot select them.)
#include <cmath>
#include <cstdint>

#include "lgc/fixed/scaled.hpp"

namespace lgc::rendezvous::terminal {

inline std::int64_t centiseconds(lgc::fixed::Q<28, lgc::fixed::dim::Cs> t) { return t.lsbs(); }
inline std::int64_t centiseconds(double t) { return std::llround(t); }

template <class A>
auto time_word(std::int64_t cs) {
  if constexpr (A::kFlight) {
    return lgc::fixed::Q<28, lgc::fixed::dim::Cs>::from_lsb(cs);
  } else {
    return static_cast<double>(cs);
  }
}

}  // namespace lgc::rendezvous::terminal
