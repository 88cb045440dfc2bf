# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""pair_style godunov/sph and sph/standard on the Sod shock tube (examples/sod/in.sod) against
the exact Riemann solution, and the hard "123" problem through the particle code."""

import os

import numpy as np
import pytest

from conftest import EXAMPLES, assert_same_columns, by_position, run_lmp, run_on_ranks
from lammps import lammps
from sphgodunov.dumps import read_dump
from sphgodunov.shocktube import from_lammps_sph, l1_errors

INPUT = os.path.join(EXAMPLES, "sod", "in.sod")


def run_sod(folder, n, scheme, extra=()):
    """Run in.sod through the Python module; returns (dump columns, lammps thermo values)."""
    args = ["-log", "none", "-screen", "none", "-nocite", "-var", "n", str(n), "-var", "scheme",
            scheme, "-var", "out", str(folder)] + list(extra)
    lmp = lammps(cmdargs=args)
    try:
        lmp.file(INPUT)
        last = lmp.last_thermo()    # the thermo line of the last step of the run
        thermo = {"time": last["Time"], "etot": last["v_etot"], "px": lmp.extract_variable("px"),
                  "safeguards": ([last[f"c_safeguards[{k}]"] for k in range(1, 5)]
                                 if scheme != "sph" else None)}
    finally:
        lmp.close()
    return read_dump(os.path.join(folder, f"sod_{scheme}_{n}.dump")), thermo


# L1 errors over |x| < 0.4 at t = 0.15, 50 and 100 particles per unit length (8 rows, h = 1.5 dx).
# Measured:            rho          v            p
#   gsph1  n =  50   3.811e-2    1.044e-1    4.352e-2
#          n = 100   2.611e-2    6.327e-2    2.718e-2
#   gsph2  n =  50   2.615e-2    9.527e-2    3.000e-2
#          n = 100   1.698e-2    5.179e-2    1.898e-2
#   gsph2  n =  50   2.734e-2    8.968e-2    3.125e-2    (volume cubic)
#          n = 100   1.654e-2    4.849e-2    1.716e-2
#   gsph2  n =  50   2.389e-2    9.781e-2    2.522e-2    (limiter minmod)
#          n = 100   1.463e-2    4.771e-2    1.534e-2
#   sph    n =  50   2.060e-2    8.587e-2    3.319e-2
#          n = 100   1.490e-2    6.205e-2    2.118e-2
#   gsph2  n =  50   2.493e-2    9.262e-2    2.982e-2    (solver hllc)
#          n = 100   1.705e-2    5.221e-2    1.948e-2
#   gsph1  n =  50   3.627e-2    9.569e-2    4.448e-2    (solver hllc)
#          n = 100   2.576e-2    6.159e-2    2.785e-2
#   gsph2  n =  50   2.473e-2    9.381e-2    2.924e-2    (shock no)
#          n = 100   1.727e-2    5.584e-2    1.918e-2
#   gsph2  n =  50   2.621e-2    9.492e-2    3.015e-2    (centring hancock)
#          n = 100   1.688e-2    5.141e-2    1.880e-2
# thresholds 2% above. HLLC's star state averages a rarefaction (tests/unit: p* 20% low on the
# Sod states), but the pairs of a resolved tube see weak jumps, where it is within 4%: its L1
# errors are those of the exact solver to 5%.
MEASURED = {
    ("gsph1", 50): (3.811e-2, 1.044e-1, 4.352e-2), ("gsph1", 100): (2.611e-2, 6.327e-2, 2.718e-2),
    ("gsph2", 50): (2.615e-2, 9.527e-2, 3.000e-2), ("gsph2", 100): (1.698e-2, 5.179e-2, 1.898e-2),
    ("gsph2cubic", 50): (2.734e-2, 8.968e-2, 3.125e-2),
    ("gsph2cubic", 100): (1.654e-2, 4.849e-2, 1.716e-2),
    ("gsph2minmod", 50): (2.389e-2, 9.781e-2, 2.522e-2),
    ("gsph2minmod", 100): (1.463e-2, 4.771e-2, 1.534e-2),
    ("sph", 50): (2.060e-2, 8.587e-2, 3.319e-2), ("sph", 100): (1.490e-2, 6.205e-2, 2.118e-2),
    ("gsph2hllc", 50): (2.493e-2, 9.262e-2, 2.982e-2),
    ("gsph2hllc", 100): (1.705e-2, 5.221e-2, 1.948e-2),
    ("gsph1hllc", 50): (3.627e-2, 9.569e-2, 4.448e-2),
    ("gsph1hllc", 100): (2.576e-2, 6.159e-2, 2.785e-2),
    ("gsph2noshock", 50): (2.473e-2, 9.381e-2, 2.924e-2),
    ("gsph2noshock", 100): (1.727e-2, 5.584e-2, 1.918e-2),
    ("gsph2hancock", 50): (2.621e-2, 9.492e-2, 3.015e-2),
    ("gsph2hancock", 100): (1.688e-2, 5.141e-2, 1.880e-2),
}


@pytest.fixture(scope="module")
def sod_runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sod")
    return {key: run_sod(folder, key[1], key[0]) for key in MEASURED}


@pytest.mark.parametrize("key", sorted(MEASURED))
def test_sod_l1_errors(sod_runs, key):
    dump, thermo = sod_runs[key]
    assert thermo["time"] == pytest.approx(0.15, abs=1e-12)
    errors = l1_errors(dump, 0.15)
    for name, measured in zip(("rho", "v", "p"), MEASURED[key]):
        assert errors[name] < 1.02 * measured, (name, errors[name])


@pytest.mark.parametrize("scheme", ["gsph1", "gsph2", "gsph2cubic", "gsph2minmod", "sph",
                                    "gsph2hllc", "gsph1hllc", "gsph2noshock", "gsph2hancock"])
def test_sod_errors_fall_with_resolution(sod_runs, scheme):
    coarse = l1_errors(sod_runs[(scheme, 50)][0], 0.15)
    fine = l1_errors(sod_runs[(scheme, 100)][0], 0.15)
    for name in ("rho", "v", "p"):
        assert fine[name] < 0.8 * coarse[name], name   # measured ratios 0.57-0.93 ... see table


def test_second_order_beats_first_order(sod_runs):
    for n in (50, 100):
        first = l1_errors(sod_runs[("gsph1", n)][0], 0.15)
        for scheme in ("gsph2", "gsph2cubic", "gsph2minmod", "gsph2hllc", "gsph2hancock"):
            second = l1_errors(sod_runs[(scheme, n)][0], 0.15)
            assert all(second[k] < first[k] for k in ("rho", "v", "p")), scheme


def rarefaction_head_overshoot(dump):
    """Largest rho - 1 and most negative v_x ahead of the rarefaction (exact head at x = -0.177
    at t = 0.15), where the gas should still be at rest with rho = 1."""
    ahead = (dump["x"] > -0.4) & (dump["x"] < -0.18)
    return dump["d_rho"][ahead].max() - 1.0, dump["vx"][ahead].min()


# Measured at n = 100 (n = 50): the Inutsuka limiter lets a compression run ahead of the
# rarefaction head, rho - 1 = 3.324e-2 (2.695e-2) with v_x = -4.64e-2: it leaves the density and
# pressure slopes unlimited, and the reconstructed states then meet with no jump at the head's
# kink, so the Riemann solver adds no dissipation there (the pairwise limiter, which lets the
# half-way value reach the neighbour's, gives 2.97e-2). minmod keeps half the pair difference
# as the jump: 5.27e-3 (6.61e-3), v_x = -7.1e-3; standard SPH 1.319e-2.
def test_minmod_limiter_removes_the_rarefaction_head_overshoot(sod_runs):
    inutsuka, _ = rarefaction_head_overshoot(sod_runs[("gsph2", 100)][0])
    minmod, speed = rarefaction_head_overshoot(sod_runs[("gsph2minmod", 100)][0])
    standard, _ = rarefaction_head_overshoot(sod_runs[("sph", 100)][0])
    assert inutsuka > 0.032
    assert minmod < 5.4e-3 and speed > -7.3e-3
    assert minmod < 0.5 * standard


@pytest.mark.parametrize("key", [("gsph2", 100), ("gsph1", 100), ("sph", 100),
                                 ("gsph2hllc", 100)])
def test_adiabatic_run_conserves_energy_and_momentum(sod_runs, key):
    dump, thermo = sod_runs[key]
    # total energy ke + sum m u starts at 0.2216821712 (the initial pressures over (gamma-1),
    # with the summation density): measured drift below 1e-15 relative over the 150-214 steps;
    # momentum sum m v_x stays 0 (the periodic tube and its mirror) to 2.2e-17
    assert thermo["etot"] == pytest.approx(0.2216821712, rel=1e-9)
    assert abs(thermo["px"]) < 1e-15
    assert np.abs(dump["vy"]).max() < 1e-13   # measured 1.6e-15 (gsph2), 1.9e-15 (gsph1), 1.7e-14 (sph)


def test_cubic_volume_keeps_the_transverse_symmetry(sod_runs):
    """The tube is the same in every lattice row: v_y must stay at round-off. Before round-off
    end slopes counted as zero in the cubic V^2, their sign switched pairs between the cubic
    and the linear form and grew v_y to 1.26e-3; measured now 8.1e-16 (n = 50), 9.4e-15 (it
    was 2.7e-10 and 1.8e-10 with the Gaussian merely cut at 3h)."""
    for n in (50, 100):
        assert np.abs(sod_runs[("gsph2cubic", n)][0]["vy"]).max() < 1e-13


def test_sod_safeguards_stay_quiet(sod_runs):
    # the Riemann solver converges, opens no vacuum and floors no pressure; the pairs solved at
    # first order in the last step are those of the shock switch (approaching faster than
    # c/3: measured 4048 at n = 100) and, without it (shock no), only the reconstructions that
    # came out with rho or p <= 0 (measured 80)
    for scheme, most, least in (("gsph2", 4500, 3500), ("gsph2noshock", 120, 40)):
        _, thermo = sod_runs[(scheme, 100)]
        not_converged, vacuum, floored, first_order = thermo["safeguards"]
        assert not_converged == 0 and vacuum == 0 and floored == 0
        assert least < first_order < most, (scheme, first_order)


# The kernels and the shock settings of docs/accuracy-cost.md through in.sod's -var settings:
# the shock setting (the spline at eta 1.2, Courant factor 0.5, HLLC, minmod), the fast one
# (the same at eta 1.3 with mutual no), the accurate one (the fast one with the Gaussian) and the
# Wendland kernels at the eta they want.
SHOCK = {"kernel": "spline", "eta": 1.2, "ccfl": 0.5, "solver": "hllc", "limiter": "minmod"}
SETTINGS = {
    "shock": SHOCK,
    "fast shock": {**SHOCK, "eta": 1.3, "mutual": "no"},
    "accurate shock": {**SHOCK, "kernel": "gaussian", "eta": 1.3, "mutual": "no"},
    "wendland/c2": {**SHOCK, "kernel": "wendland/c2", "eta": 1.6},
    "wendland/c4": {**SHOCK, "kernel": "wendland/c4", "eta": 1.8},
}
# L1 errors (rho, v, p) measured at n = 50 and 100; thresholds 2% above. At n = 100 the shock
# setting has 0.59 of gsph2's error in rho (and 0.2 of its time, docs/accuracy-cost.md)
MEASURED_SETTINGS = {
    ("shock", 50): (1.596e-2, 4.399e-2, 1.770e-2), ("shock", 100): (1.007e-2, 3.254e-2, 1.032e-2),
    ("fast shock", 50): (1.379e-2, 3.206e-2, 1.662e-2),
    ("fast shock", 100): (1.007e-2, 2.232e-2, 1.118e-2),
    ("accurate shock", 50): (1.843e-2, 6.321e-2, 2.138e-2),
    ("accurate shock", 100): (1.129e-2, 3.713e-2, 1.208e-2),
    ("wendland/c2", 50): (2.203e-2, 7.667e-2, 2.457e-2),
    ("wendland/c2", 100): (1.395e-2, 3.923e-2, 1.320e-2),
    ("wendland/c4", 50): (1.985e-2, 7.627e-2, 2.296e-2),
    ("wendland/c4", 100): (1.247e-2, 4.073e-2, 1.255e-2),
}


def setting_arguments(setting, tend=None):
    """The -var arguments of a setting of SETTINGS (and of the end time)."""
    variables = {**SETTINGS[setting], **({"tend": tend} if tend is not None else {})}
    return [word for key, value in variables.items() for word in ("-var", key, str(value))]


@pytest.fixture(scope="module")
def setting_runs(tmp_path_factory):
    """{(setting, n): (dump, thermo of the end, thermo of t = 0)}"""
    folder = tmp_path_factory.mktemp("sod_settings")
    runs = {}
    for setting, n in MEASURED_SETTINGS:
        name = setting.replace("/", "-").replace(" ", "_")
        dump, thermo = run_sod(folder / f"{name}_{n}", n, "gsph2", setting_arguments(setting))
        _, start = run_sod(folder / f"{name}_{n}_t0", n, "gsph2", setting_arguments(setting, 0))
        runs[(setting, n)] = dump, thermo, start
    return runs


@pytest.mark.parametrize("key", sorted(MEASURED_SETTINGS))
def test_sod_settings_l1_errors(setting_runs, key):
    dump, thermo, _ = setting_runs[key]
    assert thermo["time"] == pytest.approx(0.15, abs=1e-12)
    errors = l1_errors(dump, 0.15)
    for name, measured in zip(("rho", "v", "p"), MEASURED_SETTINGS[key]):
        assert errors[name] < 1.02 * measured, (name, errors[name])


@pytest.mark.parametrize("setting", sorted(SETTINGS))
def test_sod_settings_converge_and_conserve(setting_runs, setting):
    coarse = l1_errors(setting_runs[(setting, 50)][0], 0.15)
    dump, thermo, start = setting_runs[(setting, 100)]
    fine = l1_errors(dump, 0.15)
    # measured ratios n = 100 / n = 50 of the (rho, v, p) errors: shock 0.63 0.74 0.58, fast
    # shock 0.73 0.70 0.67, accurate shock 0.61 0.59 0.57, wendland/c2 0.63 0.51 0.54, wendland/c4 0.63 0.53 0.55
    assert all(fine[name] < 0.8 * coarse[name] for name in ("rho", "v", "p")), (coarse, fine)
    # the total energy of t = 0 (ke 0 + sum m u with the kernel's summation density, from a run
    # to tend 0) kept to 2.7e-14 relative (measured, 100 to 112 steps); momentum to 3.3e-17,
    # v_y to 3.7e-14
    assert thermo["etot"] == pytest.approx(start["etot"], rel=1e-12)
    assert abs(thermo["px"]) < 1e-15 and np.abs(dump["vy"]).max() < 1e-12


def test_123_problem_stays_physical(tmp_path):
    """Toro's "123" double rarefaction: finite, positive density and pressure everywhere."""
    dump, thermo = run_sod(tmp_path, 50, "gsph2", ["-var", "hgrow", "4", "-var", "one", "12000",
                                                   "-var", "rhoL", "1", "-var", "pL", "0.4",
                                                   "-var", "vL", "-2", "-var", "rhoR", "1",
                                                   "-var", "pR", "0.4", "-var", "vR", "2"])
    pressure = 0.4 * dump["d_rho"] * dump["d_u"]
    assert np.all(np.isfinite(dump["vx"])) and np.all(np.isfinite(pressure))
    # measured: rho >= 0.2585, p >= 0.0777 (the exact centre has rho 0.0219, p 0.0019, which
    # the kernel cannot resolve at this resolution); energy to 1e-15
    assert dump["d_rho"].min() > 0.25 and pressure.min() > 0.07
    assert thermo["etot"] == pytest.approx(0.9600061973, rel=1e-9)
    not_converged, vacuum, floored, first_order = thermo["safeguards"]
    # measured in the last step: no failure of the solver; 10576 pairs fell back to first order
    # (the colliding mirror tube at x = +-1 triggers the shock detector)
    assert not_converged == 0 and vacuum == 0 and floored == 0
    assert first_order > 0


def test_strong_blast_stays_physical(tmp_path):
    """Toro's test 3, a pressure ratio of 1e5 (1, 0, 1000 | 1, 0, 0.01): finite, density and
    pressure positive and bounded by the physical range, the solver never failing."""
    dump, thermo = run_sod(tmp_path, 50, "gsph2", ["-var", "pL", "1000", "-var", "rhoR", "1",
                                                   "-var", "pR", "0.01", "-var", "tend", "0.012"])
    pressure = 0.4 * dump["d_rho"] * dump["d_u"]
    assert np.all(np.isfinite(dump["vx"])) and np.all(np.isfinite(pressure))
    # measured: rho in [0.563, 5.12] (exact: 0.575 in the fan's tail, 5.999 between contact
    # and shock, a layer of 2.3 spacings here), p >= 0.0100 (the undisturbed right state),
    # total energy 400.01175 conserved to 1e-15; 20456 pairs at first order, no solver failure
    assert dump["d_rho"].min() > 0.55 and dump["d_rho"].max() < 6.0
    assert pressure.min() > 0.99e-2
    assert thermo["etot"] == pytest.approx(400.0117467, rel=1e-9)
    not_converged, vacuum, floored, first_order = thermo["safeguards"]
    assert not_converged == 0 and vacuum == 0 and floored == 0 and first_order > 0


@pytest.mark.mpi
@pytest.mark.parametrize("nprocs", [2, 3])
def test_sod_is_independent_of_the_number_of_ranks(tmp_path, nprocs):
    run_on_ranks(lambda ranks: ["-in", INPUT, "-log", "none", "-nocite", "-var", "n", "50",
                                "-var", "scheme", "gsph2", "-var", "out",
                                str(tmp_path / f"np{ranks}")], nprocs, cwd=os.path.dirname(INPUT))
    dumps = {ranks: by_position(read_dump(str(tmp_path / f"np{ranks}" / "sod_gsph2_50.dump")),
                                1.0 / 50) for ranks in (1, nprocs)}
    # Measured largest differences (x, vx, rho, u): 2.2e-16, 1.4e-15, 1.3e-15, 3.1e-15 on 2 ranks,
    # 1.1e-16, 2.5e-15, 1.2e-15, 3.1e-15 on 3. (They were 4e-8 while a round-off velocity slope
    # could switch its neighbour's slope off through the sign test of the Inutsuka limiter.)
    assert_same_columns(dumps[1], dumps[nprocs], ("x", "vx", "d_rho", "d_u"), 2e-14)


@pytest.mark.mpi
@pytest.mark.parametrize("setting,nprocs", [("wendland/c4", 2), ("wendland/c4", 3),
                                            ("fast shock", 2)])
def test_sod_settings_are_independent_of_the_number_of_ranks(tmp_path, setting, nprocs):
    run_on_ranks(lambda ranks: ["-in", INPUT, "-log", "none", "-nocite", "-var", "n", "50",
                                "-var", "out", str(tmp_path / f"np{ranks}")] +
                 setting_arguments(setting), nprocs, cwd=os.path.dirname(INPUT))
    dumps = {ranks: by_position(read_dump(str(tmp_path / f"np{ranks}" / "sod_gsph2_50.dump")),
                                1.0 / 50) for ranks in (1, nprocs)}
    # measured largest differences of x, vx, rho, u: wendland/c4 2.2e-16, 5.1e-15, 3.1e-15,
    # 1.1e-14 on 2 ranks and 2.2e-16, 2.9e-15, 1.1e-15, 5.3e-15 on 3; the fast shock setting
    # 7.8e-16, 2.0e-14, 1.7e-15, 2.4e-14 on 2 (round-off of the sums' order)
    assert_same_columns(dumps[1], dumps[nprocs], ("x", "vx", "d_rho", "d_u"), 1e-13)


def test_support_lists_give_the_tube_of_the_cutoff_lists(tmp_path):
    """fix sph/godunov lists support (atom_style sphere, neighbor multi) visits fewer
    neighbours (n = 100: 81 against 438 per particle in the density pass, 83 against 219 pairs)
    and must give the same tube. Measured largest differences at n = 50 with htol 1e-13 (x,
    vx, rho, u): 6.7e-16, 3.6e-15, 2.8e-15, 1.2e-14, round-off; with the default htol 1e-6
    they are 3.8e-10, 5.4e-9, 1.3e-9, 1.7e-8, as the other summation order ends some
    particle's smoothing-length iteration one pass earlier or later."""
    dumps = {}
    for lists in ("cutoff", "support"):
        run_sod(tmp_path / lists, 50, "gsph2", ["-var", "lists", lists, "-var", "htol", "1e-13"])
        dumps[lists] = read_dump(str(tmp_path / lists / "sod_gsph2_50.dump"))
    assert_same_columns(dumps["cutoff"], dumps["support"], ("x", "vx", "d_rho", "d_u"), 1e-13)


def test_lammps_sph_package_on_the_same_tube(tmp_path):
    """The same tube with LAMMPS's own SPH package (Lucy kernel of support 4.5 dx, continuity
    density refreshed by sph/rhosum every step, alpha = 1), for the comparison in the docs.
    It runs in a fresh `lmp` process: pair sph/idealgas never sets viscosity[2][1] (its init_one
    mirrors cut but not viscosity), so a pair visited as (type 2, type 1) reads uninitialised
    memory, which is zero in a fresh process and was garbage (lost atoms) after other tests in
    this one. Measured L1 (rho, v, p): n = 50: 2.472e-2, 7.970e-2, 3.134e-2; n = 100: 1.442e-2,
    4.352e-2, 1.679e-2 (SPH-GODUNOV gsph2 at n = 100: 1.694e-2, 5.142e-2, 1.888e-2)."""
    measured = {50: (2.472e-2, 7.970e-2, 3.134e-2), 100: (1.442e-2, 4.352e-2, 1.679e-2)}
    for n, values in measured.items():
        result = run_lmp(["-in", os.path.join(EXAMPLES, "sod", "in.sod.lammps-sph"), "-log", "none",
                          "-screen", "none", "-nocite", "-var", "n", str(n), "-var", "out",
                          str(tmp_path)], cwd=str(tmp_path))
        assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
        dump = from_lammps_sph(read_dump(str(tmp_path / f"sod_lammps-sph_{n}.dump")))
        errors = l1_errors(dump, 0.15)
        for name, value in zip(("rho", "v", "p"), values):
            assert errors[name] < 1.02 * value, (n, name, errors[name])
