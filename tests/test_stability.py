# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The linear stability analysis of the discrete operators (python/sphgodunov/stability.py,
docs/stability.md): the Jacobian of the plugin's own accelerations for one Fourier mode of a
lattice, at rest and in uniform (Lees-Edwards) shear, against what is known of the operators,
and the growing modes it finds."""

import numpy as np

from lammps import lammps
from sphgodunov.stability import (DOUBLE_SUM, SINGLE_SUM, Lattice, jacobian, lattice_commands,
                                  scan, velocity_rates)

NU = 0.01    # the viscosity of DOUBLE_SUM and SINGLE_SUM
SHEAR = 0.2


def damping(pair, m, n=32):
    """A_v's eigenvalues of mode m at rest, in units of -nu k^2"""
    lattice = Lattice(lattice_commands(n, pair))
    try:
        k = 2.0 * np.pi * np.hypot(*m)
        return velocity_rates(jacobian(lattice, m)).real / (-NU * k * k)
    finally:
        lattice.close()


def test_the_viscous_operators_damp_a_long_mode_as_the_continuum():
    # The single sum: -nu k^2 for both polarisations (the incompressible form), measured 0.99001
    # at k dx = 0.20; the double sum: 4/3 nu k^2 longitudinal (its trace part) and nu k^2
    # transverse, measured 1.2919 and 0.9689 (the lattice's moment at h = dx, docs/stability.md)
    single = damping(SINGLE_SUM, (0, 1))
    assert np.abs(single - 0.990).max() < 1e-3
    double = damping(DOUBLE_SUM, (0, 1))
    assert abs(double.min() - 0.969) < 1e-3 and abs(double.max() - 1.292) < 1e-3
    # and not the 2 dx mode: the double sum's gradient of it is zero (measured 3e-19; the
    # single sum 0.2007)
    assert np.abs(damping(DOUBLE_SUM, (0, 16))).max() < 1e-12
    assert damping(SINGLE_SUM, (0, 16)).min() > 0.19


def test_no_mode_grows_at_rest_with_viscosity_alone():
    # without pressure a displacement is neutral (rate 0) and a velocity is damped: measured
    # exactly 0 over every mode of a 16 x 16 lattice for both operators
    for pair in (DOUBLE_SUM, SINGLE_SUM):
        assert max(scan(lattice_commands(16, pair), 16).values()) < 1e-9


def test_the_double_sum_grows_the_flow_aligned_2dx_mode_in_shear():
    # uniform shear S = 0.2 (Lees-Edwards), 16 x 16: the double sum's most unstable mode is the
    # 2 dx mode along the flow, m = (8, 1), at 0.2732 = 1.366 S; the single sum's largest rate
    # is 0.0043 = 0.021 S, 65 times less (its pair force lies along v_i - v_j)
    double = scan(lattice_commands(16, DOUBLE_SUM, SHEAR), 16)
    worst = max(double, key=double.get)
    assert worst == (8, 1) and abs(double[worst] / SHEAR - 1.366) < 0.01
    single = scan(lattice_commands(16, SINGLE_SUM, SHEAR), 16)
    assert max(single.values()) < 0.03 * SHEAR


def test_the_square_lattice_under_pressure_rearranges_at_the_rate_of_the_analysis():
    # GSPH (isothermal c = 1) at rest: the square lattice is not an equilibrium of SPH under a
    # uniform pressure; the transverse displacement m = (0, 2) grows at 0.4131 by the analysis,
    # and at 0.395 in a run of that lattice (fitted exponential over t = 2.5 ... 10, dt 0.01)
    pair = "pair_style godunov/sph isothermal 1.0;pair_coeff * *"
    lattice = Lattice(lattice_commands(16, pair))
    analysis = float(np.linalg.eigvals(jacobian(lattice, (0, 2))).real.max())
    lattice.close()
    assert abs(analysis - 0.4131) < 2e-3

    eps = 1e-7
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    lmp.commands_string(lattice_commands(16, pair) + f"""
        variable shift atom {eps}*cos(4*PI*y)
        displace_atoms all move v_shift 0 0 units box
        fix integrate all sph/godunov/integrate adapt no
        timestep 0.01
    """)
    times, amplitudes = [], []
    for _ in range(40):
        n = lmp.extract_global("nlocal")
        x = np.array(lmp.numpy.extract_atom("x")[:n])
        lattice_x = (np.floor(x[:, 0] * 16) + 0.5) / 16    # the lattice column of each particle
        shape = np.cos(4 * np.pi * x[:, 1])
        amplitudes.append(np.sum((x[:, 0] - lattice_x) * shape) / np.sum(shape * shape))
        times.append(lmp.get_thermo("time"))
        lmp.command("run 25")
    lmp.close()
    rate = np.polyfit(times[10:], np.log(np.abs(amplitudes[10:])), 1)[0]
    assert abs(rate / analysis - 1.0) < 0.06
