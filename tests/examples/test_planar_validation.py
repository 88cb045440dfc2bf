# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The planar validation of Cha & Wood Secs. 4.3-4.5 at reduced resolution, through the example
inputs: two viscous layers (examples/two_layers, eqs. 37-38), the density contrast against
standard SPH, the numerical viscosity of each scheme, the high-Re Couette flow with
counter-moving plates (examples/high_re, eq. 33), and the suite's command
(examples/planar_suite.py). docs/validation.md has the full tables."""

import os

import numpy as np
import pytest

from conftest import EXAMPLES, assert_same_columns, by_position, run_lmp, run_on_ranks
from lammps import lammps
from sphgodunov.analytic import counter_moving_velocity, two_layer_time, two_layer_velocity
from sphgodunov.couette import profiles
from sphgodunov.planar_suite import cases, fitted_viscosity, interface, layers, row_spread
from sphgodunov.planar_suite import main as planar_suite_main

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


def test_two_layers_refuse_an_odd_resolution(tmp_path):
    # for odd n a lattice row lies on y = +-0.5 and would be made twice (fluid and block); the
    # example stops with a message naming n instead of failing later on the doubled row
    result = run_lmp(["-in", TWO_LAYERS, "-log", "none", "-nocite", "-var", "n", "23",
                      "-var", "out", str(tmp_path)], cwd=os.path.dirname(TWO_LAYERS))
    assert "ERROR: in.two_layers: n 23 must be even" in result.stdout
    assert "Loop time" not in result.stdout


# Given the counter-moving plates of Fig. 3 at Re = 100 (nu = 1e-3), viscosity only, with the
# single sum at n = 16, the flow stays laminar to 0.5 t_nu: v_y stays exactly 0 (the pair force
# lies along v_i - v_j) and the rms error against eq. (33) is (measured, units of v0) 3.22e-3
# at 0.07, 7.71e-5 at 0.2 and 1.152e-5 at 0.5 t_nu; thresholds 2-4% above. The step is the
# relative-speed limit's (0.3 h/|v_i - v_j|, about 0.2 against the viscous 0.49, whose blocks
# moved 0.8 dx a step: 2.76e-3 at 0.07, a time error that cancelled part of the spatial one;
# the error at 0.07 converges to 3.65e-3 as dt -> 0). (The double sum stops at 0.11 t_nu
# here: docs/validation.md.)
HIGH_RE_THRESHOLDS = {0.07: 3.3e-3, 0.2: 7.9e-5, 0.5: 1.2e-5}


def test_high_re_single_sum_stays_laminar(tmp_path):
    result = run_input(HIGH_RE, tmp_path, sorted(HIGH_RE_THRESHOLDS), n=16)
    assert sorted(result) == sorted(HIGH_RE_THRESHOLDS)
    for t, profile in result.items():
        exact = counter_moving_velocity(profile["y"], t * 1000.0, 1e-3)
        rms = np.sqrt(np.mean((profile["vx"] - exact) ** 2)) / 0.1
        assert np.abs(profile["vy"]).max() == 0.0
        assert rms < HIGH_RE_THRESHOLDS[t], t


def test_high_re_with_gsph_stays_laminar(tmp_path):
    # Re = 100 (nu = 1e-3) with hydrodynamics, the paper's scheme (double sum, GSPH order 2),
    # n = 8 so that the CFL-limited run stays short (the suite's re_sweep_hydro runs n = 16 to
    # Re = 1000). Measured: row spread 3.4e-15 and 3.1e-15 at 0.1 and 0.2 t_nu (laminar: the
    # viscosity-only double sum stops at 0.11 t_nu), rms error against eq. (33) 1.05e-2 and
    # 1.07e-3 (GSPH's numerical viscosity at n = 8), |v_y| < 1.6e-4
    result = run_input(HIGH_RE, tmp_path, [0.1, 0.2], n=8, hydro="yes", viscous="double-sum")
    for t, bound in ((0.1, 1.1e-2), (0.2, 1.15e-3)):
        profile = result[t]
        exact = counter_moving_velocity(profile["y"], t * 1000.0, 1e-3)
        assert row_spread(profile, 8) < 2e-14
        assert np.sqrt(np.mean((profile["vx"] - exact) ** 2)) / 0.1 < bound
        assert np.abs(profile["vy"]).max() < 2e-4


@pytest.mark.mpi
@pytest.mark.parametrize("nprocs", [2, 3])
@pytest.mark.parametrize("viscous, viscosity, zigzag", [("double-sum", "smoothed", 0),
                                                        ("single-sum", "harmonic", 0),
                                                        ("double-sum", "local", 0.1)])
def test_two_layers_are_independent_of_the_number_of_ranks(tmp_path, nprocs, viscous, viscosity,
                                                           zigzag):
    folder = os.path.dirname(TWO_LAYERS)
    run_on_ranks(lambda ranks: ["-in", TWO_LAYERS, "-log", "none", "-nocite", "-var", "n", "24",
                                "-var", "viscous", viscous, "-var", "viscosity", viscosity,
                                "-var", "zigzag", str(zigzag), "-var", "tend", "0.03",
                                "-var", "tout", "0.03", "-var", "out", str(tmp_path / f"np{ranks}")],
                 nprocs, cwd=folder)
    serial = by_position(profiles(str(tmp_path / "np1"))[0.03], 1.0 / 24)
    parallel = by_position(profiles(str(tmp_path / f"np{nprocs}"))[0.03], 1.0 / 24)
    # measured largest difference 1.1e-15 for each operator, on 2 and 3 ranks
    assert_same_columns(serial, parallel, ("x", "y", "vx", "vy", "d_rho", "d_h"), 2e-14)


# ---- density contrast (Sec. 4.5, Fig. 7): rho 4 and nu 0.2 below, rho 1 and nu 0.1 above ----

def odd_even_amplitude(profile, exact, t, n):
    """|sum_r (-1)^r e_r| / n over the lattice rows r of the row-mean error e_r of v_x, units
    of v0: the particle-scale zig-zag mode across the layers."""
    error = profile["vx"] - exact(profile["y"], t)
    rows = np.floor(profile["y"] * n).astype(int)
    means = np.array([error[rows == r].mean() for r in range(-n // 2, n // 2)]) / 0.1
    return float(abs(np.sum(means * (-1.0) ** np.arange(n))) / n)


# Given the density contrast 4 (eta contrast 8) at n = 24, viscosity only, then the double sum
# (eq. 34) grows a zig-zag mode across the rows, and zigzag 0.1 damps it. Measured at 0.3 t_nu:
# odd-even amplitude 9.59e-3 plain and 3.17e-4 with zigzag 0.1; max error 0.149 and 0.0842.
def test_zigzag_damps_the_odd_even_mode_at_a_viscosity_jump(tmp_path):
    exact = layers(0.1, 0.2, rho_lower=4.0)
    measured = {}
    for zigzag in (0, 0.1):
        result = run_input(TWO_LAYERS, tmp_path / f"z{zigzag}", [0.3], n=24, rho_lower=4.0,
                           zigzag=zigzag)[0.3]
        measured[zigzag] = (odd_even_amplitude(result, exact, 0.3, 24),
                            np.abs(result["vx"] - exact(result["y"], 0.3)).max() / 0.1)
    assert measured[0][0] > 9.0e-3
    assert measured[0.1][0] < 3.3e-4
    assert measured[0.1][1] < 0.087 < measured[0][1]


# Given the density contrast with hydrodynamics (double sum, eq. 34), GSPH keeps the pressure
# closer to its uniform value at the interface than standard SPH (alpha 1, beta 2), and the
# profile closer to eqs. (37)-(38). Measured at 0.3 t_nu, n = 24: largest |p/p0 - 1| 5.06e-2
# (GSPH) and 0.125 (standard); max error 9.02e-2 and 0.120. Thresholds 3-4% off.
def test_density_contrast_gsph_against_standard_sph(tmp_path):
    exact = layers(0.1, 0.2, rho_lower=4.0)
    measured = {}
    for method in ("godunov", "standard"):
        profile = run_input(TWO_LAYERS, tmp_path / method, [0.3], n=24, rho_lower=4.0,
                            hydro="yes", method=method)[0.3]
        assert np.all(np.isfinite(profile["vx"])) and np.all(np.isfinite(profile["d_u"]))
        measured[method] = (interface(profile, exact, 0.3)["pressure_blip"],
                            np.abs(profile["vx"] - exact(profile["y"], 0.3)).max() / 0.1)
    assert measured["godunov"][0] < 5.2e-2 and measured["standard"][0] > 0.12
    assert measured["godunov"][1] < 9.3e-2 and measured["standard"][1] > 0.116


# ---- the numerical viscosity of each scheme ----------------------------------------------

# Given a shear layer with nu = 1e-4 at n = 16 and hydrodynamics, the fitted viscosity of its
# spreading to 0.01 t_nu is (measured) 5.37e-3 for GSPH order 1, 1.87e-3 for order 2, 9.56e-4
# for order 2 with centring hancock (without the c^2 dt / 8 of Inutsuka's time-centring) and
# 4.12e-3 for standard SPH with alpha 1, beta 2: each far above the nu of the run, and second
# order with MUSCL-Hancock the least. Thresholds 3% off.
def test_numerical_viscosity_of_each_scheme(tmp_path):
    fitted = {}
    for case in cases(fast=True):
        if case.group == "numerical_viscosity":
            result = run_input(TWO_LAYERS, tmp_path / case.name, [0.01], **case.variables)
            fitted[case.name.split("_")[2]] = fitted_viscosity(case, result[0.01], 0.01)
    assert sorted(fitted) == ["godunov1", "godunov2", "godunov2hancock", "standard"]
    assert 5.2e-3 < fitted["godunov1"] < 5.55e-3
    assert 1.81e-3 < fitted["godunov2"] < 1.93e-3
    assert 9.27e-4 < fitted["godunov2hancock"] < 9.85e-4
    assert 4.0e-3 < fitted["standard"] < 4.25e-3


# ---- the suite's command -----------------------------------------------------------------

def test_planar_suite_writes_table_and_figures(tmp_path):
    pytest.importorskip("matplotlib")
    results = planar_suite_main(["--fast", "--out", str(tmp_path), "--only", "two_layers"],
                                examples=EXAMPLES)
    assert len(results) == 14
    assert all(not entry["error"] for entry in results.values())
    table = (tmp_path / "table.md").read_text()
    assert table.count("\n| two_layers_") == 28          # 14 runs, 2 outputs each
    for figure in ("two_layers_fig5.png", "two_layers_fig6.png"):
        assert (tmp_path / figure).stat().st_size > 10000
