# Tests of the kernel floor (sim/core/).
add_executable(test_sim_core test_config_enum.cpp)
target_link_libraries(test_sim_core PRIVATE lgcb::config GTest::gtest_main lgcb_warnings)
gtest_discover_tests(test_sim_core)
