cmake_minimum_required(VERSION 3.25)
project(sphconv VERSION 0.1 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release unless the user chose a build type (-DCMAKE_BUILD_TYPE=Debug is kept
# as given) or uses a multi-configuration generator, which has none.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release if none is given)" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt without the errno branch (nothing here reads errno), so that the pair
# loops' square roots vectorise; results are unchanged (IEEE sqrt either way).
add_compile_options(-fno-math-errno)

# Every dependency is a Debian package (scripts/install-deps installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)           # Boost.Math is header-only
find_package(GSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)      # summary.json, provenance.json, bench (lib/harness/json.hpp)
# BUILD_TESTING=OFF (CTest's own switch) builds the libraries and the CLI only,
# without GoogleTest.
option(BUILD_TESTING "Build the tests (needs GoogleTest)" ON)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()
find_package(benchmark QUIET)
# Threads inside a run (the pair loops, lib/method/slab_schedule.hpp): libgomp with
# g++, libomp with clang (scripts/install-deps).
find_package(OpenMP REQUIRED)

option(SPHCONV_ONLY_REFERENCE "Build reference/ and its tests only" OFF)

# -O3 -march=native instead of -O2 (this machine's vector units everywhere;
# the binary then runs only on CPUs like it).  The default build's pair loops
# use the vector units too, through copies chosen at load time
# (lib/method/isa_clones.hpp).  The regression baselines hold either way
# (tests/baselines/README.md gives the spread).
option(SPHCONV_NATIVE "Build with -O3 -march=native" OFF)
if(SPHCONV_NATIVE)
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer for everything (g++ or clang):
# any undefined behaviour aborts the run (no recovery), so a test that hits
# one fails.  scripts/sanitize-check builds and runs the fast tests this way.
option(SPHCONV_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
# The libFuzzer target of the scene reader (tests/fuzz/); clang only.
option(SPHCONV_FUZZ "Build the libFuzzer target tests/fuzz (clang, implies the sanitizers)" OFF)
set(SPHCONV_SANITIZER_FLAGS "")
if(SPHCONV_SANITIZE)
  # -O1: g++ compiles the instrumented code ~1.5x faster than at -O2 (the
  # build is most of the sanitizer step's time); no NDEBUG, so Eigen's index
  # checks on fixed-size vectors (which ASan cannot see inside an array of
  # them) are on as well.
  # Boost's own asserts stay off: Boost 1.74's tanh_sinh (used by
  # reference/piece_integral.hpp) overwrites its left-end abscissa (a missing
  # `else`, tanh_sinh.hpp:182-194), so `position != a` fails on a round-off
  # tie; without the assert it evaluates the bounded integrand at the end
  # point, with a weight below round-off.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DBOOST_DISABLE_ASSERTS")
endif()
if(SPHCONV_SANITIZE OR SPHCONV_FUZZ)
  # -g1: line tables only, enough for the sanitizers' stack traces.
  set(SPHCONV_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
endif()
if(SPHCONV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPHCONV_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage instrumentation for every object; only the fuzz target links
  # libFuzzer's main (-fsanitize=fuzzer, tests/fuzz/CMakeLists.txt).
  list(APPEND SPHCONV_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
endif()
add_compile_options(${SPHCONV_SANITIZER_FLAGS})
add_link_options(${SPHCONV_SANITIZER_FLAGS})

# The compiler and flags go into every provenance record.
# The flags of the build type in use (a Debug or custom build used to be
# recorded with the Release flags).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type}}" _type_flags)
set(SPHCONV_BUILD_INFO "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}: ${_type_flags}")
if(SPHCONV_SANITIZER_FLAGS)
  list(JOIN SPHCONV_SANITIZER_FLAGS " " _flags)
  string(APPEND SPHCONV_BUILD_INFO " ${_flags}")
endif()
# The parts the sanitized build compiles at -O0 (why: lib/CMakeLists.txt,
# cli/CMakeLists.txt), read there and named in the build's record: the pair
# loops' source, the harness and the command line.
if(SPHCONV_SANITIZE)
  set(SPHCONV_SANITIZE_O0 method/flux_kernel.cpp sphconv_harness_shared sphconv)
  list(JOIN SPHCONV_SANITIZE_O0 ", " _o0)
  string(APPEND SPHCONV_BUILD_INFO " (-O0: ${_o0})")
endif()

# What lib/harness/provenance.cpp records at run time besides the commit (which it
# reads then from git in this source tree): the build type, the flags of the
# compiler command (CMAKE_CXX_FLAGS, the build type's flags, the sanitizer
# flags) and the options every target adds.
string(STRIP "${_type_flags} ${SPHCONV_SANITIZER_FLAGS}" SPHCONV_CXX_FLAGS)
list(JOIN SPHCONV_CXX_FLAGS " " SPHCONV_CXX_FLAGS)
get_directory_property(_options COMPILE_OPTIONS)
list(JOIN _options " " SPHCONV_COMPILE_OPTIONS)
set(SPHCONV_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} (${CMAKE_CXX_COMPILER})")

# What cmake --install covers (cmake/install.cmake): not the instrumented
# builds (sanitizers, fuzzing), and not a reference-only build.
if(NOT SPHCONV_ONLY_REFERENCE AND NOT SPHCONV_SANITIZE AND NOT SPHCONV_FUZZ)
  set(SPHCONV_INSTALLABLE ON)
endif()

add_subdirectory(reference)   # exact solutions; depends on nothing in lib/
if(NOT SPHCONV_ONLY_REFERENCE)
  add_subdirectory(lib)       # the SPH library
  add_subdirectory(cli)       # the sphconv executable
  add_subdirectory(bench)     # Google Benchmark of the pair loop
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
  if(SPHCONV_FUZZ AND NOT SPHCONV_ONLY_REFERENCE)
    add_subdirectory(tests/fuzz)
  endif()
endif()

# cmake --install: the CLI, the three libraries with their headers, the
# studies and plot scripts, and the package files (cmake/install.cmake).
if(SPHCONV_INSTALLABLE)
  include(cmake/install.cmake)
endif()
