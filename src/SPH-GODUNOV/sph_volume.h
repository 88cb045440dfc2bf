/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: V^2_ij(h), the integral of the squared specific volume along
   the pair axis (Inutsuka 2002, eqs. 61-64; docs/theory.md section 2).
   Dependency free.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_VOLUME_H
#define SPH_GODUNOV_VOLUME_H

#include <cmath>
#include <type_traits>

namespace SPHGodunov {

enum class VolumeInterpolation { Point, Linear, Cubic };

/// Linear interpolation of V = 1/rho between the pair, integrated against a 1D Gaussian of
/// variance h^2/4 centred on the midpoint: V^2 = D^2 + C^2 h^2/4 with C = (V_i - V_j)/Delta,
/// D = (V_i + V_j)/2. Takes inv_delta2 = 1/Delta^2, 0 for coincident particles (no slope):
/// C^2 needs no square root.
inline double volume_squared_linear(double vol_i, double vol_j, double inv_delta2, double h)
{
  const double difference = vol_i - vol_j;
  const double mean = 0.5 * (vol_i + vol_j);
  return mean * mean + 0.25 * difference * difference * inv_delta2 * h * h;
}

/// 1/Delta^2 for the volume forms: 0 for coincident particles
inline double inverse_square_separation(double delta2) { return delta2 > 0.0 ? 1.0 / delta2 : 0.0; }

/// An end slope whose change of V over the pair, |V'| Delta, is below this fraction of V is
/// round-off (a particle with a symmetric neighbourhood): it counts as zero, so that its sign
/// cannot switch between the cubic and the linear form.
constexpr double CUBIC_SLOPE_ROUNDOFF = 1.0e-10;

/// Cubic Hermite interpolation of V matching V and V' = dV/ds at both ends (s along
/// e_ij = (x_i - x_j)/Delta, 0 at the midpoint), integrated against the same Gaussian
/// (moments h^2/4, 3h^4/16, 15h^6/64); falls back to linear where V'_i V'_j < 0.
inline double volume_squared_cubic(double vol_i, double vol_j, double dvol_i, double dvol_j,
                                   double delta, double h)
{
  if (std::fabs(dvol_i) * delta < CUBIC_SLOPE_ROUNDOFF * vol_i) dvol_i = 0.0;
  if (std::fabs(dvol_j) * delta < CUBIC_SLOPE_ROUNDOFF * vol_j) dvol_j = 0.0;
  if (dvol_i * dvol_j < 0.0 || delta <= 0.0)
    return volume_squared_linear(vol_i, vol_j, inverse_square_separation(delta * delta), h);
  const double A = -2.0 * (vol_i - vol_j) / (delta * delta * delta) + (dvol_i + dvol_j) / (delta * delta);
  const double B = (dvol_i - dvol_j) / (2.0 * delta);
  const double C = 1.5 * (vol_i - vol_j) / delta - 0.25 * (dvol_i + dvol_j);
  const double D = 0.5 * (vol_i + vol_j) - 0.125 * (dvol_i - dvol_j) * delta;
  const double h2 = h * h;
  return D * D + (C * C + 2.0 * B * D) * 0.25 * h2 + (B * B + 2.0 * A * C) * 0.1875 * h2 * h2 +
      A * A * (15.0 / 64.0) * h2 * h2 * h2;
}

/// The two weights V^2_ij(h_i) and V^2_ij(h_j) of a pair.
struct PairVolumes {
  double at_hi;
  double at_hj;
};

/// GPH (Cha & Whitworth 2003) treats the neighbours as point masses: V^2_ij(h_k) = 1/rho_k^2.
/// The pair loops pass the particles' specific volumes V = 1/rho, which they have at hand,
/// and 1/Delta^2 (inverse_square_separation), so that a pair needs neither a division nor a
/// square root for the point and the linear forms.
inline PairVolumes point_or_linear_volumes(VolumeInterpolation kind, double vol_i, double vol_j,
                                           double inv_delta2, double h_i, double h_j)
{
  if (kind == VolumeInterpolation::Point) return {vol_i * vol_i, vol_j * vol_j};
  return {volume_squared_linear(vol_i, vol_j, inv_delta2, h_i),
          volume_squared_linear(vol_i, vol_j, inv_delta2, h_j)};
}

/// Any of the three forms; the cubic one also takes Delta and the slopes
/// drho_i, drho_j = grad rho . e_ij.
inline PairVolumes pair_volumes(VolumeInterpolation kind, double vol_i, double vol_j,
                                double delta, double inv_delta2, double h_i, double h_j,
                                double drho_i, double drho_j)
{
  if (kind != VolumeInterpolation::Cubic)
    return point_or_linear_volumes(kind, vol_i, vol_j, inv_delta2, h_i, h_j);
  const double dvol_i = -drho_i * vol_i * vol_i, dvol_j = -drho_j * vol_j * vol_j;
  return {volume_squared_cubic(vol_i, vol_j, dvol_i, dvol_j, delta, h_i),
          volume_squared_cubic(vol_i, vol_j, dvol_i, dvol_j, delta, h_j)};
}

/// Calls body(std::integral_constant<VolumeInterpolation, kind>()) for the form given, so that
/// a pair loop is compiled once per form and tests none per pair.
template <class Body> void with_volume(VolumeInterpolation kind, Body &&body)
{
  using VI = VolumeInterpolation;
  if (kind == VI::Point)
    body(std::integral_constant<VI, VI::Point>());
  else if (kind == VI::Cubic)
    body(std::integral_constant<VI, VI::Cubic>());
  else
    body(std::integral_constant<VI, VI::Linear>());
}

}    // namespace SPHGodunov

#endif
