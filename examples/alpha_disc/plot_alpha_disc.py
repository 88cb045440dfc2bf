# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The steady alpha disc of in.alpha_disc against the steady thin disc: the surface density
(the azimuthal median of d_rho) and the inward mass flux at each snapshot, and the mass the
accretion radius swallowed against Mdot t. Prints the numbers of docs/disc.md.

usage: python plot_alpha_disc.py [--out out] [--alpha 0.1] [--cs 0.1] [--r-in 0.2]
                                 [--mdot MDOT] [--png alpha_disc.png]
MDOT: the steady accretion rate that python -m sphgodunov.disc alpha printed (by default it is
recomputed from the same parameters).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from sphgodunov.analytic import alpha_viscosity, steady_disc_surface_density
from sphgodunov.disc import alpha_disc
from sphgodunov.ring import radial_profile
from sphgodunov.steady_disc import (accretion_rate, accretion_record, mass_flux, score,
                                    snapshots)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out")
    parser.add_argument("--alpha", type=float, default=0.1)
    parser.add_argument("--cs", type=float, default=0.1)
    parser.add_argument("--r-in", type=float, default=0.2)
    parser.add_argument("--mdot", type=float, default=None)
    parser.add_argument("--png", default="alpha_disc.png")
    args = parser.parse_args()
    mdot = args.mdot or alpha_disc(1000, args.alpha, args.cs, r_in=args.r_in)["mdot"]
    snaps = snapshots(args.out)
    time, mass, count = accretion_record(args.out)

    print(f"Mdot {mdot:.4g}; in 0.4 < r < 1.2:")
    print("time   Sigma rms   Sigma mean   flux/Mdot   flux scatter   accreted/(Mdot t)")
    for t, snap in snaps.items():
        s = score(snap, mdot, args.alpha, args.cs, args.r_in)
        accreted = np.interp(t, time, mass)
        ratio = accreted / (mdot * t) if t > 0 else float("nan")
        print(f"{t:5.2f}  {s['sigma_rms']:9.3e}  {s['sigma_mean']:+10.3e}  "
              f"{s['flux_mean']:9.3f}  {s['flux_scatter']:12.3f}  {ratio:10.3f}")
    late = time.max() / 3.0
    print(f"sink rate from t = {late:.1f}: {accretion_rate(time, mass, late) / mdot:.3f} Mdot, "
          f"{int(count[-1])} particles")

    fig, (left, middle, right) = plt.subplots(1, 3, figsize=(15, 4.5))
    fine = np.linspace(args.r_in * 1.001, 2.5, 2000)
    exact = steady_disc_surface_density(fine, mdot, alpha_viscosity(fine, args.alpha, args.cs),
                                        args.r_in) * np.exp(-(fine / 2.0) ** 6)
    left.plot(fine, exact, "k-", lw=1.5, label="steady disc (tapered beyond r = 2)")
    for t, snap in snaps.items():
        r, sigma = radial_profile(snap["r"], snap["d_rho"], width=0.02, lo=0.2, hi=2.5)
        left.plot(r, sigma, ".", ms=3, label=f"t = {t:g}")
        centres, flux = mass_flux(snap, lo=0.25, hi=2.0)
        middle.plot(centres, flux / mdot, "o-", ms=3, label=f"t = {t:g}")
    left.set(xlabel="r", ylabel=r"$\Sigma$", title="surface density")
    left.legend(fontsize=8)
    middle.axhline(1.0, color="k", lw=1)
    middle.set(xlabel="r", ylabel=r"$-\sum m v_r / \Delta r$ / Mdot", title="mass flux",
               ylim=(-2, 4))
    middle.legend(fontsize=8)
    right.plot(time, mass, "b-", label="accreted")
    right.plot(time, mdot * time, "k--", label="Mdot t")
    right.set(xlabel="t", ylabel="mass", title="accretion radius")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
