// The pair loops three times in one binary: for the x86-64 baseline (SSE2,
// two doubles a vector), AVX2 (four) and AVX-512 (eight), the copy chosen
// when the program loads by the CPU it runs on (g++'s target_clones: an
// ifunc resolver, one indirect call per row or chunk of pairs).  The default
// build thus uses the vector units of the machine without -march=native, and
// stays a binary that runs on any x86-64.
//
// The same bits from every copy: no a·b + c is contracted into an FMA
// (-ffp-contract=off on the method layer, lib/CMakeLists.txt) and no sum is
// reassociated, so the copies do the same IEEE operations in the same order
// (tests/lib/flux_kernel_bits_test.cpp against plain scalar loops).
// particles.csv is bitwise the same as with the -O2 loops before the clones
// (six scenes: lattice, stored, moving, ghosts, forces, finite volumes), and
// so are the checksums of `sphconv bench`.  Measured on the benchmark's 2D
// lattice (docs/performance.md), one core, M pairs/s, the -O2 loops → the
// clones: lattice Rusanov 443 → 1385–1584, Godunov 241 → 558–645; stored
// Rusanov 424 → 508–516, Godunov 301 → 408–430.
//
// Empty where it cannot or need not apply: another compiler or
// architecture, or a build whose flags already enable AVX2
// (-DSPHCONV_NATIVE=ON on this machine).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define SPHCONV_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SPHCONV_VECTOR_CLONES
#endif
