# Persistence and configuration of runs: scene files (SceneFile, the physics'
# Scene with its JSON) and run files (RunFile, SQLite; RunTables: what a
# file is, its timings).
add_library(tapsim_store STATIC
  RunFile.cpp
  RunTables.cpp
  SceneFile.cpp
)
target_include_directories(tapsim_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tapsim_store PUBLIC tapsim_physics tapsim_io PRIVATE SQLite::SQLite3)
# The archive entry's format (ArchiveEntry: pack, check, compare), which
# reads the analysis tables through the analysis library.
add_library(tapsim_archive STATIC ArchiveEntry.cpp)
target_link_libraries(tapsim_archive PUBLIC tapsim_store tapsim_analysis)
