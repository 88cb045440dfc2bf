# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Analytic solutions the examples and tests compare with (Cha & Wood; docs/theory.md section 1)."""

import numpy as np
from scipy.special import erf, erfc


def couette_velocity(y, t, nu, v0=0.1, L=1.0, nterms=200):
    """Plane Couette start-up, eq. (26) as corrected in docs/theory.md section 1:
    v_x = v0 y/L + sum_n (-1)^n (2 v0/(n pi)) exp(-(n pi/L)^2 nu t) sin(n pi y/L).
    Outside 0 <= y <= L it is the extrapolation the boundary blocks follow."""
    y = np.asarray(y, dtype=float)
    n = np.arange(1, nterms + 1)[:, None]
    series = ((-1.0) ** n * 2.0 * v0 / (n * np.pi) * np.exp(-((n * np.pi / L) ** 2) * nu * t)
              * np.sin(n * np.pi * y[None, :].reshape(1, -1) / L))
    return (v0 * y.reshape(-1) / L + series.sum(axis=0)).reshape(y.shape)


def poiseuille_velocity(y, t, nu, vmax=0.1, L=1.0, nterms=201):
    """Poiseuille flow between plates at rest at y = 0 and L, driven from rest at t = 0 by the
    body force F = 8 nu vmax/L^2 (Morris, Fox & Zhu 1997, eq. 21, with y from the lower plate):
    v_x = F y (L - y)/(2 nu) - sum_{m odd} 4 F L^2/(nu pi^3 m^3) sin(m pi y/L)
    exp(-(m pi/L)^2 nu t), the steady parabola less its sine series decaying (docs/validation.md).
    The terms fall as 1/m^3: 201 terms leave 3.9e-8 vmax at t = 0 (at 0.05 < y < 0.95) and far less after it."""
    y = np.asarray(y, dtype=float)
    F = 8.0 * nu * vmax / L ** 2
    m = np.arange(1, nterms + 1, 2)[:, None]
    series = (4.0 * F * L ** 2 / (nu * np.pi ** 3 * m ** 3) * np.exp(-((m * np.pi / L) ** 2) * nu * t)
              * np.sin(m * np.pi * y.reshape(1, -1) / L))
    steady = F * y.reshape(-1) * (L - y.reshape(-1)) / (2.0 * nu)
    return (steady - series.sum(axis=0)).reshape(y.shape)


def counter_moving_velocity(y, t, nu, v0=0.1, L=1.0, nterms=200):
    """Counter-moving plates (Sec. 4.3), eq. (33): bottom plate at -v0, top at +v0, fluid at rest
    at t = 0: v_x = v0 (2y/L - 1) + sum_n (1 + (-1)^n) (2 v0/(n pi)) exp(-(n pi/L)^2 nu t)
    sin(n pi y/L); only even n contribute."""
    y = np.asarray(y, dtype=float)
    n = np.arange(2, nterms + 1, 2)[:, None]
    series = (4.0 * v0 / (n * np.pi) * np.exp(-((n * np.pi / L) ** 2) * nu * t)
              * np.sin(n * np.pi * y.reshape(1, -1) / L))
    return (v0 * (2.0 * y.reshape(-1) / L - 1.0) + series.sum(axis=0)).reshape(y.shape)


def counter_moving_startup(y, t0, nu, v0=0.1, L=1.0):
    """The start-up profile of eq. (33) at a small t0: eq. (29) at each plate,
    v_x = v0 [erfc((L - y)/(2 sqrt(nu t0))) - erfc(y/(2 sqrt(nu t0)))]."""
    y = np.asarray(y, dtype=float)
    width = 2.0 * np.sqrt(nu * t0)
    return v0 * (erfc((L - y) / width) - erfc(y / width))


def layer_factor(rho, nu):
    """K = sqrt(rho eta_nu) = rho sqrt(nu) of eqs. (37)-(38), eta_nu = rho nu."""
    return rho * np.sqrt(nu)


def two_layer_velocity(y, t, nu_upper, nu_lower, v0=0.1, rho_upper=1.0, rho_lower=1.0):
    """Two layers in an infinite medium (Secs. 4.4-4.5), eqs. (37)-(38): the upper layer y > 0
    starts at v0, the lower at rest; at t > 0
    upper: v_x = v0 K_U/(K_U + K_L) [1 + (K_L/K_U) erf(y/(2 sqrt(nu_U t)))],
    lower: v_x = v0 K_U/(K_U + K_L) erfc(|y|/(2 sqrt(nu_L t))),
    K = sqrt(rho eta_nu). The interface moves at v0 K_U/(K_U + K_L) for all t > 0."""
    y = np.asarray(y, dtype=float)
    k_upper, k_lower = layer_factor(rho_upper, nu_upper), layer_factor(rho_lower, nu_lower)
    interface = v0 * k_upper / (k_upper + k_lower)
    upper = interface * (1.0 + k_lower / k_upper * erf(y / (2.0 * np.sqrt(nu_upper * t))))
    lower = interface * erfc(np.abs(y) / (2.0 * np.sqrt(nu_lower * t)))
    return np.where(y > 0.0, upper, lower)


def two_layer_time(nu_upper, nu_lower, half_width=0.5):
    """t_nu = 0.5^2 / max(nu_U, nu_L), eq. (39)."""
    return half_width * half_width / max(nu_upper, nu_lower)


def couette_startup(y, t0, nu, v0=0.1, L=1.0):
    """Start-up profile eq. (29): v_x = v0 erfc((L - y) / (2 sqrt(nu t0)))."""
    return v0 * erfc((L - np.asarray(y, dtype=float)) / (2.0 * np.sqrt(nu * t0)))


def viscous_time(nu, L=1.0):
    """t_nu = L^2 / nu, eq. (28)."""
    return L * L / nu


def kepler_orbit(t, a, e, gm=1.0):
    """The two-body orbit of a test particle about a fixed mass GM that starts at periapsis on
    the +x axis moving in +y: semi-major axis a, eccentricity e < 1. Kepler's equation
    E - e sin E = n t (n = sqrt(GM/a^3)) by Newton's method; returns (x, y, vx, vy)."""
    t = np.asarray(t, dtype=float)
    mean_motion = np.sqrt(gm / a ** 3)
    mean_anomaly = mean_motion * t
    anomaly = mean_anomaly + e * np.sin(mean_anomaly)
    for _ in range(50):
        anomaly = anomaly - ((anomaly - e * np.sin(anomaly) - mean_anomaly)
                             / (1.0 - e * np.cos(anomaly)))
    cos_e, sin_e = np.cos(anomaly), np.sin(anomaly)
    root = np.sqrt(1.0 - e * e)
    rate = a * mean_motion / (1.0 - e * cos_e)
    return a * (cos_e - e), a * root * sin_e, -rate * sin_e, rate * root * cos_e


def kepler_period(a, gm=1.0):
    """2 pi sqrt(a^3/GM)."""
    return 2.0 * np.pi * np.sqrt(a ** 3 / gm)


def ring_surface_density(x, tau, mass=1.0, r0=1.0):
    """The spreading viscous ring of Lynden-Bell & Pringle (1974), eq. (42):
    Sigma = m/(pi r0^2) tau^-1 x^(-1/4) exp(-(1 + x^2)/tau) I_{1/4}(2x/tau), x = r/r0,
    tau = 12 nu t/r0^2 (eq. 40); written with the scaled Bessel function
    ive(k, z) = exp(-z) I_k(z), so that it holds for any z."""
    from scipy.special import ive
    x = np.asarray(x, dtype=float)
    z = 2.0 * x / tau
    return mass / (np.pi * r0 ** 2) * np.exp(-((1.0 - x) ** 2) / tau) * ive(0.25, z) / (
        tau * x ** 0.25)


def ring_radial_velocity(x, tau, nu, r0=1.0):
    """Eq. (43): v_r = 6 nu/(tau r0) [x - I_{-3/4}(z)/I_{1/4}(z)], z = 2x/tau."""
    from scipy.special import ive
    x = np.asarray(x, dtype=float)
    z = 2.0 * x / tau
    return 6.0 * nu / (tau * r0) * (x - ive(-0.75, z) / ive(0.25, z))


def ring_time(tau, nu, r0=1.0):
    """The time t of the dimensionless tau = 12 nu t/r0^2 (eq. 40)."""
    return tau * r0 ** 2 / (12.0 * nu)


def alpha_viscosity(r, alpha, cs, gm=1.0):
    """The Shakura-Sunyaev viscosity nu = alpha c_s H of an isothermal disc, H = c_s/Omega,
    Omega = sqrt(GM/r^3): nu = alpha c_s^2 r^(3/2)/sqrt(GM)."""
    return alpha * cs * cs * np.asarray(r, dtype=float) ** 1.5 / np.sqrt(gm)


def steady_disc_surface_density(r, mdot, nu, r_in):
    """The steady thin disc about a point mass with a torque-free inner edge at r_in
    (docs/disc.md): angular momentum flows outward at the constant rate Mdot sqrt(GM r_in),
    mdot r^2 Omega + 2 pi r^3 nu Sigma dOmega/dr = mdot sqrt(GM r_in), so with Keplerian Omega
    nu Sigma = mdot/(3 pi) (1 - sqrt(r_in/r)). nu: the viscosity at r (an array or a number)."""
    r = np.asarray(r, dtype=float)
    return mdot / (3.0 * np.pi * nu) * (1.0 - np.sqrt(r_in / r))


def tapered_steady_disc_surface_density(r, mdot, alpha, cs, r_in, r_taper, gm=1.0):
    """The steady alpha disc times exp(-(r/r_taper)^6), the initial state of
    sphgodunov.disc.alpha_disc: a smooth outer edge in rotational equilibrium."""
    r = np.asarray(r, dtype=float)
    nu = alpha_viscosity(r, alpha, cs, gm)
    return steady_disc_surface_density(np.maximum(r, r_in), mdot, nu, r_in) * np.exp(
        -(r / r_taper) ** 6)


def steady_disc_radial_velocity(r, nu, r_in):
    """The inflow of the steady disc, v_r = -mdot/(2 pi r Sigma) = -(3 nu/(2 r))/(1 -
    sqrt(r_in/r)): the same mass flux mdot through every radius."""
    r = np.asarray(r, dtype=float)
    return -1.5 * nu / r / (1.0 - np.sqrt(r_in / r))
