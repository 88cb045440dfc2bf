/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the shear-stress tensor of the paper, eq. (10), and the pair
   coefficients of the viscous operators. Depends on Eigen only.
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

/// The pairwise harmonic mean 2 a b / (a + b) of two dynamic viscosities, 0 when both are 0
/// (`viscosity harmonic`, docs/theory.md section 3).
inline double harmonic_mean(double a, double b)
{
  const double sum = a + b;
  return sum > 0.0 ? 2.0 * a * b / sum : 0.0;
}

/// The single sum's pair coefficient C_ij = (eta_i + eta_j)/(rho_i rho_j) (F_i + F_j)/2, with
/// grad_i W = F (x_i - x_j): a_i += m_j C_ij (v_i - v_j) is nu Laplacian v (Morris, Fox & Zhu
/// 1997; docs/theory.md section 3). Symmetric in i and j, and <= 0 since F <= 0. It takes the
/// specific volumes V = 1/rho, so that a pair multiplies where it would divide.
inline double single_sum_coefficient(double eta_i, double eta_j, double vol_i, double vol_j,
                                     double f_i, double f_j)
{
  return (eta_i + eta_j) * (vol_i * vol_j) * 0.5 * (f_i + f_j);
}

}    // namespace SPHGodunov

#endif
