# The physics library: scenes, the event-driven engine, the tap cycle, run files.
add_library(tapsim_engine STATIC
  AtomicFile.cpp
  Dynamics.cpp
  Grains.cpp
  JsonReader.cpp
  RunFile.cpp
  Scene.cpp
  Settler.cpp
  Sha256.cpp
  Sqlite.cpp
  StoppingRules.cpp
  TapCycle.cpp
)
target_include_directories(tapsim_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tapsim_engine PUBLIC nlohmann_json::nlohmann_json SQLite::SQLite3 PRIVATE ${NETTLE_LIBRARY})
target_include_directories(tapsim_engine PRIVATE ${NETTLE_INCLUDE_DIR})
add_subdirectory(analysis)
