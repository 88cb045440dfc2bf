# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The planar validation of Cha & Wood Secs. 4.3-4.4 at reduced resolution, through the example
inputs: two viscous layers (examples/two_layers, eqs. 37-38) and the high-Re Couette flow with
counter-moving plates (examples/high_re, eq. 33). docs/validation.md has the full tables."""

import os

import numpy as np
import pytest

from conftest import EXAMPLES, assert_same_columns, by_position, run_on_ranks
from lammps import lammps
from sphgodunov.analytic import counter_moving_velocity, two_layer_time, two_layer_velocity
from sphgodunov.couette import profiles

TWO_LAYERS = os.path.join(EXAMPLES, "two_layers", "in.two_layers")
HIGH_RE = os.path.join(EXAMPLES, "high_re", "in.high_re")


def run_input(path, folder, times, **variables):
    """Run an example input from its folder to the given times (units of t_nu)."""
    args = ["-log", "none", "-screen", "none", "-nocite", "-var", "out", str(folder),
            "-var", "tend", str(max(times))]
    for name, value in variables.items():
        args += ["-var", name, str(value)]
    args += ["-var", "tout"] + [str(t) for t in times]
    cwd = os.getcwd()
    os.chdir(os.path.dirname(path))   # in.high_re includes ../couette/in.couette
    instance = lammps(cmdargs=args)
    try:
        instance.file(os.path.basename(path))
    finally:
        instance.close()
        os.chdir(cwd)
    return profiles(str(folder))


def two_layer_max_error(profile, t, nu_upper, nu_lower):
    """max |v_x - eqs. (37)-(38)| over the fluid, in units of v0 = 0.1."""
    t_nu = two_layer_time(nu_upper, nu_lower)
    exact = two_layer_velocity(profile["y"], t * t_nu, nu_upper, nu_lower)
    return float(np.abs(profile["vx"] - exact).max() / 0.1)


# Given the two layers of Fig. 5 (nu_U / nu_L = 0.1 / 0.2) at n = 32, started from eqs. (37)-(38)
# at t_nu/200, then the max error against them is (measured, units of v0):
#   double sum, viscosity local:     4.34e-2 at 0.03 t_nu, 1.67e-2 at 0.15 t_nu
#   double sum, viscosity smoothed:  2.18e-2,              6.30e-3   (eq. 34 halves the error)
#   single sum, viscosity local:     1.22e-2,              6.82e-3
#   single sum, viscosity harmonic:  8.93e-3,              3.78e-3   (the best of the six)
# thresholds 2% above; and each treatment beats local for its operator.
CASES = {("double-sum", "local"): (4.43e-2, 1.71e-2), ("double-sum", "smoothed"): (2.23e-2, 6.43e-3),
         ("single-sum", "local"): (1.25e-2, 6.96e-3), ("single-sum", "harmonic"): (9.11e-3, 3.86e-3)}


@pytest.fixture(scope="module")
def two_layer_errors(tmp_path_factory):
    errors = {}
    for (viscous, viscosity) in CASES:
        folder = tmp_path_factory.mktemp(f"{viscous}-{viscosity}")
        result = run_input(TWO_LAYERS, folder, [0.03, 0.15], n=32, viscous=viscous,
                           viscosity=viscosity)
        errors[viscous, viscosity] = [two_layer_max_error(result[t], t, 0.1, 0.2) for t in (0.03, 0.15)]
    return errors


@pytest.mark.parametrize("case", list(CASES), ids=["-".join(c) for c in CASES])
def test_two_layers_match_eqs_37_38(two_layer_errors, case):
    for error, threshold in zip(two_layer_errors[case], CASES[case]):
        assert error < threshold


def test_two_layer_treatments_beat_the_local_viscosity(two_layer_errors):
    for t in range(2):
        assert two_layer_errors["double-sum", "smoothed"][t] < 0.6 * two_layer_errors["double-sum", "local"][t]
        assert two_layer_errors["single-sum", "harmonic"][t] < 0.75 * two_layer_errors["single-sum", "local"][t]


# Given the viscosity contrast 5 of Fig. 6 (nu_U / nu_L = 0.5 / 0.1) with hydrodynamics (GSPH
# order 2; the single sum, harmonic) at n = 24, the run stays finite and as close to eqs.
# (37)-(38) as without hydrodynamics: measured max error 1.82e-2 v0 at 0.15 t_nu (viscosity
# only: 1.76e-2), the density within 3.48e-4 of 1 (the lattice sum alone gives 2.7e-4). Before the hub checked the type pairs, the
# layers' pairs 1-2 silently had no viscosity in this hybrid, and the error was 0.45 v0.
def test_two_layers_contrast_5_with_hydrodynamics(tmp_path):
    result = run_input(TWO_LAYERS, tmp_path, [0.15], n=24, nu_upper=0.5, nu_lower=0.1,
                       viscous="single-sum", viscosity="harmonic", hydro="yes")
    error = two_layer_max_error(result[0.15], 0.15, 0.5, 0.1)
    assert error < 1.86e-2
    assert np.abs(result[0.15]["d_rho"] - 1.0).max() < 3.6e-4


# Given the counter-moving plates of Fig. 3 at Re = 100 (nu = 1e-3), viscosity only, with the
# single sum at n = 16, the flow stays laminar to 0.5 t_nu: v_y stays exactly 0 (the pair force
# lies along v_i - v_j) and the rms error against eq. (33) is (measured, units of v0) 2.755e-3
# at 0.07, 6.69e-5 at 0.2 and 1.15e-5 at 0.5 t_nu; thresholds 2-4% above. (The double sum
# stops at 0.11 t_nu here: docs/validation.md.)
HIGH_RE_THRESHOLDS = {0.07: 2.81e-3, 0.2: 6.9e-5, 0.5: 1.2e-5}


def test_high_re_single_sum_stays_laminar(tmp_path):
    result = run_input(HIGH_RE, tmp_path, sorted(HIGH_RE_THRESHOLDS), n=16)
    assert sorted(result) == sorted(HIGH_RE_THRESHOLDS)
    for t, profile in result.items():
        exact = counter_moving_velocity(profile["y"], t * 1000.0, 1e-3)
        rms = np.sqrt(np.mean((profile["vx"] - exact) ** 2)) / 0.1
        assert np.abs(profile["vy"]).max() == 0.0
        assert rms < HIGH_RE_THRESHOLDS[t], t


@pytest.mark.mpi
@pytest.mark.parametrize("nprocs", [2, 3])
def test_two_layers_are_independent_of_the_number_of_ranks(tmp_path, nprocs):
    folder = os.path.dirname(TWO_LAYERS)
    run_on_ranks(lambda ranks: ["-in", TWO_LAYERS, "-log", "none", "-nocite", "-var", "n", "24",
                                "-var", "viscosity", "smoothed", "-var", "tend", "0.03",
                                "-var", "tout", "0.03", "-var", "out", str(tmp_path / f"np{ranks}")],
                 nprocs, cwd=folder)
    serial = by_position(profiles(str(tmp_path / "np1"))[0.03], 1.0 / 24)
    parallel = by_position(profiles(str(tmp_path / f"np{nprocs}"))[0.03], 1.0 / 24)
    # measured largest difference 1.1e-15 on 2 and 3 ranks
    assert_same_columns(serial, parallel, ("x", "y", "vx", "vy", "d_rho", "d_h"), 2e-14)
