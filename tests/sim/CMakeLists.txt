# Truth-simulation tests (sim/). Each test computes its truth independently: analytic Kepler,
# the rocket equation, radial free fall, R-446 figures.
add_executable(test_sim
  test_two_body.cpp
  test_propulsion.cpp
  test_descent_engine.cpp
  test_events.cpp
  test_config.cpp
  test_attitude.cpp
  test_state_dispersion.cpp
  test_touchdown.cpp
  test_serial_ops.cpp)
target_link_libraries(test_sim PRIVATE lgcb::truth lgcb::config GTest::gtest_main lgcb_warnings)
gtest_discover_tests(test_sim)

# Interposes malloc to count allocations: its own executable.
if(LGCB_NO_ALLOC_TESTS)
  add_executable(test_sim_no_alloc test_no_alloc.cpp)
  target_link_libraries(test_sim_no_alloc PRIVATE lgcb::truth GTest::gtest_main lgcb_warnings)
  gtest_discover_tests(test_sim_no_alloc)
endif()
add_subdirectory(core)

# The bus's framed (udpm) delivery and its fault counting, two buses in one process; the checked
# decode of every message read from bus bytes.
add_executable(test_bus_faults test_bus_faults.cpp test_checked_decode.cpp test_udpm_bundle.cpp)
target_link_libraries(test_bus_faults PRIVATE lgcb::bus GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_bus_faults PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_bus_faults)

# The LEM back-up G&N's geometry and cut-off (sim/backup_gn) and the truth's injection form.
add_executable(test_backup_gn test_backup_gn.cpp)
target_link_libraries(test_backup_gn PRIVATE lgcb::backup_gn lgcb::truth GTest::gtest_main lgcb_warnings)
gtest_discover_tests(test_backup_gn)

# memq's object delivery against LCM's own encoding and liblcm's memq; the channel-id cache.
add_executable(test_bus_objects test_bus_objects.cpp)
target_link_libraries(test_bus_objects PRIVATE lgcb::bus GTest::gtest_main lgcb_warnings)
gtest_discover_tests(test_bus_objects)
