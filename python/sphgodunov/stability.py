# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The linear (von Neumann) stability of the discrete SPH operators, measured with the plugin
itself (docs/stability.md). A periodic square lattice carries a base flow, at rest or in uniform
shear v_x = S (y - 1/2) (a Lees-Edwards box: fix deform xy erate S remap v); one Fourier mode
of wavevector k = 2 pi (m_x, m_y) perturbs the particles' positions or velocities by eps, and
the change of the plugin's own accelerations, projected on the mode, gives by finite
differences the Jacobian of the linearised equations of motion,

    d/dt (dx, dv) = [[0, 1], [A_x, A_v]] (dx, dv),

with A_x = da/dx and A_v = da/dv in the basis of the mode's cos and sin in x and y. Its
eigenvalue of largest real part is the mode's growth rate (0 for a neutral mode, < 0 damped).
The base state is frozen: the lattice's own shearing is left out, so the rates are those of the
instant, the rates a perturbation sees while the lattice is still near square.

usage: python -m sphgodunov.stability [--pair "pair_style ...;pair_coeff ..."] [--n 16]
                                      [--shear 0.2] [--hub "..."] [--setup "..."]
                                      [--png map.png] [--vmax 0.3]
  prints the growth rate of every mode with 0 <= m_x, m_y <= n/2, and the most unstable one
"""

import argparse

import numpy as np

# the viscous operators of the package at nu = 0.01 (the pair lines of --pair)
DOUBLE_SUM = "pair_style sph/viscous/double-sum;pair_coeff * * 0.01"
SINGLE_SUM = "pair_style sph/viscous/single-sum;pair_coeff * * 0.01"


def lattice_commands(n, pair, shear=0.0, hub="", setup=""):
    """LAMMPS commands: n x n particles (rho = 1) in a periodic unit box, tilted as a
    Lees-Edwards box when shear != 0 with the ramp v_x = shear (y - 1/2), fix sph/godunov with
    the mutual Gaussian's support (and the keywords hub), the pair lines (';' separated), and
    setup (more commands, e.g. the internal energy of a hydrodynamic style)"""
    dx = 1.0 / n
    box = "prism 0 1 0 1 -0.5 0.5 0 0 0" if shear else "block 0 1 0 1 -0.5 0.5"
    deform = f"fix lees_edwards all deform 1 xy erate {shear:.17g} remap v" if shear else ""
    pair_lines = "\n".join(line.strip() for line in pair.split(";"))
    return f"""
        units lj
        dimension 2
        boundary p p p
        atom_style atomic
        comm_modify vel yes
        lattice sq {n * n} origin 0.5 0.5 0
        region box {box} units box
        create_box 1 box
        create_atoms 1 box
        mass 1 {dx * dx:.17g}
        neighbor {0.3 * dx:.17g} bin
        fix sph all sph/godunov cutoff {3.0 * np.sqrt(2.0) * dx * 1.02:.17g} {hub}
        {pair_lines}
        {setup}
        velocity all ramp vx {-0.5 * shear:.17g} {0.5 * shear:.17g} y 0 1 units box
        {deform}
    """


class Lattice:
    """One LAMMPS instance holding the base state; perturbed states are evaluated by run 0"""

    def __init__(self, commands):
        from lammps import lammps

        self.lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
        self.lmp.commands_string(commands)
        self.lmp.command("run 0")
        self.x0, self.v0 = self.state("x").copy(), self.state("v").copy()
        self.mass = np.array(self.lmp.numpy.extract_atom("mass"))[1]
        self.a0 = self.accelerations()

    def close(self):
        self.lmp.close()

    def state(self, name):
        return self.lmp.numpy.extract_atom(name)[:self.lmp.extract_global("nlocal")]

    def accelerations(self, dx=None, dv=None):
        """a = f/m (x and y) with the base positions and velocities plus dx and dv"""
        x, v = self.state("x"), self.state("v")
        x[:] = self.x0 + (0.0 if dx is None else dx)
        v[:] = self.v0 + (0.0 if dv is None else dv)
        self.lmp.command("run 0")
        return np.array(self.state("f")[:, :2]) / self.mass


def jacobian(lattice, m, eps=1e-6):
    """The Jacobian of the linearised equations of motion for the mode 2 pi (m_x, m_y) on the
    basis of its cos and sin (those that do not vanish on the lattice) in x and y: the state
    (dx, dv), positions first"""
    x = lattice.x0
    phase = 2.0 * np.pi * (m[0] * x[:, 0] + m[1] * x[:, 1])
    shapes = [b for b in (np.cos(phase), np.sin(phase)) if np.sum(b * b) > 1e-9 * len(phase)]
    fields = [(component, shape) for component in (0, 1) for shape in shapes]
    half = len(fields)
    jac = np.zeros((2 * half, 2 * half))
    jac[:half, half:] = np.eye(half)
    for column, (kind, (component, shape)) in enumerate(
            [(kind, field) for kind in ("x", "v") for field in fields]):
        perturbation = np.zeros_like(lattice.x0)
        perturbation[:, component] = eps * shape
        change = (lattice.accelerations(**{"d" + kind: perturbation}) - lattice.a0) / eps
        for row, (row_component, row_shape) in enumerate(fields):
            jac[half + row, column] = (np.sum(change[:, row_component] * row_shape)
                                       / np.sum(row_shape * row_shape))
    return jac


def growth_rate(jac):
    """The largest real part of the Jacobian's eigenvalues"""
    return float(np.linalg.eigvals(jac).real.max())


def velocity_rates(jac):
    """The eigenvalues of A_v alone, sorted by real part: the damping of the mode's velocity at
    frozen positions (-nu k^2 for a viscous operator in the continuum)"""
    half = jac.shape[0] // 2
    return np.sort_complex(np.linalg.eigvals(jac[half:, half:]))


def modes(n):
    """The wavevectors 2 pi (m_x, m_y) with 0 <= m_x, m_y <= n/2, the mean flow left out"""
    return [(mx, my) for mx in range(n // 2 + 1) for my in range(n // 2 + 1) if mx or my]


def scan(commands, n, eps=1e-6, wavevectors=None):
    """{(m_x, m_y): growth rate} over the modes of an n x n lattice set up by commands"""
    lattice = Lattice(commands)
    try:
        return {m: growth_rate(jacobian(lattice, m, eps)) for m in (wavevectors or modes(n))}
    finally:
        lattice.close()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pair", default=DOUBLE_SUM, help="pair lines, ';' separated")
    parser.add_argument("--n", type=int, default=16)
    parser.add_argument("--shear", type=float, default=0.2)
    parser.add_argument("--hub", default="", help="more keywords of fix sph/godunov")
    parser.add_argument("--setup", default="", help="more commands, ';' separated")
    parser.add_argument("--png", default="", help="draw the growth rate over (m_x, m_y)")
    parser.add_argument("--vmax", type=float, default=0.0,
                        help="the top of the map's colour scale (default: the largest rate)")
    args = parser.parse_args(argv)
    import sphgodunov  # noqa: F401  (the plugin on the plugin path, MPICH loaded)

    rates = scan(lattice_commands(args.n, args.pair, args.shear, args.hub,
                                  args.setup.replace(";", "\n")), args.n)
    print(f"{args.pair}, n = {args.n}, shear {args.shear:g}: growth rate of each mode")
    print("m_x m_y  k dx   rate     rate/shear")
    for (mx, my), rate in rates.items():
        kdx = 2.0 * np.pi * np.hypot(mx, my) / args.n
        relative = f"{rate / args.shear:+.3e}" if args.shear else ""
        print(f"{mx:3d} {my:3d}  {kdx:4.2f}  {rate:+.3e}  {relative}")
    worst = max(rates, key=rates.get)
    print(f"most unstable: m = {worst}, rate {rates[worst]:.3e}")
    if args.png:
        from .plots import plt, save
        grid = np.full((args.n // 2 + 1, args.n // 2 + 1), np.nan)
        for (mx, my), rate in rates.items():
            grid[my, mx] = rate
        fig, ax = plt.subplots(figsize=(5.0, 4.2))
        # every mode has its neutral position modes, so no rate is below 0
        image = ax.imshow(grid, origin="lower", cmap="Reds", vmin=0.0,
                          vmax=args.vmax or max(np.nanmax(grid), 1e-12))
        fig.colorbar(image, ax=ax, label="growth rate (0: neutral or damped)")
        ax.set_xlabel("$m_x$ (k along the flow)")
        ax.set_ylabel("$m_y$ (k across the flow)")
        ax.set_title(f"{args.pair.split(';')[0]}, n = {args.n}, shear {args.shear:g}", fontsize=8)
        save(fig, args.png)
    return rates


if __name__ == "__main__":
    main()
