// SPH-GODUNOV: the second-order Runge-Kutta-Legendre super-time-stepping scheme (RKL2) of
// Meyer, Balsara & Aslam (2014, MNRAS 422, 2102; JCP 257, 594), for dy/dt = L(y) with L the
// viscous forces at fixed positions (docs/theory.md section 6). Dependency-free.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#ifndef SPH_GODUNOV_RKL2_H
#define SPH_GODUNOV_RKL2_H

#include <cmath>

namespace SPHGodunov {

/// s stages are stable for a step tau <= dt_explicit (s^2 + s - 2)/4, dt_explicit the
/// longest stable forward-Euler step
inline double rkl2_step_ratio(int stages)
{
  return (stages * stages + stages - 2) / 4.0;
}

/// the fewest stages (at least 2) that keep a step of ratio tau/dt_explicit stable
inline int rkl2_stages_for(double ratio)
{
  if (!(ratio > 1.0)) return 2;
  const double s = 0.5 * (-1.0 + std::sqrt(9.0 + 16.0 * ratio));
  int stages = static_cast<int>(std::ceil(s - 1.0e-9 * s));
  while (rkl2_step_ratio(stages) < ratio * (1.0 - 1.0e-12)) ++stages;
  return stages;
}

/// the coefficients of stage j (1 <= j <= s):
///   Y_j = mu Y_{j-1} + nu Y_{j-2} + (1 - mu - nu) Y_0 + mu_tilde tau L(Y_{j-1})
///         + gamma_tilde tau L(Y_0)
/// (Meyer et al. 2014, eqs. 16-18); stage 1 is Y_1 = Y_0 + mu_tilde tau L(Y_0)
struct RKL2Stage {
  double mu, nu, mu_tilde, gamma_tilde;
};

inline RKL2Stage rkl2_stage(int stages, int j)
{
  auto b = [](int k) { return k <= 2 ? 1.0 / 3.0 : (k * k + k - 2.0) / (2.0 * k * (k + 1.0)); };
  const double w1 = 4.0 / (stages * stages + stages - 2.0);
  if (j == 1) return {0.0, 0.0, b(1) * w1, 0.0};
  const double mu = (2.0 * j - 1.0) / j * b(j) / b(j - 1);
  const double nu = -(j - 1.0) / j * b(j) / b(j - 2);
  const double mu_tilde = mu * w1;
  return {mu, nu, mu_tilde, -(1.0 - b(j - 1)) * mu_tilde};
}

}    // namespace SPHGodunov

#endif
