add_executable(fit main.cpp)
target_link_libraries(fit PRIVATE tapsim_cli tapsim_fit)
set_target_properties(fit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The fit code's content names cached fit results (--cache): a changed source
# of fit/ or of this stage gives new names, so no stale result is reused.
file(GLOB fit_code ${PROJECT_SOURCE_DIR}/fit/*.cpp ${PROJECT_SOURCE_DIR}/fit/*.h ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
list(SORT fit_code)
set(fit_code_hashes "")
foreach(f ${fit_code})
  file(SHA256 ${f} h)
  string(APPEND fit_code_hashes "${h}")
endforeach()
string(SHA256 fit_code_hash "${fit_code_hashes}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fit_code})
target_compile_definitions(fit PRIVATE TAPSIM_FIT_CODE_HASH="${fit_code_hash}")
