# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The analytic solutions of sphgodunov.analytic (eqs. 26, 29, 33, 37-39) on their own: each
satisfies the diffusion equation, its boundary and interface conditions, and its initial and
steady states. Finite differences and series truncation set the tolerances (stated)."""

import math

import numpy as np
import pytest

from sphgodunov.analytic import (counter_moving_startup, counter_moving_velocity,
                                 couette_startup, couette_velocity, poiseuille_velocity,
                                 two_layer_time, two_layer_velocity)


def diffusion_residual(velocity, y, t, nu, dy=1e-4, dt=1e-6):
    """max |dv/dt - nu d2v/dy2| by central differences (truncation ~1e-8 relative here)."""
    dvdt = (velocity(y, t + dt) - velocity(y, t - dt)) / (2.0 * dt)
    d2vdy2 = (velocity(y + dy, t) - 2.0 * velocity(y, t) + velocity(y - dy, t)) / dy ** 2
    return np.abs(dvdt - nu * d2vdy2).max()


@pytest.mark.parametrize("solution", [couette_velocity, counter_moving_velocity])
def test_plate_solutions_diffuse_and_meet_the_plates(solution):
    nu, t = 0.1, 0.4
    y = np.linspace(0.05, 0.95, 19)
    # |dv/dt| is up to 4e-2 here; the differences leave 2e-7
    assert diffusion_residual(lambda yy, tt: solution(yy, tt, nu), y, t, nu) < 1e-6
    plates = solution(np.array([0.0, 1.0]), t, nu)
    lower_plate = 0.0 if solution is couette_velocity else -0.1
    assert plates == pytest.approx([lower_plate, 0.1], abs=1e-15)
    # steady state: the linear profile (eq. 31), reached to exp(-pi^2 * 20) ~ 0
    steady = 0.1 * y if solution is couette_velocity else 0.1 * (2.0 * y - 1.0)
    assert np.abs(solution(y, 20.0 / nu, nu) - steady).max() < 1e-15


@pytest.mark.parametrize("solution", [couette_velocity, counter_moving_velocity])
def test_plate_solutions_start_at_rest(solution):
    # the sine series of the linear profile converges like 1/n: with 20000 terms it cancels it
    # away from the plates to 1.005e-5 (eq. 26) and 9.80e-6 (eq. 33) at y = 0.1 and 0.9, v0 = 0.1
    y = np.linspace(0.1, 0.9, 9)
    assert np.abs(solution(y, 0.0, 1.0, nterms=20000)).max() < 1.1e-5


def test_poiseuille_flow_is_driven_from_rest_to_the_parabola():
    # dv/dt = nu d2v/dy2 + F with F = 8 nu vmax, v = 0 at the plates, at rest at t = 0, the
    # parabola F y (1 - y)/(2 nu) once steady. Measured: the residual 7.4e-10 by central
    # differences, the start 3.9e-8 with 201 terms (the terms fall as 1/m^3), the steady
    # state to 2.8e-17
    nu, vmax = 0.1, 0.1
    F = 8.0 * nu * vmax
    y = np.linspace(0.05, 0.95, 19)
    dvdt = (poiseuille_velocity(y, 0.4 + 1e-6, nu) - poiseuille_velocity(y, 0.4 - 1e-6, nu)) / 2e-6
    d2v = (poiseuille_velocity(y + 1e-4, 0.4, nu) - 2.0 * poiseuille_velocity(y, 0.4, nu)
           + poiseuille_velocity(y - 1e-4, 0.4, nu)) / 1e-8
    assert np.abs(dvdt - nu * d2v - F).max() < 1e-8
    assert poiseuille_velocity(np.array([0.0, 1.0]), 0.4, nu) == pytest.approx([0.0, 0.0],
                                                                                abs=1e-15)
    assert np.abs(poiseuille_velocity(y, 0.0, nu)).max() < 5e-8
    steady = F * y * (1.0 - y) / (2.0 * nu)
    assert np.abs(poiseuille_velocity(y, 50.0 / nu, nu) - steady).max() < 1e-16


def test_counter_moving_flow_is_antisymmetric_about_the_midplane():
    y = np.linspace(0.0, 1.0, 41)
    for t in (0.005, 0.05, 0.5):
        assert np.abs(counter_moving_velocity(y, t, 1.0)
                      + counter_moving_velocity(1.0 - y, t, 1.0)).max() < 1e-15


@pytest.mark.parametrize("series, startup", [(couette_velocity, couette_startup),
                                             (counter_moving_velocity, counter_moving_startup)])
def test_startup_profiles_are_the_series_at_early_times(series, startup):
    # at t0 = t_nu/200 the erfc profiles differ from the series by the images beyond the far
    # plate, erfc(1/(2 sqrt(1/200))) = 2e-23 of v0: measured 4.2e-17 (eq. 26) and 3.0e-17
    # (eq. 33), the round-off of the 200-term series
    y = np.linspace(0.0, 1.0, 101)
    t0 = 1.0 / 200.0
    assert np.abs(series(y, t0, 1.0) - startup(y, t0, 1.0)).max() < 1e-16


@pytest.mark.parametrize("nu_u, nu_l, rho_u, rho_l", [(0.1, 0.2, 1.0, 1.0), (0.5, 0.1, 1.0, 1.0),
                                                      (0.1, 0.2, 1.0, 4.0)])
def test_two_layers_meet_the_interface_conditions(nu_u, nu_l, rho_u, rho_l):
    t, eps = 0.3, 1e-9
    v = lambda y, tt=t: two_layer_velocity(y, tt, nu_u, nu_l, rho_upper=rho_u, rho_lower=rho_l)
    # each layer diffuses with its own nu
    upper, lower = np.linspace(0.02, 1.0, 20), np.linspace(-1.0, -0.02, 20)
    assert diffusion_residual(v, upper, t, nu_u) < 1e-6
    assert diffusion_residual(v, lower, t, nu_l) < 1e-6
    # the velocity and the stress eta dv/dy (eta = rho nu) are continuous at y = 0
    assert v(np.array(eps)) == pytest.approx(v(np.array(-eps)), abs=1e-9)
    slope_u = (v(np.array(2 * eps)) - v(np.array(eps))) / eps
    slope_l = (v(np.array(-eps)) - v(np.array(-2 * eps))) / eps
    assert rho_u * nu_u * slope_u == pytest.approx(rho_l * nu_l * slope_l, rel=1e-5)
    # the interface moves at v0 K_U / (K_U + K_L) at every t, K = rho sqrt(nu)
    k_u, k_l = rho_u * np.sqrt(nu_u), rho_l * np.sqrt(nu_l)
    for tt in (1e-4, 1.0, 100.0):
        assert v(np.array(-1e-15), tt) == pytest.approx(0.1 * k_u / (k_u + k_l), rel=1e-12)
    # far field: the initial states, v0 above and rest below
    assert v(np.array([50.0, -50.0])) == pytest.approx([0.1, 0.0], abs=1e-15)


def test_two_layers_equal_viscosity_is_the_symmetric_erfc():
    y = np.linspace(-1.0, 1.0, 41)
    exact = 0.05 * (1.0 + np.sign(y) * np.vectorize(math.erf)(np.abs(y) / (2.0 * np.sqrt(0.1))))
    assert np.abs(two_layer_velocity(y, 1.0, 0.1, 0.1) - exact).max() < 1e-15


def test_two_layer_time_is_eq39():
    assert two_layer_time(0.1, 0.2) == pytest.approx(1.25)
    assert two_layer_time(0.5, 0.1) == pytest.approx(0.5)


def test_kepler_orbit_keeps_energy_and_angular_momentum_and_closes():
    # the two-body orbit of kepler_orbit: energy -GM/(2a) and L_z sqrt(GM a (1 - e^2)) at every
    # time (measured 1.8e-15 and 4.4e-16), back at periapsis after one period (y 2.5e-16)
    from sphgodunov.analytic import kepler_orbit, kepler_period
    a, e = 1.3, 0.6
    t = np.linspace(0.0, kepler_period(a), 97)
    x, y, vx, vy = kepler_orbit(t, a, e)
    energy = 0.5 * (vx ** 2 + vy ** 2) - 1.0 / np.hypot(x, y)
    assert np.abs(energy / (-0.5 / a) - 1.0).max() < 5e-15
    assert np.abs((x * vy - y * vx) / np.sqrt(a * (1 - e * e)) - 1.0).max() < 1e-14
    assert abs(x[-1] - a * (1 - e)) < 1e-15 and abs(y[-1]) < 1e-15
