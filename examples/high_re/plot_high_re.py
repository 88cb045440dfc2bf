# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Figs. 3-4 of Cha & Wood from one run of in.high_re: v_x against y at every output
with eq. (33), and at the last output v_x against x and dv_x/dy against y (the dispersion
of Fig. 4); print the rms error and the rms spread of v within each lattice row.

usage: python plot_high_re.py [--out out] [--png high_re.png]
It reads the run that the folder's run.txt records (its snapshots, nu and n).
"""

import argparse

import numpy as np

from sphgodunov.couette import profiles, run_parameters
from sphgodunov.planar_suite import plates, profile_figure, row_spread, velocity_gradient_xy
from sphgodunov.plots import plt, save


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the profile dumps")
    parser.add_argument("--png", default="high_re.png")
    args = parser.parse_args()
    run = run_parameters(args.out)
    nu, n = float(run["nu"]), int(run["n"])
    exact = plates(nu, counter=True)
    data = profiles(args.out)
    if not data:
        raise SystemExit(f"{args.out}/run.txt names no snapshot: the run stopped early")
    for t, profile in data.items():
        rms = np.sqrt(np.mean((profile["vx"] - exact(profile["y"], t)) ** 2)) / 0.1
        print(f"t = {t:5.3f} t_nu: rms |v_x - eq. (33)| = {rms:.3e} v0, "
              f"row spread {row_spread(profile, n):.2e} v0")
    profile_figure([(f"counter-moving plates, Re = {0.1 / nu:g}, {run['viscous']} viscosity"
                     + (" and GSPH" if run["hydro"] == "yes" else "") + f", n = {n}", args.out,
                     exact, (0.0, 1.0))], args.png)
    t, profile = list(data.items())[-1]
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.5, 4.0))
    left.plot(profile["x"] % 1.0, profile["vx"], "k.", ms=1.5)
    right.plot(velocity_gradient_xy(profile), profile["y"], "k.", ms=1.5)
    left.set_xlabel(r"$x$"), left.set_ylabel(r"$v_x$"), left.set_title(f"t = {t} t_nu", fontsize=9)
    right.set_xlabel(r"$dv_x/dy$"), right.set_ylabel(r"$y$")
    save(fig, args.png.replace(".png", "_dispersion.png"))


if __name__ == "__main__":
    main()
