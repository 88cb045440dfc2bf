/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the shear-stress tensor of the paper, eq. (10). Depends on Eigen only.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_VISCOUS_STRESS_H
#define SPH_GODUNOV_VISCOUS_STRESS_H

#include <Eigen/Core>

namespace SPHGodunov {

/// Trace factor of eq. (10): 2/3 for a 3D fluid (the paper, also for its plane 2D flows),
/// 2/d for a truly d-dimensional fluid (docs/theory.md section 1).
inline double trace_factor(bool fluid_is_3d, int dim)
{
  return fluid_is_3d ? 2.0 / 3.0 : 2.0 / dim;
}

/// sigma^{ab} = G^{ab} + G^{ba} - f delta^{ab} G^{cc}, G^{ab} = dv^a/dx^b (eq. 10, bulk part omitted).
inline Eigen::Matrix3d shear_stress(const Eigen::Matrix3d &velocity_gradient, double trace_fac,
                                    int dim)
{
  Eigen::Matrix3d sigma = velocity_gradient + velocity_gradient.transpose();
  const double div = velocity_gradient.trace();
  for (int a = 0; a < dim; ++a) sigma(a, a) -= trace_fac * div;
  return sigma;
}

}    // namespace SPHGodunov

#endif
