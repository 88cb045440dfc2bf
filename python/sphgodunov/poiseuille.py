# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Reading and scoring the profiles that examples/poiseuille/in.poiseuille (and its LAMMPS
twin in.poiseuille.lammps-sph) write."""

import numpy as np

from .analytic import poiseuille_velocity
from .dumps import read_dump
from .runs import read_run, snapshot_key


def profiles(folder):
    """{t/t_nu: dump columns} of the profile_<t>.dump snapshots of the last run in folder."""
    _, snapshots = read_run(folder)
    return dict(sorted((snapshot_key(path, "profile_"), read_dump(path)) for path in snapshots))


def l2_error(profile, t_over_tnu, nu, vmax=0.1):
    """Root-mean-square |v_x - the series solution| over the fluid particles, in units of the
    steady peak speed vmax."""
    exact = poiseuille_velocity(profile["y"], t_over_tnu / nu, nu, vmax=vmax)
    return float(np.sqrt(np.mean((profile["vx"] - exact) ** 2)) / vmax)
