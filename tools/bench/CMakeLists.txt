# Benchmarks: executables that print ratios; never timed asserts (docs/CONVENTIONS.md).
add_executable(bench_backbone bench_backbone.cpp)
target_link_libraries(bench_backbone PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_backbone PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")


# ---- bench_sim: truth simulation wall cost per 10 ms frame (issue 2, item 4) ----
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE lgcb::truth lgcb_warnings)
# ---- end bench_sim ----

# ---- bench_lgc_exec: idle-frame wall cost and Executive overhead (issue 3, items 2-3) ----
add_executable(bench_lgc_exec bench_lgc_exec.cpp)
target_link_libraries(bench_lgc_exec PRIVATE lgcb::lgc_exec lgcb_warnings)
# ---- end bench_lgc_exec ----

# ---- bench_sensors_imu: IMU + CDU wall cost per 10 ms frame (issue 4, Speed) ----
add_executable(bench_sensors_imu bench_sensors_imu.cpp)
target_link_libraries(bench_sensors_imu PRIVATE lgcb::imu lgcb::cdu lgcb_warnings)
# ---- end bench_sensors_imu ----

# ---- bench_radar: RR update per frame, LR four beams against 1M triangles (issue 4, Speed) ----
add_executable(bench_radar bench_radar.cpp)
target_link_libraries(bench_radar PRIVATE lgcb::radar lgcb_terrain_gen lgcb_warnings)
# ---- end bench_radar ----

# ---- bench_lgc_node: LgcComponent wall cost per frame with SERVICER (issue 3 item 7, issue 5 item 1) ----
add_executable(bench_lgc_node bench_lgc_node.cpp)
target_link_libraries(bench_lgc_node PRIVATE lgcb::lgc_node lgcb_warnings)
# ---- end bench_lgc_node ----

# ---- bench_sim_ascent: truth cost of the Fig. 6.8 / 6.18 powered ascent, before and after (docs/sim.md) ----
add_executable(bench_sim_ascent bench_sim_ascent.cpp)
target_link_libraries(bench_sim_ascent PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_sim_ascent PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_sim_ascent ----

# ---- bench_chain: the whole chain, lift-off to 500 ft, against 2000x real time (issue 6, Speed) ----
add_executable(bench_chain bench_chain.cpp)
target_link_libraries(bench_chain PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_chain PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_chain ----

# ---- bench_two_computers: the LEM active, the CSM monitoring, against 1500x (issue 16, Speed) ----
add_executable(bench_two_computers bench_two_computers.cpp)
target_link_libraries(bench_two_computers PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_two_computers PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_two_computers ----

# ---- bench_descent: the powered landing against 2000x real time (issue 14, Speed) ----
add_executable(bench_descent bench_descent.cpp)
target_link_libraries(bench_descent PRIVATE lgcb::runner lgcb_terrain_gen lgcb_warnings)
target_compile_definitions(bench_descent PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_descent ----

# ---- bench_rendezvous_montecarlo: the 200-run standard ascent rendezvous Monte Carlo, wall time
# against issue 6's 2 minutes on 2 cores ----
add_executable(bench_rendezvous_montecarlo bench_rendezvous_montecarlo.cpp)
target_link_libraries(bench_rendezvous_montecarlo PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_rendezvous_montecarlo PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_rendezvous_montecarlo ----

# ---- bench_montecarlo: the 1000-run chain campaign against issue 19's 5 minutes on 2 cores ----
add_executable(bench_montecarlo bench_montecarlo.cpp)
target_link_libraries(bench_montecarlo PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_montecarlo PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_montecarlo ----

# ---- bench_udpm: udpm (three processes) beside memq, Fig. 6.8 and the chain (issue 12, item 9) ----
if(TARGET lgc-bench)
  add_executable(bench_udpm bench_udpm.cpp)
  target_link_libraries(bench_udpm PRIVATE lgcb::runner lgcb_warnings)
  target_compile_definitions(bench_udpm PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LGCB_BENCH_EXE="$<TARGET_FILE:lgc-bench>")
  add_dependencies(bench_udpm lgc-bench)
endif()
# ---- end bench_udpm ----

# ---- bench_abort: the abort chain against 2000x real time (issue 15, Speed) ----
add_executable(bench_abort bench_abort.cpp)
target_link_libraries(bench_abort PRIVATE lgcb::runner lgcb_warnings)
target_compile_definitions(bench_abort PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ---- end bench_abort ----
