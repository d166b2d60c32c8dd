# Tests of the fit library: unit tests of the special functions and of the
# fits on synthetic data.
tapsim_add_test(fit_mittag_leffler test_mittag_leffler.cpp LIBS tapsim_fit LABELS unit)
target_compile_definitions(fit_mittag_leffler PRIVATE
  TAPSIM_MLF_REFERENCE="${PROJECT_SOURCE_DIR}/fit/reference/mlf_reference.tsv")
# Its slowest case (about 10 s of refits, half of the whole) is a test of its
# own, so that `make test-fast` (ctest -j2) runs the two halves side by side.
set(fit_laws_slow "*a replica started from the fit to all data*")
tapsim_add_test(fit_checks test_checks.cpp LIBS tapsim_fit LABELS unit)
tapsim_add_test(fit_laws test_laws.cpp LIBS tapsim_fit LABELS unit ARGS "--test-case-exclude=${fit_laws_slow}")
add_test(NAME fit_laws_slow COMMAND fit_laws "--test-case=${fit_laws_slow}")
set_tests_properties(fit_laws_slow PROPERTIES LABELS unit)

# Work-precision benchmark (prints numbers, never fails on time; not a test).
add_executable(fit_bench fit_bench.cpp)
target_link_libraries(fit_bench PRIVATE tapsim_fit)
target_compile_definitions(fit_bench PRIVATE
  TAPSIM_MLF_REFERENCE="${PROJECT_SOURCE_DIR}/fit/reference/mlf_reference.tsv")

# The executable: values, a recovered law, bad input (exit 2, nothing written).
add_test(NAME fit_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fit_cli.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fit_cli PROPERTIES LABELS integration)

# The budget executable: known shifts recovered, equal readings exactly 0 +- 0, bad input.
add_test(NAME budget_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/budget_cli.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(budget_cli PROPERTIES LABELS integration)

# The fit version's guard: every law's numbers on fixed data against those of
# fit/VERSION (tests/fit/golden_fit.cpp says what to do when they move).
add_executable(golden_fit golden_fit.cpp)
target_link_libraries(golden_fit PRIVATE tapsim_fit)
add_test(NAME fit_golden COMMAND golden_fit check ${PROJECT_SOURCE_DIR}/tests/data/golden-fits.json)
set_tests_properties(fit_golden PROPERTIES LABELS unit)
