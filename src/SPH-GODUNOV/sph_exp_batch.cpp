// SPH-GODUNOV: exp(-x) over an array (see sph_exp_batch.h). Built with -ffast-math and
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
// -fopenmp-simd (CMakeLists.txt) so that the loop may call a vector exp.

#include "sph_exp_batch.h"

#include <cmath>

void SPHGodunov::exp_negative_in_place(double *x, int n)
{
#pragma omp simd
  for (int k = 0; k < n; ++k) x[k] = std::exp(-x[k]);
}
