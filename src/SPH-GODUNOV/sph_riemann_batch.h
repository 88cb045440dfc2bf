/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the Riemann solvers' weak jumps for many pairs at once.
   Compiled in its own file, so that on x86-64 it may be built for AVX2 as
   well as for the baseline; dependency free.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_RIEMANN_BATCH_H
#define SPH_GODUNOV_RIEMANN_BATCH_H

#include "sph_riemann.h"

namespace SPHGodunov {

/// The states of n pairs in arrays (left: the neighbour j, right: the host i) with each
/// pair's gamma, for the batch below.
struct RiemannPairBatch {
  const double *rho_left, *u_left, *p_left, *rho_right, *u_right, *p_right, *gamma;
};

/// riemann_exact's weak-jump branch for n pairs at once: weak[k] = 1.0 where the jump is weak,
/// and p[k], u[k] are then riemann_exact's answer to the last bit; the other pairs need
/// riemann_exact itself. One loop without branches, so that the compiler vectorises it and
/// the pairs' square roots and divisions overlap (a pair loop that solves as it goes waits
/// for each pair's chain of them).
void acoustic_star_states(const RiemannPairBatch &batch, int n, double tolerance, double *p,
                          double *u, double *weak);

/// riemann_hllc's weak-jump branch for n pairs at once (detail::hllc_weak_star_state), as
/// acoustic_star_states is the exact solver's: weak[k] = 1.0 where p[k], u[k] are
/// riemann_hllc's answer to the last bit.
void hllc_weak_star_states(const RiemannPairBatch &batch, int n, double *p, double *u,
                           double *weak);

}    // namespace SPHGodunov

#endif
