// SPH-GODUNOV: exp(-x) over an array (see sph_exp_batch.h). Built with -ffast-math and
// -fopenmp-simd (CMakeLists.txt) so that the loop may call a vector exp. On x86-64 it is
// compiled twice, for AVX2 (glibc's 4-wide exp) and for the baseline (2-wide); the loader
// picks the one the processor runs (docs/benchmarks.md: 1.5x faster per exp with AVX2); the
// loader's choice (an ifunc) needs glibc, hence Linux only.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_exp_batch.h"

#include <cmath>

#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__INTEL_COMPILER)
__attribute__((target_clones("avx2", "default")))
#endif
void SPHGodunov::exp_negative_in_place(double *x, int n)
{
#pragma omp simd
  for (int k = 0; k < n; ++k) x[k] = std::exp(-x[k]);
}
