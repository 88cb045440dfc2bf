# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Scoring the viscous ring of examples/ring (Sec. 5, Fig. 8) against eqs. (42)-(43):
the surface density profile, its peak, width and the effective viscosity that fits it."""

import numpy as np

from .analytic import ring_radial_velocity, ring_surface_density
from .dumps import read_dump
from .runs import read_run, snapshot_key


def with_polar(snap):
    """The dump columns with the radius r and the radial velocity v_r about the origin added."""
    snap["r"] = np.hypot(snap["x"], snap["y"])
    snap["vr"] = (snap["x"] * snap["vx"] + snap["y"] * snap["vy"]) / snap["r"]
    return snap


def snapshots(folder):
    """{tau: dump columns} of the ring_<tau>.dump snapshots of the last run in folder (its
    run.txt: sphgodunov.runs), with r and v_r added."""
    _, paths = read_run(folder)
    return dict(sorted((snapshot_key(path, "ring_"), with_polar(read_dump(path)))
                       for path in paths))


def radial_profile(r, values, width=0.01, lo=0.3, hi=2.0):
    """The median of values in radial bins of the given width: (bin centres, medians), empty
    bins left out (the azimuthal mean that Fig. 8 draws, robust to the few capped particles)."""
    edges = np.arange(lo, hi + width, width)
    index = np.digitize(r, edges) - 1
    centres, medians = [], []
    for k in range(len(edges) - 1):
        inside = values[index == k]
        if len(inside):
            centres.append(0.5 * (edges[k] + edges[k + 1]))
            medians.append(np.median(inside))
    return np.array(centres), np.array(medians)


def peak_and_width(r, sigma):
    """Radius and height of the peak of a profile (a parabola through the highest bin and its
    neighbours) and its full width at half maximum (linear interpolation)."""
    k = int(np.argmax(sigma))
    k = min(max(k, 1), len(sigma) - 2)
    a, b, c = np.polyfit(r[k - 1:k + 2], sigma[k - 1:k + 2], 2)
    peak_r = -b / (2.0 * a)
    peak = c - b * b / (4.0 * a)
    half = 0.5 * peak
    above = np.nonzero(sigma >= half)[0]
    i, j = above[0], above[-1]
    left = np.interp(half, [sigma[i - 1], sigma[i]], [r[i - 1], r[i]]) if i > 0 else r[i]
    right = np.interp(half, [sigma[j + 1], sigma[j]], [r[j + 1], r[j]]) if j + 1 < len(r) else r[j]
    return peak_r, peak, right - left


def fitted_tau(r, sigma, tau_guess):
    """The tau at which eq. (42) fits the profile best (least squares over the bins with sigma
    above a tenth of its peak): the spreading the run achieved."""
    from scipy.optimize import minimize_scalar
    use = sigma > 0.1 * sigma.max()

    def misfit(tau):
        return np.mean((sigma[use] - ring_surface_density(r[use], tau)) ** 2)

    return float(minimize_scalar(misfit, bounds=(0.3 * tau_guess, 3.0 * tau_guess),
                                 method="bounded").x)


def score(snap, tau, nu, tau0=0.016):
    """Numbers of one snapshot: peak radius, peak Sigma, FWHM (run and eq. 42), the fitted tau
    and the effective viscosity it gives, the rms error of Sigma and v_r in the ring (where
    Sigma > Sigma_peak/10), and the rms azimuthal scatter of Sigma about its radial median."""
    r_bins, sigma_bins = radial_profile(snap["r"], snap["d_rho"])
    peak_r, peak, fwhm = peak_and_width(r_bins, sigma_bins)
    fine = np.linspace(0.3, 2.0, 20001)
    exact = ring_surface_density(fine, tau)
    exact_peak_r, exact_peak, exact_fwhm = peak_and_width(fine, exact)
    tau_fit = fitted_tau(r_bins, sigma_bins, tau)
    ring = ring_surface_density(snap["r"], tau) > 0.1 * exact_peak
    sigma_error = snap["d_rho"][ring] - ring_surface_density(snap["r"][ring], tau)
    vr_error = snap["vr"][ring] - ring_radial_velocity(snap["r"][ring], tau, nu)
    median_at = np.interp(snap["r"][ring], r_bins, sigma_bins)
    return {"peak_r": peak_r, "peak_r_exact": exact_peak_r, "peak": peak, "peak_exact": exact_peak,
            "fwhm": fwhm, "fwhm_exact": exact_fwhm, "tau_fit": tau_fit,
            "nu_fit": nu * (tau_fit - tau0) / (tau - tau0) if tau > tau0 else nu,
            "sigma_rms": float(np.sqrt(np.mean(sigma_error ** 2)) / exact_peak),
            "vr_rms": float(np.sqrt(np.mean(vr_error ** 2))),
            "scatter": float(np.sqrt(np.mean((snap["d_rho"][ring] - median_at) ** 2)) / exact_peak)}


def column_density(r, m, radii, width):
    """The surface density of a vertically resolved disc at the given radii: the particles'
    masses m (one value or one per particle) smoothed in R by a Gaussian of the given width,
    Sigma(R) = sum_i m_i K(R - R_i) / (2 pi R). Rings sampled by whole annuli need it: a bin narrower than the annuli' spacing
    alternates between full and empty."""
    r = np.asarray(r)
    radii = np.asarray(radii)
    kernel = np.exp(-0.5 * ((radii[:, None] - r[None, :]) / width) ** 2)
    masses = np.broadcast_to(np.asarray(m, dtype=float), r.shape)
    return kernel @ masses / (np.sqrt(2.0 * np.pi) * width * 2.0 * np.pi * radii)


def smoothed_surface_density(radii, r, sigma, width):
    """A surface density Sigma(r) given on an even grid r, smoothed in R as column_density
    smooths the particles (the mass of each annulus, 2 pi r Sigma dr, spread by the same
    Gaussian): the reference a vertically resolved disc's Sigma is measured against."""
    r = np.asarray(r)
    mass = 2.0 * np.pi * r * np.asarray(sigma) * (r[1] - r[0])
    return column_density(r, mass, radii, width)


def smoothed_ring_density(radii, tau, width, r0=1.0):
    """Eq. (42) smoothed in R as column_density smooths the particles: the reference that
    the 3D ring's Sigma is measured against."""
    fine = np.linspace(1e-3, 3.0, 6001)
    return smoothed_surface_density(radii, fine, ring_surface_density(fine, tau, r0=r0), width)


def column_score(snap, m, tau, nu, tau0=0.016, width=0.02):
    """The numbers of score for a 3D snapshot, from the column density (column_density and
    the equally smoothed eq. 42): peak radius and height, FWHM, the fitted tau and viscosity,
    and the rms Sigma error where Sigma > Sigma_peak/10."""
    from scipy.optimize import minimize_scalar
    radii = np.linspace(0.4, 1.8, 281)
    sigma = column_density(snap["r"], m, radii, width)
    exact = smoothed_ring_density(radii, tau, width)
    peak_r, peak, fwhm = peak_and_width(radii, sigma)
    exact_peak_r, exact_peak, exact_fwhm = peak_and_width(radii, exact)
    use = sigma > 0.1 * sigma.max()
    tau_fit = minimize_scalar(
        lambda t: np.sum((smoothed_ring_density(radii[use], t, width) - sigma[use]) ** 2),
        bounds=(0.5 * tau0, 4.0 * tau), method="bounded").x
    ring = exact > 0.1 * exact_peak
    return {"peak_r": peak_r, "peak_r_exact": exact_peak_r, "peak": peak,
            "peak_exact": exact_peak, "fwhm": fwhm, "fwhm_exact": exact_fwhm,
            "tau_fit": tau_fit,
            "nu_fit": nu * (tau_fit - tau0) / (tau - tau0) if tau > tau0 else nu,
            "sigma_rms": float(np.sqrt(np.mean((sigma - exact)[ring] ** 2)) / exact_peak)}


def scale_heights(snap, cs, bands=((0.8, 0.9), (0.9, 1.1), (1.1, 1.2)), gm=1.0):
    """sqrt(<z^2>) of the particles in radial bands over that of the isothermal column in
    vertical balance (sphgodunov.disc.isothermal_column at the particles' radii): 1 where the
    disc keeps the vertical structure of c_s/Omega."""
    from .disc import isothermal_column
    ratios = []
    for lo, hi in bands:
        inside = (snap["r"] > lo) & (snap["r"] < hi)
        reference = []
        for radius in np.linspace(lo, hi, 9):
            z, f = isothermal_column(radius, cs, gm)
            reference.append(np.trapezoid(z * z * f, z) / np.trapezoid(f, z))
        expected = np.interp(snap["r"][inside], np.linspace(lo, hi, 9), reference)
        ratios.append(float(np.sqrt(np.mean(snap["z"][inside] ** 2) / np.mean(expected))))
    return ratios


def median_torque(snaps, mass, clock_nu, tau0=0.016, gm=1.0):
    """The torque across the ring's Lagrangian median: the particles that start inside the
    median radius (of the first snapshot) lose angular momentum L_inner(t) only through the
    torque G that the outer half exerts on them (radial forces, the breathing of a cold ring
    among them, change no angular momentum), so G = -dL_inner/dt, a least-squares slope over the
    snapshots; those of them that the accretion radius swallows by the last snapshot are left
    out of L_inner at every time. Its effective viscosity is
    nu_eff = G / (3 pi Sigma sqrt(GM r)) (G = -2 pi r^3 nu Sigma dOmega/dr for Keplerian Omega),
    with Sigma the mean over the snapshots of the median d_rho within 0.01 of the median radius.
    snaps: {tau: dump with id, x, y, vx, vy, d_rho} in
    the clock of examples/ring, t = (tau - tau0) / (12 clock_nu). Returns a dict of t, L_inner,
    torque, r_median, sigma, nu_eff and lost (how many were left out)."""
    taus = sorted(snaps)
    first = snaps[taus[0]]
    r0 = np.hypot(first["x"], first["y"])
    r_median = float(np.median(r0))
    started_inside = first["id"][r0 < r_median].astype(int)
    # those the accretion radius swallows took angular momentum with them: follow the others
    inner = np.intersect1d(started_inside, snaps[taus[-1]]["id"].astype(int))
    t, l_inner, sigma = [], [], []
    for tau in taus:
        snap = snaps[tau]
        keep = np.isin(snap["id"].astype(int), inner)
        l_inner.append(mass * np.sum(snap["x"][keep] * snap["vy"][keep]
                                     - snap["y"][keep] * snap["vx"][keep]))
        t.append((tau - tau0) / (12.0 * clock_nu))
        near = np.abs(np.hypot(snap["x"], snap["y"]) - r_median) < 0.01
        sigma.append(float(np.median(snap["d_rho"][near])))
    t, l_inner = np.array(t), np.array(l_inner)
    torque = -float(np.polyfit(t, l_inner, 1)[0])
    mean_sigma = float(np.mean(sigma))
    return {"t": t, "L_inner": l_inner, "torque": torque, "r_median": r_median,
            "sigma": mean_sigma, "lost": len(started_inside) - len(inner),
            "nu_eff": torque / (3.0 * np.pi * mean_sigma * np.sqrt(gm * r_median))}
