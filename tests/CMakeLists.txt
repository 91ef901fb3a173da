# ctest suites mirror the source folders; tests/acceptance reproduces R-446 results.
include(GoogleTest)

# The floor check on #include lines (cmake/check_includes.cmake; the links are checked when the
# tree configures, cmake/floors.cmake).
add_test(NAME floors_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
foreach(sub sim lgc imu_model cdu radar_model tools acceptance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
