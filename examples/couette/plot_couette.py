# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Fig. 1 of Cha & Wood: v_x against y of the fluid particles at each output time of
in.couette (points) with eq. (26) (lines).

usage: python plot_couette.py [--out out] [--nu 0.1] [--png couette.png]
"""

import argparse

import numpy as np

from sphgodunov.analytic import couette_velocity
from sphgodunov.couette import l2_error, profiles
from sphgodunov.plots import plt, save


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the profile dumps")
    parser.add_argument("--nu", type=float, default=0.1, help="kinematic viscosity of the run")
    parser.add_argument("--v0", type=float, default=0.1)
    parser.add_argument("--png", default="couette.png")
    args = parser.parse_args()

    data = profiles(args.out)
    if not data:
        raise SystemExit(f"no profile_*.dump in {args.out}: run lmp -in in.couette first")
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    y_line = np.linspace(0.0, 1.0, 400)
    for t, profile in data.items():
        ax.plot(profile["vx"], profile["y"], "k.", ms=1.5)
        ax.plot(couette_velocity(y_line, t / args.nu, args.nu, v0=args.v0), y_line, "r-", lw=1)
        err = l2_error(profile, t, args.nu, v0=args.v0)
        print(f"t = {t:5.3f} t_nu: rms |v_x - eq. (26)| = {err:.3e} v0")
    ax.set_xlabel(r"$v_x$")
    ax.set_ylabel(r"$y$")
    ax.set_title(rf"Couette flow, viscosity only, $\nu$ = {args.nu:g}: "
                 + ", ".join(f"{t:g}" for t in data) + r" $t_\nu$", fontsize=9)
    ax.set_xlim(0.0, 1.05 * args.v0)
    ax.set_ylim(0.0, 1.0)
    save(fig, args.png, dpi=150)


if __name__ == "__main__":
    main()
