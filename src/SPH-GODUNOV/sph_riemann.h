/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the one place that picks the Riemann solver of GSPH's pairs.
   Each solver is a header of its own (sph_riemann_exact.h, sph_riemann_hllc.h)
   with the same two entry points: solve(L, R, gamma), the pair's star state,
   and weak_star_states(batch, n, p, u, weak), its weak jumps for many pairs at
   once. A new solver is one header, one kind and one case in each switch
   below; a kind without its case is a compiler warning (-Wswitch), so that no
   solver takes another's batch. Dependency free.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_RIEMANN_H
#define SPH_GODUNOV_RIEMANN_H

#include "sph_riemann_exact.h"
#include "sph_riemann_hllc.h"

namespace SPHGodunov {

enum class RiemannSolverKind { Exact, HLLC };

/// the solver a pair style chose, with the exact solver's settings
struct RiemannSolver {
  RiemannSolverKind kind;
  ExactRiemannSolver exact;
  HLLCRiemannSolver hllc;

  /// SHOCK: the shock curve of the exact solver; HLLC needs only the sound speeds, which
  /// gamma p / rho gives for both (with a barotropic law's P and gamma)
  template <ShockCurve SHOCK = ShockCurve::Adiabatic>
  RiemannResult solve(const FluidState &L, const FluidState &R, double gamma) const
  {
    switch (kind) {
      case RiemannSolverKind::Exact:
        return exact.solve<SHOCK>(L, R, gamma);
      case RiemannSolverKind::HLLC:
        return hllc.solve(L, R, gamma);
    }
    return exact.solve<SHOCK>(L, R, gamma);    // not reached: every kind has its case
  }

  void weak_star_states(const RiemannPairBatch &batch, int n, double *p, double *u,
                        double *weak) const
  {
    switch (kind) {
      case RiemannSolverKind::Exact:
        return exact.weak_star_states(batch, n, p, u, weak);
      case RiemannSolverKind::HLLC:
        return hllc.weak_star_states(batch, n, p, u, weak);
    }
  }
};

}    // namespace SPHGodunov

#endif
