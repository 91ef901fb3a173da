// P20's flight path names no double (issue 13): every header listed after the poison below is
// compiled with the identifiers that would reach double arithmetic poisoned, and its templates
// are instantiated on FlightArith. A `double`, a `float`, `to_double`, `value` (A::value: the
// policy's conversion to double), the libm names or Eigen anywhere in those headers fails this
// test (tests/lgc/CMakeLists.txt, p20_flight_path). The reference instance's double overloads
// live in headers included before the poison (lgc/fixed, word_ops.hpp), which the flight
// instance cannot select: its operands are Q words.
//
// To add a flight-path header (the terminal phase's, for example): include its non-flight
// dependencies in the first block, the header itself in the second, and instantiate its
// templates on F at the end.

// ---- dependencies (may name double: the reference instance's overloads) ----
#include <cstdint>

#include "lgc/fixed/arith.hpp"
#include "lgc/guidance/scaled_ops.hpp"
#include "lgc/orbit/units.hpp"
#include "lgc/rendezvous/nav_types.hpp"
#include "lgc/rendezvous/word_ops.hpp"

#pragma GCC poison double float to_double value frexp ldexp hypot atan2 asin acos fabs pow2 Eigen

// ---- P20's flight path ----
#include "lgc/rendezvous/scaled_filter.hpp"
#include "lgc/rendezvous/word_extrapolation.hpp"
#include "lgc/rendezvous/word_geometry.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
// The SVC decision on the words (issue 13 step 2).
#include "lgc/rendezvous/word_cstar.hpp"
#include "lgc/rendezvous/word_svc.hpp"
#include "lgc/rendezvous/word_xmatrix.hpp"

namespace wd = lgc::rendezvous::word;
using F = lgc::fixed::FlightArith;

template class wd::WordNavigator<F>;
template wd::Frame<F> wd::mark_frame<F>(const wd::Pos<F>&, const wd::Pos<F>&, const wd::Vel<F>&);
template wd::Unit<F> wd::measured_los<F>(const std::int32_t (&)[5], const F::M<1>&);
template wd::Angles<F> wd::angles<F>(const wd::Unit<F>&, const wd::Frame<F>&);

template wd::PhiColumns<F> wd::phi_columns<F>(const wd::Pos<F>&, const wd::Vel<F>&, std::int32_t, wd::Mu<F>);
template wd::CStar<F> wd::c_star_from_columns<F>(const wd::PhiColumns<F>&);
template wd::CStar<F> wd::c_star<F>(const wd::Pos<F>&, const wd::Vel<F>&, std::int32_t, wd::Mu<F>);
template wd::CStarRows<F> wd::c_star_rows<F>(const wd::PhiColumns<F>&, std::int32_t);
template void wd::advance<F>(wd::CStarRows<F>&, const wd::Pos<F>&, const wd::Vel<F>&, std::int32_t, wd::Mu<F>);
template wd::PhiColumns<F> wd::columns<F>(const wd::CStarRows<F>&);
template bool wd::reseed<F>(wd::CStarRows<F>&, bool&, std::int32_t, const wd::Pos<F>&, const wd::Vel<F>&, wd::Mu<F>);
template wd::XMat<F> wd::x_from_w<F>(const lgc::rendezvous::WsMat<F>&, const wd::Scales&);
template void wd::extrapolate_x<F>(wd::XMat<F>&, const wd::Pos<F>&, const wd::Vel<F>&, std::int32_t, wd::Mu<F>);
template void wd::extrapolate_x_over<F>(wd::XMat<F>&, wd::Pos<F>&, wd::Vel<F>&, std::int32_t, wd::Mu<F>);
template void wd::update_x_after_correction<F>(wd::XMat<F>&, const lgc::rendezvous::WsMat<F>&, const wd::Scales&,
                                               const wd::CStar<F>&);
template wd::SvcWords<F> wd::svc_decide<F>(const wd::CStar<F>&, const lgc::rendezvous::WsMat<F>&, const wd::Scales&,
                                           const wd::XMat<F>&, F::Q<0>);

int main() { return 0; }
