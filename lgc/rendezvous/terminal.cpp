// The terminal-phase aim point (R-446 Figs. 7.14, 7.15) in both arithmetic policies: the flight
// instance on the LGC's scaled double precision, the reference on double (terminal_aimpoint.hpp).
// The rest of the terminal phase (criteria, engine choice, thrust guidance, the program) is
// header-only double precision; docs/lgc-rendezvous.md, "Terminal phase", says why.
#include "lgc/rendezvous/terminal_aimpoint.hpp"

namespace lgc::rendezvous::terminal {

template AimPoint<lgc::fixed::FlightArith> terminal_aim_point<lgc::fixed::FlightArith>(
    const lo::Pos<lgc::fixed::FlightArith>&, const lo::Vel<lgc::fixed::FlightArith>&,
    const lo::Pos<lgc::fixed::FlightArith>&, const lo::Vel<lgc::fixed::FlightArith>&,
    Speed<lgc::fixed::FlightArith>, lo::Mu<lgc::fixed::FlightArith>);
template AimPoint<lgc::fixed::RefArith> terminal_aim_point<lgc::fixed::RefArith>(
    const lo::Pos<lgc::fixed::RefArith>&, const lo::Vel<lgc::fixed::RefArith>&, const lo::Pos<lgc::fixed::RefArith>&,
    const lo::Vel<lgc::fixed::RefArith>&, Speed<lgc::fixed::RefArith>, lo::Mu<lgc::fixed::RefArith>);

}  // namespace lgc::rendezvous::terminal
