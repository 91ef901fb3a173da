# Compiles SRC with -fsyntax-only. EXPECT=pass: must compile. EXPECT=fail: must fail, and the
# diagnostic must match MATCH (default: operator+ / operator- on scaled quantities), not some
# unrelated error.
execute_process(
  COMMAND ${CXX} -std=c++20 -fsyntax-only -I${INC} ${SRC}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expected ${SRC} to compile, it did not:\n${err}")
  endif()
else()
  if(rc EQUAL 0)
    message(FATAL_ERROR "expected ${SRC} NOT to compile, but it compiled")
  endif()
  if(NOT DEFINED MATCH)
    set(MATCH "no match for.+operator[+-]")
  endif()
  if(NOT err MATCHES "${MATCH}")
    message(FATAL_ERROR "${SRC} failed to compile, but not on what it tests (${MATCH}):\n${err}")
  endif()
  message(STATUS "rejected as expected")
endif()
