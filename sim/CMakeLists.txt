# sim/ holds three floors (the third: backup_gn/) (docs/ARCHITECTURE.md): core/, the ground floor every part stands on, and
# truth/, the truth simulation, which nothing in flight or sensor code may reach.
add_subdirectory(core)
add_subdirectory(truth)
# backup_gn/: the LEM's back-up G&N flying R-446 9.2.2's Delta V_1 (a component on sim/core).
add_subdirectory(backup_gn)
