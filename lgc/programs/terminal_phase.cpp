// P20's terminal phase compiled once for each arithmetic policy (terminal_phase.hpp): the flight
// instance P20 flies, and the reference instance (lem.lgc.rendezvous.arithmetic: reference).
#include "lgc/programs/terminal_phase.hpp"

namespace lgc::programs {

template class TerminalPhase<fx::FlightArith>;
template class TerminalPhase<fx::RefArith>;

}  // namespace lgc::programs
