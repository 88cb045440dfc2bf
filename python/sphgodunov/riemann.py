# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Exact solutions of the Riemann problem of an ideal gas (Toro 2009, ch. 4) and of a liquid
with Tait's law, independent of the C++ solver: the references of the shock-tube examples and
tests."""

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq


def _pressure_function(p, rho, pk, gamma):
    """f_K(p) and the velocity change across the wave of side K (Toro eqs. 4.6-4.7)."""
    c = np.sqrt(gamma * pk / rho)
    if p > pk:
        a = 2.0 / ((gamma + 1.0) * rho)
        b = (gamma - 1.0) / (gamma + 1.0) * pk
        return (p - pk) * np.sqrt(a / (p + b))
    return 2.0 * c / (gamma - 1.0) * ((p / pk) ** ((gamma - 1.0) / (2.0 * gamma)) - 1.0)


def star_state(left, right, gamma):
    """(p*, u*) of left = (rho, u, p), right = (rho, u, p), by root bracketing."""
    rl, ul, pl = left
    rr, ur, pr = right

    def f(p):
        return _pressure_function(p, rl, pl, gamma) + _pressure_function(p, rr, pr, gamma) + ur - ul

    pstar = brentq(f, 1e-14 * max(pl, pr), 1e3 * max(pl, pr), xtol=1e-14, rtol=1e-13)
    ustar = 0.5 * (ul + ur) + 0.5 * (_pressure_function(pstar, rr, pr, gamma)
                                     - _pressure_function(pstar, rl, pl, gamma))
    return pstar, ustar


def sample(xi, left, right, gamma):
    """rho, u, p at the similarity coordinates xi = (x - x0)/t (Toro sec. 4.5)."""
    rl, ul, pl = left
    rr, ur, pr = right
    pstar, ustar = star_state(left, right, gamma)
    g = gamma
    cl, cr = np.sqrt(g * pl / rl), np.sqrt(g * pr / rr)
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    rho, u, p = np.empty_like(xi), np.empty_like(xi), np.empty_like(xi)
    for k, s in enumerate(xi):
        if s <= ustar:   # left of the contact
            if pstar > pl:   # left shock
                speed = ul - cl * np.sqrt((g + 1) / (2 * g) * pstar / pl + (g - 1) / (2 * g))
                if s <= speed:
                    rho[k], u[k], p[k] = rl, ul, pl
                else:
                    rho[k] = rl * (pstar / pl + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * pstar / pl + 1)
                    u[k], p[k] = ustar, pstar
            else:   # left rarefaction
                cstar = cl * (pstar / pl) ** ((g - 1) / (2 * g))
                head, tail = ul - cl, ustar - cstar
                if s <= head:
                    rho[k], u[k], p[k] = rl, ul, pl
                elif s >= tail:
                    rho[k], u[k], p[k] = rl * (pstar / pl) ** (1 / g), ustar, pstar
                else:
                    factor = 2 / (g + 1) + (g - 1) / ((g + 1) * cl) * (ul - s)
                    rho[k] = rl * factor ** (2 / (g - 1))
                    u[k] = 2 / (g + 1) * (cl + (g - 1) / 2 * ul + s)
                    p[k] = pl * factor ** (2 * g / (g - 1))
        else:   # right of the contact
            if pstar > pr:   # right shock
                speed = ur + cr * np.sqrt((g + 1) / (2 * g) * pstar / pr + (g - 1) / (2 * g))
                if s >= speed:
                    rho[k], u[k], p[k] = rr, ur, pr
                else:
                    rho[k] = rr * (pstar / pr + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * pstar / pr + 1)
                    u[k], p[k] = ustar, pstar
            else:   # right rarefaction
                cstar = cr * (pstar / pr) ** ((g - 1) / (2 * g))
                head, tail = ur + cr, ustar + cstar
                if s >= head:
                    rho[k], u[k], p[k] = rr, ur, pr
                elif s <= tail:
                    rho[k], u[k], p[k] = rr * (pstar / pr) ** (1 / g), ustar, pstar
                else:
                    factor = 2 / (g + 1) - (g - 1) / ((g + 1) * cr) * (ur - s)
                    rho[k] = rr * factor ** (2 / (g - 1))
                    u[k] = 2 / (g + 1) * (-cr + (g - 1) / 2 * ur + s)
                    p[k] = pr * factor ** (2 * g / (g - 1))
    return rho, u, p


def tait_pressure(rho, rho0, c0, gamma):
    """Tait's law p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2/gamma."""
    return rho0 * c0 ** 2 / gamma * ((rho / rho0) ** gamma - 1.0)


def tait_star_state(left, right, rho0, c0, gamma):
    """(rho*, p*, u*) of the Riemann problem of a liquid with Tait's law, left and
    right = (rho, u), from the definitions of its two waves: across a shock the Hugoniot of
    mass and momentum, du = sqrt((p* - p)(1/rho - 1/rho*)); across a rarefaction the Riemann
    invariant, du = integral of c/rho drho with c^2 = dp/drho (by quadrature). p* by root
    bracketing; independent of the C++ solver."""
    B = rho0 * c0 ** 2 / gamma

    def density(p):
        return rho0 * ((p + B) / B) ** (1.0 / gamma)

    def sound_speed(rho):
        return c0 * (rho / rho0) ** (0.5 * (gamma - 1.0))

    def velocity_change(p, rho):
        pk = tait_pressure(rho, rho0, c0, gamma)
        rho_star = density(p)
        if p >= pk:
            return np.sqrt((p - pk) * (1.0 / rho - 1.0 / rho_star))
        return -quad(lambda r: sound_speed(r) / r, rho_star, rho, epsabs=1e-14, epsrel=1e-12)[0]

    (rl, ul), (rr, ur) = left, right

    def f(p):
        return velocity_change(p, rl) + velocity_change(p, rr) + ur - ul

    pstar = brentq(f, -B * (1.0 - 1e-12), 100.0 * B, xtol=1e-15 * B, rtol=1e-14)
    ustar = 0.5 * (ul + ur) + 0.5 * (velocity_change(pstar, rr) - velocity_change(pstar, rl))
    return density(pstar), pstar, ustar    # a barotropic law has no contact jump
