# Truth simulation (docs/sim.md): both vehicles on CVODE, lunar gravity and rotation, propulsion,
# staging, kinematic attitude, surface rest and impact, effector errors. Only tools/ and tests/
# link it; a flight or sensor target that does fails the floor check (cmake/floors.cmake).
add_library(lgcb_truth
  moon.cpp
  sim_config.cpp
  rcs.cpp
  attitude.cpp
  initial_state.cpp
  serial_ops.cpp
  sundials_state.cpp
  cvode_integrator.cpp
  erk_integrator.cpp
  vehicle_truth.cpp
  vehicle_commands.cpp
  vehicle_attitude_steps.cpp
  vehicle_touchdown.cpp
  truth_sim.cpp)
target_include_directories(lgcb_truth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_truth
  PUBLIC lgcb::time lgcb::config lgcb::lcmtypes Eigen3::Eigen SUNDIALS::cvode SUNDIALS::arkode
  PRIVATE lgcb_warnings)
add_library(lgcb::truth ALIAS lgcb_truth)

# The truth on the bus (sim/truth/truth_component.hpp): the frame master component.
add_library(lgcb_truth_component STATIC truth_component.cpp)
target_include_directories(lgcb_truth_component PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_truth_component PUBLIC lgcb::truth lgcb::bus PRIVATE lgcb_warnings)
add_library(lgcb::truth_component ALIAS lgcb_truth_component)
