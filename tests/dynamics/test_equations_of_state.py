# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The barotropic equations of state of the hydrodynamic pair styles (eos isothermal,
polytropic, tait) through the whole particle code: the Riemann problem of a liquid against its
exact solution, the law's sound speed in a standing wave, a polytrope against the ideal gas on
its adiabat, and the per-type parameters from a materials file."""

import os

import numpy as np
import pytest

from conftest import lattice_commands, new_lammps, per_atom, periodic_dumps_on_ranks, REPO, wave_setup
from sphgodunov.riemann import tait_star_state

PAPER = os.path.join(REPO, "potentials", "paper.lj.sph")


def tait_step_commands(order, n, cross=6, t_end=0.1, heavy=1.2, solver="exact"):
    """A periodic tube of Tait liquid (rho0 = 1, c0 = 1, gamma = 7), rho = heavy for x < 0.5
    (the heavier type 2) and 1 beyond, at rest: a right-going shock and a left-going
    rarefaction from x = 0.5 (and their mirror images from x = 0), run to t_end."""
    dx = 1.0 / n
    return lattice_commands(n, eta=1.2, cross=cross, types=2, margin=1.3) + f"""
        region heavy block 0 0.5 INF INF INF INF units box
        set region heavy type 2
        mass 2 {heavy * dx * dx}
        pair_style godunov/sph order {order} solver {solver} eos tait
        pair_coeff * * 1.0 1.0 7.0
        fix int all sph/godunov/integrate ccfl 0.3 until {t_end}
        run 100000
    """


def tait_step(order, n=200, solver="exact"):
    """x, rho and v_x of the particles of tait_step_commands at its end."""
    lmp = new_lammps()
    lmp.commands_string(tait_step_commands(order, n, solver=solver))
    result = per_atom(lmp, "x")[:, 0], per_atom(lmp, "d_rho"), per_atom(lmp, "v")[:, 0]
    lmp.close()
    return result


# The plateau between the two waves of the step at x = 0.5 (|x - 0.5 - u* t| < 0.03 at
# t = 0.1, inside the rarefaction's tail and the shock): the exact solution
# (sphgodunov.riemann.tait_star_state) has rho* = 1.108669, u* = 0.121761. Measured errors of
# the plateau's mean at n = 100, 200, 400: order 2 rho 1.1e-5, 7.4e-5, 5.7e-5 and v 4.2e-4,
# 2.2e-5, 5.7e-6; order 1 rho 1.2e-3, 5.2e-4, 2.9e-4 and v 5.9e-4, 7.1e-5, 9.5e-5. Bounds: the
# errors at n = 200 times 1.5. The ideal gas's shock curve instead of the law's moves u* by
# 1.2e-3 (-1.0%), 37 times the order-2 bound.
# HLLC with the law's sound speed (c^2 = gamma P/rho), at second order: measured 7.5e-5 and
# 1.8e-5, as close as the exact solver.
PLATEAU = {(2, "exact"): (7.4e-5, 2.2e-5), (1, "exact"): (5.2e-4, 7.1e-5),
           (2, "hllc"): (7.5e-5, 1.8e-5)}


@pytest.mark.parametrize("order, solver", sorted(PLATEAU))
def test_tait_step_plateau_matches_the_exact_solution(order, solver):
    rho_star, _, u_star = tait_star_state((1.2, 0.0), (1.0, 0.0), 1.0, 1.0, 7.0)
    x, rho, vx = tait_step(order, solver=solver)
    plateau = np.abs(x - 0.5 - u_star * 0.1) < 0.03
    assert plateau.sum() > 70
    rho_error = abs(rho[plateau].mean() - rho_star)
    v_error = abs(vx[plateau].mean() - u_star)
    rho_bound, v_bound = PLATEAU[(order, solver)]
    assert rho_error < 1.5 * rho_bound, rho_error
    assert v_error < 1.5 * v_bound, v_error


@pytest.mark.mpi
def test_tait_step_is_independent_of_the_number_of_ranks(tmp_path):
    # second order on 1, 2 and 3 ranks, compared by position: measured at most 4.4e-16 apart on
    # 2 ranks, 2.8e-15 on 3 (v_x and rho; the order of the sums over ghosts): bound 5e-15
    script = tmp_path / "in.tait"
    script.write_text(tait_step_commands(2, 100, t_end=0.05) + "write_dump all custom ${out} "
                      "id x y vx vy d_rho modify sort id format float %.17g\n")
    states = periodic_dumps_on_ranks(script, tmp_path, ("x", "y", "vx", "vy", "rho"), 0.01,
                                     ranks=(1, 2, 3))
    for ranks in (2, 3):
        for column in ("x", "vx", "vy", "rho"):
            assert np.abs(states[1][column] - states[ranks][column]).max() < 5e-15, column


def quarter_period(pair_lines, n=32, amplitude=1e-3):
    """The first zero of the standing wave's velocity amplitude (wave_setup's wave at c = 1
    with the pair style replaced by pair_lines: a quarter period, exactly 1/4 for omega = c k)."""
    lmp = new_lammps()
    setup = wave_setup(2, 2, n, 4, amplitude).replace(
        "pair_style godunov/sph order 2\n        pair_coeff * * 1.6666666666666667", pair_lines)
    assert pair_lines in setup
    lmp.commands_string(setup + "run 0 post no")
    times, amplitudes = [0.0], [lmp.last_thermo()["c_wave"]]
    while amplitudes[-1] > 0.0 and times[-1] < 0.5:
        lmp.command("run 1 post no")
        times.append(lmp.last_thermo()["Time"])
        amplitudes.append(lmp.last_thermo()["c_wave"])
    lmp.close()
    t0, t1, a0, a1 = times[-2], times[-1], amplitudes[-2], amplitudes[-1]
    return t0 + (t1 - t0) * a0 / (a0 - a1)


def test_tait_wave_travels_at_c0_and_a_polytrope_follows_the_adiabat():
    # At c0 = 1 (Tait, rho0 = 1) and on the ideal gas's adiabat through rho = 1 (polytropic K
    # = 0.6, gamma 5/3) the wave of test_standing_sound_wave_frequency (2D, order 2, n = 32).
    # Measured quarter periods (exact 0.25): ideal gas 0.246184, polytrope 0.246612, Tait
    # 0.250193. The polytrope keeps the ideal gas's background pressure p = 0.6 and so its
    # error; Tait's p(rho0) = 0 removes the error that SPH's sums of a uniform pressure carry,
    # which makes it 20 times smaller. Bounds: the measured errors times 1.5, and the
    # polytrope within 1.5 times its measured distance from the ideal gas.
    ideal = quarter_period("pair_style godunov/sph order 2\n        pair_coeff * * 1.6666666666666667")
    tait = quarter_period("pair_style godunov/sph order 2 eos tait\n        pair_coeff * * 1.0 1.0 7.0")
    polytrope = quarter_period("pair_style godunov/sph order 2 eos polytropic\n        pair_coeff * * 0.6 1.6666666666666667")
    assert abs(tait - 0.25) < 1.5 * 1.93e-4
    assert abs(polytrope - 0.25) < 1.5 * 3.39e-3
    assert abs(polytrope - ideal) < 1.5 * 4.28e-4
