# Persistence and configuration of runs: scene files (SceneFile, the physics'
# Scene with its JSON) and run files (RunFile, SQLite).
add_library(tapsim_store STATIC
  RunFile.cpp
  SceneFile.cpp
)
target_include_directories(tapsim_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tapsim_store PUBLIC tapsim_physics tapsim_io PRIVATE SQLite::SQLite3)
