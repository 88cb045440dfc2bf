/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: exp(-x) over an array, for the Gaussian kernel sums. Compiled in
   its own file so that the compiler may use a vector exp (glibc's libmvec) for
   it alone; the result differs from std::exp by a few units in the last place.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_EXP_BATCH_H
#define SPH_GODUNOV_EXP_BATCH_H

namespace SPHGodunov {

/// x[k] = exp(-x[k]) for k < n
void exp_negative_in_place(double *x, int n);

}    // namespace SPHGodunov

#endif
