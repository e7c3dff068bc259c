include(GoogleTest)

# Tests of reference/ (exact solutions, quadrature): they link reference only.
file(GLOB REFERENCE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_executable(reference_tests ${REFERENCE_TEST_SOURCES})
target_link_libraries(reference_tests PRIVATE sphconv_reference GTest::gtest_main)
gtest_discover_tests(reference_tests DISCOVERY_TIMEOUT 60)

if(SPHCONV_ONLY_REFERENCE)
  return()
endif()

# Tests of lib/ (the paper's properties of the scheme).
file(GLOB LIB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
add_executable(lib_tests ${LIB_TEST_SOURCES})
target_link_libraries(lib_tests PRIVATE sphconv_harness GTest::gtest_main)
# SPHCONV_BINARY: the sphconv executable, for the tests that run it as a child
# process (kill-and-resume of a sweep, exit codes).
target_compile_definitions(lib_tests PRIVATE SPHCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPHCONV_BINARY="$<TARGET_FILE:sphconv>"
                                             SPHCONV_VERSION="${PROJECT_VERSION}")
add_dependencies(lib_tests sphconv)
# Without contraction, as the method layer is compiled: tests that compare
# bitwise what they compute inline (the scalar loops of
# flux_kernel_bits_test.cpp, pair_flux against the flux's own g) would
# otherwise see g++ fuse a·b + c differently at two sites in a build with
# FMA (-DSPHCONV_NATIVE=ON).
target_compile_options(lib_tests PRIVATE -ffp-contract=off)
# GoogleTest's and Eigen's headers (through the solver's) parsed once, not
# in each file (the Release build of lib_tests: 381 -> 185 CPU s).  Not in
# cli_version_test.cpp: there g++ 12 then warns, falsely (-Warray-bounds in
# char_traits.h), of its chains of std::string operator+.
target_precompile_headers(lib_tests PRIVATE <gtest/gtest.h> <cmath> <vector> <random> <numbers> <string> <algorithm>
                          <fstream> <filesystem> ${PROJECT_SOURCE_DIR}/lib/method/solver.hpp)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lib/cli_version_test.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
gtest_discover_tests(lib_tests DISCOVERY_TIMEOUT 60)

# The two layers of lib/: the method alone links and runs (it links only
# sphconv_method), and no file of lib/method includes the harness or its
# libraries.
add_executable(method_only_test layers/method_only_test.cpp)
target_link_libraries(method_only_test PRIVATE sphconv_method GTest::gtest_main)
gtest_discover_tests(method_only_test DISCOVERY_TIMEOUT 60)
add_test(NAME layers.method_includes_no_harness
         COMMAND sh -c "! grep -rnE '#include [<\"](lib/harness/|toml|nlohmann|CLI)' ${PROJECT_SOURCE_DIR}/lib/method")

# Under the sanitizers (scripts/sanitize-check) the test sources are compiled
# at -O0: most of the instrumented library they call keeps -O1 (its pair
# loops and the harness are at -O0 there too, lib/CMakeLists.txt, which made
# the tests 193 -> 214 s), and their compilation (gtest's macros, at -O1 most
# of the sanitizer build) takes about half the time.
if(SPHCONV_SANITIZE)
  foreach(target reference_tests lib_tests method_only_test)
    target_compile_options(${target} PRIVATE -O0)
  endforeach()
endif()

# The regression label: fresh coarse studies against tests/baselines/, and the
# proof that the check bites (the same check on a library with test-only
# defects, lib/method/fault_injection.hpp).
add_library(sphconv_regression_check STATIC EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/regression/regression_check.cpp)
target_link_libraries(sphconv_regression_check PUBLIC sphconv_harness)
add_library(sphconv_regression_check_faults STATIC EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/regression/regression_check.cpp)
target_link_libraries(sphconv_regression_check_faults PUBLIC sphconv_harness_faults)

add_executable(regression_tests regression/regression_test.cpp regression/regression_check_test.cpp)
target_link_libraries(regression_tests PRIVATE sphconv_regression_check GTest::gtest_main)
target_compile_definitions(regression_tests PRIVATE SPHCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regression TIMEOUT 600)

add_executable(fault_injection_tests regression/fault_injection_test.cpp)
target_link_libraries(fault_injection_tests PRIVATE sphconv_regression_check_faults GTest::gtest_main)
target_compile_definitions(fault_injection_tests PRIVATE SPHCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fault_injection_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regression TIMEOUT 600)

add_executable(regression_tool regression/regression_tool.cpp)
target_link_libraries(regression_tool PRIVATE sphconv_regression_check)
target_compile_definitions(regression_tool PRIVATE SPHCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The malformed corpus (tests/malformed/README.md): each file through the
# command line, its exit code and message checked, nothing written.
file(GLOB MALFORMED_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/malformed/*.toml)
foreach(file ${MALFORMED_FILES})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME malformed.${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/malformed/run.sh $<TARGET_FILE:sphconv> ${file})
  set_tests_properties(malformed.${name} PROPERTIES LABELS malformed TIMEOUT 30)
endforeach()
add_test(NAME malformed.outputs_and_usage
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/malformed/outputs_and_usage.sh $<TARGET_FILE:sphconv>
                 ${CMAKE_CURRENT_SOURCE_DIR}/malformed/good/quick.toml)
set_tests_properties(malformed.outputs_and_usage PROPERTIES LABELS malformed TIMEOUT 60)

# particles.vtu read back by VTK's XML reader (python3-vtk9) and compared
# with particles.csv; skipped (77) only where no python3 imports vtk.
add_test(NAME vtu.read_back COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/vtu/run.sh $<TARGET_FILE:sphconv>
                                     ${CMAKE_CURRENT_SOURCE_DIR}/vtu/tiny-2d.toml)
set_tests_properties(vtu.read_back PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# A sweep's points as separate commands (GNU parallel; the Slurm script's
# batch tasks, run here without Slurm) give the in-process sweep's tables.
foreach(mode parallel slurm)
  add_test(NAME distributed.${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/distributed/run.sh ${mode}
                                            $<TARGET_FILE:sphconv> ${CMAKE_CURRENT_SOURCE_DIR}/distributed/study.toml)
  set_tests_properties(distributed.${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

# The installed package (cmake/install.cmake): install into a temporary
# prefix, build a small consumer project against it, run it.  And a configure
# with BUILD_TESTING=OFF needs no GoogleTest and defines no test target.
if(SPHCONV_INSTALLABLE)
  add_test(NAME package.install_and_consume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/run.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/malformed/good/quick.toml)
  set_tests_properties(package.install_and_consume PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  add_test(NAME package.build_testing_off
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/build_testing_off.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.build_testing_off PROPERTIES TIMEOUT 300)
endif()
target_precompile_headers(reference_tests PRIVATE <gtest/gtest.h> <cmath> <vector> <random> <numbers> <string> <algorithm> <memory> ${PROJECT_SOURCE_DIR}/reference/catalogue.hpp ${PROJECT_SOURCE_DIR}/reference/quadrature.hpp)
