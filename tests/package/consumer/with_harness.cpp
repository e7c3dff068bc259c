// sphconv::harness: a scene file read and run as `sphconv run` does, its L¹
// error against the exact solution printed.
#include <cstdio>

#include "lib/harness/run.hpp"
#include "lib/harness/scene.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: with_harness SCENE.toml\n");
    return 2;
  }
  const sphconv::Scene scene = sphconv::load_scene(argv[1]);
  const sphconv::RunResult r = sphconv::run_scene(scene);
  if (!r.errors) return 1;
  std::printf("particles %zu steps %ld l1 %.6e\n", r.particles, r.steps, r.errors->l1);
  return 0;
}
