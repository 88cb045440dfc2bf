/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the relative-speed (advective) scale of a set of pairs,
   min h_ij / |v_i - v_j| with h_ij = min(h_i, h_j): the integrator keeps
   dt below ccfl times it, so that no two neighbours move by more than a
   fraction ccfl of their smoothing length against each other in one step
   (docs/fix_sph_godunov_integrate.rst). Dependency free.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_RELATIVE_SPEED_H
#define SPH_GODUNOV_RELATIVE_SPEED_H

#include <algorithm>
#include <cmath>
#include <limits>

namespace SPHGodunov {

/// min over the pairs added of h_ij / |v_i - v_j|, kept as the largest squared rate
/// |dv|^2 / h_ij^2: a pair's rate does not depend on the running maximum, so the one
/// loop-carried operation is the max, no longer than the pair loops' own sums of the forces
/// (pairs at rest against each other do not count; the scale is infinite without a moving pair)
struct RelativeSpeedScale {
  double largest_rate_squared = 0.0;

  /// one pair: the smaller of the two smoothing lengths and |v_i - v_j|^2
  void add(double h_min, double relative_speed_squared)
  {
    largest_rate_squared =
        std::max(largest_rate_squared, relative_speed_squared / (h_min * h_min));
  }
  double timescale() const
  {
    return largest_rate_squared > 0.0 ? 1.0 / std::sqrt(largest_rate_squared)
                                      : std::numeric_limits<double>::infinity();
  }
};

}    // namespace SPHGodunov

#endif
