cmake_minimum_required(VERSION 3.25)
project(lgc_bench VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# Full DWARF (-g) made the tree 5.5 GB, 97 % of it debug info copied into each of ~60 test
# executables, and a CI machine ran out of disk linking them (stop 28). Line tables (-g1) keep
# backtraces and profiles with file:line at an eighth of the size. GCC's -g level never changes
# the generated code, so results are bit-identical either way. LGCB_FULL_DEBUG_INFO=ON for gdb.
# -O3 rather than CMake's -O2: 4.3 % fewer instructions on the whole chain (callgrind, session 20),
# and the same bytes out (tools/same-outputs.sh): without -ffast-math GCC never reassociates a
# floating-point sum, so vectorising a loop cannot change a result.
option(LGCB_FULL_DEBUG_INFO "RelWithDebInfo with full DWARF (-g) instead of line tables (-g1)" OFF)
if(NOT LGCB_FULL_DEBUG_INFO)
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O3 -g1 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g1 -DNDEBUG")
endif()

option(LGCB_WERROR "Treat project warnings as errors" OFF)
# The allocation-counting tests replace operator new/malloc, which a sanitizer's runtime owns:
# tools/sanitize.sh builds without them (they run in the normal build).
option(LGCB_NO_ALLOC_TESTS "Build the tests that count heap allocations (off under sanitizers)" ON)

# Project code is warning-free under these; generated and third-party headers are SYSTEM.
add_library(lgcb_warnings INTERFACE)
target_compile_options(lgcb_warnings INTERFACE -Wall -Wextra $<$<BOOL:${LGCB_WERROR}>:-Werror>)
# GCC 12 at -O3 warns inside libstdc++'s std::string, where it inlines a concatenation
# (-Wrestrict, GCC PR 105651) or a default-constructed string member's destructor
# (-Wmaybe-uninitialized, e.g. RrConfig{}'s preset in the radar tests, named or temporary alike):
# false positives in a system header. Clang's builds (tools/sanitize.sh, tools/fuzz.sh) keep both.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(lgcb_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# SUNDIALS: the -O2 build of Debian's own 6.4.1 source that tools/deps/sundials.sh makes (Debian's
# package is compiled at -O0; the same source optimised gives the same bits, faster), else the
# package. Both define SUNDIALS::cvode and SUNDIALS::arkode (here over the static archives).
set(LGCB_SUNDIALS_PREFIX "${CMAKE_SOURCE_DIR}/.deps/sundials" CACHE PATH
    "Install prefix of tools/deps/sundials.sh's SUNDIALS build (used when present)")
set(lgcb_sundials_config "${LGCB_SUNDIALS_PREFIX}/lib/cmake/sundials")
if(EXISTS "${lgcb_sundials_config}/SUNDIALSConfig.cmake")
  set(SUNDIALS_DIR "${lgcb_sundials_config}" CACHE PATH "SUNDIALS' CMake package" FORCE)
  find_package(SUNDIALS 6.4.1 EXACT REQUIRED COMPONENTS cvode arkode)
  message(STATUS "SUNDIALS: the -O2 build in ${LGCB_SUNDIALS_PREFIX}")
else()
  if(SUNDIALS_DIR STREQUAL lgcb_sundials_config)
    unset(SUNDIALS_DIR CACHE)
  endif()
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode)
  message(STATUS "SUNDIALS: Debian's package (-O0; tools/deps/sundials.sh builds a faster one)")
endif()
find_package(assimp 5 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
find_package(Java 17 COMPONENTS Development QUIET)
find_package(Python3 COMPONENTS Interpreter)

include(cmake/lcm.cmake)

enable_testing()

add_subdirectory(lcmtypes)
add_subdirectory(sim)
add_subdirectory(lgc)
add_subdirectory(imu_model)
add_subdirectory(cdu)
add_subdirectory(radar_model)
add_subdirectory(tools)
add_subdirectory(tests)

# The floors are a fact of the build (docs/ARCHITECTURE.md): flight, sensor and truth targets link
# only sim/core, lcmtypes and third-party libraries (cmake/floors_rules.cmake), checked here over
# every target's links; ctest `floors_includes` checks the #include lines the same way.
include(cmake/floors.cmake)
lgcb_check_floors()
# libFuzzer targets: a clang build of their own (tools/fuzz.sh, build-fuzz/).
option(LGCB_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; tools/fuzz.sh)" OFF)
if(LGCB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
