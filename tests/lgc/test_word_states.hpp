#pragma once
// A truth state (S6: m, m/s) on P20's navigation words (word_geometry.hpp: position B24 m,
// velocity B7 m/cs), for the word tests of the navigator and the SVC decision.
#include "lgc/rendezvous/word_geometry.hpp"
#include "test_rndz_case.hpp"

namespace word_states {

namespace wd = lgc::rendezvous::word;
using rndz_case::S6;

template <class A>
wd::Pos<A> pos(const S6& s) {
  return A::template v<24, lgc::fixed::dim::M>(s[0], s[1], s[2]);
}
template <class A>
wd::Vel<A> vel(const S6& s) {
  return A::template v<7, lgc::fixed::dim::MPerCs>(s[3] / 100, s[4] / 100, s[5] / 100);
}
// The flight words' values: the twin, the flight instance and the double functions then see the
// same numbers.
inline S6 rounded(const S6& s) {
  using F = lgc::fixed::FlightArith;
  const auto p = pos<F>(s);
  const auto v = vel<F>(s);
  return {p[0].to_double(), p[1].to_double(), p[2].to_double(), v[0].to_double() * 100, v[1].to_double() * 100,
          v[2].to_double() * 100};
}

}  // namespace word_states
