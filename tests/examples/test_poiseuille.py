# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Poiseuille flow between plates (Morris, Fox & Zhu 1997) against its series solution: the
example inputs examples/poiseuille/in.poiseuille (GSPH with Tait's liquid and the viscosity,
or the viscosity alone) and its LAMMPS twin in.poiseuille.lammps-sph."""

import os

import pytest

from conftest import EXAMPLES, assert_same_columns, by_position, run_lmp
from sphgodunov.poiseuille import l2_error, profiles

FOLDER = os.path.join(EXAMPLES, "poiseuille")


def poiseuille(folder, n, tend, variables=(), name="in.poiseuille", ranks=1):
    """{t: profile} of one run of the example into folder."""
    settings = ["-var", "n", str(n), "-var", "tend", str(tend), "-var", "out", str(folder)]
    for key, value in dict(variables).items():
        settings += ["-var", key, str(value)]
    result = run_lmp(["-in", name, "-log", "none", "-nocite"] + settings, nprocs=ranks,
                     cwd=FOLDER)
    assert result.returncode == 0, result.stdout[-2000:]
    return profiles(str(folder))


RKL2 = {"rkl2": 32, "cvisc": 0.5, "dtmax": 0.02}
# rms |v_x - series| / vmax at n = 16, measured at 0.05 and 0.2 t_nu: GSPH 6.462e-3, 8.984e-3;
# the single sum alone 8.298e-3, 1.783e-2 (noslip walls), 1.239e-3, 7.070e-4 (exact walls);
# LAMMPS 3.419e-2, 1.061e-1. Thresholds 2% above.
# GSPH with eos tait does better than the viscosity alone between the same walls; the exact
# walls (the series continued into the blocks) leave the operators' own error, LAMMPS's
# stationary wall particles a first-order error of the wall's position (docs/validation.md)
CASES = {
    "GSPH eos tait + single sum, rkl2, noslip walls": ({**RKL2}, {0.05: 6.59e-3, 0.2: 9.16e-3}),
    "single sum, noslip walls": ({"hydro": "no"}, {0.05: 8.46e-3, 0.2: 1.82e-2}),
    "single sum, exact walls": ({"hydro": "no", "walls": "exact"}, {0.05: 1.26e-3, 0.2: 7.21e-4}),
    "LAMMPS sph/taitwater/morris": ({}, {0.05: 3.49e-2, 0.2: 1.082e-1}),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_poiseuille_profile_matches_the_series(tmp_path, case):
    variables, thresholds = CASES[case]
    name = "in.poiseuille.lammps-sph" if case.startswith("LAMMPS") else "in.poiseuille"
    result = poiseuille(tmp_path, 16, max(thresholds), variables, name=name)
    for t, threshold in thresholds.items():
        assert len(result[t]["vx"]) == 16 * 16
        assert l2_error(result[t], t, 0.1) < threshold, t


@pytest.mark.mpi
def test_poiseuille_is_independent_of_the_number_of_ranks(tmp_path):
    # GSPH with eos tait and the single sum between noslip walls, 16 x 16 to 0.05 t_nu, on 1
    # and 2 ranks, compared by position: measured 1.1e-16 apart in x and v, 1.1e-15 in rho
    # (the order of the sums over ghosts): bound 5e-15
    serial = poiseuille(tmp_path / "np1", 16, 0.05, RKL2)[0.05]
    parallel = poiseuille(tmp_path / "np2", 16, 0.05, RKL2, ranks=2)[0.05]
    assert_same_columns(by_position(serial, 1.0 / 16), by_position(parallel, 1.0 / 16),
                        ("x", "y", "vx", "vy", "d_rho"), 5e-15)
