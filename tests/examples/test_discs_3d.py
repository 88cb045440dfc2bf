# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Vertically resolved discs (docs/disc.md, "Discs in 3D"): the isothermal column and its
sampling by equal-mass rings, the rotation on cylinders, the data file and the Python
interface in 3D, the scheme's hydrostatic balance at t = 0, and reduced runs of examples/ring3d
and of examples/alpha_disc in 3D on 1 and 2 ranks (budgets and vertical structure)."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import EXAMPLES, new_lammps, per_atom, ring_commands, run_lmp
from sphgodunov.analytic import (alpha_viscosity, ring_radial_velocity, ring_surface_density,
                                 tapered_steady_disc_surface_density)
from sphgodunov.disc import (column_integral, create_atoms, isothermal_column,
                             rotation_velocity_3d, vertical_alpha_disc, vertical_layers,
                             vertical_ring, write_data)
from sphgodunov.ring import column_density, column_score, median_torque, scale_heights, snapshots
from sphgodunov.runs import thermo_table
from sphgodunov.steady_disc import snapshots as disc_snapshots
from sphgodunov.thin_disc import azimuthal_acceleration

INPUT = os.path.join(EXAMPLES, "ring3d", "in.ring3d")
ALPHA_INPUT = os.path.join(EXAMPLES, "alpha_disc", "in.alpha_disc")
CS = 0.05


def column_moment(radius, power, cs=CS):
    """<(z/H)^power> of the isothermal column at radius R"""
    z, f = isothermal_column(radius, cs)
    return np.trapezoid((z / (cs * radius ** 1.5)) ** power * f, z) / np.trapezoid(f, z)


def test_the_isothermal_column_is_in_vertical_balance_and_nearly_gaussian():
    # c_s^2 d ln rho/dz = -GM z/(R^2+z^2)^(3/2): residual of the finite difference relative to
    # gravity, measured 3.9e-8 (the difference's error). To first order in eps = H/R the
    # column's exponent is -zeta^2/2 + (3/8) eps^2 zeta^4, so its integral exceeds sqrt(2 pi) H
    # by (9/8) eps^2 and its <zeta^2> exceeds 1 by (3/8)(15 - 3) eps^2 = 4.5 eps^2: measured
    # 2.829e-3 (derived 2.813e-3) and 1.141e-2 (1.125e-2) at eps = 0.05, 4.504e-4 (4.500e-4) and
    # 1.804e-3 (1.800e-3) at eps = 0.02; the remainders are second order (ratio 6.6 and 6.3
    # between the two, 6.25 for eps^4)
    for cs in (0.05, 0.02):
        z, f = isothermal_column(1.0, cs)
        slope = cs * cs * np.gradient(np.log(f), z)
        gravity = -z / np.hypot(1.0, z) ** 3
        assert np.abs(slope - gravity)[5:-5].max() < 1e-7 * np.abs(gravity).max()
        integral_excess = column_integral(1.0, cs) / (np.sqrt(2.0 * np.pi) * cs) - 1.0
        moment_excess = column_moment(1.0, 2, cs) - 1.0
        assert abs(integral_excess / (1.125 * cs ** 2) - 1.0) < 7.0 * cs ** 2
        assert abs(moment_excess / (4.5 * cs ** 2) - 1.0) < 6.0 * cs ** 2


def test_a_column_of_layers_holds_its_count_symmetrically():
    # vertical_layers: every count is exact (odd counts get a midplane ring), the rings are
    # mirrored, every ring holds at least 32 particles, and the layers' spacing follows
    # (m/rho)^(1/3): measured spacing between the two lowest rings against the midplane's
    # (m/rho_0)^(1/3), 1.048 and 0.952 for 4000 and 4001 particles (22 and 23 layers where the
    # column holds 21.7 spacings: the whole number of layers, and one more for an odd count)
    m, rho0 = 1e-5, 10.0
    for count in (4000, 4001):
        heights, counts = vertical_layers(1.0, count, m, rho0, CS)
        mirrored = np.where(heights == 0.0, 1, 2)
        assert counts.sum() == count and np.all(counts % mirrored == 0)
        assert (counts // mirrored).min() >= 32 and np.all(np.diff(heights) > 0)
        spacing = np.cbrt(m / rho0)
        lowest = heights[1] - heights[0] if heights[0] == 0.0 else 2.0 * heights[0]
        assert abs(lowest / spacing - 1.0) < 0.06


@pytest.mark.parametrize("n, deficit", [(100000, 0.0111), (300000, 0.0053)])
def test_the_ring_samples_the_column(n, deficit):
    # <(z/H)^2> of the particles in 0.9 < R < 1.1 against the isothermal column's: measured
    # 1.1% and 0.53% low at 1e5 and 3e5 particles (the layers sit at their mass-weighted mean
    # height, which loses their own width, about (s/H)^2/12; half at three times the count);
    # the mass 1 but for the tails left out (1.0e-4 and 3.5e-5), symmetric about the midplane
    # to round-off, and the mass inside R against eq. (42) within the mass of one annulus
    ring = vertical_ring(n, cs=CS)
    r, z = np.hypot(ring["x"], ring["y"]), ring["z"]
    assert abs(n * ring["m"] + ring["mass_dropped"] - 1.0) < 1e-12
    assert 0.0 < ring["mass_dropped"] < 2e-4
    assert abs(z.sum()) < 1e-12 * n
    body = (r > 0.9) & (r < 1.1)
    expected = np.mean([column_moment(radius, 2) for radius in r[body][::97]])
    measured = np.mean((z[body] / (CS * r[body] ** 1.5)) ** 2)
    assert abs(1.0 - measured / expected - deficit) < 0.0015
    fine = np.linspace(1e-3, 3.0, 30001)
    enclosed = np.cumsum(2.0 * np.pi * fine * ring_surface_density(fine, 0.016)) \
        * (fine[1] - fine[0])
    annulus = ring["m"] * np.unique(np.round(r, 12), return_counts=True)[1].max()
    for radius in (0.9, 1.0, 1.1):
        assert abs(ring["m"] * np.sum(r < radius) - np.interp(radius, fine, enclosed)) \
            < annulus


def test_the_rotation_is_on_cylinders_and_balances_gravity_and_pressure():
    # The radial balance v_phi^2/R = GM R/(R^2+z^2)^(3/2) + c_s^2 d ln rho/dR, evaluated from
    # rho(R, z) itself by finite differences at z = 0, H and 2H, against v_phi of
    # rotation_velocity_3d, which has no z: measured residual 1.9e-11, 1.7e-10 and 7.2e-10 of
    # GM/R^2 (the finite differences' error, growing with z)
    sigma = lambda radius: ring_surface_density(radius, 0.016)
    radii = np.array([0.9, 1.0, 1.1])
    v_phi = rotation_velocity_3d(radii, 1.0, sigma, CS)
    dr = 1e-4
    for zeta in (0.0, 1.0, 2.0):
        def log_rho(radius):
            z = zeta * CS * 1.0 ** 1.5     # one height at all three radii
            rho0 = sigma(radius) / np.array([column_integral(q, CS) for q in radius])
            return np.log(rho0) - (1.0 / CS ** 2) * (1.0 / radius - 1.0 / np.hypot(radius, z))
        z = zeta * CS
        pressure = CS ** 2 * (log_rho(radii + dr) - log_rho(radii - dr)) / (2.0 * dr)
        gravity = radii / np.hypot(radii, z) ** 3
        residual = v_phi ** 2 / radii - gravity - pressure
        assert np.abs(residual * radii ** 2).max() < 3e-9


def test_the_alpha_disc_in_3d_keeps_the_steady_disc():
    # The same Sigma, mdot and inflow as the 2D disc; its mass 1 but for the tails
    # (measured 2.1e-4 at 20000), v_r that of the steady disc at every height, v_z = 0
    disc = vertical_alpha_disc(20000)
    r = np.hypot(disc["x"], disc["y"])
    assert abs(disc["mdot"] - 1.8129e-3) < 1e-7 and 0.0 < disc["mass_dropped"] < 3e-4
    assert np.all(disc["vz"] == 0.0) and abs(disc["z"].sum()) < 1e-12 * len(r)
    v_phi = (disc["x"] * disc["vy"] - disc["y"] * disc["vx"]) / r
    assert np.abs(v_phi * np.sqrt(r) - 1.0)[r < 1.5].max() < 0.03


def test_data_file_and_python_interface_in_3d(tmp_path):
    # Both ways of starting a run give LAMMPS the same particles: positions and velocities
    # read back to round-off of the 16 printed digits (measured 0 and 1e-16)
    ring = vertical_ring(20000, cs=CS)
    write_data(str(tmp_path / "ring3d.data"), ring, atom_style="atomic")
    read = new_lammps()
    read.commands_string(f"units lj\ndimension 3\nboundary s s s\natom_style atomic\n"
                         f"read_data {tmp_path / 'ring3d.data'}")
    made = new_lammps()
    half = np.abs(np.concatenate([ring["x"], ring["y"]])).max() + 0.5
    top = np.abs(ring["z"]).max() + 0.5
    made.commands_string(f"units lj\ndimension 3\nboundary s s s\natom_style atomic\n"
                         f"region box block {-half} {half} {-half} {half} {-top} {top}\n"
                         f"create_box 1 box")
    create_atoms(made, ring)
    expected_x = np.column_stack([ring["x"], ring["y"], ring["z"]])
    expected_v = np.column_stack([ring["vx"], ring["vy"], ring["vz"]])
    for instance in (read, made):
        assert np.abs(per_atom(instance, "x") - expected_x).max() < 1e-14
        assert np.abs(per_atom(instance, "v") - expected_v).max() < 1e-14
        assert instance.extract_global("natoms") == len(ring["x"])
        instance.close()


def ring_forces(ring, tmp_path, pair="godunov/sph isothermal 0.05\npair_coeff * *",
                gravity=True, eta=0.8, hcap=0.05, commands=""):
    """One evaluation (run 0) of the pair style (by default GSPH's isothermal pressure) and,
    with gravity, the point mass's, on the ring as examples/ring3d sets them: positions,
    velocities and accelerations (more input commands before the pair style: commands)"""
    rc = 3.0 * np.sqrt(2.0) * hcap
    lmp = new_lammps()
    lmp.commands_string(ring_commands(ring, tmp_path, "ring3d", "sphere") + f"""
        neighbor {0.02 * hcap} multi
        neigh_modify every 1 delay 0 check yes one 20000 page 200000 &
            collection/interval 6 {0.25 * rc} {0.32 * rc} {0.4 * rc} {0.6 * rc} {rc} {2 * rc}
        fix sph all sph/godunov cutoff {rc} eta {eta} hcap yes lists support
        {commands}
        pair_style {pair}
        {'fix star all sph/godunov/gravity 1.0 0 0 0 accrete 0.2' if gravity else ''}
        run 0
    """)
    x, v, a = per_atom(lmp, "x"), per_atom(lmp, "v"), per_atom(lmp, "f") / ring["m"]
    lmp.close()
    return x, v, a


@pytest.mark.parametrize("stress, expected", [("double-sum", (1.007, 0.945)),
                                               ("single-sum stress full", (0.789, 0.863)),
                                               ("single-sum stress laplacian", (0.0, 0.0))])
def test_the_viscous_stress_lifts_a_spreading_column(tmp_path, stress, expected):
    # Eq. (10)'s stress has the trace term -(2/3) rho nu div v in sigma_zz; where the ring spreads
    # (div v > 0: v_r of eq. 43 with v independent of z) its z-derivative is a vertical force
    # per mass (2/3) nu div v z/H^2 (d ln rho/dz = -z/H^2), the only one: every other stress
    # component with z vanishes. At tau = 0.016 and nu = 3e-3 it is 0.87-0.91 of gravity's
    # Omega^2 z (docs/disc.md, "The viscous ring in 3D"). One evaluation of the viscosity alone
    # on the 20000-particle ring, median a_z over that force at 0.3 < |z|/H < 1 in
    # 0.95 < R < 1.0 and 1.0 < R < 1.05, measured: double sum 1.007, 0.945; single sum with the
    # full stress 0.789, 0.863 (0.955, 0.953 at 100000 particles: it converges); Morris' form
    # (stress laplacian) exactly 0, as its pair force is along v_i - v_j, which has no z
    nu = 3e-3
    ring = vertical_ring(20000, nu=nu, cs=CS)
    x, _, a = ring_forces(ring, tmp_path, pair=f"sph/viscous/{stress}\npair_coeff * * {nu}",
                          gravity=False)
    big_r = np.hypot(x[:, 0], x[:, 1])
    dr = 1e-5
    flux = lambda radius: radius * ring_radial_velocity(radius, 0.016, nu)
    divergence = (flux(big_r + dr) - flux(big_r - dr)) / (2.0 * dr) / big_r
    scale = CS * big_r ** 1.5
    predicted = (2.0 / 3.0) * nu * divergence * x[:, 2] / scale ** 2
    near = (np.abs(x[:, 2]) > 0.3 * scale) & (np.abs(x[:, 2]) < scale)
    for (lo, hi), value in zip(((0.95, 1.0), (1.0, 1.05)), expected):
        band = near & (big_r > lo) & (big_r < hi)
        if value == 0.0:
            assert np.all(a[band, 2] == 0.0)
        else:
            assert abs(np.median(a[band, 2] / predicted[band]) - value) < 0.01


def test_the_scheme_holds_the_column_at_t0(tmp_path):
    # The vertical force of GSPH's pressure against gravity's on the initial ring of 20000
    # particles (H/s = 2.4 midplane spacings per scale height at r0, eta 0.8): the median of
    # the net a_z over gravity's g_z in 0.9 < R < 1.1, measured -0.128, -0.251 and +0.092 at
    # |z|/H < 1, 1-2 and 2-3 (negative: pressure pushes out harder than gravity pulls in; the
    # column broadened by h, docs/disc.md), and the radial residual a_R + v_phi^2/R, measured
    # median 1.7e-3 of GM/R^2 (rotation set on the analytic pressure correction)
    ring = vertical_ring(20000, cs=CS)
    x, v, a = ring_forces(ring, tmp_path)
    big_r = np.hypot(x[:, 0], x[:, 1])
    zeta = x[:, 2] / (CS * big_r ** 1.5)
    g_z = -x[:, 2] / np.linalg.norm(x, axis=1) ** 3
    body = (big_r > 0.9) & (big_r < 1.1)
    ratios = []
    for lo, hi in ((0.0, 1.0), (1.0, 2.0), (2.0, 3.0)):
        band = body & (np.abs(zeta) > lo) & (np.abs(zeta) < hi)
        ratios.append(np.median(a[band, 2] / g_z[band]))
    a_r = (a[:, 0] * x[:, 0] + a[:, 1] * x[:, 1]) / big_r
    radial = np.median(((a_r + (v[:, 0] ** 2 + v[:, 1] ** 2) / big_r) * big_r ** 2)[body])
    assert np.allclose(ratios, [-0.128, -0.251, 0.092], atol=0.01)
    assert 1.2e-3 < radial < 2.2e-3


def run_ring3d(tmp_path, name, nprocs=1, tauend=0.02, viscous="single-sum", options=()):
    """examples/ring3d on a 20000-particle ring from tau 0.016 to tauend (more -var pairs in
    options): its snapshots, its thermo rows and the particle mass"""
    ring = vertical_ring(20000, cs=CS)
    data = tmp_path / f"{name}.data"
    write_data(str(data), ring, atom_style="sphere")
    log = tmp_path / f"{name}.log"
    result = run_lmp(["-in", INPUT, "-nocite", "-log", str(log), "-screen", "none",
                      "-var", "data", str(data), "-var", "out", str(tmp_path / name),
                      "-var", "viscous", viscous, "-var", "nu", "3e-3", "-var", "hcap", "0.05",
                      "-var", "tauend", str(tauend),
                      "-var", "tauout", "0.016", str(tauend), "-var", "every", "5", *options],
                     nprocs=nprocs, cwd=os.path.dirname(INPUT))
    assert result.returncode == 0, open(log).read()[-2000:]
    rows = [row for row in thermo_table(open(log).read()) if "v_tau" in row]    # the run's own
    return snapshots(str(tmp_path / name)), rows, ring["m"]


def test_reduced_3d_ring_spreads_and_keeps_its_budgets(tmp_path):
    # 20000 particles, tau 0.016 -> 0.02 (t = 0.11, 10 steps), single sum with the full stress.
    # Measured: particles kept or accreted 20000 (none accreted); L_z + the accreted L_z up by
    # 1.40e-4 of itself (the single sum's body force is not an exchange between pairs: 2D's
    # 10410-particle ring gains 7.2e-4 over tau 0.016 -> 0.168, docs/disc.md; GSPH alone
    # changes it by -6e-6 over t = 1); Sigma 0.26% rms from eq. (42) equally smoothed, the
    # peak radius 4e-5 from it, fitted nu 3.09e-3; sqrt(<z^2>) over the isothermal column's
    # 0.977, 0.983, 0.951 in 0.8-0.9, 0.9-1.1, 1.1-1.2 (0.935, 0.982, 0.970 at the start: the
    # layers' sampling, test_the_ring_samples_the_column)
    snaps, rows, m = run_ring3d(tmp_path, "np1")
    first, last = rows[0], rows[-1]
    assert last["Atoms"] + last["f_star[9]"] == 20000
    lz_change = (last["v_lz"] + last["f_star[7]"]) / first["v_lz"] - 1.0
    assert abs(lz_change - 1.40e-4) < 1e-5
    result = column_score(snaps[0.02], m, 0.02, 3e-3)
    assert result["sigma_rms"] < 0.004
    assert abs(result["peak_r"] - result["peak_r_exact"]) < 5e-4
    assert abs(result["nu_fit"] / 3.09e-3 - 1.0) < 0.01
    assert np.allclose(scale_heights(snaps[0.016], CS), [0.935, 0.982, 0.970], atol=0.002)
    assert np.allclose(scale_heights(snaps[0.02], CS), [0.977, 0.983, 0.951], atol=0.002)
    # the figure script reads the same run and prints its numbers, one row per snapshot
    pytest.importorskip("matplotlib")
    plot = subprocess.run([sys.executable, os.path.join(os.path.dirname(INPUT), "plot_ring3d.py"),
                           "--out", str(tmp_path / "np1"), "--png", str(tmp_path / "ring3d.png")],
                          capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr
    rows = [line.split() for line in plot.stdout.splitlines() if line[:5] in ("0.016", "0.020")]
    assert len(rows) == 2 and abs(float(rows[1][8]) / 3.09e-3 - 1.0) < 0.01
    assert os.path.getsize(tmp_path / "ring3d.png") > 10000


def test_reduced_3d_ring_is_independent_of_the_number_of_ranks(tmp_path):
    # tau 0.016 -> 0.018 on 1 and 2 ranks: largest differences measured 1.1e-15 in x, y and
    # v_x, v_y, 1e-16 in z, 1.6e-17 in v_z, 5e-15 relative in rho
    serial = run_ring3d(tmp_path, "np1", tauend=0.018)[0][0.018]
    parallel = run_ring3d(tmp_path, "np2", tauend=0.018, nprocs=2)[0][0.018]
    for key in ("x", "y", "z", "vx", "vy", "vz"):
        assert np.abs(serial[key] - parallel[key]).max() < 1e-14, key
    assert np.abs(serial["d_rho"] / parallel["d_rho"] - 1.0).max() < 5e-14


@pytest.mark.parametrize("style, expected", [
    ("double-sum", (0.973, 0.939, 0.895, 0.747)),
    ("single-sum stress full", (0.431, 0.380, 0.369, 0.341))])
def test_the_3d_alpha_disc_torque_needs_the_column_resolved(tmp_path, style, expected):
    # One evaluation of the viscosity alone with nu = alpha c_s^2 R^3/2 per atom (the
    # example's variable, R cylindrical) on the 20000-particle 3D alpha disc: the mean a_phi in
    # radial bands against the thin disc's dG/dr / (2 pi R^2 Sigma) of the same Sigma, which
    # the vertically integrated 3D torque equals (nu does not vary with z). Measured in 0.3-0.5,
    # 0.5-0.7, 0.7-0.9, 0.9-1.2: double sum 0.973, 0.939, 0.895, 0.747 (0.886, 0.850, 0.943,
    # 0.940 at 100000), single sum with the full stress 0.431, 0.380, 0.369, 0.341 (0.603, 0.559,
    # 0.545, 0.515 at 100000), where 2D gives 0.98-1.03 (test_alpha_disc.py): the column holds
    # 2 to 3 spacings per H here, and the steady disc's torque is a small remainder of terms
    # that each carry the error of the vertical resolution (docs/disc.md, "Discs in 3D")
    disc = vertical_alpha_disc(20000)
    x, _, a = ring_forces(disc, tmp_path, gravity=False, hcap=0.08,
                          commands="variable nu atom 0.1*0.1^2*(x*x+y*y)^0.75",
                          pair=f"sph/viscous/{style} nu v_nu\npair_coeff * * 0.0")
    big_r = np.hypot(x[:, 0], x[:, 1])
    a_phi = (x[:, 0] * a[:, 1] - x[:, 1] * a[:, 0]) / big_r
    sigma = lambda radius: tapered_steady_disc_surface_density(radius, disc["mdot"], 0.1, 0.1,
                                                               0.2, 2.0)
    exact = azimuthal_acceleration(big_r, sigma, lambda radius: alpha_viscosity(radius, 0.1,
                                                                                 0.1))
    ratios = [a_phi[(big_r >= lo) & (big_r < hi)].mean() / exact[(big_r >= lo) & (big_r < hi)].mean()
              for lo, hi in ((0.3, 0.5), (0.5, 0.7), (0.7, 0.9), (0.9, 1.2))]
    assert np.allclose(ratios, expected, atol=0.005)


def test_gsph_numerical_viscosity_in_the_3d_ring(tmp_path):
    # GSPH alone (viscous none) on the ring of nu = 5e-4 (its v_r), tau 0.016 -> 0.0185 at
    # that clock (t = 0.42, 20000 particles): the torque across the Lagrangian median
    # (sphgodunov.ring.median_torque) as a viscosity G / (3 pi Sigma sqrt(GM r)), Sigma the
    # column density there. Measured 8.63e-5 (1.05e-4 over t = 2.3): a sixth to a fifth of
    # nu = 5e-4 at c_s = 0.05 with 2.4 layers per H (docs/disc.md)
    nu = 5e-4
    ring = vertical_ring(20000, nu=nu, cs=CS)
    data = tmp_path / "control.data"
    write_data(str(data), ring, atom_style="sphere")
    log = tmp_path / "control.log"
    result = run_lmp(["-in", INPUT, "-nocite", "-log", str(log), "-screen", "none",
                      "-var", "data", str(data), "-var", "out", str(tmp_path / "control"),
                      "-var", "viscous", "none", "-var", "nu", str(nu), "-var", "hcap", "0.05",
                      "-var", "tauend", "0.0185", "-var", "tauout", "0.016", "0.0185"],
                     cwd=os.path.dirname(INPUT))
    assert result.returncode == 0, open(log).read()[-2000:]
    snaps = snapshots(str(tmp_path / "control"))
    torque = median_torque(snaps, ring["m"], nu)
    sigma = np.mean([column_density(snap["r"], ring["m"], [torque["r_median"]], 0.02)[0]
                     for snap in snaps.values()])
    nu_numerical = torque["torque"] / (3.0 * np.pi * sigma * np.sqrt(torque["r_median"]))
    assert abs(nu_numerical / 8.63e-5 - 1.0) < 0.02


def run_alpha_disc3d(tmp_path, name, nprocs=1, tend=0.3, options=()):
    """examples/alpha_disc in 3D on the 20000-particle disc to tend (more -var pairs in
    options): its snapshots at 0 and tend, the disc and the run's folder"""
    disc = vertical_alpha_disc(20000)
    data = tmp_path / f"{name}.data"
    write_data(str(data), disc, atom_style="sphere")
    log, out = tmp_path / f"{name}.log", tmp_path / name
    result = run_lmp(["-in", ALPHA_INPUT, "-nocite", "-log", str(log), "-screen", "none",
                      "-var", "dimension", "3", "-var", "eta", "0.8", "-var", "hcap", "0.06",
                      "-var", "data", str(data), "-var", "out", str(out),
                      "-var", "tend", str(tend), "-var", "dtout", str(tend), *options],
                     nprocs=nprocs, cwd=os.path.dirname(ALPHA_INPUT))
    assert result.returncode == 0, open(log).read()[-2000:]
    return disc_snapshots(str(out)), disc, out


def test_reduced_3d_alpha_disc_holds_the_steady_disc_on_1_and_2_ranks(tmp_path):
    # examples/alpha_disc in 3D (GSPH + double sum, the balanced start) on 20000 particles to
    # t = 0.15 (12 steps, a quarter orbit at the inner edge). Measured: the 1- and 2-rank runs
    # agree to 1.1e-15 in x, y, 1.1e-16 in z, 1.8e-15 in v_x, v_y, 8e-17 in v_z and 6e-15
    # relative in rho; no particle accreted yet; Sigma (the masses smoothed in R) within
    # 1.11e-4 rms of the thin-disc equation at t = 0 and 2.52e-4 at 0.15 in 0.4 < R < 1.2;
    # sqrt(<z^2>) over the isothermal column's 0.929, 0.963, 0.978 at the start (the layers'
    # sampling) and 0.930, 0.966, 0.979 at 0.15 in 0.4-0.6, 0.6-0.9, 0.9-1.2
    serial_snaps, _, serial_out = run_alpha_disc3d(tmp_path, "np1", tend=0.15)
    parallel = run_alpha_disc3d(tmp_path, "np2", nprocs=2, tend=0.15)[0][0.15]
    serial = serial_snaps[0.15]
    assert len(serial["x"]) == len(parallel["x"]) == 20000
    for key in ("x", "y", "z", "vx", "vy", "vz"):
        assert np.abs(serial[key] - parallel[key]).max() < 1e-14, key
    assert np.abs(serial["d_rho"] / parallel["d_rho"] - 1.0).max() < 5e-14
    heights = [0.4, 0.6, 0.9, 1.2]
    bands = tuple(zip(heights[:-1], heights[1:]))
    assert np.allclose(scale_heights(serial_snaps[0.0], 0.1, bands), [0.929, 0.963, 0.978],
                       atol=0.002)
    assert np.allclose(scale_heights(serial, 0.1, bands), [0.930, 0.966, 0.979], atol=0.002)
    # the figure script reads the run, measures Sigma against the thin-disc equation
    pytest.importorskip("matplotlib")
    plot = subprocess.run([sys.executable, os.path.join(os.path.dirname(ALPHA_INPUT),
                                                        "plot_alpha_disc.py"),
                           "--out", str(serial_out), "--png", str(tmp_path / "alpha_disc.png")],
                          capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr
    rows = {line.split()[0]: line.split() for line in plot.stdout.splitlines()
            if line[:5] in (" 0.00", " 0.15")}
    assert float(rows["0.00"][1]) < 1.3e-4 and float(rows["0.15"][1]) < 3e-4
    assert "0 particles" in plot.stdout and os.path.getsize(tmp_path / "alpha_disc.png") > 10000
