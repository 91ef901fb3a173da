# libFuzzer targets (docs/reliability.md "Fuzzing"). Built only in a clang build with
# -DLGCB_FUZZ=ON (tools/fuzz.sh makes build-fuzz/); the main gcc build never sees them.
# Each target is a ctest test that runs it for LGCB_FUZZ_SECONDS from its corpus in the tree
# (a fixed -seed, so a CI failure reruns the same way); tools/fuzz.sh campaign runs them longer.
set(LGCB_FUZZ_SECONDS 10 CACHE STRING "seconds per fuzz target in its ctest test")
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(lgcb_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_definitions(fuzz_${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(lgcb_fuzz fuzz_${name})
  # New inputs go to a scratch directory: the corpus in the tree changes only by hand.
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
                   $<TARGET_FILE:fuzz_${name}> -seed=1 -max_total_time=${LGCB_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/crash-${name}-
                   ${CMAKE_BINARY_DIR}/fuzz/new-${name} ${corpus}/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz/new-${name})
endfunction()

add_custom_target(lgcb_fuzz)
lgcb_fuzz_target(scenario lgcb_runner)
lgcb_fuzz_target(set lgcb_runner)
lgcb_fuzz_target(decode lgcb_runner)
lgcb_fuzz_target(terrain lgcb::radar)
