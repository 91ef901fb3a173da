# tools/ground: the ground and planning layer (docs/ARCHITECTURE.md), above the flight and sensor
# floor and the truth. What mission control and the prelaunch load compute: R-446 ascent cases,
# the scenario's load of the LGC's erasable, the aim point scenario; later the uplink. It may link
# anything below it; nothing in lgc/, imu_model/, cdu/, radar_model/ or sim/ may link it.
add_library(lgcb_ground STATIC
  ascent_case.cpp
  ascent_case_section.cpp
  descent_case.cpp
  descent_case_section.cpp
  abort_case.cpp
  scenario_load.cpp
  aimpoint_scenario.cpp)
target_include_directories(lgcb_ground PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_ground
  PUBLIC lgcb::truth lgcb::lgc_node lgcb::lgc_targeting lgcb::config Eigen3::Eigen
  PRIVATE lgcb_warnings)
add_library(lgcb::ground ALIAS lgcb_ground)
