/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the gravity of a point mass with Plummer softening, and the
   step limit of an acceleration. Dependency free.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_POINT_MASS_H
#define SPH_GODUNOV_POINT_MASS_H

#include <cmath>

namespace SPHGodunov {

/// phi = -GM / sqrt(|d|^2 + eps^2), a = -GM d / (|d|^2 + eps^2)^(3/2), d the displacement
/// from the mass (docs/fix_sph_godunov_gravity.rst)
struct PointMass {
  double gm;
  double softening2;    // eps^2

  /// 1/sqrt(|d|^2 + eps^2) from |d|^2
  double inverse_distance(double d2) const { return 1.0 / std::sqrt(d2 + softening2); }
  double potential(double d2) const { return -gm * inverse_distance(d2); }
  /// a = factor * d
  double acceleration_factor(double d2) const
  {
    const double inv = inverse_distance(d2);
    return -gm * inv * inv * inv;
  }
  /// |a| at the distance sqrt(d2)
  double acceleration(double d2) const { return -acceleration_factor(d2) * std::sqrt(d2); }
};

/// the step over which an acceleration |a| moves a particle by a fraction of h:
/// dt = c sqrt(h / |a|) (Phantom's force criterion, c = 0.25); infinite for a = 0
inline double acceleration_step_limit(double c, double h, double accel)
{
  return accel > 0.0 ? c * std::sqrt(h / accel) : INFINITY;
}

}    // namespace SPHGodunov

#endif
