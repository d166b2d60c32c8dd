# The physics library: the event-driven engine, its stopping rules, the tap
# cycle and the plain scene they run (Scene.h). No files, JSON or SQLite:
# engine/store reads and writes scenes and runs.
add_library(tapsim_physics STATIC
  Dynamics.cpp
  Grains.cpp
  Settler.cpp
  StoppingRules.cpp
  System.cpp
  TapCycle.cpp
)
target_include_directories(tapsim_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# TapCycle.cpp throws InputError (io/Errors.h, a header only): nothing of io is linked.
target_include_directories(tapsim_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)
add_subdirectory(io)
add_subdirectory(store)
add_subdirectory(analysis)
