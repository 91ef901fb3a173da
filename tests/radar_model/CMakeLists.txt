add_executable(test_radar_model
  test_rr_geometry.cpp
  test_rr_statistics.cpp
  test_rr_acquisition.cpp
  test_rr_faults.cpp
  test_radar_words.cpp
  test_radar_config.cpp
  test_bvh.cpp
  test_terrain_files.cpp
  test_landing_radar.cpp)
target_link_libraries(test_radar_model PRIVATE lgcb::radar lgcb::config GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_radar_model PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_radar_model DISCOVERY_TIMEOUT 60)

# The terrain generator's strip options and the coverage check (tools/terrain, terrain_coverage.hpp).
add_executable(test_terrain_gen test_terrain_gen.cpp)
target_link_libraries(test_terrain_gen PRIVATE lgcb::radar lgcb_terrain_gen GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_terrain_gen PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_terrain_gen DISCOVERY_TIMEOUT 60)

# Through the bus with the truth simulation (sim::TruthComponent lives in the runner library).
if(TARGET lgcb::runner)
  add_executable(test_radar_bus test_radar_bus.cpp)
  target_link_libraries(test_radar_bus PRIVATE lgcb::radar_bus lgcb::runner GTest::gtest_main lgcb_warnings)
  target_compile_definitions(test_radar_bus PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_radar_bus)
endif()

# Replaces global operator new: its own executable.
if(LGCB_NO_ALLOC_TESTS)
  add_executable(test_radar_no_alloc test_radar_no_alloc.cpp)
  target_link_libraries(test_radar_no_alloc PRIVATE lgcb::radar GTest::gtest_main lgcb_warnings)
  target_compile_definitions(test_radar_no_alloc PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_radar_no_alloc)
endif()
