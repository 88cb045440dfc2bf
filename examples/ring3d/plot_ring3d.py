# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw the 3D viscous ring of in.ring3d: the vertically integrated Sigma(R) of the particles
(their mass smoothed in R by a Gaussian of width 0.02) at each snapshot with eq. (42) smoothed
alike and the full axisymmetric equations, the scale height sqrt(<z^2>) in radial bins over
the isothermal column's (H = c_s/Omega), and the particles of a thin wedge in the (R, z)
plane; print the numbers of docs/disc.md (peak radius and height, FWHM, fitted viscosity, rms
Sigma error, scale height in three bands).

usage: python plot_ring3d.py [--out out] [--png ring3d.png]
"""

import argparse

import numpy as np

from sphgodunov.axisymmetric import spread_ring
from sphgodunov.disc import isothermal_column
from sphgodunov.plots import plt, save
from sphgodunov.ring import (column_density, column_score, scale_heights, smoothed_ring_density,
                             snapshots)
from sphgodunov.runs import read_run

WIDTH = 0.02    # the Gaussian smoothing of Sigma(R) in R


def column_height(radius, cs):
    """sqrt(<z^2>) of the isothermal column at radius R"""
    z, f = isothermal_column(radius, cs)
    return np.sqrt(np.trapezoid(z * z * f, z) / np.trapezoid(f, z))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the ring_<tau>.dump snapshots")
    parser.add_argument("--png", default="ring3d.png")
    args = parser.parse_args()
    data = snapshots(args.out)
    if not data:
        raise SystemExit(f"{args.out}/run.txt names no snapshot: the run of in.ring3d stopped "
                         "early")
    run = read_run(args.out)[0]
    nu, cs = float(run["nu"]), float(run["cs"])
    later = [tau for tau in data if tau > min(data)]
    full = spread_ring(nu, later, cs=cs) if later else {}
    fig, (left, middle, right) = plt.subplots(1, 3, figsize=(14, 4.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    radii = np.linspace(0.4, 1.8, 281)
    print("tau    N      peak r (eq. 42)   peak Sigma (eq. 42)  FWHM (eq. 42)   nu fit     "
          "Sigma rms  H/H_col in 0.8-0.9, 0.9-1.1, 1.1-1.2")
    for k, (tau, snap) in enumerate(data.items()):
        colour = colours[k % len(colours)]
        numbers = column_score(snap, snap["mass"], tau, nu, width=WIDTH)
        heights = scale_heights(snap, cs)
        print(f"{tau:5.3f}  {len(snap['r']):6d} {numbers['peak_r']:.4f} "
              f"({numbers['peak_r_exact']:.4f})   {numbers['peak']:.4f} "
              f"({numbers['peak_exact']:.4f})      {numbers['fwhm']:.4f} "
              f"({numbers['fwhm_exact']:.4f})  {numbers['nu_fit']:.3e}  "
              f"{numbers['sigma_rms']:.2e}   " + ", ".join(f"{h:.3f}" for h in heights))
        left.plot(radii, column_density(snap["r"], snap["mass"], radii, WIDTH), "-",
                  color=colour, lw=1.2, label=rf"particles, $\tau$ = {tau:g}")
        left.plot(radii, smoothed_ring_density(radii, tau, WIDTH), "--", color=colour, lw=0.9)
        if tau in full:
            r_full, sigma_full = full[tau]
            inside = (r_full > 0.4) & (r_full < 1.8)    # the tails' annuli may drift far out
            left.plot(r_full[inside], sigma_full[inside], ":", color=colour, lw=0.9)
        edges = np.linspace(0.6, 1.5, 37)
        index = np.digitize(snap["r"], edges) - 1
        centres, ratio = [], []
        for b in range(len(edges) - 1):
            inside = index == b
            if inside.sum() >= 50:
                centre = snap["r"][inside].mean()
                centres.append(centre)
                ratio.append(np.sqrt(np.mean(snap["z"][inside] ** 2)) / column_height(centre, cs))
        middle.plot(centres, ratio, "o-", color=colour, ms=3, lw=1.0, label=rf"$\tau$ = {tau:g}")
    middle.axhline(1.0, color="k", lw=0.8)
    middle.axhspan(0.95, 1.05, color="0.9")
    last = data[max(data)]
    wedge = np.abs(np.arctan2(last["y"], last["x"])) < 0.02
    right.scatter(last["r"][wedge], last["z"][wedge], c=last["d_rho"][wedge], s=2)
    r_line = np.linspace(0.6, 1.5, 100)
    for n_heights in (1, 2, 3):
        right.plot(r_line, n_heights * cs * r_line ** 1.5, "k-", lw=0.6)
        right.plot(r_line, -n_heights * cs * r_line ** 1.5, "k-", lw=0.6)
    left.set_xlim(0.4, 1.8)
    left.set_xlabel(r"$R/r_0$"), left.set_ylabel(r"$\Sigma$")
    left.set_title(rf"3D viscous ring, $\nu$ = {nu:g}, $c_s$ = {cs:g}: particles (solid), "
                   "eq. (42) (dashed), axisymmetric eqs. (dotted)", fontsize=7)
    left.legend(fontsize=7)
    middle.set_xlabel(r"$R/r_0$"), middle.set_ylabel(r"$\sqrt{\langle z^2\rangle}$ / column's")
    middle.set_title(r"scale height against the isothermal column ($\pm$5% shaded)", fontsize=8)
    middle.legend(fontsize=7)
    right.set_xlabel(r"$R/r_0$"), right.set_ylabel(r"$z$")
    right.set_title(rf"$\tau$ = {max(data):g}: a wedge of 0.04 rad, colour $\rho$; "
                    r"lines $\pm$1, 2, 3 $c_s/\Omega$", fontsize=8)
    save(fig, args.png)


if __name__ == "__main__":
    main()
