# The ground floor (docs/ARCHITECTURE.md): sim time, units, seeded random, the config visitor,
# the bus facade and the lockstep component. Depends on nothing of ours but lcmtypes/.

# Sim time, units and seeded random are header-only and shared by every part (the LGC included:
# a clock is not truth).
add_library(lgcb_time INTERFACE)
target_include_directories(lgcb_time INTERFACE ${PROJECT_SOURCE_DIR})
add_library(lgcb::time ALIAS lgcb_time)

# Config structs loaded from YAML by a visitor (sim/core/config.hpp): header-only over yaml-cpp.
add_library(lgcb_config INTERFACE)
target_include_directories(lgcb_config INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_config INTERFACE yaml-cpp)
add_library(lgcb::config ALIAS lgcb_config)

# The bus facade over LCM (sim/core/bus.hpp) and the lockstep component and node.
add_library(lgcb_bus STATIC bus.cpp checked_decode.cpp udpm_socket.cpp lockstep.cpp)
target_include_directories(lgcb_bus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_bus PUBLIC lgcb::time lgcb::lcmtypes PRIVATE lgcb_warnings)
add_library(lgcb::bus ALIAS lgcb_bus)

# The whole floor as one name.
add_library(lgcb_core INTERFACE)
target_link_libraries(lgcb_core INTERFACE lgcb::time lgcb::config lgcb::bus)
add_library(lgcb::core ALIAS lgcb_core)
