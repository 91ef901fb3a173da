#pragma once
// The midcourse correction's burn on the words (R-446 7.2.4.1: the correction is thrust along
// Delta-V-hat until the PIPAs have measured it): the +X jets' acceleration from the PIPA counts
// of a SERVICER period or of the whole burn, and the time still to burn as whole centiseconds.
// On the terminal phase's scales (terminal_scales.hpp): Delta-V at VN's B7 m/cs, the acceleration
// at a_T's B-9 m/cs^2 (below 19.5 m/s^2; the four +X jets give 0.2-0.7 m/s^2), times to go at
// B17 cs (below 1310 s), the time words at B28 cs. On P20's flight path
// (tests/lgc/compile/p20_terminal_flight_path.cpp).
#include <cstdint>

#include "lgc/orbit/detail.hpp"
#include "lgc/rendezvous/terminal_scales.hpp"
#include "lgc/rendezvous/terminal_word_ops.hpp"

namespace lgc::programs::p20 {

template <class A>
using BurnWords = lgc::rendezvous::terminal::Words<A>;

// The acceleration that gave `dv` (B7 m/cs) over `dt` (B17 cs).
template <class A>
typename BurnWords<A>::Accel burn_accel(typename BurnWords<A>::Speed dv, typename BurnWords<A>::Dt dt) {
  return lgc::orbit::detail::div<-9>(dv, dt);
}

// The time to burn `rest` (B7 m/cs) at `accel`, whole centiseconds (0 when nothing is left).
template <class A>
std::int64_t burn_cs(typename BurnWords<A>::Speed rest, typename BurnWords<A>::Accel accel) {
  if (!(rest > typename BurnWords<A>::Speed{})) return 0;
  const typename BurnWords<A>::Dt dt = lgc::orbit::detail::div<17>(rest, accel);  // B7 / B-9 -> B17 cs
  return lgc::rendezvous::terminal::centiseconds(lgc::fixed::rescale<28>(dt));
}

// A whole number of centiseconds (below 1310 s) as a B17 cs time to go: exact.
template <class A>
typename BurnWords<A>::Dt burn_dt(std::int64_t cs) {
  return lgc::fixed::rescale<17>(lgc::rendezvous::terminal::time_word<A>(cs));
}

}  // namespace lgc::programs::p20
