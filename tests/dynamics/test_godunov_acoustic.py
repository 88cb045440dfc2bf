# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""A standing sound wave through pair_style godunov/sph in 2D and 3D: its frequency against
omega = c k, and the total energy, through the whole particle code."""

import numpy as np
import pytest

from conftest import assert_same_columns, new_lammps, run_on_ranks, wave_setup
from sphgodunov.dumps import read_dump


def standing_wave(dims, order, n=16, cross=4, amplitude=1e-3):
    """The time of the first zero of the wave's velocity amplitude (a quarter period, 1/4
    exactly for omega = c k) and the relative drift of the total energy up to then."""
    lmp = new_lammps()
    try:
        lmp.commands_string(wave_setup(dims, order, n, cross, amplitude) + "run 0 post no")
        energy0 = lmp.last_thermo()["v_etot"]
        times, amplitudes = [0.0], [lmp.last_thermo()["c_wave"]]
        while amplitudes[-1] > 0.0 and times[-1] < 0.5:
            lmp.command("run 1 post no")
            last = lmp.last_thermo()
            times.append(last["Time"])
            amplitudes.append(last["c_wave"])
        drift = abs(last["v_etot"] / energy0 - 1.0)
    finally:
        lmp.close()
    # the zero crossing by linear interpolation between the last two steps
    t0, t1, a0, a1 = times[-2], times[-1], amplitudes[-2], amplitudes[-1]
    return t0 + (t1 - t0) * a0 / (a0 - a1), drift


# Measured quarter periods (exact 0.25 for omega = c k; h = 1.2 dx, ccfl 0.2), n particles per
# wavelength:     n = 16     n = 32     n = 48     n = 64
#   2D order 1    0.24392    0.24592               0.24785
#   2D order 2    0.23754    0.24618               0.24924
#   3D order 1    0.25058    0.24898    0.24917    0.24939
#   3D order 2    0.24045    0.24729
# The error falls with resolution (by 3.3x and 3.5x at second order from 16 to 32); at first
# order in 3D it changes sign between 16 and 32 (+5.8e-4, -1.0e-3) and then falls, so that case
# compares 32 with 64. Total energy is conserved to 7.3e-15 relative. Thresholds: the finer
# error + 5%.
QUARTER = {(2, 1): ((16, 0.24392), (32, 0.24592)), (2, 2): ((16, 0.23754), (32, 0.24618)),
           (3, 1): ((32, 0.24898), (64, 0.24939)), (3, 2): ((16, 0.24045), (32, 0.24729))}


@pytest.mark.parametrize("dims, order", sorted(QUARTER))
def test_standing_sound_wave_frequency(dims, order):
    (n_coarse, _), (n_fine, measured) = QUARTER[(dims, order)]
    coarse, drift_coarse = standing_wave(dims, order, n=n_coarse)
    fine, drift_fine = standing_wave(dims, order, n=n_fine)
    assert abs(fine - 0.25) < 1.05 * abs(measured - 0.25)
    assert abs(fine - 0.25) < 0.7 * abs(coarse - 0.25)
    assert drift_coarse < 1e-13 and drift_fine < 1e-13


@pytest.mark.mpi
@pytest.mark.parametrize("nprocs", [2, 3])
def test_3d_wave_is_independent_of_the_number_of_ranks(tmp_path, nprocs):
    """A strong (Mach 0.3) 3D wave at second order for 40 steps on 1 and on 2 or 3 ranks."""
    def arguments(ranks):
        path = tmp_path / f"in.wave{ranks}"
        path.write_text(wave_setup(3, 2, 16, 4, 0.3, margin=1.3) + f"""
            run 40
            write_dump all custom {tmp_path}/wave{ranks}.dump id x y z vx vy vz d_rho d_u &
                modify sort id format float %.16g
        """)
        return ["-in", str(path), "-log", "none", "-nocite"]

    run_on_ranks(arguments, nprocs)
    dumps = {}
    for ranks in (1, nprocs):
        dump = read_dump(str(tmp_path / f"wave{ranks}.dump"))
        # atom IDs depend on the decomposition; the wave moves particles along x only
        order = np.lexsort((dump["x"], np.floor(dump["y"] * 16), np.floor(dump["z"] * 16)))
        dumps[ranks] = {key: values[order] for key, values in dump.items()}
    # measured largest differences (x, vx, vy, rho, u): 1.1e-16, 3.7e-16, 1.4e-16, 2.0e-15,
    # 1.1e-15 on 2 ranks; 1.1e-16, 5.7e-16, 1.7e-16, 1.1e-15, 1.1e-15 on 3 (summation order)
    assert np.abs(dumps[1]["d_rho"] - 1.0).max() > 0.2    # a strongly nonlinear wave
    assert_same_columns(dumps[1], dumps[nprocs], ("x", "vx", "vy", "d_rho", "d_u"), 1e-14)


def lattice_noise(kernel, eta, layout="square", vx=0.0, n=32, tend=1.5, seed=1e-5):
    """rms |v - (vx, 0)| at tend of a lattice at rest or moving with vx (square, n x n, or
    hexagonal of the same density: rows of round(0.93 n) particles, sqrt(3)/2 of their spacing
    apart), seeded with random velocities of rms seed; second-order GSPH, c = 2.04"""
    if layout == "square":
        count, height, lattice = n * n, 1.0, f"lattice sq {n * n} origin 0.5 0.5 0.0"
    else:
        nx = int(round(n * 0.75 ** 0.25))
        rows = 2 * int(round(n / 0.75 ** 0.25 / 2))
        count, height = nx * rows, rows * 0.75 ** 0.5 / nx
        lattice = (f"lattice custom {2 * nx * nx / 3 ** 0.5} a1 1 0 0 a2 0 {3 ** 0.5} 0 a3 0 0 1 "
                   "basis 0.25 0.25 0 basis 0.75 0.75 0")
    support = 3.0 if kernel == "gaussian" else 2.0
    mass = height / count
    lmp = new_lammps()
    lmp.commands_string(f"""
        units lj
        dimension 2
        boundary p p p
        atom_style atomic
        comm_modify vel yes
        {lattice}
        region box block 0 1 0 {height} -0.5 0.5 units box
        create_box 1 box
        create_atoms 1 box
        mass * {mass}
        neighbor {0.3 / n} bin
        fix sph all sph/godunov cutoff {support * 2 ** 0.5 * eta * 1.3 / n} eta {eta} kernel {kernel}
        set group all d_u 3.75
        velocity all create {mass * seed ** 2 / 2} 4928 dist gaussian mom yes rot no
        velocity all set {vx} 0 0 sum yes units box
        pair_style godunov/sph order 2
        pair_coeff * * 1.6666666666666667
        fix int all sph/godunov/integrate ccfl 0.3 until {tend}
        run 100000
    """)
    v = np.array(lmp.numpy.extract_atom("v")[: lmp.extract_global("nlocal")])
    lmp.close()
    return float(np.sqrt(np.mean((v[:, 0] - vx) ** 2 + v[:, 1] ** 2)))


def test_spline_lattice_noise_grows_on_the_square_lattice_and_not_under_the_gaussian():
    # Random velocity noise of 1e-5 on 32 x 32 at c = 2.04 (the Kelvin-Helmholtz layers' gas),
    # to t = 1.5. The cubic spline at eta 1.2 under the mutual smoothing W(x, sqrt2 h): on the
    # square lattice the noise falls, then grows at 0.060 c/dx (3.9 per unit time here, 7.8
    # on 64 x 64, where it reaches 2.0e-2) to 1.20e-4; on the hexagonal lattice of the same
    # density it falls to 1.2e-6 by t = 0.5 and grows from there at about half that rate
    # (3.6e-6 at t = 1.5; 1.0e-4 on 64 x 64). The Gaussian at 1.5 keeps the square lattice's at
    # 8.7e-7. The same to 1e-10 when the lattice moves at vx = 0.5 (Galilean invariance).
    # Bounds: 5 times the seed, half of it, and a fifth
    square, hexagonal = lattice_noise("spline", 1.2), lattice_noise("spline", 1.2, "hex")
    assert square > 5e-5 and hexagonal < 5e-6
    assert lattice_noise("gaussian", 1.5) < 2e-6
    assert lattice_noise("spline", 1.2, vx=0.5) == pytest.approx(square, rel=1e-6)
