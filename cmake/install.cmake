# cmake --install BUILD [--prefix DIR] installs
#   bin/sphconv                                the command line
#   lib/libsphconv_{method,harness,reference}.a
#   include/sphconv/{lib/method,lib/harness,reference}/*.hpp
#                                              (the headers keep the paths the
#                                              sources include them by)
#   lib/cmake/sphconv/                         sphconvConfig.cmake: the targets
#                                              sphconv::method, sphconv::harness,
#                                              sphconv::reference and the
#                                              dependencies they need
#   share/sphconv/                             the studies, scenes, plot scripts
#                                              and Makefile.studies (docs/cli.md)
# tests/package checks it: a small project finds the installed package and
# runs the scheme through each target.
include(CMakePackageConfigHelpers)

install(TARGETS sphconv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sphconv_method sphconv_harness sphconv_reference EXPORT sphconvTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir IN ITEMS lib/method lib/harness reference)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphconv/${dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

set(SPHCONV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sphconv)
install(EXPORT sphconvTargets NAMESPACE sphconv:: DESTINATION ${SPHCONV_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sphconvConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sphconvConfig.cmake INSTALL_DESTINATION ${SPHCONV_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphconvConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphconvConfig.cmake ${PROJECT_BINARY_DIR}/sphconvConfigVersion.cmake
        DESTINATION ${SPHCONV_CMAKE_DIR})

# The studies without their results (studies/results is 160 MB of committed
# tables and plots; a user reruns what they need), and what Makefile.studies
# reads to run and plot them.
set(SPHCONV_DATA_DIR ${CMAKE_INSTALL_DATADIR}/sphconv)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/studies/ DESTINATION ${SPHCONV_DATA_DIR}/studies
        PATTERN results EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plots/ DESTINATION ${SPHCONV_DATA_DIR}/plots)
install(FILES ${PROJECT_SOURCE_DIR}/Makefile.studies DESTINATION ${SPHCONV_DATA_DIR})
