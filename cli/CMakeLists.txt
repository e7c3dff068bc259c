add_executable(sphconv main.cpp)
target_link_libraries(sphconv PRIVATE sphconv_harness CLI11::CLI11)
target_compile_definitions(sphconv PRIVATE SPHCONV_VERSION="${PROJECT_VERSION}")
