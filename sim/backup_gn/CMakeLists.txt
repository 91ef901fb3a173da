# The LEM's back-up G&N flying R-446 9.2.2's Delta V_1 (backup_gn.hpp): a lockstep component on
# sim/core that reads LEM_TRUTH and commands LEM_EFFECTORS.
add_library(lgcb_backup_gn STATIC backup_gn.cpp)
target_include_directories(lgcb_backup_gn PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lgcb_backup_gn PUBLIC lgcb::time lgcb::config lgcb::bus lgcb::lcmtypes Eigen3::Eigen PRIVATE lgcb_warnings)
add_library(lgcb::backup_gn ALIAS lgcb_backup_gn)
