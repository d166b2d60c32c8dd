add_executable(archive main.cpp Metadata.cpp)
target_link_libraries(archive PRIVATE tapsim_runs tapsim_archive tapsim_fit)  # tapsim_fit: its cached fits (check, fits)
set_target_properties(archive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
