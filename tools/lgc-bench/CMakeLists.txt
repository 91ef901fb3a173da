# The bench runner: a library (so tests can drive runs in-process) and the lgc-bench executable.
find_package(CLI11 REQUIRED)
if(NOT TARGET lgcb_truth)
  message(STATUS "lgc-bench: waiting for lgcb_truth")
  return()
endif()
add_library(lgcb_runner STATIC scenario.cpp ascent_report.cpp landing_report.cpp abort_report.cpp rendezvous_report.cpp terminal_report.cpp coast_approach.cpp midcourse_statistics.cpp logger.cpp lcm_log_writer.cpp sequencer.cpp crew.cpp summary.cpp touchdown_report.cpp emergency_launch_report.cpp run.cpp nodes.cpp bus_report.cpp montecarlo.cpp campaign_progress.cpp data_link.cpp voice_pad.cpp backup_abort_report.cpp retrieval_report.cpp)
target_include_directories(lgcb_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_runner PUBLIC lgcb::ground lgcb::truth lgcb::truth_component lgcb::bus lgcb::config lgcb::imu_bus lgcb::cdu_bus lgcb::radar_bus lgcb::lgc_node lgcb::backup_gn nlohmann_json::nlohmann_json PRIVATE lgcb_warnings)
target_compile_definitions(lgcb_runner PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Data built with the tree (the cratered track mesh, tools/terrain/CMakeLists.txt) is looked up
# in the build tree too; on scenario.cpp alone so the other sources keep their objects.
set_source_files_properties(scenario.cpp PROPERTIES COMPILE_DEFINITIONS LGCB_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_library(lgcb::runner ALIAS lgcb_runner)

add_executable(lgc-bench main.cpp)
target_link_libraries(lgc-bench PRIVATE lgcb_runner CLI11::CLI11 lgcb_warnings)
set_target_properties(lgc-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
