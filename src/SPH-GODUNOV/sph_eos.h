/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: equations of state. Dependency free.

   The barotropic laws (isothermal, polytropic, Tait) share one form: the
   shifted pressure P = p + B is a polytrope P = K rho^gamma, so that their
   Riemann problems are solved in P with the wave curves of
   sph_riemann_exact.h (docs/design.md, "Equations of state").
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_EOS_H
#define SPH_GODUNOV_EOS_H

#include <cmath>

namespace SPHGodunov {

/// Ideal gas, eq. (5): p = (gamma - 1) rho u, c = sqrt(gamma p / rho).
struct IdealGas {
  static double pressure(double rho, double u, double gamma) { return (gamma - 1.0) * rho * u; }
  static double sound_speed(double rho, double p, double gamma) { return std::sqrt(gamma * p / rho); }
};

/// Isothermal gas: p = c_s^2 rho, the Riemann problem at gamma = 1.
struct IsothermalGas {
  static double pressure(double rho, double cs) { return cs * cs * rho; }
};

/// A barotropic law p(rho) = K rho^gamma - B, with c^2 = dp/drho = gamma (p + B) / rho:
///  - isothermal(c):            K = c^2, gamma = 1, B = 0
///  - polytropic(K, gamma):     p = K rho^gamma
///  - tait(rho0, c0, gamma):    p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma (Monaghan
///    1994; the law of LAMMPS's sph/taitwater and RHEO's tait/general), c(rho0) = c0
struct BarotropicLaw {
  double K, gamma, B;

  static BarotropicLaw isothermal(double c) { return {c * c, 1.0, 0.0}; }
  static BarotropicLaw polytropic(double K, double gamma) { return {K, gamma, 0.0}; }
  static BarotropicLaw tait(double rho0, double c0, double gamma)
  {
    const double B = rho0 * c0 * c0 / gamma;
    return {B / std::pow(rho0, gamma), gamma, B};
  }

  double shifted_pressure(double rho) const { return K * std::pow(rho, gamma); }
  double pressure(double rho) const { return shifted_pressure(rho) - B; }
  double sound_speed(double rho) const { return std::sqrt(gamma * shifted_pressure(rho) / rho); }
  /// the density at pressure p (p + B > 0)
  double density(double p) const { return std::pow((p + B) / K, 1.0 / gamma); }
};

}    // namespace SPHGodunov

#endif
