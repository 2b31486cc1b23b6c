// Function multi-versioning for the hot kernels. The default build must run on any
// x86-64 (no -march=native), yet the bond loops gain 40-60 % from AVX2/FMA or AVX-512.
// PERIPORO_MULTIVERSION compiles a function for x86-64-v4, x86-64-v3 and the baseline,
// and the loader picks the best one for the CPU once (GNU ifunc). Results are bitwise
// identical for any number of threads on one machine; machines with different vector
// units may differ in the last bits (fused multiply-add).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(PERIPORO_NO_MULTIVERSION)
#define PERIPORO_MULTIVERSION __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define PERIPORO_MULTIVERSION
#endif

#define PERIPORO_ALWAYS_INLINE inline __attribute__((always_inline))
