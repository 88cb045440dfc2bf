# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Fig. 8 of Cha & Wood: the surface density d_rho of every particle against r (points)
at each snapshot of in.ring with eq. (42) (lines), the radial velocity with eq. (43), and
print the numbers of docs/disc.md (peak radius and height, FWHM, fitted viscosity, rms
azimuthal scatter).

usage: python plot_ring.py [--out out] [--png ring.png] [--map map.png]
It reads the run that the folder's run.txt records (its snapshots and its nu).
"""

import argparse

import numpy as np

from sphgodunov.analytic import ring_radial_velocity, ring_surface_density
from sphgodunov.plots import plt, save
from sphgodunov.ring import score, snapshots
from sphgodunov.runs import read_run


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the ring_<tau>.dump snapshots")
    parser.add_argument("--png", default="ring.png")
    parser.add_argument("--map", default="", help="also draw the particles in the plane")
    args = parser.parse_args()
    data = snapshots(args.out)
    nu = float(read_run(args.out)[0]["nu"])
    if not data:
        raise SystemExit(f"{args.out}/run.txt names no snapshot: the run of in.ring stopped early")
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    r_line = np.linspace(0.3, 2.0, 600)
    print("tau    peak r (eq. 42)    peak Sigma (eq. 42)    FWHM (eq. 42)    nu fit   scatter")
    for k, (tau, snap) in enumerate(data.items()):
        colour = colours[k % len(colours)]
        numbers = score(snap, tau, nu)
        print(f"{tau:5.3f}  {numbers['peak_r']:.4f} ({numbers['peak_r_exact']:.4f})    "
              f"{numbers['peak']:.4f} ({numbers['peak_exact']:.4f})    {numbers['fwhm']:.4f} "
              f"({numbers['fwhm_exact']:.4f})   {numbers['nu_fit']:.3e}  {numbers['scatter']:.2e}")
        left.plot(snap["r"], snap["d_rho"], ".", color=colour, ms=0.6, alpha=0.5)
        left.plot(r_line, ring_surface_density(r_line, tau), "-", color=colour, lw=1.0,
                  label=rf"$\tau$ = {tau:g}")
        right.plot(snap["r"], snap["vr"], ".", color=colour, ms=0.6, alpha=0.5)
        right.plot(r_line, ring_radial_velocity(r_line, tau, nu), "-", color=colour, lw=1.0,
                   label=rf"$\tau$ = {tau:g}")
    left.set_xlim(0.3, 2.0)
    left.set_xlabel(r"$r/r_0$"), left.set_ylabel(r"$\Sigma$ (d_rho)")
    left.set_title(rf"viscous ring, $\nu$ = {nu:g}: particles (points), eq. (42) (lines)",
                   fontsize=8)
    left.legend(fontsize=8, markerscale=8)
    right.set_xlim(0.3, 2.0), right.set_ylim(-0.2, 0.2)
    right.set_xlabel(r"$r/r_0$"), right.set_ylabel(r"$v_r$")
    right.set_title("radial velocity: particles (points), eq. (43) (lines)", fontsize=8)
    right.legend(fontsize=8, markerscale=8)
    save(fig, args.png)
    if args.map:
        fig, axes = plt.subplots(1, len(data), figsize=(4.0 * len(data), 4.0), squeeze=False)
        for ax, (tau, snap) in zip(axes[0], data.items()):
            ax.scatter(snap["x"], snap["y"], c=snap["d_rho"], s=0.3, vmin=0.0, vmax=0.75)
            ax.set_aspect("equal"), ax.set_xlim(-1.6, 1.6), ax.set_ylim(-1.6, 1.6)
            ax.set_title(rf"$\tau$ = {tau:g}, colour: $\Sigma$ (d_rho)", fontsize=8)
        save(fig, args.map, dpi=70)


if __name__ == "__main__":
    main()
