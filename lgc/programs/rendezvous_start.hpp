#pragma once
// P20's entry in the program registry (program_table.cpp), kept out of P20's own files
// (rendezvous_program.*): P20 built inside the SERVICER listed before it and started, its words
// on the downlink.
#include <memory>

#include "lgc/programs/program_registry.hpp"

namespace lgc::programs {

std::unique_ptr<Started> start_rendezvous(StartContext& ctx);

}  // namespace lgc::programs
