# The executables. Each stage is thin: parse options, call a library, write results.
# tapsim_cli: options and --help (CLI11), exit statuses (common/Cli); tapsim_runs: running
# taps and naming runs (common/RunDriver, common/RunName), on the run files, and the
# archive's SHA256SUMS (common/Checksums).
add_library(tapsim_cli STATIC common/Cli.cpp)
target_include_directories(tapsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(tapsim_cli PUBLIC tapsim_io CLI11::CLI11 PRIVATE tapsim_store)  # (checkOutput: is it a run file?)
add_library(tapsim_runs STATIC common/RunDriver.cpp common/RunName.cpp common/Checksums.cpp)
target_link_libraries(tapsim_runs PUBLIC tapsim_cli tapsim_store)

foreach(stage settle tap runinfo plan collect archtrack report budget)
  add_executable(${stage} ${stage}/main.cpp)
  set_target_properties(${stage} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
target_link_libraries(settle PRIVATE tapsim_runs)
target_link_libraries(tap PRIVATE tapsim_runs)
target_link_libraries(runinfo PRIVATE tapsim_runs)
target_link_libraries(plan PRIVATE tapsim_runs tapsim_analysis tapsim_fit)  # checks the scenes' analysis settings; the steady state (fit/Drift.h)
target_link_libraries(collect PRIVATE tapsim_cli tapsim_store tapsim_analysis tapsim_fit)  # tapsim_analysis: the pore histograms and the v0_pore estimator (collect tail); tapsim_fit: the mean and its error
target_link_libraries(archtrack PRIVATE tapsim_cli tapsim_store tapsim_analysis)  # the arch-following rule (ArchTracking.h)
target_link_libraries(report PRIVATE tapsim_cli tapsim_report)
# tapsim_report: the report's page (report/Report.h), from the run files, their rho(t) and the fit results.
add_library(tapsim_report STATIC report/Report.cpp)
target_include_directories(tapsim_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/report)
target_link_libraries(tapsim_report PUBLIC tapsim_runs tapsim_analysis tapsim_fit)
target_link_libraries(budget PRIVATE tapsim_cli tapsim_fit tapsim_budget)  # fits both readings of the paired bootstrap
# tapsim_budget: the budget's store of results (budget/Store.h) and its tables (budget/Tables.h). The budget's
# version (budget/VERSION: bumped when the pairing or the bootstrap changes a
# number) and the fit's name the code of every stored result.
add_library(tapsim_budget STATIC budget/Store.cpp budget/Tables.cpp)
target_include_directories(tapsim_budget PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/budget)
target_link_libraries(tapsim_budget PUBLIC tapsim_io tapsim_fit)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/budget/VERSION tapsim_budget_version LIMIT_COUNT 1)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/budget/VERSION)
target_compile_definitions(tapsim_budget PRIVATE TAPSIM_BUDGET_VERSION="${tapsim_budget_version}")
# claims: the study's claims judged on the results (tapsim_claims: the rules and their inputs)
add_library(tapsim_claims STATIC claims/Claims.cpp claims/ClaimFiles.cpp)
target_include_directories(tapsim_claims PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/claims)
target_link_libraries(tapsim_claims PUBLIC tapsim_fit)
add_executable(claims claims/main.cpp)
set_target_properties(claims PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(claims PRIVATE tapsim_cli tapsim_claims)
add_subdirectory(analyse)
add_subdirectory(fit)
add_subdirectory(archive)
