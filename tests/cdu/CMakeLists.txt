add_executable(test_cdu test_cdu.cpp test_cdu_drive.cpp test_cdu_faults.cpp)
target_link_libraries(test_cdu PRIVATE lgcb::cdu lgcb::imu lgcb::config GTest::gtest_main lgcb_warnings)
target_include_directories(test_cdu PRIVATE ${PROJECT_SOURCE_DIR}/tests/imu_model)
gtest_discover_tests(test_cdu)

# Replaces global operator new: its own executable.
if(LGCB_NO_ALLOC_TESTS)
  add_executable(test_sensors_no_alloc test_no_alloc.cpp)
  target_link_libraries(test_sensors_no_alloc PRIVATE lgcb::cdu lgcb::imu GTest::gtest_main lgcb_warnings)
  gtest_discover_tests(test_sensors_no_alloc)
endif()

# Through the bus with the truth simulation (needs the runner library, which holds
# sim::TruthComponent).
if(TARGET lgcb::runner)
  add_executable(test_sensors_bus test_sensors_bus.cpp)
  target_link_libraries(test_sensors_bus PRIVATE lgcb::imu_bus lgcb::cdu_bus lgcb::runner GTest::gtest_main lgcb_warnings)
  gtest_discover_tests(test_sensors_bus)
endif()
