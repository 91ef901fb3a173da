# The floors (docs/ARCHITECTURE.md), as data for both checks: cmake/floors.cmake (configure time,
# every flight and sensor target's links, transitively) and cmake/check_includes.cmake (ctest
# `floors_includes`, every #include line). A folder is named by its path from the repository
# root, sim/ by its two floors (sim/core, sim/truth).
#
#   sim/core                      the ground floor: time, units, random, config, bus, lockstep
#   lgc/ imu_model/ cdu/ radar_model/   flight and sensors, peers over sim/core
#   sim/truth                     the truth simulation, over sim/core beside flight and sensors
#   sim/backup_gn                 the LEM's back-up G&N (R-446 9.2.2), a peer of flight and sensors
#   tools/ (tools/ground, the runner) and tests/   above everything; unchecked
#
# LGCB_FLOOR_CHECKED lists the folders whose code is held to a rule; LGCB_FLOOR_MAY_<folder> the
# project folders it may include and link besides its own. Third-party libraries and headers
# (Eigen, yaml-cpp, LCM, assimp, the standard library) are always allowed; `lgcb/...` headers are
# lcmtypes/'s generated ones.
set(LGCB_FLOOR_CHECKED lgc imu_model cdu radar_model sim/core sim/truth sim/backup_gn)
set(LGCB_FLOOR_MAY_sim/core lcmtypes)
# The truth stands on the ground floor beside flight and sensors: it knows no flight or sensor
# code (what it learns of them comes as bus messages: effector commands, the frame clock).
set(LGCB_FLOOR_MAY_sim/truth sim/core lcmtypes)
set(LGCB_FLOOR_MAY_lgc sim/core lcmtypes)
# The LEM's back-up G&N (R-446 9.2.2's Delta V_1) is flight equipment beside the LGC: it reads the
# truth only as LEM_TRUTH messages, as the sensor models do, and commands LEM_EFFECTORS.
set(LGCB_FLOOR_MAY_sim/backup_gn sim/core lcmtypes)
set(LGCB_FLOOR_MAY_imu_model sim/core lcmtypes)
set(LGCB_FLOOR_MAY_radar_model sim/core lcmtypes)
# The one edge between peers: the CDUs are the IMU's angle electronics (R-446's coupling data
# units read the IMU's gimbal resolvers), so cdu/ reads the gimbal order from imu_model/gimbal.hpp
# rather than keep a second copy of it.
set(LGCB_FLOOR_MAY_cdu sim/core lcmtypes imu_model)

# lgcb_floor_folder(PATH ROOT OUT): the floor folder of an absolute PATH under ROOT ("sim/core",
# "lgc", "tools", ...; "." for ROOT itself; "" outside ROOT).
function(lgcb_floor_folder path root out)
  file(RELATIVE_PATH rel "${root}" "${path}")
  if(rel STREQUAL "")
    set(${out} "." PARENT_SCOPE)
    return()
  endif()
  if(rel MATCHES "^\\.\\.")
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  string(REPLACE "/" ";" parts "${rel}")
  list(GET parts 0 first)
  list(LENGTH parts n)
  if(first STREQUAL "sim" AND n GREATER 1)
    list(GET parts 1 second)
    set(first "sim/${second}")
  endif()
  set(${out} "${first}" PARENT_SCOPE)
endfunction()

# lgcb_floor_allows(FROM TO OUT): TRUE if code in folder FROM may reach folder TO.
function(lgcb_floor_allows from to out)
  set(ok FALSE)
  if(to STREQUAL from OR to IN_LIST LGCB_FLOOR_MAY_${from})
    set(ok TRUE)
  endif()
  set(${out} ${ok} PARENT_SCOPE)
endfunction()
