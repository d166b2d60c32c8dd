# The executables. Each stage is thin: parse options, call a library, write results.
add_library(tapsim_cli STATIC common/Cli.cpp)
target_include_directories(tapsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(tapsim_cli PUBLIC tapsim_engine)
