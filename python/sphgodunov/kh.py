# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The Kelvin-Helmholtz test of McNally, Lyra & Passy (2012, ApJS 201, 18): two smooth shear
layers at y = 1/4 and 3/4 of a periodic unit square, density 1 outside and 2 between them,
v_x = +-1/2, uniform pressure 2.5, gamma 5/3, seeded with v_y = 0.01 sin(4 pi x); and their
diagnostic, the amplitude of the seeded mode (their eqs. 4-7).

Equal-mass particles in rows (`equal_mass_rows`): each row holds N_x = round(n sqrt(rho))
particles, and its strip of the square holds exactly their mass, so that the spacing along
and across a row is about 1/(n sqrt(rho)) and the particles' smoothing lengths follow the
density. Written as a LAMMPS data file for atom_style atomic (ours) or sph (LAMMPS's SPH
package, which has one mass per type: equal masses are what it can take).

usage: python -m sphgodunov.kh --n 64 --out kh.data [--atom-style atomic|sph]
                              [--layout square|hex]
"""

import argparse

import numpy as np

from .runs import thermo_table

RHO_1, RHO_2, V_1, V_2 = 1.0, 2.0, 0.5, -0.5
SMOOTHING = 0.025          # L of the exponential profiles
PRESSURE, GAMMA = 2.5, 5.0 / 3.0
SEED = 0.01                # amplitude of v_y = SEED sin(4 pi x)


def profile(y):
    """(rho, v_x) of McNally et al.'s eq. (1)-(2) at heights y in [0, 1)."""
    y = np.asarray(y, dtype=float)
    rho_m, v_m = 0.5 * (RHO_1 - RHO_2), 0.5 * (V_1 - V_2)
    # distance past the nearer interface, as the four quarters of their eq. (1) write it
    lower = y < 0.5
    d = np.where(lower, np.abs(y - 0.25), np.abs(y - 0.75))
    outside = np.where(lower, y < 0.25, y >= 0.75)
    decay = np.exp(-d / SMOOTHING)
    rho = np.where(outside, RHO_1 - rho_m * decay, RHO_2 + rho_m * decay)
    vx = np.where(outside, V_1 - v_m * decay, V_2 + v_m * decay)
    return rho, vx


def cumulative_mass(samples=400001):
    """y and the mass below y per unit length in x, int_0^y rho, on a fine grid (trapezoids)."""
    y = np.linspace(0.0, 1.0, samples)
    rho, _ = profile(y)
    mass = np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(y))])
    return y, mass


# the particles per row against n sqrt(rho) of each layout: square rows are as far apart as their
# particles; hexagonal rows sqrt(3)/2 of it, with (sqrt(3)/2)^(1/2) fewer particles each
ROW_FRACTION = {"square": 1.0, "hex": (0.75 ** 0.5) ** 0.5}


def equal_mass_rows(n, layout="square"):
    """Equal-mass particles: rows of N_x = round(f n sqrt(rho)) particles whose strips hold their
    mass exactly, alternate rows half a spacing apart (f of ROW_FRACTION: 1 for square cells,
    0.93 for a hexagonal lattice). n is the particles per unit length where rho = 1. Returns a
    dict of x, y, vx, vy (the seed), m, and the rows' count."""
    y_grid, mass_below = cumulative_mass()
    total = mass_below[-1]
    fraction = ROW_FRACTION[layout]
    # first pass: the rows' particle counts at m = 1/n^2
    def row_count(y):
        return max(1, int(round(fraction * n * np.sqrt(profile(y)[0]))))

    counts, mass = [], 0.0
    while mass < total - 0.5 / n ** 2:
        # the count at the strip's bottom, then at its middle
        estimate = row_count(np.interp(mass, mass_below, y_grid))
        counts.append(row_count(np.interp(mass + 0.5 * estimate / n ** 2, mass_below, y_grid)))
        mass += counts[-1] / n ** 2
    counts = np.array(counts)
    # the mass that makes the rows fill the square exactly; each row at its strip's mass centre
    m = total / counts.sum()
    edges = np.concatenate([[0.0], np.cumsum(counts) * m])
    centres = np.interp(0.5 * (edges[1:] + edges[:-1]), mass_below, y_grid)
    x, y = [], []
    for k, (count, y_row) in enumerate(zip(counts, centres)):
        shift = 0.5 * (k % 2)    # alternate rows half a spacing apart
        x.append((np.arange(count) + 0.5 + shift) % count / count)
        y.append(np.full(count, y_row))
    x, y = np.concatenate(x), np.concatenate(y)
    _, vx = profile(y)
    return {"x": x, "y": y, "vx": vx, "vy": SEED * np.sin(4.0 * np.pi * x), "m": m,
            "rows": len(counts)}


def mode_amplitude(x, y, vy, volume):
    """McNally et al.'s eqs. (4)-(7): the amplitude M of the seeded mode, the sums weighted by
    the particles' (or cells') volumes; M = 0.01 for the seed on a uniform grid."""
    x, y, vy, volume = (np.asarray(a, dtype=float) for a in (x, y, vy, volume))
    weight = volume * np.where(y < 0.5, np.exp(-4.0 * np.pi * np.abs(y - 0.25)),
                               np.exp(-4.0 * np.pi * np.abs(1.0 - y - 0.25)))
    s = np.sum(weight * vy * np.sin(4.0 * np.pi * x))
    c = np.sum(weight * vy * np.cos(4.0 * np.pi * x))
    d = np.sum(weight)
    return 2.0 * np.hypot(s / d, c / d)


def thermo_rows(text):
    """The thermo rows of in.kh's output (those under its header Step Time Dt v_mode ...), as
    dicts of floats by column name, in order; the mode amplitude against time."""
    return thermo_table(text, ("Step", "Time", "Dt", "v_mode"))


def write_data(path, particles, atom_style="atomic"):
    """A LAMMPS data file of the particles in the periodic unit square (one type of mass m):
    atom_style atomic (ours; u is set from the summation density after a run 0, in.kh) or sph
    (LAMMPS's package: rho from the profile, e the energy per particle m P/((gamma - 1) rho))."""
    if atom_style not in ("atomic", "sph"):
        raise ValueError(f"atom_style must be atomic or sph, not {atom_style}")
    x, y, m = particles["x"], particles["y"], particles["m"]
    lines = ["# SPH-GODUNOV Kelvin-Helmholtz (McNally et al. 2012)", "", f"{len(x)} atoms",
             "1 atom types", "", "0 1 xlo xhi", "0 1 ylo yhi", "-0.5 0.5 zlo zhi", "",
             "Masses", "", f"1 {m:.16g}", "", f"Atoms # {atom_style}", ""]
    if atom_style == "atomic":
        lines += [f"{k + 1} 1 {x[k]:.16g} {y[k]:.16g} 0" for k in range(len(x))]
    else:
        rho, _ = profile(y)
        energy = m * PRESSURE / ((GAMMA - 1.0) * rho)
        # atom_style sph: atom-ID atom-type rho esph cv x y z
        lines += [f"{k + 1} 1 {rho[k]:.16g} {energy[k]:.16g} 1 {x[k]:.16g} {y[k]:.16g} 0"
                  for k in range(len(x))]
    lines += ["", "Velocities", ""]
    lines += [f"{k + 1} {particles['vx'][k]:.16g} {particles['vy'][k]:.16g} 0"
              for k in range(len(x))]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=64)
    parser.add_argument("--out", default="kh.data")
    parser.add_argument("--atom-style", default="atomic", choices=["atomic", "sph"])
    parser.add_argument("--layout", default="square", choices=sorted(ROW_FRACTION))
    args = parser.parse_args(argv)
    particles = equal_mass_rows(args.n, args.layout)
    write_data(args.out, particles, args.atom_style)
    print(f"{len(particles['x'])} particles in {particles['rows']} rows, m = "
          f"{particles['m']:.6g}: {args.out}")


if __name__ == "__main__":
    main()
