add_executable(fit main.cpp)
target_link_libraries(fit PRIVATE tapsim_cli tapsim_fit)
set_target_properties(fit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
