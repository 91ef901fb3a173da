# tests/lgc: one executable per test file, test_<prefix>_*.cpp linked to the library it tests.

# Adds one gtest executable per file matching test_<prefix>_*.cpp; a file named *exhaustive* is
# labelled slow.
function(lgcb_lgc_tests prefix)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_${prefix}_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} lgcb_warnings GTest::gtest_main)
    if(name MATCHES "exhaustive")
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
    else()
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
endfunction()

# ---- fixed point (lgcb::lgc_fixed) ----
lgcb_lgc_tests(fixed lgcb::lgc_fixed)

# A scale or unit mismatch must not compile; the positive twin proves the same command line
# compiles correct code, so the negative tests cannot pass for a wrong reason (a bad include path,
# a missing flag).
foreach(case match:pass scale_mismatch:fail unit_mismatch:fail)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 what)
  list(GET parts 1 expect)
  add_test(NAME fixed_compile_${what}
    COMMAND ${CMAKE_COMMAND}
      -DCXX=${CMAKE_CXX_COMPILER}
      -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile/fixed_${what}.cpp
      -DINC=${PROJECT_SOURCE_DIR}
      -DEXPECT=${expect}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/expect_compile.cmake)
endforeach()
# P20's flight path names no double (compile/p20_flight_path.cpp says how to add a header); the
# negative twin proves the poison bites.
add_test(NAME p20_flight_path_no_double
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile/p20_flight_path.cpp
    -DINC=${PROJECT_SOURCE_DIR} -DEXPECT=pass -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/expect_compile.cmake)
add_test(NAME p20_flight_path_poison_bites
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile/p20_flight_path_double.cpp
    -DINC=${PROJECT_SOURCE_DIR} -DEXPECT=fail "-DMATCH=attempt to use poisoned" -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/expect_compile.cmake)
# ---- end fixed point ----

# ---- Executive, Waitlist, erasable, counters (lgcb::lgc_exec) ----
lgcb_lgc_tests(exec lgcb::lgc_exec)
if(TARGET test_exec_bus_adapter)
  target_link_libraries(test_exec_bus_adapter PRIVATE lgcb::lgc_bus)
endif()
# ---- end Executive ----

# ---- powered ascent guidance (lgcb::lgc_guidance) ----
# (test_ascent_guidance also checks the ground's R-446 case geometry, tools/ground/ascent_case.hpp.)
lgcb_lgc_tests(ascent lgcb::lgc_guidance lgcb::ground)
# ---- end powered ascent guidance ----

# ---- landing guidance's law (lgcb::lgc_guidance, issue 14; the prototype's table) ----
lgcb_lgc_tests(landing lgcb::lgc_guidance)
# ---- end landing guidance ----

# ---- LGC node (lgcb::lgc_node): LgcComponent, SERVICER, downlink; the integration tests need
# the truth component (lgcb::runner) and the sensor bus components ----
if(TARGET lgcb::lgc_node AND TARGET lgcb::runner AND TARGET lgcb::imu_bus AND TARGET lgcb::cdu_bus)
    lgcb_lgc_tests(node lgcb::lgc_node lgcb::runner lgcb::imu_bus lgcb::cdu_bus)
endif()
# ---- end LGC node ----

# ---- PINBALL, the DSKY's verbs and nouns (lgcb::lgc_node; issue 17) ----
if(TARGET lgcb::lgc_node)
    lgcb_lgc_tests(pinball lgcb::lgc_node)
endif()

# ---- prelaunch aim point and launch window (lgcb::lgc_targeting, issue 5 item 3) ----
lgcb_lgc_tests(aimpoint lgcb::lgc_targeting)
# ---- end prelaunch aim point ----

# ---- conic routines, Kepler and Lambert (lgcb::lgc_orbit; issue 5 item 2) ----
lgcb_lgc_tests(orbit lgcb::lgc_orbit)
# The calculator test drives the lgc-calc executable.
if(TARGET test_orbit_calc)
  if(TARGET lgc-calc)
    target_compile_definitions(test_orbit_calc PRIVATE LGC_CALC_EXE="$<TARGET_FILE:lgc-calc>")
    target_link_libraries(test_orbit_calc PRIVATE nlohmann_json::nlohmann_json)
    add_dependencies(test_orbit_calc lgc-calc)
  else()
    set_target_properties(test_orbit_calc PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endif()
# ---- end conic routines ----

# ---- rendezvous navigation and SVC logic (lgcb::lgc_rendezvous; issue 6) ----
lgcb_lgc_tests(rndz lgcb::lgc_rendezvous)
# The word navigator's line of sight is checked against Eigen's gimbal matrix.
if(TARGET test_rndz_words)
  target_link_libraries(test_rndz_words PRIVATE Eigen3::Eigen)
endif()
# The terminal phase's flight path names no double (compile/p20_terminal_flight_path.cpp, issue 13);
# the check that the poison bites is p20's negative twin, or: add terminal_reference.hpp after it.
add_test(NAME p20_terminal_flight_path_no_double
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile/p20_terminal_flight_path.cpp
    -DINC=${PROJECT_SOURCE_DIR} -DEXPECT=pass -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/expect_compile.cmake)
# ---- end rendezvous navigation ----

# ---- R12, the landing radar's update in the LGC (lgcb::lgc_node; issue 14 item 4) ----
# The closed loop (test_lrnav_closed_loop) flies the truth, the IMU, the CDUs and the LR model with
# the LGC, as the node tests do.
if(TARGET lgcb::lgc_node AND TARGET lgcb::runner AND TARGET lgcb::imu_bus AND TARGET lgcb::cdu_bus AND TARGET lgcb::radar_bus)
  lgcb_lgc_tests(lrnav lgcb::lgc_node lgcb::runner lgcb::imu_bus lgcb::cdu_bus lgcb::radar_bus)
  target_compile_definitions(test_lrnav_closed_loop PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# ---- end R12 ----

# ---- lgc/programs: the program registry ----
add_subdirectory(programs)
