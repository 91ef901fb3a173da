# Rendezvous radar (with transponder) and landing radar (beams against terrain meshes).
# docs/sensors-radar.md describes the models, their numbers and where each comes from.
add_library(lgcb_radar
  moon_frame.cpp
  faults.cpp
  rr_errors.cpp
  rr_geometry.cpp
  rr_spiral.cpp
  radar_words.cpp
  rendezvous_radar.cpp
  triangle_mesh.cpp
  bvh.cpp
  terrain.cpp
  terrain_coverage.cpp
  lr_geometry.cpp
  landing_radar.cpp
  messages.cpp)
target_include_directories(lgcb_radar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_radar
  PUBLIC lgcb::time lgcb::config lgcb::lcmtypes Eigen3::Eigen
  PRIVATE assimp::assimp lgcb_warnings)
add_library(lgcb::radar ALIAS lgcb_radar)

# The radars as bus components (radar_model/radar_components.hpp).
add_library(lgcb_radar_bus STATIC radar_components.cpp)
target_link_libraries(lgcb_radar_bus PUBLIC lgcb::radar lgcb::bus PRIVATE lgcb_warnings)
add_library(lgcb::radar_bus ALIAS lgcb_radar_bus)
