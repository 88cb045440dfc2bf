/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the first-moment correction of SPH gradients (Bonet & Lok
   1999). Dependency free.

   An SPH gradient G = sum_j V_j (q_j - q_i) grad_i W of a linear field
   q = A x is A M with the moment M^cb = -sum_j V_j del^c F del^b
   (grad_i W = F del, del = x_i - x_j), which is the identity only in the
   continuum; G M^-1 is A on any particle arrangement.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_GRADIENT_CORRECTION_H
#define SPH_GODUNOV_GRADIENT_CORRECTION_H

#include <cmath>

namespace SPHGodunov {

/// The least conditioning, det M / (tr M / d)^d, of a first moment that the correction inverts.
/// It is 1 where the neighbours surround the particle evenly, 0.91 to 0.95 for two rows of a
/// lattice, at a free surface or in a corner, 0 where they do not span d dimensions (a single
/// row in 2d, a single plane in 3d) and of order (eps/h)^2 where such a row is displaced by
/// eps: there the inverse would multiply the velocity differences across the row by (h/eps)^2.
/// Measured on a row of 32 particles with a transverse wave: stable and decaying as the
/// uncorrected gradient with any limit from 1e-2 up, growing at 1e-3, blown up (h without
/// bound) at 1e-4 (docs/pair_sph_viscous_double_sum.rst)
constexpr double MOMENT_CONDITIONING_LIMIT = 0.1;

/// det M / (tr M / d)^d of the dim x dim leading block of a 3 x 3 moment (row major), which a
/// first moment of neighbours about a particle (symmetric, positive semi-definite) keeps in
/// [0, 1]
inline double moment_conditioning(const double m[9], int dim)
{
  if (dim == 1) return m[0] > 0.0 ? 1.0 : 0.0;
  if (dim == 2) {
    const double trace = 0.5 * (m[0] + m[4]);
    return trace > 0.0 ? (m[0] * m[4] - m[1] * m[3]) / (trace * trace) : 0.0;
  }
  const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) + m[1] * (m[5] * m[6] - m[3] * m[8]) +
      m[2] * (m[3] * m[7] - m[4] * m[6]);
  const double trace = (m[0] + m[4] + m[8]) / 3.0;
  return trace > 0.0 ? det / (trace * trace * trace) : 0.0;
}

/// inverse of the dim x dim leading block of a 3 x 3 moment (row major); false, and the
/// identity, where the block is ill-conditioned (moment_conditioning below the limit: the
/// neighbours do not span dim dimensions), so that the gradient is left as it is
inline bool invert_moment(const double m[9], int dim, double inverse[9])
{
  for (int k = 0; k < 9; ++k) inverse[k] = (k % 4 == 0) ? 1.0 : 0.0;
  if (!(moment_conditioning(m, dim) >= MOMENT_CONDITIONING_LIMIT)) return false;
  if (dim == 1) {
    inverse[0] = 1.0 / m[0];
    return true;
  }
  if (dim == 2) {
    const double det = m[0] * m[4] - m[1] * m[3];
    inverse[0] = m[4] / det;
    inverse[1] = -m[1] / det;
    inverse[3] = -m[3] / det;
    inverse[4] = m[0] / det;
    return true;
  }
  const double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8],
               c02 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  inverse[0] = c00 / det;
  inverse[1] = (m[2] * m[7] - m[1] * m[8]) / det;
  inverse[2] = (m[1] * m[5] - m[2] * m[4]) / det;
  inverse[3] = c01 / det;
  inverse[4] = (m[0] * m[8] - m[2] * m[6]) / det;
  inverse[5] = (m[2] * m[3] - m[0] * m[5]) / det;
  inverse[6] = c02 / det;
  inverse[7] = (m[1] * m[6] - m[0] * m[7]) / det;
  inverse[8] = (m[0] * m[4] - m[1] * m[3]) / det;
  return true;
}

/// g (3 x 3, [a][b] = d q^a / d x^b, row major) times the inverse moment, in place
inline void correct_gradient(double g[9], const double inverse[9], int dim)
{
  double out[9] = {0.0};
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b)
      for (int c = 0; c < dim; ++c) out[3 * a + b] += g[3 * a + c] * inverse[3 * c + b];
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) g[3 * a + b] = out[3 * a + b];
}

}    // namespace SPHGodunov

#endif
