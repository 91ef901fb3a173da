# User-facing executables and scripts, over the ground layer (tools/ground, lgcb::ground).
add_subdirectory(ground)
add_subdirectory(lgc-bench)
foreach(sub spy bench terrain lgc-calc)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
