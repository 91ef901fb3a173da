// P20's terminal phase names no double on its flight path (issue 13): every header after the
// poison below is compiled with the identifiers that would reach double arithmetic poisoned (the
// list of p20nav's tests/lgc/compile/p20_flight_path.cpp, and the libm exponentials), and its
// templates are instantiated on FlightArith. The dependencies before the poison (lgc/fixed,
// lgc/orbit, the configuration structs, terminal_word_ops.hpp, the erasable accessors) hold the
// reference instance's double overloads and the pad-load conversions, which the flight
// instance, whose operands are Q words, cannot select. The SI facade (terminal_reference.hpp) is
// not on the flight path.

// ---- dependencies (may name double) ----
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "lgc/erasable/registry.hpp"
#include "lgc/fixed/arith.hpp"
#include "lgc/orbit/orbit.hpp"
#include "lgc/guidance/scaled_ops.hpp"
#include "lgc/programs/cdu_angles.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/programs/terminal_phase_config.hpp"
#include "lgc/rendezvous/terminal_config.hpp"
#include "lgc/rendezvous/nav_types.hpp"
#include "lgc/rendezvous/terminal_word_ops.hpp"
#include "lgc/rendezvous/word_ops.hpp"
#include "sim/core/units.hpp"
// The navigation's Average-G step (the thrust point found a cycle ahead) is on P20's flight path
// and checked by p20_flight_path_no_double; its exponent fields are named exp, which this list
// poisons for libm's exp.
#include "lgc/rendezvous/scaled_filter.hpp"
#include "lgc/rendezvous/word_extrapolation.hpp"
#include "lgc/rendezvous/word_geometry.hpp"

#pragma GCC poison double float to_double value frexp ldexp hypot atan2 asin acos fabs pow2 Eigen exp log expm1 log1p

// ---- the terminal phase's flight path ----
#include "lgc/rendezvous/terminal_scales.hpp"
#include "lgc/rendezvous/terminal_series.hpp"
#include "lgc/rendezvous/terminal_aimpoint.hpp"
#include "lgc/rendezvous/terminal_criteria.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"
#include "lgc/rendezvous/terminal_burn.hpp"
#include "lgc/rendezvous/terminal_program.hpp"
#include "lgc/programs/terminal_phase.hpp"
// The midcourse correction's burn (its acceleration and cutoff time; the program's glue around
// it, with the bench's double twins, is midcourse_correction.hpp).
#include "lgc/programs/midcourse_burn.hpp"
// The mark cycle's pointing (the LEM's attitude and the RR's designation).
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/mark_pointing.hpp"

namespace trm = ::lgc::rendezvous::terminal;
using F = lgc::fixed::FlightArith;

template class trm::CriteriaOn<F>;
template class trm::TerminalBurnOn<F>;
template class trm::TerminalProgramOn<F>;
template class lgc::programs::TerminalPhase<F>;
template trm::AimPoint<F> trm::terminal_aim_point_at<F>(const lgc::orbit::Pos<F>&, const lgc::orbit::Vel<F>&,
                                                      const lgc::orbit::Pos<F>&, const lgc::orbit::Vel<F>&,
                                                      F::Q<16, lgc::fixed::dim::M>, F::Q<1, lgc::fixed::dim::MPerCs>,
                                                      lgc::orbit::Mu<F>);
template trm::EnginePlanOn<F> trm::choose_engines_on<F>(trm::Words<F>::Rate, trm::Words<F>::Speed, trm::Words<F>::Mass,
                                                      trm::Words<F>::Mass, trm::Words<F>::Rate, trm::Words<F>::Ve,
                                                      const trm::EngineChoiceConfig&);

template trm::Words<F>::Accel lgc::programs::p20::burn_accel<F>(trm::Words<F>::Speed, trm::Words<F>::Dt);
template std::int64_t lgc::programs::p20::burn_cs<F>(trm::Words<F>::Speed, trm::Words<F>::Accel);
template trm::Words<F>::Dt lgc::programs::p20::burn_dt<F>(std::int64_t);
template lgc::programs::MarkPointing lgc::programs::mark_pointing<F>(const trm::Words<F>::Pos&, const trm::Words<F>::Vel&,
                                                                   const trm::Words<F>::Pos&, const F::M<1>&, bool,
                                                                   const F::Q<0, lgc::fixed::dim::Rev> (&)[3]);
int main() { return 0; }
