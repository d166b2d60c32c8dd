# The executables. Each stage is thin: parse options, call a library, write results.
add_library(tapsim_cli STATIC common/Cli.cpp common/RunDriver.cpp common/RunName.cpp)
target_include_directories(tapsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(tapsim_cli PUBLIC tapsim_engine)

foreach(stage settle tap runinfo plan collect archtrack report)
  add_executable(${stage} ${stage}/main.cpp)
  target_link_libraries(${stage} PRIVATE tapsim_cli)
  set_target_properties(${stage} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
target_link_libraries(plan PRIVATE tapsim_analysis)  # checks the scenes' analysis settings
target_link_libraries(collect PRIVATE tapsim_analysis)  # the v0_pore estimator (collect tail)
target_link_libraries(report PRIVATE tapsim_fit)     # reads fit results
add_subdirectory(analyse)
add_subdirectory(fit)
add_subdirectory(archive)
