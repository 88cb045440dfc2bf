# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The steady alpha disc of in.alpha_disc against thin-disc theory: the surface density (the
azimuthal median of d_rho in 2D, the masses smoothed in R in 3D) at each snapshot and the inward mass flux through four annuli over
time, against the thin-disc equation solved from the same initial state (sphgodunov.thin_disc:
the steady disc inside, its tapered outer edge evolving), and the mass the accretion radius
swallowed against Mdot t; in 3D also the scale height sqrt(<z^2>) in three bands against the
isothermal column's. Prints the numbers of docs/disc.md.

usage: python plot_alpha_disc.py [--out out] [--mdot MDOT] [--png alpha_disc.png]
It reads the run that the folder's run.txt records (its snapshots, alpha, c_s and r_in).
MDOT: the steady accretion rate that python -m sphgodunov.disc alpha printed (by default it is
recomputed from the run's parameters).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from sphgodunov.disc import alpha_disc
from sphgodunov.ring import scale_heights
from sphgodunov.runs import read_run
from sphgodunov.steady_disc import (accretion_rate, accretion_record, reference_density, score,
                                    snapshots, surface_density)
from sphgodunov.thin_disc import alpha_disc_reference

BANDS = ((0.3, 0.5), (0.5, 0.7), (0.7, 0.9), (0.9, 1.2))    # the annuli of in.alpha_disc
HEIGHT_BANDS = ((0.4, 0.6), (0.6, 0.9), (0.9, 1.2))           # 3D: sqrt(<z^2>) against c_s/Omega's


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out")
    parser.add_argument("--mdot", type=float, default=None)
    parser.add_argument("--png", default="alpha_disc.png")
    args = parser.parse_args()
    run = read_run(args.out)[0]
    args.alpha, args.cs, args.r_in = float(run["alpha"]), float(run["cs"]), float(run["rin"])
    dimension = int(run.get("dimension", 2))
    mdot = args.mdot or alpha_disc(1000, args.alpha, args.cs, r_in=args.r_in)["mdot"]
    snaps = snapshots(args.out)
    time, mass, count = accretion_record(args.out)
    flux = np.loadtxt(f"{args.out}/flux.txt", ndmin=2).T
    times = sorted(set(snaps) | set(np.round(np.arange(0.5, flux[0].max() + 0.25, 0.5), 6)))
    reference = alpha_disc_reference([t for t in times if t > 0], args.alpha, args.cs, mdot,
                                     args.r_in)

    def reference_bands(t):
        edges, inflow = reference[t][2]
        return [np.mean(inflow[(edges >= lo) & (edges < hi)]) / mdot for lo, hi in BANDS]

    print(f"Mdot {mdot:.4g}; Sigma against the thin-disc equation in 0.4 < r < 1.2:")
    print("time   Sigma rms   Sigma mean   (against the steady disc: rms, mean)"
          + ("   H / column's in " + ", ".join(f"{lo}-{hi}" for lo, hi in HEIGHT_BANDS)
             if dimension == 3 else ""))
    for t, snap in snaps.items():
        rr, exact, _, _ = reference[min(reference, key=lambda k: abs(k - t))]
        r, sigma = surface_density(snap, dimension, lo=0.4, hi=1.2)
        ratio = sigma / reference_density(r, rr, exact, dimension) - 1.0
        s = score(snap, mdot, args.alpha, args.cs, args.r_in, dimension=dimension)
        heights = (", ".join(f"{h:.3f}" for h in scale_heights(snap, args.cs, HEIGHT_BANDS))
                   if dimension == 3 else "")
        print(f"{t:5.2f}  {np.sqrt(np.mean(ratio ** 2)):9.3e}  {np.mean(ratio):+10.3e}   "
              f"({s['sigma_rms']:.3e}, {s['sigma_mean']:+.3e})   {heights}")
    half = flux[0].max() / 2.0
    late = flux[0] >= half
    ref_late = np.mean([reference_bands(t) for t in times if t >= half], axis=0)
    print(f"inward mass flux / Mdot, mean over t >= {half:g} (thin-disc equation):")
    for k, (lo, hi) in enumerate(BANDS):
        print(f"  {lo:.1f} < r < {hi:.1f}: {np.mean(flux[k + 1][late]) / mdot:6.3f} "
              f"({ref_late[k]:.3f})")
    print(f"accretion radius: {accretion_rate(time, mass, half) / mdot:.3f} Mdot over "
          f"t >= {half:g} (thin-disc equation: {reference[max(reference)][3] / (mdot * max(reference)):.3f}"
          f" over the run), {int(count[-1])} particles")

    fig, (left, middle, right) = plt.subplots(1, 3, figsize=(15, 4.5))
    for t, snap in snaps.items():
        r, sigma = surface_density(snap, dimension, lo=0.2, hi=2.5)
        line, = left.plot(r, sigma, ".", ms=3, label=f"t = {t:g}")
        rr, exact, _, _ = reference[min(reference, key=lambda k: abs(k - t))]
        left.plot(r, reference_density(r, rr, exact, dimension), "-", color=line.get_color(),
                  lw=1)
    left.set(xlabel="r", ylabel=r"$\Sigma$", title="surface density (lines: thin-disc equation)")
    left.legend(fontsize=8)
    for k, (lo, hi) in enumerate(BANDS):
        line, = middle.plot(flux[0], flux[k + 1] / mdot, lw=1, label=f"{lo} < r < {hi}")
        middle.plot([t for t in times if t > 0], [reference_bands(t)[k] for t in times if t > 0],
                    "--", color=line.get_color(), lw=1)
    middle.axhline(1.0, color="k", lw=0.5)
    middle.set(xlabel="t", ylabel="inward mass flux / Mdot", ylim=(-1, 3),
               title="mass flux (dashed: thin-disc equation)")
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
