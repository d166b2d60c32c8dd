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
  Statistics.cpp
)
target_include_directories(tapsim_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tapsim_fit PUBLIC GSL::gsl tapsim_io)
# The fit version (fit/VERSION, also read by the budget's Make fragment) names
# cached fits and stored budget results: bumped when a fit's numbers can
# change (tests/fit/golden_fit guards it), so that an edit that changes none
# (a comment, a message, a check of bad input) keeps every archived fit.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/VERSION tapsim_fit_version LIMIT_COUNT 1)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/VERSION)
target_compile_definitions(tapsim_fit PUBLIC TAPSIM_FIT_VERSION="${tapsim_fit_version}")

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
