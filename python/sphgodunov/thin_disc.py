# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The thin-disc equation as the reference of examples/alpha_disc (docs/disc.md): the surface
density of a Keplerian disc whose viscosity nu(r) moves angular momentum outward,

    dSigma/dt = (3/r) d/dr [ r^1/2 d/dr (nu Sigma r^1/2) ],

whose inward mass flux through radius r is Mdot(r) = 6 pi r^1/2 d/dr (nu Sigma r^1/2), with a
torque-free inner edge (nu Sigma = 0 at r_in, where the mass leaves) and an empty outer edge.
Finite volumes on a uniform grid, explicit steps of courant dr^2/(3 nu_max) (3 nu: the
diffusivity of Sigma).

usage: python -m sphgodunov.thin_disc [--alpha 0.1] [--cs 0.1] [--times 3 6 9 12]
"""

import argparse

import numpy as np

from .analytic import alpha_viscosity


def evolve(sigma0, nu, r_in, r_out, times, cells=1000, courant=0.2):
    """{t: (r, Sigma, (r_edges, Mdot at the edges), mass through r_in)} at each of times
    (ascending) from sigma0(r); nu(r) a function of radius."""
    edges = np.linspace(r_in, r_out, cells + 1)
    r = 0.5 * (edges[1:] + edges[:-1])
    dr = edges[1] - edges[0]
    area = np.pi * (edges[1:] ** 2 - edges[:-1] ** 2)    # the annuli, 2 pi r dr exactly
    sigma = np.asarray(sigma0(r), dtype=float)
    nu_r = np.asarray(nu(r), dtype=float)
    dt_max = courant * dr * dr / (3.0 * nu_r.max())    # the diffusivity of Sigma is 3 nu
    accreted, t, result = 0.0, 0.0, {}

    def inflow(sigma):
        # g = nu Sigma r^1/2 at the centres, 0 at the torque-free inner edge and beyond the
        # outer one; Mdot at the edges from its differences
        g = np.concatenate([[0.0], nu_r * sigma * np.sqrt(r), [0.0]])
        nodes = np.concatenate([[r_in], r, [r_out]])
        return 6.0 * np.pi * np.sqrt(edges) * np.diff(g) / np.diff(nodes)

    for t_out in times:
        while t < t_out - 1e-12:
            dt = min(dt_max, t_out - t)
            flux = inflow(sigma)
            # an annulus gains what enters through its outer edge, loses what leaves inward
            sigma = sigma + dt * (flux[1:] - flux[:-1]) / area
            accreted += dt * flux[0]
            t += dt
        result[t_out] = (r, sigma.copy(), (edges, inflow(sigma)), accreted)
    return result


def azimuthal_acceleration(r, sigma, nu, gm=1.0, dr=1e-5):
    """The azimuthal acceleration that the viscous torque G = 2 pi r^3 nu Sigma dOmega/dr gives
    a Keplerian disc, a_phi = (dG/dr) / (2 pi r^2 Sigma); sigma(r), nu(r) functions. In the
    steady disc it is v_r Omega/2 (the inflow that carries the angular momentum lost)."""
    r = np.asarray(r, dtype=float)
    torque = lambda x: x ** 3 * nu(x) * sigma(x) * (-1.5 * np.sqrt(gm) * x ** -2.5)
    return (torque(r + dr) - torque(r - dr)) / (2.0 * dr) / (r * r * sigma(r))


def alpha_disc_reference(times, alpha=0.1, cs=0.1, mdot=None, r_in=0.2, r_taper=2.0, r_out=4.0,
                         cells=1000, gm=1.0):
    """The thin-disc evolution of the initial state of sphgodunov.disc.alpha_disc (the steady
    disc with its outer taper): {t: (r, Sigma, (r_edges, Mdot), accreted)}."""
    from .analytic import tapered_steady_disc_surface_density
    nu = lambda r: alpha_viscosity(r, alpha, cs, gm)
    sigma0 = lambda r: tapered_steady_disc_surface_density(r, mdot, alpha, cs, r_in, r_taper, gm)
    return evolve(sigma0, nu, r_in, r_out, [0.0] + list(times) if times[0] > 0 else times,
                  cells=cells)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--alpha", type=float, default=0.1)
    parser.add_argument("--cs", type=float, default=0.1)
    parser.add_argument("--times", type=float, nargs="+", default=[3.0, 6.0, 9.0, 12.0])
    args = parser.parse_args(argv)
    from .disc import alpha_disc
    mdot = alpha_disc(1000, args.alpha, args.cs)["mdot"]
    for t, (r, sigma, (edges, flux), accreted) in alpha_disc_reference(
            args.times, args.alpha, args.cs, mdot).items():
        bands = [np.mean(flux[(edges >= lo) & (edges < hi)]) / mdot
                 for lo, hi in ((0.3, 0.5), (0.5, 0.7), (0.7, 0.9), (0.9, 1.2))]
        print(f"t {t:5.2f}  accreted/(Mdot t) {accreted / (mdot * t) if t else 0:.3f}  flux/Mdot "
              + " ".join(f"{b:.3f}" for b in bands))


if __name__ == "__main__":
    main()
