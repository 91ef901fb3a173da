if(NOT TARGET lgcb_runner)
  return()
endif()
# The bench runner: scenarios, determinism, transports, bad input, the command line.
add_executable(test_runner test_scenario.cpp test_runner.cpp test_cli.cpp test_two_computers.cpp test_bad_input.cpp test_montecarlo_stats.cpp)
target_link_libraries(test_runner PRIVATE lgcb_runner GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_runner PRIVATE
  LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LGCB_BENCH_EXE="$<TARGET_FILE:lgc-bench>")
add_dependencies(test_runner lgc-bench)
gtest_discover_tests(test_runner WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)

# The data link between the two computers (issue 16 item 1).
add_executable(test_data_link test_data_link.cpp)
target_link_libraries(test_data_link PRIVATE lgcb_runner GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_data_link PRIVATE
  LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LGCB_BENCH_EXE="$<TARGET_FILE:lgc-bench>")
add_dependencies(test_data_link lgc-bench)
gtest_discover_tests(test_data_link WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)

# The CMC's monitoring navigation against the LGC's (issue 16 item 2).
add_executable(test_cmc_monitor test_cmc_monitor.cpp)
target_link_libraries(test_cmc_monitor PRIVATE lgcb_runner GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_cmc_monitor PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_cmc_monitor WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)

# lcm-spy decodes a live run and a replayed log (needs Java, Xvfb and the udpm route).
add_test(NAME spy_decodes_live_run_and_replay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/spy_live.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(spy_decodes_live_run_and_replay PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# Interposes malloc: its own executable.
if(LGCB_NO_ALLOC_TESTS)
  add_executable(test_runner_no_alloc test_runner_no_alloc.cpp)
  target_link_libraries(test_runner_no_alloc PRIVATE lgcb_runner GTest::gtest_main lgcb_warnings)
  target_compile_definitions(test_runner_no_alloc PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_runner_no_alloc WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# The Python log reader decodes every channel with the generated Python types.
add_test(NAME python_log_reader_decodes_every_channel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lgc_log_check.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# tools/lgc-plot draws a run's standard plots (PNG) from summary.json and run.lcmlog.
add_test(NAME lgc_plot_draws_the_standard_plots
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lgc_plot_check.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(lgc_plot_draws_the_standard_plots PROPERTIES TIMEOUT 300)

# Multi-process (udpm) runs: transports, injected faults, isolation, dead peers, stop signals.
# Needs the loopback multicast route (tools/setup.sh): fails without it, never skips.
add_executable(test_udpm test_udpm.cpp)
target_link_libraries(test_udpm PRIVATE lgcb::bus nlohmann_json::nlohmann_json lcm::lcm GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_udpm PRIVATE
  LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LGCB_BENCH_EXE="$<TARGET_FILE:lgc-bench>")
add_dependencies(test_udpm lgc-bench)
gtest_discover_tests(test_udpm WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)

# The descent prototype (tools/proto/descent_proto.py, docs/descent-guidance.md), the double
# second method the landing guidance will be tested against: its guidance algebra meets its
# boundary conditions and T_go is a root of the jerk cubic.
add_test(NAME descent_prototype_selftest
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/descent_proto.py --selftest)
set_tests_properties(descent_prototype_selftest PROPERTIES PASS_REGULAR_EXPRESSION ": ok")

# R-446 Fig. 9.4's alpha_co 6 / INCL 2 H_A2 (109 nm) against its own row (tools/proto/fig9_4_ha2_geometry.py,
# two-body, independent of the bench): every other row of Figs. 9.3-9.4 implies its printed H_A2,
# this one 99.6-102.0 nm (ours 100.9). The registry's cause for fig9_4.aco6_incl2.h_a2_nm rests on it.
add_test(NAME fig9_4_ha2_geometry
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/fig9_4_ha2_geometry.py --check)
set_tests_properties(fig9_4_ha2_geometry PROPERTIES PASS_REGULAR_EXPRESSION "H_A2 geometry: ok")

# R-446 Fig. 9.3's alpha_co 6 / INCL 2 phi_2 (52 deg) and Delta V_T (563 fps) (tools/proto/fig9_3_incl_phi2.py,
# two-body, independent of the bench): the row's printed Delta V1/Delta V2 do not fit its own geometry,
# and its phi_2 is the least Delta V_T only of a search blind to the LEM's out-of-plane state, which
# breaks Fig. 9.4's INCL row. The registry's causes for fig9_3.aco6_incl2.phi_2_deg / dvt_fps rest on it.
add_test(NAME fig9_3_incl_phi2
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/fig9_3_incl_phi2.py --check)
set_tests_properties(fig9_3_incl_phi2 PROPERTIES PASS_REGULAR_EXPRESSION "INCL phi_2: ok" TIMEOUT 300)

# R-446 Figs. 8.3-8.6, the 459 s abort (tools/proto/fig8_3_t459_causes.py, two-body, independent of the
# bench): Fig. 8.3's 459 s row is the apolune-tangent optimum for a CSM lead of +7.0 deg, not for its
# own Fig. 8.4 theta_f +8.04 (167.8 deg, 7.46 nm); Fig. 8.6's unstaged 36,650 ft is a +0.8 deg
# injection whose perilune follows the aim point (ours 317 s later: 5,742 of the 12,431 ft). The
# registry's causes for fig8_3.t459.phi_deg / h_per_nm and fig8_6.t459.h_per_nm rest on it.
add_test(NAME fig8_3_t459_causes
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/fig8_3_t459_causes.py --check)
set_tests_properties(fig8_3_t459_causes PROPERTIES PASS_REGULAR_EXPRESSION "fig8_3 t459 causes: ok" TIMEOUT 30)

# R-446 Fig. 9.12 (tools/proto/fig9_12_early_start.py, two-body, independent of the bench): retrieval
# orbits exist 10 minutes before C (228.8 deg, 232.7 fps), and at C the above-180 family holds R-446's
# transfer (101 fps, 12.3 x 4.6 nm, D 8.3 nm); a walk from 340 deg timed from the LEM's apolune rate
# ends on its first trial. The registry's causes for sec9_3_3_1_fig9_12.start_c_minus_600s_found,
# d_altitude_nm and apolune_nm rest on it.
add_test(NAME fig9_12_early_start
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/fig9_12_early_start.py --check)
set_tests_properties(fig9_12_early_start PROPERTIES PASS_REGULAR_EXPRESSION "fig9_12 early start: ok" TIMEOUT 30)

# R-446 Fig. 7.40 items 1-5 and Fig. 7.23 (tools/proto/fig7_40_lincov.py, an independent linear-covariance
# study): it gives the bench's rows from Fig. 7.27's covariance, R-446's items 1-2 last corrections
# outside its 200-run range, and D-2's tracking floor above R-446's late corrections. The registry's
# causes for fig7_40.item1/2 last_rms and the D-8/D-2 entries rest on it.
add_test(NAME fig7_40_lincov
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/fig7_40_lincov.py --check)
set_tests_properties(fig7_40_lincov PROPERTIES PASS_REGULAR_EXPRESSION "fig7_40 lincov: ok" TIMEOUT 300)

# R-446 Figs. 8.4-8.5's aborts from the Hohmann landing (tools/proto/fig8_4_abort_causes.py, rocket
# equation and an independent point-mass abort burn): R-446's abort rows (t_T, theta_T, t_stage, Delta h)
# need a LEM at ~3,750 fps and ~24,900 lb at 150 s, its landing rows (R_1, theta_1) >= 4,377 fps and a
# LEM its staging weights forbid. The registry's causes for fig8_4.case2/3 and fig8_5.t150/t354/t459 rest on it.
add_test(NAME fig8_4_abort_causes
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/proto/fig8_4_abort_causes.py --check)
set_tests_properties(fig8_4_abort_causes PROPERTIES PASS_REGULAR_EXPRESSION "fig8_4 abort causes: ok" TIMEOUT 300)

# tools/lgc-mc on Dask (a LocalCluster of two workers; a dask scheduler with two workers):
# montecarlo.json identical to the local pool's, gathered to the client and in a shared
# directory, a failed run retried once then reported (skipped without dask.distributed).
add_test(NAME lgc_mc_dask_matches_local_pool
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mc_dask_check.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(lgc_mc_dask_matches_local_pool PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 PROCESSORS 2)

# The browser DSKY (tools/lgc-dsky) in Debian's headless chromium: keys on the page reach the
# computer, its display reaches the page, bad input is refused, the replay is read-only.
# Screenshots in build/tests/tools/dsky_artifacts/{fake,bench}/. Against the fake computer
# (tools/lgc-dsky/fake_lgc.py: the page's own checks, bad frames) and against the bench below.
add_test(NAME dsky_browser_against_fake
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dsky/dsky_browser.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/dsky_artifacts/fake fake)
set_tests_properties(dsky_browser_against_fake PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "dsky_browser: ok")
add_test(NAME dsky_server_refuses_bad_input
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/dsky/dsky_server_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(dsky_server_refuses_bad_input PROPERTIES
  ENVIRONMENT "LGCB_PY_TYPES=${CMAKE_BINARY_DIR}/lcmtypes/python" PASS_REGULAR_EXPRESSION "dsky_server: ok")
# The crew's scripted keys and keys from outside a paced udpm run (lgc-dsky) reach the computer in
# one live run, all of them, through the crew's one seq numbering (docs/lgc-dsky.md).
add_test(NAME dsky_crew_and_outside_keys_in_one_run
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/dsky/dsky_crew_keys_check.py
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/dsky_crew_keys)
set_tests_properties(dsky_crew_and_outside_keys_in_one_run PROPERTIES TIMEOUT 180 PASS_REGULAR_EXPRESSION "dsky_crew_keys: ok")
# The browser DSKY on the real bench: live paced udpm runs with PINBALL in the LGC, the ascent
# keyed and answered on the page, N54 in P20 read off the page and judged against the truth.
add_test(NAME dsky_browser_against_bench
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dsky/dsky_browser.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/dsky_artifacts/bench bench)
set_tests_properties(dsky_browser_against_bench PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "dsky_bench: ok")

# The bench's LCM log writer against liblcm's writer and reader (issue 19: the log's cost).
add_executable(test_lcm_log_writer test_lcm_log_writer.cpp)
target_link_libraries(test_lcm_log_writer PRIVATE lgcb_runner GTest::gtest_main lgcb_warnings)
gtest_discover_tests(test_lcm_log_writer)

add_executable(test_cmc_monitor_burns test_cmc_monitor_burns.cpp)
target_link_libraries(test_cmc_monitor_burns PRIVATE lgcb_runner GTest::gtest_main lgcb_warnings)
target_compile_definitions(test_cmc_monitor_burns PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_cmc_monitor_burns WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)
