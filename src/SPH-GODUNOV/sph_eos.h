/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: equations of state. Dependency free.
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

}    // namespace SPHGodunov

#endif
