// Explicit instances of the midcourse correction logic (midcourse.hpp): the orchestration on the
// reference navigator, and the Lambert correction and band test in both arithmetic policies.
#include "lgc/rendezvous/midcourse.hpp"

namespace lgc::rendezvous {

template class ReferenceTrajectory<fx::RefArith>;
template class MidcourseLogic<fx::RefArith>;

template bool in_band<fx::RefArith>(const orbit::Pos<fx::RefArith>&, const orbit::Pos<fx::RefArith>&,
                                    fx::RefArith::Q<0, fx::dim::Rev>);
template bool in_band<fx::FlightArith>(const orbit::Pos<fx::FlightArith>&, const orbit::Pos<fx::FlightArith>&,
                                       fx::FlightArith::Q<0, fx::dim::Rev>);
template LambertCorrection<fx::RefArith> lambert_correction<fx::RefArith>(
    const orbit::Pos<fx::RefArith>&, const orbit::Vel<fx::RefArith>&, const orbit::Pos<fx::RefArith>&,
    orbit::Time<fx::RefArith>, orbit::Mu<fx::RefArith>, const orbit::Unit<fx::RefArith>&, bool,
    fx::RefArith::Q<0, fx::dim::Rev>);
template LambertCorrection<fx::FlightArith> lambert_correction<fx::FlightArith>(
    const orbit::Pos<fx::FlightArith>&, const orbit::Vel<fx::FlightArith>&, const orbit::Pos<fx::FlightArith>&,
    orbit::Time<fx::FlightArith>, orbit::Mu<fx::FlightArith>, const orbit::Unit<fx::FlightArith>&, bool,
    fx::FlightArith::Q<0, fx::dim::Rev>);

}  // namespace lgc::rendezvous
