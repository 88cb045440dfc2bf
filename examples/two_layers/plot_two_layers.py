# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Figs. 5-7 of Cha & Wood: v_x against y at every output of in.two_layers (points) with
eqs. (37)-(38) (lines), and print the errors.

usage: python plot_two_layers.py [--out out] [--nu-upper 0.1] [--nu-lower 0.2]
       [--rho-lower 1] [--png two_layers.png]
"""

import argparse

import numpy as np

from sphgodunov.couette import profiles
from sphgodunov.planar_suite import layers, profile_figure


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the profile dumps")
    parser.add_argument("--nu-upper", type=float, default=0.1)
    parser.add_argument("--nu-lower", type=float, default=0.2)
    parser.add_argument("--rho-lower", type=float, default=1.0)
    parser.add_argument("--png", default="two_layers.png")
    args = parser.parse_args()
    exact = layers(args.nu_upper, args.nu_lower, rho_lower=args.rho_lower)
    data = profiles(args.out)
    if not data:
        raise SystemExit(f"no profile_*.dump in {args.out}: run lmp -in in.two_layers first")
    for t, profile in data.items():
        error = np.abs(profile["vx"] - exact(profile["y"], t)).max() / 0.1
        print(f"t = {t:5.3f} t_nu: max |v_x - eqs. (37)-(38)| = {error:.3e} v0")
    title = (f"two layers, nu_U = {args.nu_upper:g}, nu_L = {args.nu_lower:g}, "
             f"rho_L = {args.rho_lower:g}: " + ", ".join(f"{t:g}" for t in data) + " t_nu")
    profile_figure([(title, args.out, exact, (-0.5, 0.5))], args.png)


if __name__ == "__main__":
    main()
