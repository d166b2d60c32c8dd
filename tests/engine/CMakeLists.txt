# Kernels and rules on hand-made inputs.
foreach(t collision dynamics event_tree random)
  tapsim_add_test(engine_${t} test_${t}.cpp LIBS tapsim_physics LABELS unit)
endforeach()
tapsim_add_test(engine_sha256 test_sha256.cpp LIBS tapsim_io LABELS unit)
# Whole settlings and taps of up to 1000 disks (minutes).
tapsim_add_test(engine_settle test_settle.cpp LIBS tapsim_physics LABELS integration)
tapsim_add_test(engine_system test_system.cpp LIBS tapsim_physics LABELS integration)
tapsim_add_test(engine_stopping test_stopping.cpp LIBS tapsim_physics tapsim_io LABELS integration)

target_compile_definitions(engine_stopping PRIVATE TAPSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")

tapsim_add_test(engine_runfile test_runfile.cpp LIBS tapsim_runs LABELS integration)
target_compile_definitions(engine_runfile PRIVATE TAPSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")

add_test(NAME engine_kill_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/../data/kill_scene.json)
set_tests_properties(engine_kill_resume PROPERTIES LABELS integration)

# Regression tests of issue 16 (bad input, damaged run files, faults).
tapsim_add_test(engine_bad_input test_bad_input.cpp LIBS tapsim_runs LABELS regression)
target_compile_definitions(engine_bad_input PRIVATE TAPSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
add_test(NAME engine_bad_input_stages
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_stages.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/../data/golden_scene.json)
set_tests_properties(engine_bad_input_stages PROPERTIES LABELS regression)

# Regression test of issue 33, N4: run names from the effective parameters.
tapsim_add_test(regression_run_names test_run_names.cpp LIBS tapsim_runs LABELS regression)
target_compile_definitions(regression_run_names PRIVATE TAPSIM_REPO="${PROJECT_SOURCE_DIR}")
