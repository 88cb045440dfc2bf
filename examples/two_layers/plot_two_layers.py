# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Figs. 5-7 of Cha & Wood: v_x against y at every output of in.two_layers (points) with
eqs. (37)-(38) (lines), and print the errors.

usage: python plot_two_layers.py [--out out] [--png two_layers.png]
It reads the run that the folder's run.txt records (its snapshots and its viscosities and
densities).
"""

import argparse

import numpy as np

from sphgodunov.couette import profiles, run_parameters
from sphgodunov.planar_suite import layers, profile_figure


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the profile dumps")
    parser.add_argument("--png", default="two_layers.png")
    args = parser.parse_args()
    run = run_parameters(args.out)
    nu_upper, nu_lower = float(run["nu_upper"]), float(run["nu_lower"])
    rho_lower = float(run["rho_lower"])
    exact = layers(nu_upper, nu_lower, rho_lower=rho_lower)
    data = profiles(args.out)
    if not data:
        raise SystemExit(f"{args.out}/run.txt names no snapshot: the run stopped early")
    for t, profile in data.items():
        error = np.abs(profile["vx"] - exact(profile["y"], t)).max() / 0.1
        print(f"t = {t:5.3f} t_nu: max |v_x - eqs. (37)-(38)| = {error:.3e} v0")
    title = (rf"two layers, $\nu_U$ = {nu_upper:g}, $\nu_L$ = {nu_lower:g}, "
             rf"$\rho_L$ = {rho_lower:g}, {run['viscosity']} $\eta$: "
             + ", ".join(f"{t:g}" for t in data) + r" $t_\nu$")
    profile_figure([(title, args.out, exact, (-0.5, 0.5))], args.png)


if __name__ == "__main__":
    main()
