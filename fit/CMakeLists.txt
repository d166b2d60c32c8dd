# The maths library: special functions (Mittag-Leffler) and least-squares fits.
find_package(GSL REQUIRED)

add_library(tapsim_fit STATIC
  DataInput.cpp
  Coverage.cpp
  Drift.cpp
  FitJson.cpp
  GslStatus.cpp
  Laws.cpp
  LeastSquares.cpp
  MittagLeffler.cpp
)
target_include_directories(tapsim_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tapsim_fit PUBLIC GSL::gsl tapsim_io PRIVATE SQLite::SQLite3)

# The MPFR reference table of E_{alpha,beta}(-x) (not part of the default build):
#   cmake --build build --target mlf_reference_table
# rebuilds fit/reference/mlf_reference.tsv (write-then-rename).
find_library(TAPSIM_MPFR_LIBRARY mpfr)
find_library(TAPSIM_GMP_LIBRARY gmp)
if(TAPSIM_MPFR_LIBRARY AND TAPSIM_GMP_LIBRARY)
  add_executable(mlf_reference EXCLUDE_FROM_ALL reference/mlfReference.cpp)
  target_link_libraries(mlf_reference PRIVATE ${TAPSIM_MPFR_LIBRARY} ${TAPSIM_GMP_LIBRARY})
  set(table ${CMAKE_CURRENT_SOURCE_DIR}/reference/mlf_reference.tsv)
  add_custom_target(mlf_reference_table
    COMMAND mlf_reference > ${table}.tmp
    COMMAND ${CMAKE_COMMAND} -E rename ${table}.tmp ${table}
    DEPENDS mlf_reference
    COMMENT "mlf_reference: writing ${table}")
endif()
