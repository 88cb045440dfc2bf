# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Scoring the steady alpha disc of examples/alpha_disc against the steady thin disc
(docs/disc.md): its surface density, the mass flux through every radius and the rate at which
the accretion radius swallows mass, each against Mdot."""

import os

import numpy as np

from .analytic import alpha_viscosity, steady_disc_surface_density
from .dumps import read_dump
from .ring import column_density, radial_profile, smoothed_surface_density, with_polar
from .runs import read_run, snapshot_key


def snapshots(folder):
    """{time: dump columns} of the disc_<time>.dump snapshots of the last run in folder (its
    run.txt: sphgodunov.runs), with r and v_r added."""
    _, paths = read_run(folder)
    return dict(sorted((snapshot_key(path, "disc_"), with_polar(read_dump(path)))
                       for path in paths))


def accretion_record(folder):
    """Time, mass accreted and particles accreted, from the accreted.txt of fix print."""
    return np.loadtxt(os.path.join(folder, "accreted.txt"), ndmin=2).T


def accretion_rate(time, mass, since):
    """The least-squares slope of the accreted mass over time >= since."""
    use = time >= since
    return float(np.polyfit(time[use], mass[use], 1)[0])


def mass_flux(snap, width=0.05, lo=0.3, hi=1.5):
    """The inward mass flux through each annulus, -sum(m v_r)/width (the flux of a thin annulus
    is its mass times its mean v_r over its width): (bin centres, fluxes)."""
    edges = np.arange(lo, hi + 0.5 * width, width)
    index = np.digitize(snap["r"], edges) - 1
    centres = 0.5 * (edges[1:] + edges[:-1])
    flux = np.array([-np.sum((snap["mass"] * snap["vr"])[index == k]) / width
                     for k in range(len(centres))])
    return centres, flux


BIN_WIDTH = 0.02      # 2D: the radial bins of the azimuthal median of d_rho
COLUMN_WIDTH = 0.04   # 3D: the Gaussian in R; the tori of 2e4 particles lie up to 0.07 apart, and
                      # the initial disc's Sigma is within 1.1e-4 rms of the steady disc's with it
                      # (2.0e-3 at 0.03, 5.0e-2 at 0.02)


def surface_density(snap, dimension, lo, hi):
    """Sigma(r) of one snapshot in lo < r < hi: in 2D the azimuthal median of d_rho in radial
    bins of BIN_WIDTH; in 3D the particles' masses smoothed in R by a Gaussian of COLUMN_WIDTH
    (sphgodunov.ring.column_density). (radii, Sigma)."""
    if dimension == 2:
        return radial_profile(snap["r"], snap["d_rho"], width=BIN_WIDTH, lo=lo, hi=hi)
    radii = np.arange(lo + 0.5 * BIN_WIDTH, hi, BIN_WIDTH)
    return radii, column_density(snap["r"], snap["mass"], radii, COLUMN_WIDTH)


def reference_density(radii, r, sigma, dimension):
    """A reference Sigma given on an even grid r, at radii as surface_density measures the
    particles: interpolated in 2D, smoothed alike in 3D."""
    if dimension == 2:
        return np.interp(radii, r, sigma)
    return smoothed_surface_density(radii, r, sigma, COLUMN_WIDTH)


def score(snap, mdot, alpha, cs, r_in, lo=0.4, hi=1.2, gm=1.0, dimension=2):
    """Numbers of one snapshot in lo < r < hi: the rms relative error of Sigma (surface_density)
    against the steady disc, and the mean and rms scatter of the mass flux against Mdot."""
    r, sigma = surface_density(snap, dimension, lo, hi)
    fine = np.linspace(r_in, 3.0, 5601)[1:]
    steady = steady_disc_surface_density(fine, mdot, alpha_viscosity(fine, alpha, cs, gm), r_in)
    exact = reference_density(r, fine, steady, dimension)
    centres, flux = mass_flux(snap, lo=lo, hi=hi)
    return {"sigma_rms": float(np.sqrt(np.mean((sigma / exact - 1.0) ** 2))),
            "sigma_mean": float(np.mean(sigma / exact - 1.0)),
            "flux_mean": float(np.mean(flux) / mdot),
            "flux_scatter": float(np.std(flux) / mdot)}
