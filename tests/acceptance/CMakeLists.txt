# tests/acceptance: reproductions of R-446 results. One glob block per prefix, so each part adds
# its own without touching the others'.

# ---- the R-446 registry (disagreements.yaml; docs/disagreements.md): every acceptance test links
# it (the loop at the end of this file), so any check can go through r446::check ----
add_library(lgcb_r446_registry STATIC r446_registry.cpp)
target_include_directories(lgcb_r446_registry PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(lgcb_r446_registry PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lgcb_r446_registry PUBLIC GTest::gtest yaml-cpp PRIVATE lgcb_warnings)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/disagreements.yaml)
# ---- end the R-446 registry ----

# ---- powered ascent (R-446 6.2-6.4; lgcb::lgc_guidance on lgcb::truth, cases from lgcb::ground) ----
file(GLOB LGCB_ACCEPT_ASCENT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_ascent_*.cpp)
foreach(src ${LGCB_ACCEPT_ASCENT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::lgc_guidance lgcb::ground lgcb::truth lgcb_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
if(TARGET test_ascent_scenarios)
  target_link_libraries(test_ascent_scenarios PRIVATE lgcb::runner)
  target_compile_definitions(test_ascent_scenarios PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# ---- end powered ascent ----

# ---- prelaunch aim point and launch window (R-446 5.4, Figs. 5.7/5.8; lgcb::lgc_targeting) ----
file(GLOB LGCB_ACCEPT_AIMPOINT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_aimpoint_*.cpp)
foreach(src ${LGCB_ACCEPT_AIMPOINT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::ground lgcb_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# ---- end prelaunch aim point ----

# ---- abort aim point during the descent coast (R-446 8.2, Fig. 8.2; lgcb::lgc_targeting, the case
# from lgcb::ground) ----
file(GLOB LGCB_ACCEPT_ABORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_abort_*.cpp)
foreach(src ${LGCB_ACCEPT_ABORT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::ground lgcb_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# test_abort_fig8_2 also drives `lgc-calc abortaim` end to end.
if(TARGET test_abort_fig8_2 AND TARGET lgc-calc)
  target_compile_definitions(test_abort_fig8_2 PRIVATE LGC_CALC_EXE="$<TARGET_FILE:lgc-calc>")
  target_link_libraries(test_abort_fig8_2 PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_abort_fig8_2 lgc-calc)
endif()
# ---- end abort aim point ----

# ---- back-up G&N aborts from the landing, the first correction from the CSM (R-446 9.2.3.1,
# Figs. 9.3/9.4; lgcb::lgc_targeting's abort aim point in its double instance) ----
file(GLOB LGCB_ACCEPT_BACKUP_ABORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_backup_abort_*.cpp)
foreach(src ${LGCB_ACCEPT_BACKUP_ABORT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::ground lgcb_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# The same rows flown in the loop (the CMC, the voice pad, the back-up G&N on lgcb::runner).
if(TARGET test_backup_abort_fig9_3_loop)
  target_link_libraries(test_backup_abort_fig9_3_loop PRIVATE lgcb::runner)
  target_compile_definitions(test_backup_abort_fig9_3_loop PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# ---- end back-up G&N aborts ----

# ---- powered ascent flown by the LGC on the bench (P12 on lgcb::runner) ----
file(GLOB LGCB_ACCEPT_LGC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_lgc_*.cpp)
foreach(src ${LGCB_ACCEPT_LGC_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::runner lgcb::lgc_guidance lgcb::ground lgcb::truth lgcb_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name MATCHES "montecarlo|error_volumes")
    # One label: gtest_discover_tests splits a list value into separate properties (CMake issue
    # 17812), so "acceptance;slow" never gave these a `slow` label (the TIMEOUT says they are).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance TIMEOUT 900)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
  endif()
endforeach()
# ---- end powered ascent flown by the LGC ----

# ---- terminal rendezvous (R-446 7.2.4.2, 7.6, Figs. 7.43-7.46; lgcb::lgc_rendezvous on lgcb::truth) ----
file(GLOB LGCB_ACCEPT_RNDZ_TERM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_rndz_term_*.cpp)
foreach(src ${LGCB_ACCEPT_RNDZ_TERM_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::lgc_rendezvous lgcb::lgc_orbit lgcb::lgc_guidance lgcb::ground lgcb::truth lgcb_warnings
    GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# ---- end terminal rendezvous ----

# ---- midcourse rendezvous (R-446 7.2.4.1, 7.4-7.5, Figs. 7.22, 7.30, 7.32, 7.40;
# lgcb::lgc_rendezvous with its midcourse logic, case files through lgcb::config) ----
file(GLOB LGCB_ACCEPT_RNDZ_MID_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_rndz_mid_*.cpp)
foreach(src ${LGCB_ACCEPT_RNDZ_MID_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::lgc_rendezvous lgcb::lgc_orbit lgcb::config lgcb_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# ---- end midcourse rendezvous ----

# ---- surface tracking (R-446 5.3.2, Table 5.2; lgcb::lgc_rendezvous's SurfaceNavigator) ----
file(GLOB LGCB_ACCEPT_SURFACE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_surface_*.cpp)
foreach(src ${LGCB_ACCEPT_SURFACE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::lgc_rendezvous lgcb::truth lgcb_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# ---- end surface tracking ----

# ---- emergency launch under the LEM back-up G&N (R-446 9.2.2, Tables 9.1/9.2; the back-up
# G&N sim/backup_gn on lgcb::runner) ----
file(GLOB LGCB_ACCEPT_EMERGENCY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_emergency_*.cpp)
foreach(src ${LGCB_ACCEPT_EMERGENCY_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::runner lgcb_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# ---- end emergency launch ----

# ---- the CSM's computer flying the rendezvous (R-446 9.3, the CMC's cmc_retrieval on lgcb::runner) ----
file(GLOB LGCB_ACCEPT_CSM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_csm_*.cpp)
foreach(src ${LGCB_ACCEPT_CSM_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgcb::runner lgcb_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS acceptance)
endforeach()
# ---- end the CSM's computer flying the rendezvous ----

# (test_lgc_aimpoint, the aim point program's bench run beside lgc-calc's path, reads the aim
# point scenario through lgcb::ground, linked by the block above.)

# ---- the R-446 registry, linked into every acceptance test; and the count, named in ctest's own
# output. CMake counts the registry's entries at configure time for the test's name; the test
# reads the registry again, checks every entry and fails if its counts are not the name's. ----
get_property(lgcb_accept_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(t ${lgcb_accept_targets})
  get_target_property(t_type ${t} TYPE)
  if(t_type STREQUAL "EXECUTABLE" AND t MATCHES "^test_")
    target_link_libraries(${t} PRIVATE lgcb_r446_registry)
  endif()
endforeach()
add_executable(r446_registry_count r446_registry_count.cpp)
target_link_libraries(r446_registry_count PRIVATE lgcb_r446_registry lgcb_warnings)
target_compile_definitions(r446_registry_count PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/disagreements.yaml lgcb_registry_text)
string(FIND "${lgcb_registry_text}" "\nreproduced:" lgcb_split)
string(SUBSTRING "${lgcb_registry_text}" 0 ${lgcb_split} lgcb_dis_text)
string(SUBSTRING "${lgcb_registry_text}" ${lgcb_split} -1 lgcb_rep_text)
string(REGEX MATCHALL "\n  - id:" lgcb_dis_ids "${lgcb_dis_text}")
string(REGEX MATCHALL "\n  - id:" lgcb_rep_ids "${lgcb_rep_text}")
list(LENGTH lgcb_dis_ids lgcb_n_dis)
list(LENGTH lgcb_rep_ids lgcb_n_rep)
add_test(NAME "R-446 checks: ${lgcb_n_rep} reproduced, ${lgcb_n_dis} disagreements (guarded)"
         COMMAND r446_registry_count ${lgcb_n_rep} ${lgcb_n_dis})
set_tests_properties("R-446 checks: ${lgcb_n_rep} reproduced, ${lgcb_n_dis} disagreements (guarded)" PROPERTIES LABELS acceptance)
# ---- end the R-446 registry's count ----

# ---- the R-446 report (tools/lgc-report) on a subset: its pages exist, link only plots that exist,
# and its counts are the registry's count above (the N and M of that test's name) ----
add_test(NAME "R-446 report (tools/lgc-report r446, a subset)"
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_subset
                 ${lgcb_n_rep} ${lgcb_n_dis})
set_tests_properties("R-446 report (tools/lgc-report r446, a subset)" PROPERTIES LABELS acceptance TIMEOUT 600)
# ---- end the R-446 report ----
