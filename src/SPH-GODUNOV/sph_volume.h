/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: V^2_ij(h), the integral of the squared specific volume along
   the pair axis (Inutsuka 2002, eqs. 61-64; method-notes section 2).
   Dependency free.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_VOLUME_H
#define SPH_GODUNOV_VOLUME_H

namespace SPHGodunov {

enum class VolumeInterpolation { Point, Linear };

/// Linear interpolation of V = 1/rho between the pair, integrated against a 1D Gaussian of
/// variance h^2/4 centred on the midpoint: V^2 = D^2 + C^2 h^2/4 with C = (V_i - V_j)/Delta,
/// D = (V_i + V_j)/2.
inline double volume_squared_linear(double vol_i, double vol_j, double delta, double h)
{
  const double slope = delta > 0.0 ? (vol_i - vol_j) / delta : 0.0;
  const double mean = 0.5 * (vol_i + vol_j);
  return mean * mean + 0.25 * slope * slope * h * h;
}

/// The two weights V^2_ij(h_i) and V^2_ij(h_j) of a pair.
struct PairVolumes {
  double at_hi;
  double at_hj;
};

/// GPH (Cha & Whitworth 2003) treats the neighbours as point masses: V^2_ij(h_k) = 1/rho_k^2.
inline PairVolumes pair_volumes(VolumeInterpolation kind, double rho_i, double rho_j, double delta,
                                double h_i, double h_j)
{
  const double vol_i = 1.0 / rho_i;
  const double vol_j = 1.0 / rho_j;
  if (kind == VolumeInterpolation::Point) return {vol_i * vol_i, vol_j * vol_j};
  return {volume_squared_linear(vol_i, vol_j, delta, h_i),
          volume_squared_linear(vol_i, vol_j, delta, h_j)};
}

}    // namespace SPHGodunov

#endif
