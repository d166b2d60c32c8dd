# Tests of the analysis library and the analyse stage: unit tests on exact
# geometry (equal disks, mixtures, periodic sides, a rough floor) and on the
# arch-following rule; integration tests on a settled 1000-disk packing and on
# run files.
tapsim_add_test(analysis_geometry test_geometry.cpp LIBS tapsim_analysis LABELS unit)
tapsim_add_test(analysis_arches test_arches.cpp LIBS tapsim_analysis LABELS unit)
tapsim_add_test(analysis_mixtures test_mixtures.cpp LIBS tapsim_analysis LABELS unit)
tapsim_add_test(analysis_archtracking test_archtracking.cpp LIBS tapsim_analysis LABELS unit)

# Benchmark (not a test): every observable of one settled 1000-disk packing.
add_executable(analysis_bench analysis_bench.cpp)
target_link_libraries(analysis_bench PRIVATE tapsim_analysis tapsim_cli)
tapsim_add_test(analysis_packing test_packing.cpp LIBS tapsim_analysis LABELS integration)
tapsim_add_test(analysis_stage test_stage.cpp LIBS tapsim_analysis tapsim_runs LABELS integration)
target_compile_definitions(analysis_stage PRIVATE TAPSIM_BIN="${CMAKE_BINARY_DIR}/bin")
add_dependencies(analysis_stage analyse)
