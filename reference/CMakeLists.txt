# reference/: exact entropy solutions, cell averages and norms.
# It must not link or include anything from lib/.
file(GLOB SPHCONV_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphconv_reference STATIC ${SPHCONV_REFERENCE_SOURCES})
target_include_directories(sphconv_reference PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphconv>)
add_library(sphconv::reference ALIAS sphconv_reference)
set_target_properties(sphconv_reference PROPERTIES EXPORT_NAME reference)
target_link_libraries(sphconv_reference PUBLIC Boost::boost GSL::gsl)
