add_executable(sphconv main.cpp)
target_link_libraries(sphconv PRIVATE sphconv_lib CLI11::CLI11)
