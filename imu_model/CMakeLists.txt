# imu_model: the LEM IMU (stable member, gimbals, PIPAs, gyros, R-446 Fig. 6.17 errors) and the
# AOT with the Apollo navigation star catalog. docs/sensors-imu-cdu.md describes both.
add_library(lgcb_imu STATIC
  gimbal.cpp
  imu_errors.cpp
  imu.cpp
  star_catalog.cpp
  aot.cpp
  fill.cpp)
target_include_directories(lgcb_imu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_imu PUBLIC lgcb::time lgcb::config lgcb::lcmtypes Eigen3::Eigen PRIVATE lgcb_warnings)
add_library(lgcb::imu ALIAS lgcb_imu)

# The IMU and the AOT as bus components: the IMU subscribes <V>_TRUTH and <V>_IMU_CMD and
# publishes <V>_IMU and <V>_IMU_GIMBAL each frame; the AOT answers <V>_AOT_REQUEST with
# <V>_AOT_MARK.
add_library(lgcb_imu_bus STATIC imu_component.cpp aot_component.cpp)
target_link_libraries(lgcb_imu_bus PUBLIC lgcb::imu lgcb::bus PRIVATE lgcb_warnings)
add_library(lgcb::imu_bus ALIAS lgcb_imu_bus)
