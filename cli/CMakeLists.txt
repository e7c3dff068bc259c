add_executable(sphconv main.cpp)
target_link_libraries(sphconv PRIVATE sphconv_harness CLI11::CLI11)
target_compile_definitions(sphconv PRIVATE SPHCONV_VERSION="${PROJECT_VERSION}")
# Under the sanitizers at -O0, as the harness (lib/CMakeLists.txt): the
# command line's parsing costs nothing at run time, and CLI11's templates
# took 34 s to compile at -O1 there.
if("sphconv" IN_LIST SPHCONV_SANITIZE_O0)
  target_compile_options(sphconv PRIVATE -O0)
endif()
