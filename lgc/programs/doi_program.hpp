#pragma once
// The descent-orbit injection (program `doi`, major mode 40 as the flown LGC's DPS thrusting
// program, from general knowledge): R-446 6.1 flies it with the ascent guidance, unthrottled. So
// this is P12 itself (ascent_program.cpp: the same source, the same erasable, the same restart
// group), given the pad load lem.lgc.doi and lit in flight on the descent engine (bus.ascent_stage
// false: channel 11's engine-on bit fires the DPS, at full thrust).
#include <memory>

#include "lgc/lgc_config.hpp"
#include "lgc/programs/ascent_program.hpp"

namespace lgc::programs {

// The E-guidance burn the DOI load describes (see doi_program.cpp for the retrograde plane).
AscentBurn doi_burn(const LgcConfig& cfg);

// The registry's start (program_table.cpp).
std::unique_ptr<Started> start_doi(StartContext& ctx);

}  // namespace lgc::programs
