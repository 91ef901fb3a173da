# sim/ holds two floors (docs/ARCHITECTURE.md): core/, the ground floor every part stands on, and
# truth/, the truth simulation, which nothing in flight or sensor code may reach.
add_subdirectory(core)
add_subdirectory(truth)
