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
target_link_libraries(lib_tests PRIVATE sphconv_lib GTest::gtest_main)
# SPHCONV_BINARY: the sphconv executable, for the tests that run it as a child
# process (kill-and-resume of a sweep, exit codes).
target_compile_definitions(lib_tests PRIVATE SPHCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPHCONV_BINARY="$<TARGET_FILE:sphconv>")
add_dependencies(lib_tests sphconv)
gtest_discover_tests(lib_tests DISCOVERY_TIMEOUT 60)
