// The terminal phase (R-446 7.2.4.2, 7.6) compiled once for each arithmetic policy: the flight
// instance P20 flies (lgc/programs/terminal_phase.cpp) and the reference instance, its twin and the
// acceptance harness's (terminal_program.hpp).
#include "lgc/rendezvous/terminal_program.hpp"

namespace lgc::rendezvous::terminal {

template AimPoint<lgc::fixed::FlightArith> terminal_aim_point<lgc::fixed::FlightArith>(
    const lo::Pos<lgc::fixed::FlightArith>&, const lo::Vel<lgc::fixed::FlightArith>&,
    const lo::Pos<lgc::fixed::FlightArith>&, const lo::Vel<lgc::fixed::FlightArith>&,
    Speed<lgc::fixed::FlightArith>, lo::Mu<lgc::fixed::FlightArith>);
template AimPoint<lgc::fixed::RefArith> terminal_aim_point<lgc::fixed::RefArith>(
    const lo::Pos<lgc::fixed::RefArith>&, const lo::Vel<lgc::fixed::RefArith>&, const lo::Pos<lgc::fixed::RefArith>&,
    const lo::Vel<lgc::fixed::RefArith>&, Speed<lgc::fixed::RefArith>, lo::Mu<lgc::fixed::RefArith>);

template class CriteriaOn<lgc::fixed::FlightArith>;
template class CriteriaOn<lgc::fixed::RefArith>;
template class TerminalBurnOn<lgc::fixed::FlightArith>;
template class TerminalBurnOn<lgc::fixed::RefArith>;
template class TerminalProgramOn<lgc::fixed::FlightArith>;
template class TerminalProgramOn<lgc::fixed::RefArith>;

}  // namespace lgc::rendezvous::terminal
