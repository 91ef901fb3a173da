# lgc: targets are added as the parts land.

# ---- lgcb_lgc_fixed: AGC fixed-point words, scaled types, interpretive ops (issue 3, item 1) ----
add_library(lgcb_lgc_fixed STATIC
  fixed/sqrt.cpp
  fixed/trig.cpp
  fixed/vector.cpp)
add_library(lgcb::lgc_fixed ALIAS lgcb_lgc_fixed)
target_include_directories(lgcb_lgc_fixed PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lgcb_lgc_fixed PUBLIC cxx_std_20)
target_link_libraries(lgcb_lgc_fixed PRIVATE lgcb_warnings)
# ---- end lgcb_lgc_fixed ----

# ---- lgcb_lgc_exec: erasable, Executive/Waitlist, cycle accounting, restarts, counters and
# channels (issue 3, items 2-5) ----
add_library(lgcb_lgc_exec STATIC
  erasable/ones_complement.cpp
  erasable/erasable.cpp
  erasable/registry.cpp
  io/counters.cpp
  io/channels.cpp
  exec/context.cpp
  exec/executive.cpp
  exec/waitlist.cpp
  exec/restart.cpp
  exec/computer.cpp
  exec/computer_frame.cpp)
add_library(lgcb::lgc_exec ALIAS lgcb_lgc_exec)
target_include_directories(lgcb_lgc_exec PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lgcb_lgc_exec PUBLIC cxx_std_20)
target_link_libraries(lgcb_lgc_exec PUBLIC lgcb::time PRIVATE lgcb_warnings)

# The LGC's bus adapter: messages <-> counters and channels (kept out of lgcb_lgc_exec so the
# emulator core needs no LCM).
add_library(lgcb_lgc_bus STATIC io/bus_adapter.cpp)
add_library(lgcb::lgc_bus ALIAS lgcb_lgc_bus)
target_link_libraries(lgcb_lgc_bus PUBLIC lgcb::lgc_exec lgcb::bus lgcb::lcmtypes PRIVATE lgcb_warnings)
# ---- end lgcb_lgc_exec ----

# ---- bench_lgc_fixed: emulated MCT per wall second of lgcb::lgc_fixed (issue 3) ----
# Source lives with the other benchmarks in tools/bench/; the target is defined here so that
# tools/bench/CMakeLists.txt stays its owner's.
add_executable(bench_lgc_fixed ${PROJECT_SOURCE_DIR}/tools/bench/bench_lgc_fixed.cpp)
target_link_libraries(bench_lgc_fixed PRIVATE lgcb::lgc_fixed lgcb_warnings)
set_target_properties(bench_lgc_fixed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools/bench)
# ---- end bench_lgc_fixed ----

# ---- lgcb_lgc_orbit: conic routines, universal-variable Kepler and Lambert, flight and
# reference instances (issue 5, item 2) ----
add_library(lgcb_lgc_orbit STATIC orbit/orbit.cpp)
add_library(lgcb::lgc_orbit ALIAS lgcb_lgc_orbit)
target_include_directories(lgcb_lgc_orbit PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lgcb_lgc_orbit PUBLIC cxx_std_20)
target_link_libraries(lgcb_lgc_orbit PUBLIC lgcb::lgc_fixed PRIVATE lgcb_warnings)
# ---- end lgcb_lgc_orbit ----

# ---- lgcb_lgc_node: the LGC on the bus (LgcComponent, SERVICER, downlink; issue 3 items 6-7,
# issue 5 item 1) ----
add_library(lgcb_lgc_node STATIC
  lgc_component.cpp
  downlink/downlink_list.cpp
  programs/program_table.cpp
  programs/rendezvous_start.cpp
  programs/servicer.cpp
  programs/ascent_program.cpp
  programs/landing_program.cpp
  programs/doi_program.cpp
  programs/abort_program.cpp
  programs/rendezvous_program.cpp
  programs/terminal_phase.cpp
  programs/r12_program.cpp
  programs/pinball.cpp
  programs/pinball_display.cpp
  programs/pinball_nouns.cpp
  programs/uplink_program.cpp
  programs/uplink_send_program.cpp
  programs/cmc_monitor_program.cpp
  programs/cmc_backup_targeting_program.cpp
  programs/cmc_retrieval_program.cpp
  programs/cmc_retrieval_aim_room.cpp
  programs/cmc_retrieval_catch_up.cpp)
add_library(lgcb::lgc_node ALIAS lgcb_lgc_node)
target_include_directories(lgcb_lgc_node PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_lgc_node PUBLIC lgcb::lgc_bus lgcb::lgc_exec lgcb::lgc_fixed lgcb::lgc_guidance lgcb::lgc_rendezvous lgcb::config lgcb::bus lgcb::lcmtypes
  Eigen3::Eigen PRIVATE lgcb_warnings)
# ---- end lgcb_lgc_node ----

# ---- lgcb_lgc_guidance: powered ascent E guidance, T_go, 1/a_T filter, burnout prediction
# (issue 5, item 4); header-only templates over the arithmetic policy. The R-446 ascent-case
# geometry is the ground's (tools/ground/ascent_case.hpp, lgcb::ground). ----
add_library(lgcb_lgc_guidance INTERFACE)
add_library(lgcb::lgc_guidance ALIAS lgcb_lgc_guidance)
target_include_directories(lgcb_lgc_guidance INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(lgcb_lgc_guidance INTERFACE cxx_std_20)
target_link_libraries(lgcb_lgc_guidance INTERFACE lgcb::lgc_fixed lgcb::lgc_orbit)
# ---- end lgcb_lgc_guidance ----

# ---- lgcb_lgc_targeting: prelaunch aim point and launch window, R-446 5.4 (issue 5, item 3) ----
# Templates over the arithmetic policy (lgc/fixed/arith.hpp) on lgc/orbit's Kepler and Lambert
# (header-only); aimpoint.cpp instantiates them for flight (fixed point) and reference (double).
add_library(lgcb_lgc_targeting STATIC targeting/aimpoint.cpp targeting/aimpoint_job.cpp)
add_library(lgcb::lgc_targeting ALIAS lgcb_lgc_targeting)
target_include_directories(lgcb_lgc_targeting PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lgcb_lgc_targeting PUBLIC cxx_std_20)
target_link_libraries(lgcb_lgc_targeting PUBLIC lgcb::lgc_orbit lgcb::lgc_fixed lgcb::lgc_exec lgcb::config PRIVATE lgcb_warnings)
# The scenario side of the program (world from `sim` terms -> prelaunch load) is the ground's:
# tools/ground/aimpoint_scenario.hpp (lgcb::ground).
# ---- end lgcb_lgc_targeting ----

# ---- lgcb_lgc_node aim point program: the prelaunch aim point search as a program in the LGC
# (lgc/programs/aimpoint_program, R-446 5.4; issue 5, item 3) ----
target_sources(lgcb_lgc_node PRIVATE programs/aimpoint_program.cpp)
target_link_libraries(lgcb_lgc_node PUBLIC lgcb::lgc_targeting)
# ---- end lgcb_lgc_node aim point program ----

# ---- lgcb_lgc_rendezvous: rendezvous navigation (9-state with radar biases, E/W forms, X
# matrix) and the statistical velocity-correction logic, R-446 7.2.2-7.2.4.1 (issue 6, item 2-3) ----
add_library(lgcb_lgc_rendezvous STATIC rendezvous/rendezvous.cpp)
add_library(lgcb::lgc_rendezvous ALIAS lgcb_lgc_rendezvous)
target_include_directories(lgcb_lgc_rendezvous PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lgcb_lgc_rendezvous PUBLIC cxx_std_20)
target_link_libraries(lgcb_lgc_rendezvous PUBLIC lgcb::lgc_fixed lgcb::config PRIVATE lgcb_warnings)
# ---- end lgcb_lgc_rendezvous ----

# ---- lgcb_lgc_rendezvous midcourse: SVC / fixed-time decision, 180 deg band, Lambert Delta-V-hat,
# final correction at 25 nm, R-446 7.2.4.1, 7.5 (issue 6, midcourse) ----
target_sources(lgcb_lgc_rendezvous PRIVATE rendezvous/midcourse.cpp)
target_link_libraries(lgcb_lgc_rendezvous PUBLIC lgcb::lgc_orbit)
# ---- end lgcb_lgc_rendezvous midcourse ----

# ---- lgcb_lgc_rendezvous terminal: terminal rendezvous phase, R-Rdot criteria, shifting aim
# point, engine choice, explicit thrust guidance, R-446 7.2.4.2, 7.6 (issue 6, terminal) ----
target_sources(lgcb_lgc_rendezvous PRIVATE rendezvous/terminal.cpp)
target_link_libraries(lgcb_lgc_rendezvous PUBLIC lgcb::lgc_orbit)
# ---- end lgcb_lgc_rendezvous terminal ----
