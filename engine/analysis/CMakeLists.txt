# The analysis library: observables of static packings (bulk window and rho,
# contacts, Delaunay free volumes, arches and their following, six-fold order,
# mobility) and their tables in the run file. CGAL is used in Delaunay.cpp only.
find_package(CGAL REQUIRED)

add_library(tapsim_analysis STATIC
  Analysis.cpp
  AnalysisSettings.cpp
  AnalysisStore.cpp
  ArchTracking.cpp
  Arches.cpp
  Contacts.cpp
  Delaunay.cpp
  FreeVolumes.cpp
  Order.cpp
  Window.cpp
)
target_include_directories(tapsim_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tapsim_analysis PUBLIC tapsim_physics tapsim_io PRIVATE CGAL::CGAL SQLite::SQLite3)
