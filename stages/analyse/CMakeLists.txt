add_executable(analyse main.cpp)
target_link_libraries(analyse PRIVATE tapsim_cli tapsim_store tapsim_analysis)
set_target_properties(analyse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
