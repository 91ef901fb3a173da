# Sim time is header-only and shared by every part (the LGC included: it is a clock, not truth).
add_library(lgcb_time INTERFACE)
target_include_directories(lgcb_time INTERFACE ${PROJECT_SOURCE_DIR})
add_library(lgcb::time ALIAS lgcb_time)

# Config structs loaded from YAML by a visitor (sim/config.hpp): header-only over yaml-cpp.
add_library(lgcb_config INTERFACE)
target_include_directories(lgcb_config INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_config INTERFACE yaml-cpp)
add_library(lgcb::config ALIAS lgcb_config)

# The bus facade over LCM (sim/bus.hpp): every component publishes and subscribes through it.
add_library(lgcb_bus STATIC bus.cpp lockstep.cpp)
target_include_directories(lgcb_bus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_bus PUBLIC lgcb::lcmtypes PRIVATE lgcb_warnings)
add_library(lgcb::bus ALIAS lgcb_bus)

# Truth simulation (owner: sim engineer): both vehicles on CVODE, lunar gravity and rotation,
# propulsion, staging, kinematic attitude, surface rest and impact. See docs/sim.md.
add_library(lgcb_sim
  moon.cpp
  sim_config.cpp
  rcs.cpp
  attitude.cpp
  initial_state.cpp
  cvode_integrator.cpp
  vehicle_truth.cpp
  truth_sim.cpp)
target_include_directories(lgcb_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_sim
  PUBLIC lgcb::time lgcb::lcmtypes Eigen3::Eigen SUNDIALS::cvode
  PRIVATE lgcb_warnings)
add_library(lgcb::sim ALIAS lgcb_sim)
# ---- speed: ARKODE ERK for thrusting flight (sim/erk_integrator.hpp, docs/sim.md) ----
target_sources(lgcb_sim PRIVATE erk_integrator.cpp)
target_link_libraries(lgcb_sim PUBLIC SUNDIALS::arkode)
# ---- end speed ----

# The truth on the bus (sim/truth_component.hpp): the frame master component over lgcb::sim.
add_library(lgcb_truth_component STATIC truth_component.cpp)
target_include_directories(lgcb_truth_component PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_truth_component PUBLIC lgcb::sim lgcb::bus PRIVATE lgcb_warnings)
add_library(lgcb::truth_component ALIAS lgcb_truth_component)
