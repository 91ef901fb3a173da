# cdu: coupling data units (angle -> CDUX/Y/Z, OPTX/OPTY counter pulses, error-counter drive,
# Apollo 11 RR flood fault). docs/sensors-imu-cdu.md describes it.
add_library(lgcb_cdu STATIC cdu.cpp fill.cpp)
target_include_directories(lgcb_cdu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_cdu PUBLIC lgcb::imu lgcb::config lgcb::time lgcb::lcmtypes Eigen3::Eigen PRIVATE lgcb_warnings)
add_library(lgcb::cdu ALIAS lgcb_cdu)

# The CDUs as a bus component (subscribes <V>_IMU_GIMBAL, <V>_RR_ANTENNA, <V>_CDU_DRIVE,
# publishes <V>_CDU and <V>_CDU_ACTUATION each frame).
add_library(lgcb_cdu_bus STATIC cdu_component.cpp)
target_link_libraries(lgcb_cdu_bus PUBLIC lgcb::cdu lgcb::bus PRIVATE lgcb_warnings)
add_library(lgcb::cdu_bus ALIAS lgcb_cdu_bus)
