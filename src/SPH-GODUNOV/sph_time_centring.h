/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the time-centred Riemann states of second-order GSPH
   (docs/theory.md section 2, "Second-order Riemann states"). Dependency-free.

   A particle's state on a pair's axis (rho, u = v . e, P) and its slopes along e
   become the state at the interface, half the separation Delta away, half a
   step ahead. side = +1 for the left particle j (the interface lies at +Delta/2
   along e), -1 for the right particle i.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_TIME_CENTRING_H
#define SPH_GODUNOV_TIME_CENTRING_H

#include "sph_riemann_common.h"

namespace SPHGodunov {

enum class TimeCentring {
  Inutsuka,    // each state traced along the pair's axis at its sound speed (Inutsuka 2002)
  Hancock      // each particle advanced half a step by its own gradients (MUSCL-Hancock)
};

/// Inutsuka (2002): q + side slope (Delta/2 - c dt/2), the state that the sound wave from the
/// particle brings to the interface. It treats the velocity change along the axis as a 1D
/// compression, also where it is the projection of a shear (divergence-free): a linear shear
/// then meets the Riemann solver as a jump slope c dt, whose dissipation is first order in dt.
inline FluidState inutsuka_interface_state(const FluidState &q, const FluidState &slope,
                                           double side, double separation, double c,
                                           double half_dt)
{
  const double shift = side * (0.5 * separation - c * half_dt);
  return {q.rho + slope.rho * shift, q.u + slope.u * shift, q.p + slope.p * shift};
}

/// MUSCL-Hancock (Toro 2009, Sec. 14.4; in multi-D particle form Hopkins 2015): the particle's
/// state advanced half a step in its own frame by the Lagrangian Euler equations with its own
/// gradients, drho/dt = -rho div v, du/dt = -(grad p . e)/rho, dP/dt = -rho c^2 div v, then
/// moved to the interface, q + dt/2 dq/dt + side slope Delta/2. A linear field of any kind
/// meets the Riemann solver with no jump; a shear changes neither rho nor P.
/// axial_pressure_gradient is grad p . e before any limiter.
inline FluidState hancock_interface_state(const FluidState &q, const FluidState &slope,
                                          double side, double separation, double c,
                                          double divergence, double axial_pressure_gradient,
                                          double half_dt)
{
  const double shift = side * 0.5 * separation;
  const double compression = half_dt * q.rho * divergence;
  return {q.rho - compression + slope.rho * shift,
          q.u - half_dt * axial_pressure_gradient / q.rho + slope.u * shift,
          q.p - compression * c * c + slope.p * shift};
}

}    // namespace SPHGodunov

#endif
