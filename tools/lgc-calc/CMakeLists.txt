# lgc-calc: the LGC's calculators (JSON in, JSON out). Each subcommand is a cmd_<name>.cpp that
# registers itself with one LGC_CALC_COMMAND line; the glob picks new files up.
if(NOT TARGET lgcb_lgc_orbit OR NOT TARGET lgcb_truth)
  message(STATUS "lgc-calc: waiting for lgcb_lgc_orbit and lgcb_truth")
  return()
endif()
file(GLOB LGC_CALC_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(lgc-calc main.cpp json_input.cpp ${LGC_CALC_COMMANDS})
target_link_libraries(lgc-calc PRIVATE lgcb::lgc_orbit lgcb::truth nlohmann_json::nlohmann_json lgcb_warnings)
# cmd_aimpoint.cpp reads an aim point scenario through the ground layer (tools/ground).
target_link_libraries(lgc-calc PRIVATE lgcb::ground)
set_target_properties(lgc-calc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
