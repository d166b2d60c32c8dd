# Persistence and configuration, the general part: the InputError every layer
# throws (Errors.h), files written whole (AtomicFile), validated JSON
# (JsonReader), comma-separated lists (ItemList), SQLite (Sqlite; a table's
# rows by column name: TableReader), SHA-256 (Sha256, nettle's). Nothing of
# the physics.
add_library(tapsim_io STATIC
  AtomicFile.cpp
  ItemList.cpp
  JsonReader.cpp
  Sha256.cpp
  Sqlite.cpp
  TableReader.cpp
)
target_include_directories(tapsim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tapsim_io PRIVATE ${NETTLE_INCLUDE_DIR})
target_link_libraries(tapsim_io PUBLIC nlohmann_json::nlohmann_json PRIVATE SQLite::SQLite3 ${NETTLE_LIBRARY})
