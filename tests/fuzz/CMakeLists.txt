# The libFuzzer target of the scene reader and the particle setup
# (SPHCONV_FUZZ=ON with clang; tests/fuzz/README.md).  Everything else is
# compiled with -fsanitize=fuzzer-no-link (top-level CMakeLists.txt); this
# executable links libFuzzer's main.
add_executable(scene_fuzz scene_fuzz.cpp)
target_link_libraries(scene_fuzz PRIVATE sphconv_harness)
target_link_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
