# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The shock-tube set-ups of the examples and their error norms against the exact solution."""

import numpy as np

from .riemann import sample

SOD = {"left": (1.0, 0.0, 1.0), "right": (0.125, 0.0, 0.1), "gamma": 1.4}


def from_lammps_sph(dump):
    """A dump of in.sod.lammps-sph (LAMMPS's SPH package: c_rho, energy per particle c_esph)
    in the columns of SPH-GODUNOV's dumps (d_rho, specific energy d_u)."""
    result = dict(dump)
    result["d_rho"] = dump["c_rho"]
    result["d_u"] = dump["c_esph"] / dump["mass"]
    return result


def l1_errors(dump, t, problem=SOD, xmax=0.4):
    """Mean |q - exact| over the particles with |x| < xmax (the region the mirror tube of the
    periodic set-up does not reach), for rho, v_x and p = (gamma - 1) rho u."""
    x = dump["x"]
    inside = np.abs(x) < xmax
    rho, v, p = sample(x[inside] / t, problem["left"], problem["right"], problem["gamma"])
    pressure = (problem["gamma"] - 1.0) * dump["d_rho"] * dump["d_u"]
    return {"rho": float(np.mean(np.abs(dump["d_rho"][inside] - rho))),
            "v": float(np.mean(np.abs(dump["vx"][inside] - v))),
            "p": float(np.mean(np.abs(pressure[inside] - p)))}
