cmake_minimum_required(VERSION 3.25)
project(tapsim VERSION 0.1.0 LANGUAGES CXX)

# Results must be bit-for-bit reproducible: no contraction of a*b+c into FMA,
# no -ffast-math, the same flags for every build type.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic
                    -Wshadow -Wconversion -Wno-sign-conversion)

find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# SHA-256 (engine/io/Sha256.cpp): nettle, Debian's nettle-dev.
find_path(NETTLE_INCLUDE_DIR nettle/sha2.h REQUIRED)
find_library(NETTLE_LIBRARY nettle REQUIRED)
# Options and --help of every stage (stages/common/Cli.h): CLI11, Debian's libcli11-dev.
find_package(CLI11 2 CONFIG REQUIRED)

enable_testing()
add_subdirectory(engine)
add_subdirectory(fit)
add_subdirectory(stages)
add_subdirectory(tests)
