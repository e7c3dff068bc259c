// The pair loops twice in one binary: for the x86-64 baseline (SSE2, two
// doubles a vector) and for AVX2 (four), the copy chosen when the program
// loads by the CPU it runs on (g++'s target_clones: an ifunc resolver, one
// indirect call per row or chunk of pairs).  The default build thus uses
// the vector units of the machine without -march=native, and stays a binary
// that runs on any x86-64.
//
// AVX2 without FMA: the clones do the same IEEE operations in the same
// order (no a·b + c is contracted, no sum reassociated), so they give the
// same bits; the checksums of `sphconv bench` are equal for both and for the
// -O2 loops before the clones.  Measured on the 2D lattice of the benchmark
// (docs/performance.md): the lattice loop 1.9× faster (Rusanov 446 → 874,
// Godunov 252 → 488 M pairs/s on one core), stored pairs ~1.07×.
//
// Empty where it cannot or need not apply: another compiler or
// architecture, or a build whose flags already enable AVX2
// (-DSPHCONV_NATIVE=ON on this machine).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define SPHCONV_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SPHCONV_AVX2_CLONES
#endif
