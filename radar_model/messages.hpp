#pragma once
// Thin converters between the radar models and their bus messages (lcmtypes/rr_*.lcm,
// lr_*.lcm, truth_state_t.lcm). No logic lives here.
#include "lgcb/lr_cmd_t.hpp"
#include "lgcb/lr_data_t.hpp"
#include "lgcb/rr_antenna_t.hpp"
#include "lgcb/rr_cmd_t.hpp"
#include "lgcb/rr_data_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "radar_model/landing_radar.hpp"
#include "radar_model/rendezvous_radar.hpp"

namespace radar {

VehicleState from_truth(const lgcb::truth_state_t& m);
// Time, position and velocity only (attitude identity, rates zero): what the RR uses of the
// transponder's vehicle, without from_truth's quaternion normalisation.
VehicleState from_truth_translation(const lgcb::truth_state_t& m);
RrCommand from_msg(const lgcb::rr_cmd_t& m);
lgcb::rr_cmd_t to_msg(const RrCommand& c, sim::time_ns t);
lgcb::rr_data_t to_msg(const RrReading& r);
lgcb::rr_antenna_t to_msg(const RrAntennaState& s);
LrCommand from_msg(const lgcb::lr_cmd_t& m);
lgcb::lr_cmd_t to_msg(const LrCommand& c, sim::time_ns t);
lgcb::lr_data_t to_msg(const LrReading& r);

}  // namespace radar
