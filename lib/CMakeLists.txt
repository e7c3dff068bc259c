# lib/: the SPH library.  It uses reference/ only for its quadrature engine
# (cell averages of the initial data (36 i) and the error norms of (23)).
file(GLOB SPHCONV_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphconv_lib STATIC ${SPHCONV_LIB_SOURCES})
target_include_directories(sphconv_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphconv_lib PUBLIC sphconv_reference Eigen3::Eigen Boost::boost GSL::gsl PkgConfig::TOMLPP OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_link_libraries(sphconv_lib PRIVATE CLI11::CLI11)  # its version macro only (lib/provenance.cpp)
# The run-time provenance (lib/provenance.hpp): where the source tree is, and
# the build's type, flags and compiler.  On this one file only, so that a
# changed flag string does not recompile the library.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "SPHCONV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";SPHCONV_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";SPHCONV_CXX_FLAGS=\"${SPHCONV_CXX_FLAGS}\";SPHCONV_COMPILE_OPTIONS=\"${SPHCONV_COMPILE_OPTIONS}\";SPHCONV_COMPILER=\"${SPHCONV_COMPILER}\"")
target_compile_definitions(sphconv_lib PRIVATE SPHCONV_BUILD_INFO="${SPHCONV_BUILD_INFO}" SPHCONV_GIT_COMMIT="${SPHCONV_GIT_COMMIT}")

# The same library with the test-only defects of lib/fault_injection.hpp
# compiled in; only tests/regression's fault-injection test links it.
add_library(sphconv_lib_faults STATIC EXCLUDE_FROM_ALL ${SPHCONV_LIB_SOURCES})
target_include_directories(sphconv_lib_faults PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphconv_lib_faults PUBLIC sphconv_reference Eigen3::Eigen Boost::boost GSL::gsl PkgConfig::TOMLPP OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_link_libraries(sphconv_lib_faults PRIVATE CLI11::CLI11)
target_compile_definitions(sphconv_lib_faults PUBLIC SPHCONV_FAULT_INJECTION
                           PRIVATE SPHCONV_BUILD_INFO="${SPHCONV_BUILD_INFO}" SPHCONV_GIT_COMMIT="${SPHCONV_GIT_COMMIT}")
