# lib/: the SPH library.  It uses reference/ only for its quadrature engine
# (cell averages of the initial data (36 i) and the error norms of (23)).
file(GLOB SPHCONV_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphconv_lib STATIC ${SPHCONV_LIB_SOURCES})
target_include_directories(sphconv_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphconv_lib PUBLIC sphconv_reference Eigen3::Eigen Boost::boost GSL::gsl PkgConfig::TOMLPP)
target_compile_definitions(sphconv_lib PRIVATE SPHCONV_BUILD_INFO="${SPHCONV_BUILD_INFO}" SPHCONV_GIT_COMMIT="${SPHCONV_GIT_COMMIT}")
