# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The Kelvin-Helmholtz set-up of McNally et al. (2012) (sphgodunov.kh, examples/kelvin_helmholtz):
the profile, the equal-mass rows, the mode amplitude, and a short run of in.kh."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import EXAMPLES, assert_same_columns, run_lmp, run_on_ranks
from sphgodunov import kh
from sphgodunov.dumps import read_dump
from sphgodunov.runs import read_run

INPUT = os.path.join(EXAMPLES, "kelvin_helmholtz", "in.kh")


def test_profile_is_mcnally_s_eq_1():
    # the interfaces at 1/4 and 3/4 carry the mean density and no x velocity; far from them
    # rho and v_x reach 1 and +1/2 outside, 2 and -1/2 between, to exp(-10) (4.5e-5) at the
    # quarter's edge
    rho, vx = kh.profile([0.25, 0.75, 0.0, 0.5, 0.1, 0.4])
    assert rho[:2] == pytest.approx([1.5, 1.5], abs=1e-15)
    assert vx[:2] == pytest.approx([0.0, 0.0], abs=1e-15)
    assert rho[2:4] == pytest.approx([1.0, 2.0], abs=2.3e-5)
    assert vx[2:4] == pytest.approx([0.5, -0.5], abs=2.3e-5)
    # symmetric about y = 1/2
    y = np.linspace(0.0, 0.49, 50)
    assert np.abs(kh.profile(y)[0] - kh.profile(1.0 - y)[0]).max() < 1e-14


@pytest.mark.parametrize("n", [32, 64])
def test_equal_mass_rows_fill_the_square_with_its_mass(n):
    particles = kh.equal_mass_rows(n)
    x, y, m = particles["x"], particles["y"], particles["m"]
    # the total is int rho = 1.5 (less 2 L^2 ... exp(-10) terms, below 1e-5): measured 1.5 to 4e-14
    assert m * len(x) == pytest.approx(1.5, abs=1e-12)
    assert np.all((x >= 0) & (x < 1) & (y >= 0) & (y < 1))
    # the rows' spacing follows 1/(n sqrt(rho)): measured 0.70 to 1.00 of 1/n (rho 2 to 1)
    rows = np.unique(y)
    spacing = np.diff(rows) * n
    assert spacing.min() > 0.69 and spacing.max() < 1.005
    # the mass of the particles is within 0.6% of 1/n^2 (measured 0.994 to 0.999 at n = 32 to 128)
    assert abs(m * n * n - 1.0) < 6e-3
    # the seed: M = 0.01 with the particles' volumes m/rho (the profile's rho)
    volume = m / kh.profile(y)[0]
    assert kh.mode_amplitude(x, y, particles["vy"], volume) == pytest.approx(0.01, rel=1e-12)


@pytest.mark.parametrize("n", [32, 128])
def test_hexagonal_rows_are_sqrt3_over_2_of_their_spacing_apart(n):
    # layout hex: rows of round(0.93 n sqrt(rho)) particles, alternate rows half a spacing apart,
    # so that neighbouring rows form near-equilateral triangles: the rows' distance over the
    # mean spacing within the two rows, measured 0.78 to 0.88 (median 0.855 at n = 32, 0.862
    # at 128; sqrt(3)/2 = 0.866, the rounding of the counts takes the rest); the mass 1.5 to
    # 4e-14, m within 0.8% of 1/n^2, the seed's M 0.01
    particles = kh.equal_mass_rows(n, "hex")
    rows, counts = np.unique(particles["y"], return_counts=True)
    spacing = 1.0 / counts
    ratio = np.diff(rows) / (0.5 * (spacing[1:] + spacing[:-1]))
    assert 0.77 < ratio.min() and ratio.max() < 0.89
    assert abs(np.median(ratio) - 0.75 ** 0.5) < 0.015
    assert particles["m"] * len(particles["x"]) == pytest.approx(1.5, abs=1e-12)
    assert abs(particles["m"] * n * n - 1.0) < 8e-3
    volume = particles["m"] / kh.profile(particles["y"])[0]
    assert kh.mode_amplitude(particles["x"], particles["y"], particles["vy"], volume) == \
        pytest.approx(0.01, rel=1e-12)


def test_mode_amplitude_of_a_grid():
    # a cell-centred grid with the seed alone: exactly 0.01; a mode of another wavenumber or a
    # uniform v_y: 0 to round-off
    g = (np.arange(128) + 0.5) / 128
    x, y = np.meshgrid(g, g)
    x, y, volume = x.ravel(), y.ravel(), np.full(x.size, 1.0 / x.size)
    assert kh.mode_amplitude(x, y, 0.01 * np.sin(4 * np.pi * x), volume) == pytest.approx(0.01, rel=1e-13)
    assert kh.mode_amplitude(x, y, 0.01 * np.sin(2 * np.pi * x), volume) < 1e-16
    assert kh.mode_amplitude(x, y, np.full(x.size, 0.01), volume) < 1e-16


def test_in_kh_starts_at_the_seed_and_conserves_energy(tmp_path):
    data = tmp_path / "kh.data"
    kh.write_data(data, kh.equal_mass_rows(24))
    result = run_lmp(["-in", INPUT, "-log", "none", "-nocite", "-var", "data", str(data),
                      "-var", "n", "24", "-var", "tend", "0.1", "-var", "out", str(tmp_path)],
                     cwd=os.path.dirname(INPUT))
    assert result.returncode == 0, result.stdout[-2000:]
    rows = kh.thermo_rows(result.stdout)
    first, last = rows[0], rows[-1]
    # the mode amplitude of the seed with the summation density's volumes: measured
    # 1 - 1.2e-8 of 0.01 (n = 24; the weights m/rho change little from the profile's rho)
    assert first["v_mode"] == pytest.approx(0.01, rel=1e-7)
    assert last["Time"] == pytest.approx(0.1, abs=1e-12)
    # total energy ke + sum m u over the 31 steps: measured equal to the 15 digits printed
    assert last["v_etot"] == pytest.approx(first["v_etot"], rel=1e-13)
    dump = read_dump(str(tmp_path / "kh_gsph2_24.dump"))
    assert len(dump["x"]) == len(kh.equal_mass_rows(24)["x"])


def test_in_kh_records_its_snapshots_and_plot_kh_draws_them(tmp_path):
    # to t = 0.55 at n = 16: a snapshot at the reference's t = 0.5 and one at the end, in the
    # run's record; mode.txt holds the thermo column v_mode (the same 12 digits); plot_kh.py
    # scores the snapshot against the grid reference and draws the figure
    pytest.importorskip("matplotlib")
    data, out = tmp_path / "kh.data", tmp_path / "out"
    kh.write_data(data, kh.equal_mass_rows(16))
    result = run_lmp(["-in", INPUT, "-log", "none", "-nocite", "-var", "data", str(data),
                      "-var", "n", "16", "-var", "tend", "0.55", "-var", "thermo", "1",
                      "-var", "out", str(out)], cwd=os.path.dirname(INPUT))
    assert result.returncode == 0, result.stdout[-2000:]
    parameters, snapshots = read_run(str(out))
    assert parameters["scheme"] == "gsph2" and parameters["n"] == "16"
    assert [os.path.basename(s) for s in snapshots] == ["kh_gsph2_16_t0.5.dump", "kh_gsph2_16.dump"]
    history = np.loadtxt(out / "mode.txt")
    thermo = {round(r["Time"], 9): r["v_mode"] for r in kh.thermo_rows(result.stdout)}
    assert len(history) > 20 and history[-1, 0] == pytest.approx(0.55, abs=1e-12)
    assert all(mode == pytest.approx(thermo[round(t, 9)], rel=1e-11) for t, mode in history)
    plot = subprocess.run([sys.executable, os.path.join(os.path.dirname(INPUT), "plot_kh.py"),
                           "--out", str(out), "--png", str(tmp_path / "kh.png")],
                          capture_output=True, text=True, cwd=tmp_path)
    assert plot.returncode == 0, plot.stderr
    assert "M / reference - 1 at t = 0.5:" in plot.stdout
    assert (tmp_path / "kh.png").stat().st_size > 10000


def kinetic_energy_lost(tmp_path, scheme, n=24, tend=0.5):
    """The fraction of the kinetic energy in.kh turns into heat by tend, on hexagonal rows with
    the Gaussian at eta 1 (the validation's nearest setting), and the last thermo row."""
    data = tmp_path / "kh.data"
    kh.write_data(data, kh.equal_mass_rows(n, "hex"))
    result = run_lmp(["-in", INPUT, "-log", "none", "-nocite", "-var", "data", str(data),
                      "-var", "n", str(n), "-var", "tend", str(tend), "-var", "scheme", scheme,
                      "-var", "eta", "1.0", "-var", "out", str(tmp_path / scheme)],
                     cwd=os.path.dirname(INPUT))
    assert result.returncode == 0, result.stdout[-2000:]
    rows = kh.thermo_rows(result.stdout)
    return 1.0 - rows[-1]["KinEng"] / rows[0]["KinEng"], rows[0], rows[-1]


def test_hancock_centring_dissipates_less_of_the_shear_than_inutsuka_s(tmp_path):
    # n = 24 to t = 0.5: the default (Inutsuka's tracing, with its shear viscosity c^2 dt / 8)
    # turns 10.716% of the kinetic energy into heat, centring hancock 7.707% (0.719 of it);
    # both keep the total energy to the 15 digits printed. Bounds: 2% about each, ratio 0.75
    lost = {}
    for scheme in ("gsph2", "gsph2hancock"):
        lost[scheme], first, last = kinetic_energy_lost(tmp_path, scheme)
        assert last["Time"] == pytest.approx(0.5, abs=1e-12)
        assert last["v_etot"] == pytest.approx(first["v_etot"], rel=1e-13)
    assert lost["gsph2"] == pytest.approx(0.10716, rel=0.02)
    assert lost["gsph2hancock"] == pytest.approx(0.07707, rel=0.02)
    assert lost["gsph2hancock"] < 0.75 * lost["gsph2"]


@pytest.mark.mpi
@pytest.mark.parametrize("nprocs", [2, 3])
def test_in_kh_with_hancock_centring_is_independent_of_the_number_of_ranks(tmp_path, nprocs):
    # the shear layers at n = 24 to t = 0.1 with scheme gsph2hancock (the ghosts' gradients
    # enter each pair's half step); IDs come from the data file
    data = tmp_path / "kh.data"
    kh.write_data(data, kh.equal_mass_rows(24))
    run_on_ranks(lambda ranks: ["-in", INPUT, "-log", "none", "-nocite", "-var", "data", str(data),
                                "-var", "n", "24", "-var", "tend", "0.1", "-var", "scheme",
                                "gsph2hancock", "-var", "out", str(tmp_path / f"np{ranks}")],
                 nprocs, cwd=os.path.dirname(INPUT))
    dumps = {ranks: read_dump(str(tmp_path / f"np{ranks}" / "kh_gsph2hancock_24.dump"))
             for ranks in (1, nprocs)}
    # measured largest differences (x, y, vx, vy, rho, u): 2.2e-16, 1.7e-16, 5.6e-16, 5.7e-16,
    # 3.1e-15, 2.2e-15 on 2 ranks; 2.2e-16, 2.2e-16, 6.7e-16, 5.9e-16, 2.2e-15, 3.1e-15 on 3
    assert_same_columns(dumps[1], dumps[nprocs], ("x", "y", "vx", "vy", "d_rho", "d_u"), 1e-13)
