# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The viscous ring by the full axisymmetric equations, as an independent reference for
examples/ring (docs/disc.md): eq. (42) is the thin-ring limit, which neglects radial inertia;
this solves the isothermal 2D Navier-Stokes equations of an axisymmetric ring on Lagrangian
annuli, with the stress of eq. (10) (trace factor 2/3, as the double sum by default).

usage: python -m sphgodunov.axisymmetric [--nu 3e-3] [--cells 400] [--tau 0.054 0.11]
"""

import argparse

import numpy as np

from .analytic import ring_radial_velocity, ring_surface_density
from .ring import fitted_tau, peak_and_width


def spread_ring(nu, taus, cells=400, cs=0.01, gm=1.0, tau0=0.016, r_range=(0.55, 1.55),
                trace=2.0 / 3.0, radial_viscosity=True, courant=0.2, annuli=False):
    """{tau: (r, Sigma)} at each tau of taus (ascending), from eqs. (42)-(43) at tau0; with
    annuli, {tau: (r, Sigma, m, j)}, each annulus' mass and specific angular momentum too.

    Annuli k between nodes r_k and r_k+1 carry a fixed mass m_k and a specific angular
    momentum j_k; nodes carry v_r. Per step (explicit, dt = courant dr^2/nu):
      dJ_k/dt = G_k+1 - G_k,  G = 2 pi r^3 eta dOmega/dr at the nodes (the viscous torque),
      dv/dt = j^2/r^3 - GM/r^2 - (1/Sigma) dp/dr + F_r/Sigma at the nodes, p = cs^2 Sigma,
      F_r = (1/r) d(r sigma_rr)/dr - sigma_phiphi/r with sigma_rr = eta (2 dv/dr - f div v),
      sigma_phiphi = eta (2 v/r - f div v), div v = (1/r) d(r v)/dr (radial_viscosity),
      dr/dt = v.
    Rotation starts Keplerian with the pressure correction, v_r from eq. (43)."""
    sigma0 = lambda x: ring_surface_density(x, tau0)
    r = np.linspace(r_range[0], r_range[1], cells + 1)
    fine = np.linspace(0.3, 2.0, 200001)
    dm = 2.0 * np.pi * fine * sigma0(fine)
    enclosed = np.concatenate([[0.0], np.cumsum(0.5 * (dm[1:] + dm[:-1]) * np.diff(fine))])
    m = np.maximum(np.diff(np.interp(r, fine, enclosed)), 1e-14)    # empty tails: a floor
    v = ring_radial_velocity(r, tau0, nu)
    rc = 0.5 * (r[1:] + r[:-1])
    slope = (np.log(sigma0(rc * (1 + 1e-5))) - np.log(sigma0(rc * (1 - 1e-5)))) / 2e-5
    j = rc * np.sqrt(gm / rc + cs * cs * slope)
    dt = courant * np.diff(r).min() ** 2 / nu
    t, result = 0.0, {}
    for tau in taus:
        t_end = (tau - tau0) / (12.0 * nu)
        while t < t_end - 1e-14:
            step = min(dt, t_end - t)
            rc = 0.5 * (r[1:] + r[:-1])
            sigma = m / (np.pi * (r[1:] ** 2 - r[:-1] ** 2))
            eta = nu * sigma
            inner = r[1:-1]
            torque = np.zeros(cells + 1)
            torque[1:-1] = (2.0 * np.pi * inner ** 3 * 0.5 * (eta[1:] + eta[:-1])
                            * np.diff(j / rc ** 2) / np.diff(rc))
            node_mass = 0.5 * (m[1:] + m[:-1])
            accel = np.empty(cells + 1)
            accel[1:-1] = (0.25 * (j[1:] + j[:-1]) ** 2 / inner ** 3 - gm / inner ** 2
                           - 2.0 * np.pi * inner * cs * cs * np.diff(sigma) / node_mass)
            if radial_viscosity:
                dvdr = np.diff(v) / np.diff(r)
                v_centre = 0.5 * (v[1:] + v[:-1])
                div = dvdr + v_centre / rc
                s_rr = eta * (2.0 * dvdr - trace * div)
                s_pp = eta * (2.0 * v_centre / rc - trace * div)
                # the force on a node's control volume, from centre k-1 to centre k
                accel[1:-1] += 2.0 * np.pi * (np.diff(rc * s_rr) - 0.5 * (s_pp[1:] + s_pp[:-1])
                                              * np.diff(rc)) / node_mass
            accel[0] = j[0] ** 2 / r[0] ** 3 - gm / r[0] ** 2        # the ends: free
            accel[-1] = j[-1] ** 2 / r[-1] ** 3 - gm / r[-1] ** 2
            v = v + step * accel
            r = r + step * v
            j = j + step * np.diff(torque) / m
            t += step
        result[tau] = (0.5 * (r[1:] + r[:-1]), m / (np.pi * (r[1:] ** 2 - r[:-1] ** 2)))
        if annuli:
            result[tau] += (m, j.copy())
    return result


def inner_angular_momentum(m, j, fraction):
    """The angular momentum of the innermost annuli that hold the given fraction of the mass
    (the last one in part)."""
    enclosed = np.cumsum(m)
    target = fraction * enclosed[-1]
    k = int(np.searchsorted(enclosed, target))
    below = enclosed[k - 1] if k else 0.0
    return float(np.sum(m[:k] * j[:k]) + (target - below) * j[k])


def numbers(r, sigma, tau, nu, tau0=0.016):
    """Peak radius, peak Sigma, FWHM and the fitted nu of a profile, as sphgodunov.ring.score."""
    peak_r, peak, fwhm = peak_and_width(r, sigma)
    return {"peak_r": peak_r, "peak": peak, "fwhm": fwhm,
            "nu_fit": nu * (fitted_tau(r, sigma, tau) - tau0) / (tau - tau0)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nu", type=float, default=3e-3)
    parser.add_argument("--cells", type=int, default=400)
    parser.add_argument("--tau", type=float, nargs="+", default=[0.054, 0.11])
    parser.add_argument("--thin", action="store_true", help="leave out the radial viscous force")
    args = parser.parse_args(argv)
    fine = np.linspace(0.3, 2.0, 20001)
    for tau, (r, sigma) in spread_ring(args.nu, args.tau, args.cells,
                                       radial_viscosity=not args.thin).items():
        run, exact = numbers(r, sigma, tau, args.nu), peak_and_width(fine, ring_surface_density(fine, tau))
        print(f"tau {tau}: peak r {run['peak_r']:.4f} ({exact[0]:.4f})  peak {run['peak']:.4f} "
              f"({exact[1]:.4f})  FWHM {run['fwhm']:.4f} ({exact[2]:.4f})  nu fit {run['nu_fit']:.4e}")


if __name__ == "__main__":
    main()
