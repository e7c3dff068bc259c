cmake_minimum_required(VERSION 3.25)
project(sphconv VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)

# Every dependency is a Debian package (scripts/install-deps installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)           # Boost.Math is header-only
find_package(GSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# The compiler and flags go into every provenance record.
set(SPHCONV_BUILD_INFO "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")

option(SPHCONV_ONLY_REFERENCE "Build reference/ and its tests only" OFF)

execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SPHCONV_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SPHCONV_GIT_COMMIT)
  set(SPHCONV_GIT_COMMIT "unknown")
endif()

add_subdirectory(reference)   # exact solutions; depends on nothing in lib/
if(NOT SPHCONV_ONLY_REFERENCE)
  add_subdirectory(lib)       # the SPH library
  add_subdirectory(cli)       # the sphconv executable
  add_subdirectory(bench)     # Google Benchmark of the pair loop
endif()

enable_testing()
add_subdirectory(tests)
