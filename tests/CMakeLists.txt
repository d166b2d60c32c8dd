# Tests: doctest executables registered with CTest.
find_package(doctest REQUIRED)

add_library(tapsim_doctest_main STATIC doctest_main.cpp)
target_link_libraries(tapsim_doctest_main PUBLIC doctest::doctest)

# Tiers (CTest labels), exactly one on every test (the test tiers_test.sh):
#   unit         kernels, rules, fits and analysis on hand-made or small inputs
#                (`make test-fast`: under 30 s)
#   integration  whole settlings and taps; the stages' executables on run files
#   validation   the engine against physics statements with their sources
#   pipeline     make goals end to end, and the committed results
#   regression   one test per fixed defect
# `make test` runs them all, `ctest --test-dir build -L TIER` one tier.
#
# tapsim_add_test(NAME source... LIBS lib... [LABELS label...] [ARGS arg...]):
# one doctest executable, one CTest test (run with ARGS).
function(tapsim_add_test name)
  cmake_parse_arguments(T "" "" "LIBS;LABELS;ARGS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE tapsim_doctest_main ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

add_subdirectory(engine)
add_subdirectory(fit)
add_subdirectory(analysis)
add_subdirectory(validation)
add_subdirectory(claims)
add_subdirectory(budget)

# Benchmarks print figures; they are not tests (`make bench` runs them).
add_executable(engine_bench bench/engine_bench.cpp)
target_link_libraries(engine_bench PRIVATE tapsim_cli tapsim_physics)

# collect's derived numbers of the figures (v0_pore pooled, A1 and A2) on known inputs.
add_test(NAME collect_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/collect_test.sh ${CMAKE_BINARY_DIR}/bin
                                  ${CMAKE_CURRENT_SOURCE_DIR}/data/golden_scene.json)
set_tests_properties(collect_cli PROPERTIES LABELS integration)

# The pipeline's DAG: reruns decided by content (tests/pipeline/dag_test.sh);
# the smoke scale from nothing, after which `make -n figures` lists no work.
add_test(NAME pipeline_dag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/dag_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME pipeline_smoke_figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/smoke_figures.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# The system beyond the study's (make system): a mixture, periodic sides and a
# rough floor through every stage to a figure, at the smoke scale.
add_test(NAME pipeline_system_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/system_smoke.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(pipeline_dag pipeline_smoke_figures pipeline_system_smoke PROPERTIES LABELS pipeline)
# The archive round trip: make archive, figures from the archive alone, make
# verify, a changed value found, a changed scene re-simulated.
add_test(NAME pipeline_archive
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/archive_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# The committed paper-scale figures against the archive (skipped without one).
add_test(NAME pipeline_paper_figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/paper_figures_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(pipeline_archive PROPERTIES LABELS pipeline)
set_tests_properties(pipeline_paper_figures PROPERTIES SKIP_RETURN_CODE 77 LABELS pipeline)
# The committed uncertainty budget against its store and the archive, and the
# store's keys (tests/pipeline/budget_store_test.sh; skipped without an archive).
add_test(NAME pipeline_budget_store
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/budget_store_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(pipeline_budget_store PROPERTIES SKIP_RETURN_CODE 77 LABELS pipeline)
# Every stored budget result keeps its key: the key budget computes from the
# plan's identity of each equals the one its file carries (and the shell's
# SHA-256 of the same text), and `make -n budget-shifts` lists no work
# (tests/pipeline/budget_keys_test.sh; skipped without an archive).
add_test(NAME pipeline_budget_keys
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/budget_keys_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(pipeline_budget_keys PROPERTIES SKIP_RETURN_CODE 77 LABELS pipeline)
# The pipeline through a one-node Slurm cluster of its own (tests/pipeline/slurm_test.sh);
# skipped, with the reason, where Slurm and munge are not installed (`make
# test` installs Debian's) or the test does not run as root.
add_test(NAME pipeline_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/slurm_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(pipeline_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS pipeline)
# Every test in exactly one tier (tests/tiers_test.sh).
add_test(NAME test_tiers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tiers_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_tiers PROPERTIES LABELS unit)
# .ci/deps.sh on made-up machines: only what is missing is installed.
add_test(NAME ci_deps COMMAND ${PROJECT_SOURCE_DIR}/.ci/deps_test.sh)
set_tests_properties(ci_deps PROPERTIES LABELS unit)

# Regressions of the pipeline, archive and stage options (issue 16), one test
# per defect: tests/pipeline/regression_test.sh CASE (its header lists them).
foreach(defect F1 F2 F3 F4 F9 F10 F13 F14 F15 F16 F21 F22)
  add_test(NAME regression_pipeline_${defect}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/regression_test.sh ${defect} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(regression_pipeline_${defect} PROPERTIES LABELS regression)
endforeach()
# Regressions of issue 33 (the archive's verification, concurrent makes,
# input edges, citation metadata): one test per defect, the same script.
foreach(defect N1 N2 N3 N5 N6 N7 N8)
  add_test(NAME regression_pipeline_${defect}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/regression_test.sh ${defect} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(regression_pipeline_${defect} PROPERTIES LABELS regression)
endforeach()
# N9: the citation metadata read by a YAML 1.1 and a YAML 1.2 reader and as an
# RO-Crate (Debian's python3-yaml and python3-ruamel.yaml, hence /usr/bin/python3).
add_test(NAME regression_citation_N9
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/citation_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(regression_citation_N9 PROPERTIES LABELS regression)
