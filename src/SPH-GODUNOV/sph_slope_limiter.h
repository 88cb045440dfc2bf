/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: slope limiters of the second-order Riemann states
   (docs/theory.md section 2, "Second-order Riemann states"). Dependency-free.

   A pair's slope along e_ij is limited against the pair difference D = q_i - q_j
   over the separation Delta; delta = slope * Delta.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_SLOPE_LIMITER_H
#define SPH_GODUNOV_SLOPE_LIMITER_H

#include <algorithm>
#include <cmath>

namespace SPHGodunov {

enum class SlopeLimiter {
  Inutsuka,    // Inutsuka (2002): velocity slopes of opposite sign zeroed, others kept
  Pairwise,    // Iwasaki & Inutsuka (2011), each slope against the pair difference
  Minmod       // each slope at most the pair difference, and of its sign
};

/// Iwasaki & Inutsuka (2011): delta_lim = sgn(D) min(2|D|, |delta|, 2|2 delta - D|) when D,
/// delta and 2 delta - D share a sign, else 0. The half-way value may reach q_i.
inline double pairwise_limited_slope(double slope, double difference, double separation)
{
  const double delta = slope * separation;
  const double third = 2.0 * delta - difference;
  if (difference * delta <= 0.0 || difference * third <= 0.0) return 0.0;
  const double magnitude =
      std::min(std::min(2.0 * std::fabs(difference), std::fabs(delta)), 2.0 * std::fabs(third));
  return std::copysign(magnitude, difference) / separation;
}

/// minmod: delta_lim = sgn(D) min(|D|, |delta|) when D and delta share a sign, else 0. The
/// half-way value stays within half the pair difference of the particle's own, which keeps
/// the jump the Riemann solver sees (and with it its dissipation) at a wave's kink.
inline double minmod_limited_slope(double slope, double difference, double separation)
{
  const double delta = slope * separation;
  if (difference * delta <= 0.0) return 0.0;
  return std::copysign(std::min(std::fabs(difference), std::fabs(delta)), difference) /
      separation;
}

/// A slope whose change over the pair is below this fraction of the pair's scale (the sound
/// speed for velocities) is round-off: it counts as zero in the sign tests below, so that a
/// random sign cannot switch a neighbour's slope on or off (which made results depend on the
/// summation order, hence on the number of MPI ranks, at the 1e-8 level).
constexpr double SLOPE_ROUNDOFF = 1.0e-10;

/// Inutsuka (2002): velocity slopes of opposite signs are both set to zero.
inline void inutsuka_velocity_slopes(double &slope_i, double &slope_j, double separation,
                                     double scale)
{
  const double roundoff = SLOPE_ROUNDOFF * scale;    // compared with |slope| separation
  if (std::fabs(slope_i) * separation < roundoff) slope_i = 0.0;
  if (std::fabs(slope_j) * separation < roundoff) slope_j = 0.0;
  if (slope_i * slope_j < 0.0) slope_i = slope_j = 0.0;
}

template <SlopeLimiter LIMITER>
inline double limited_slope(double slope, double difference, double separation)
{
  if constexpr (LIMITER == SlopeLimiter::Pairwise)
    return pairwise_limited_slope(slope, difference, separation);
  else if constexpr (LIMITER == SlopeLimiter::Minmod)
    return minmod_limited_slope(slope, difference, separation);
  else
    return slope;
}

}    // namespace SPHGodunov

#endif
