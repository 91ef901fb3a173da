#pragma once
// Interpretive loads and stores of scaled DP quantities in erasable (VLOAD/STOVL/STORE, DLOAD),
// with their cycle cost, shared by the programs. lgc/fixed's cost table covers arithmetic only;
// a move costs the interpreter's dispatch plus a DCA/DXCH per DP word (an estimate).
//
// get<A>/put<A> are the same accesses for a program written over an arithmetic policy: the
// flight instance moves the words (and pays for it), the reference instance reads and writes the
// value in the variable's unit (no cost: it is not the LGC's work).
#include "lgc/erasable/registry.hpp"
#include "lgc/fixed/arith.hpp"
#include "lgc/fixed/costs.hpp"
#include "lgc/mct.hpp"

namespace lgc::programs {

namespace fx = lgc::fixed;

inline constexpr mct_t kDpMoveMct = fx::cost_basis::kDispatch + fx::cost_basis::kThree;
inline constexpr mct_t kVecMoveMct = fx::cost_basis::kDispatch + 3 * fx::cost_basis::kThree;

template <int B, class D>
fx::Q<B, D> ld(const Erasable& e, const ErasableVar& v, int i = 0) {
  mct::charge(kDpMoveMct);
  const DpWords w = e.get_dp(v.dp(i));
  return {fx::DP{fx::SP::from_bits(w.high), fx::SP::from_bits(w.low)}};
}
template <int B, class D>
void st(Erasable& e, const ErasableVar& v, fx::Q<B, D> q, int i = 0) {
  mct::charge(kDpMoveMct);
  e.set_dp(v.dp(i), DpWords{q.x.hi.bits, q.x.lo.bits});
}
template <int B, class D>
fx::Vec3<fx::Q<B, D>> ldv(const Erasable& e, const ErasableVar& v) {
  mct::charge(kVecMoveMct);
  fx::Vec3<fx::Q<B, D>> r;
  for (int i = 0; i < 3; ++i) {
    const DpWords w = e.get_dp(v.dp(i));
    r[i] = {fx::DP{fx::SP::from_bits(w.high), fx::SP::from_bits(w.low)}};
  }
  return r;
}
template <int B, class D>
void stv(Erasable& e, const ErasableVar& v, const fx::Vec3<fx::Q<B, D>>& q) {
  mct::charge(kVecMoveMct);
  for (int i = 0; i < 3; ++i) e.set_dp(v.dp(i), DpWords{q[i].x.hi.bits, q[i].x.lo.bits});
}

template <class A, int B, class D = fx::dim::None>
typename A::template Q<B, D> get(const Erasable& e, const ErasableVar& v, int i = 0) {
  if constexpr (A::kFlight) {
    return ld<B, D>(e, v, i);
  } else {
    return read_dp(e, v, i);
  }
}
template <class A, int B, class D = fx::dim::None>
typename A::template V<B, D> getv(const Erasable& e, const ErasableVar& v) {
  if constexpr (A::kFlight) {
    return ldv<B, D>(e, v);
  } else {
    return {{read_dp(e, v, 0), read_dp(e, v, 1), read_dp(e, v, 2)}};
  }
}
template <class A, int B, class D>
void put(Erasable& e, const ErasableVar& v, const fx::Q<B, D>& q, int i = 0) {
  st(e, v, q, i);
}
template <class A>
void put(Erasable& e, const ErasableVar& v, double q, int i = 0) {
  write_dp(e, v, q, i);
}
template <class A, int B, class D>
void putv(Erasable& e, const ErasableVar& v, const fx::Vec3<fx::Q<B, D>>& q) {
  stv(e, v, q);
}
template <class A>
void putv(Erasable& e, const ErasableVar& v, const fx::Vec3<double>& q) {
  for (int i = 0; i < 3; ++i) write_dp(e, v, q[i], i);
}

}  // namespace lgc::programs
