# Tests of lgc/programs/ that are not one program's (the program registry).
add_executable(test_program_registry test_program_registry.cpp)
target_link_libraries(test_program_registry PRIVATE lgcb::lgc_node lgcb_warnings GTest::gtest_main)
gtest_discover_tests(test_program_registry DISCOVERY_TIMEOUT 60)
