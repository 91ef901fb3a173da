# Terrain generator for the landing radar (library for tests and benchmarks, and a tool).
add_library(lgcb_terrain_gen terrain_gen.cpp mesh_writers.cpp)
target_include_directories(lgcb_terrain_gen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_terrain_gen PUBLIC lgcb::time PRIVATE lgcb_warnings)
add_executable(lgcb-terrain main.cpp)
target_link_libraries(lgcb-terrain PRIVATE lgcb_terrain_gen lgcb_warnings)

# The cratered strip along the Hohmann descent's ground track (scenarios/r446/descent_cratered.yaml,
# terrain_file terrain/cratered_track.ply, found in the build tree: tools/lgc-bench/scenario.cpp).
# Too large to ship (some 8 MB), so built with the tree, seeded like every other source. The
# extent: from 150 km uprange (west) of the site, where the beams first meet the ground within the
# LR's range (109 km out: docs/lgc-landing.md, "Cratered terrain"), to 15 km beyond it (in the
# approach the LEM is pitched back and a velocity beam meets the ground 7 km past the site), 5 km
# either side of the track (the velocity beams' 20.38 deg cone spreads them sideways); on the
# reference sphere (R-446 profile, the site at altitude 0), so the strip lies on it 150 km out (a
# plane would be 6.5 km above); 0.83 craters per km^2 as the shipped 6 km mesh (30 on 36 km^2);
# cells of 90 m (--cells 450: 2 x 1833 x 111 triangles); a level pad of 500 m about the site, the
# craters faded in up to 1 km (the truth lands on the sphere; the LEM touches down within 1,000 ft
# of the site and from its 200 ft hover the beams fan out some 30 m: the pad holds both).
set(LGCB_TERRAIN_TRACK ${PROJECT_BINARY_DIR}/terrain/cratered_track)
add_custom_command(OUTPUT ${LGCB_TERRAIN_TRACK}.ply
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/terrain
  COMMAND lgcb-terrain cratered ${LGCB_TERRAIN_TRACK} --extent-m -150000,15000,-5000,5000 --sphere-radius-m 1741600
          --cells 450 --craters 1375 --pad-m 500 --seed 1 --formats ply
  DEPENDS lgcb-terrain
  COMMENT "lgcb-terrain: the cratered strip along the descent's track")
add_custom_target(lgcb_terrain_track ALL DEPENDS ${LGCB_TERRAIN_TRACK}.ply)
