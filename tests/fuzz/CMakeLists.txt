# libFuzzer targets (docs/reliability.md "Fuzzing"). Built only in a clang build with
# -DLGCB_FUZZ=ON (tools/fuzz.sh makes build-fuzz/); the main gcc build never sees them.
# Each target is a ctest test that runs it from its corpus in the tree for a fixed number of
# inputs with a fixed -seed: the same inputs on any machine, so a CI failure reruns the same way
# (a time limit reaches more inputs on a faster machine). tools/fuzz.sh campaign runs them longer.
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(lgcb_fuzz_target name runs)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_definitions(fuzz_${name} PRIVATE LGCB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(lgcb_fuzz fuzz_${name})
  # New inputs go to a scratch directory, emptied first (what is in it is part of the corpus
  # libFuzzer reads): the corpus in the tree changes only by hand.
  set(scratch ${CMAKE_BINARY_DIR}/fuzz/new-${name})
  add_test(NAME fuzz_${name}
           COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && exec \"$@\"" sh ${scratch}
                   ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
                   $<TARGET_FILE:fuzz_${name}> -seed=1 -runs=${runs} -timeout=20 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/crash-${name}-
                   ${scratch} ${corpus}/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

add_custom_target(lgcb_fuzz)
# Inputs per target in the smoke: a few seconds each (fuzz_decode's input is a short run of the
# whole chain, about 0.1 s under the sanitizers).
lgcb_fuzz_target(scenario 2000 lgcb_runner)
lgcb_fuzz_target(set 4000 lgcb_runner)
lgcb_fuzz_target(decode 300 lgcb_runner)
lgcb_fuzz_target(terrain 2000 lgcb::radar)
