# A project of a user of the installed package: it finds sphconv and builds one
# program per exported target (tests/package/run.sh builds and runs them).
cmake_minimum_required(VERSION 3.25)
project(sphconv_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sphconv 0.1 REQUIRED)

add_executable(with_method with_method.cpp)
target_link_libraries(with_method PRIVATE sphconv::method)
add_executable(with_reference with_reference.cpp)
target_link_libraries(with_reference PRIVATE sphconv::reference)
add_executable(with_harness with_harness.cpp)
target_link_libraries(with_harness PRIVATE sphconv::harness)
