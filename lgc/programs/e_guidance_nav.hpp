#pragma once
// The E guidance's navigation input (EGuidance<A>::Nav) from SERVICER's words, for every program
// that flies the E guidance (P12, the DOI, P70/P71): the state RN, VN at PIPTIME, the cycle's
// length, and the PIPA counts the navigation just used (1 pulse = 1 cm/s = 1e-4 m/cs), turned from
// stable member to reference axes with REFSMMAT transposed. Not DELV: under a heavy load READACCS
// can have taken the next reading before the guidance runs (seen at a 47% RR CDU flood: the 1/a_T
// filter read a mismatched cycle and cut the engine off at 32 s).
#include <cstdint>

#include "lgc/erasable/layout.hpp"
#include "lgc/guidance/e_guidance.hpp"
#include "lgc/programs/erasable_access.hpp"

namespace lgc::programs {

struct EGuidanceNavVars {
  const ErasableVar *rn, *vn, *delvnav;
};

template <class A>
typename A::template M<1> read_refsmmat(const Erasable& e, const ErasableVar& refsmmat) {
  typename A::template M<1> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.a[i][j] = get<A, 1>(e, refsmmat, 3 * i + j);
  return m;
}

// `clock` is the guidance clock at `piptime`, `last_piptime` the previous cycle's PIPTIME,
// `refsmmat` read by the caller (read_refsmmat); the caller decides thrusting_whole_cycle.
template <class A>
typename guidance::EGuidance<A>::Nav read_e_guidance_nav(const Erasable& e, const EGuidanceNavVars& x,
                                                         typename A::template Q<19, fx::dim::Cs> clock,
                                                         typename A::template Q<28, fx::dim::Cs> piptime,
                                                         typename A::template Q<28, fx::dim::Cs> last_piptime,
                                                         const typename A::template M<1>& refsmmat) {
  namespace dim = fx::dim;
  typename guidance::EGuidance<A>::Nav nav;
  nav.t = clock;
  nav.r = getv<A, 24, dim::M>(e, *x.rn);
  nav.v = getv<A, 7, dim::MPerCs>(e, *x.vn);
  nav.dt = fx::rescale<17>(piptime - last_piptime);
  typename A::template V<1, dim::MPerCs> dv_sm;
  for (int i = 0; i < 3; ++i) {
    const std::int32_t n = sp_value(e.read(static_cast<addr::address_t>(x.delvnav->address + i)));
    if constexpr (A::kFlight) {
      dv_sm[i] = fx::rescale<1>(fx::Q<14>::from_lsb(static_cast<std::int64_t>(n) << 14) *
                                A::template q<-13, dim::MPerCs>(1e-4));
    } else {
      dv_sm[i] = n * 1e-4;
    }
  }
  nav.dv = fx::rescale<1>(fx::vxm(dv_sm, refsmmat));
  return nav;
}

}  // namespace lgc::programs
