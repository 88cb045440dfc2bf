# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Analytic solutions the examples and tests compare with (Cha & Wood; docs/theory.md section 1)."""

import numpy as np
from scipy.special import erfc


def couette_velocity(y, t, nu, v0=0.1, L=1.0, nterms=200):
    """Plane Couette start-up, eq. (26) as corrected in docs/theory.md section 1:
    v_x = v0 y/L + sum_n (-1)^n (2 v0/(n pi)) exp(-(n pi/L)^2 nu t) sin(n pi y/L).
    Outside 0 <= y <= L it is the extrapolation the boundary blocks follow."""
    y = np.asarray(y, dtype=float)
    n = np.arange(1, nterms + 1)[:, None]
    series = ((-1.0) ** n * 2.0 * v0 / (n * np.pi) * np.exp(-((n * np.pi / L) ** 2) * nu * t)
              * np.sin(n * np.pi * y[None, :].reshape(1, -1) / L))
    return (v0 * y.reshape(-1) / L + series.sum(axis=0)).reshape(y.shape)


def couette_startup(y, t0, nu, v0=0.1, L=1.0):
    """Start-up profile eq. (29): v_x = v0 erfc((L - y) / (2 sqrt(nu t0)))."""
    return v0 * erfc((L - np.asarray(y, dtype=float)) / (2.0 * np.sqrt(nu * t0)))


def viscous_time(nu, L=1.0):
    """t_nu = L^2 / nu, eq. (28)."""
    return L * L / nu
