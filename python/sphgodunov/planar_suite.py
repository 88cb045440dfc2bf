# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The planar validation suite of Cha & Wood Sec. 4 in one command: runs the example inputs
(couette, high_re, two_layers) with the wheel's lmp, shows a progress bar with the elapsed
and remaining time of each run, scores every output against its analytic solution, and
writes the figures, results.json and table.md into one folder. docs/validation.md explains
the cases and the numbers.

usage: python examples/planar_suite.py --out results [--fast] [--np 2] [--only couette,...]
"""

import argparse
import dataclasses
import json
import os
import subprocess
import sys
import time

import numpy as np

from .analytic import (counter_moving_velocity, couette_velocity, two_layer_time,
                       two_layer_velocity, viscous_time)
from .couette import profiles

V0 = 0.1
GROUPS = ("couette", "high_re", "re_sweep", "re_sweep_hydro", "two_layers",
          "density_contrast", "numerical_viscosity")


@dataclasses.dataclass
class Case:
    """One run of an example input and how to score it."""
    name: str                 # its folder under --out
    group: str                # one of GROUPS
    example: str              # the input, relative to examples/
    variables: dict           # -var NAME VALUE
    times: list               # output times in units of t_nu
    exact: object = None      # v_x(y, t/t_nu) or None

    @property
    def tend(self):
        return max(self.times)


def plates(nu, counter=False):
    """eq. (26) or eq. (33) as a function of y and t/t_nu."""
    t_nu = viscous_time(nu)
    if counter:
        return lambda y, t: counter_moving_velocity(y, t * t_nu, nu, v0=V0)
    return lambda y, t: couette_velocity(y, t * t_nu, nu, v0=V0)


def layers(nu_upper, nu_lower, rho_upper=1.0, rho_lower=1.0):
    """eqs. (37)-(38) as a function of y and t/t_nu, t_nu of eq. (39)."""
    t_nu = two_layer_time(nu_upper, nu_lower)
    return lambda y, t: two_layer_velocity(y, t * t_nu, nu_upper, nu_lower, v0=V0,
                                           rho_upper=rho_upper, rho_lower=rho_lower)


def cases(fast=False):
    """The runs of the suite: the paper's resolution, or a reduced one (fast) for the tests."""
    out = []
    times = [0.01, 0.03, 0.07, 0.15, 0.5]
    # Couette start-up, Figs. 1-2: nu = 1 and 0.1, with and without hydrodynamics, over n
    for n in ([16] if fast else [32, 50, 100]):
        for hydro in ("no", "yes"):
            for nu in (1.0, 0.1):
                t = [0.01, 0.03] if fast else (times[:4] if n == 100 else times)
                out.append(Case(f"couette_n{n}_nu{nu:g}_hydro{hydro}", "couette", "couette/in.couette",
                                dict(n=n, nu=nu, hydro=hydro), t, plates(nu)))
    # High Re, Figs. 3-4: counter-moving plates, nu = 1e-3 (Re = 100) and 0.1 (Re = 1)
    n_high = 16 if fast else 32
    for viscous in ("double-sum", "single-sum"):
        out.append(Case(f"high_re_{viscous}", "high_re", "high_re/in.high_re",
                        dict(n=n_high, viscous=viscous), [0.01, 0.03] if fast else
                        [0.01, 0.03, 0.07, 0.15, 0.2, 0.5], plates(1e-3, counter=True)))
    # with hydrodynamics the CFL step is 13 times shorter than the viscous one: the paper's
    # scheme (double sum, order 2) runs to 0.5 t_nu for Fig. 4, the others to 0.2 t_nu
    for viscous, order in (("double-sum", 2), ("double-sum", 1), ("single-sum", 2)):
        hydro_times = [0.01] if fast else [0.01, 0.03, 0.07, 0.15, 0.2] + (
            [0.5] if (viscous, order) == ("double-sum", 2) else [])
        out.append(Case(f"high_re_{viscous}_hydro_order{order}", "high_re", "high_re/in.high_re",
                        dict(n=n_high, viscous=viscous, hydro="yes", order=order), hydro_times,
                        plates(1e-3, counter=True)))
    out.append(Case("high_re_re1_hydro", "high_re", "high_re/in.high_re",
                    dict(n=n_high, nu=0.1, hydro="yes", viscous="double-sum"),
                    [0.03] if fast else [0.5], plates(0.1, counter=True)))
    # Re sweep: where the counter-moving flow leaves the laminar state, viscosity only
    for viscous in ("double-sum", "single-sum"):
        for nu in ([1e-2, 1e-3] if fast else [1e-2, 3e-3, 1e-3, 3e-4, 1e-4]):
            out.append(Case(f"re_sweep_{viscous}_nu{nu:g}", "re_sweep", "high_re/in.high_re",
                            dict(n=n_high, nu=nu, viscous=viscous), [0.03] if fast else [0.2, 0.5],
                            plates(nu, counter=True)))
    # Re sweep with hydrodynamics, GSPH orders 1 and 2: the CFL step makes the cost grow as
    # 1/nu, so the sweep runs at half the resolution of the viscosity-only one
    for order in (1, 2):
        for nu in ([1e-2] if fast else [1e-2, 3e-3, 1e-3, 3e-4, 1e-4]):
            out.append(Case(f"re_sweep_hydro_order{order}_nu{nu:g}", "re_sweep_hydro",
                            "high_re/in.high_re",
                            dict(n=n_high // 2, nu=nu, viscous="double-sum", hydro="yes",
                                 order=order), [0.01] if fast else [0.1, 0.2],
                            plates(nu, counter=True)))
    # Two layers, Figs. 5-6
    n_layers = 16 if fast else 64
    layer_times = [0.01, 0.03] if fast else times
    for figure, (nu_u, nu_l) in (("fig5", (0.1, 0.2)), ("fig6", (0.5, 0.1))):
        for viscous, viscosity in (("double-sum", "local"), ("double-sum", "smoothed"),
                                   ("double-sum", "harmonic"), ("single-sum", "local"),
                                   ("single-sum", "harmonic")):
            out.append(Case(f"two_layers_{figure}_{viscous}_{viscosity}", "two_layers",
                            "two_layers/in.two_layers",
                            dict(n=n_layers, nu_upper=nu_u, nu_lower=nu_l, viscous=viscous,
                                 viscosity=viscosity), layer_times, layers(nu_u, nu_l)))
        out.append(Case(f"two_layers_{figure}_double-sum_smoothed_jump", "two_layers",
                        "two_layers/in.two_layers",
                        dict(n=n_layers, nu_upper=nu_u, nu_lower=nu_l, viscosity="smoothed",
                             start="jump"), layer_times, layers(nu_u, nu_l)))
        out.append(Case(f"two_layers_{figure}_double-sum_smoothed_hydro", "two_layers",
                        "two_layers/in.two_layers",
                        dict(n=n_layers, nu_upper=nu_u, nu_lower=nu_l, viscosity="smoothed",
                             hydro="yes"), layer_times, layers(nu_u, nu_l)))
    # Density contrast, Fig. 7: rho 4 below (nu 0.2), 1 above (nu 0.1), with hydrodynamics
    n_contrast = 16 if fast else 48
    contrast_times = [0.03] if fast else [0.03, 0.1, 0.3, 1.0]
    exact = layers(0.1, 0.2, rho_lower=4.0)
    for method in ("godunov", "standard"):
        for viscous, viscosity, zigzag in (("double-sum", "smoothed", 0), ("double-sum", "smoothed", 0.1),
                                           ("single-sum", "harmonic", 0)):
            label = f"{viscous}_{viscosity}" + (f"_zigzag{zigzag:g}" if zigzag else "")
            out.append(Case(f"density_contrast_{method}_{label}", "density_contrast",
                            "two_layers/in.two_layers",
                            dict(n=n_contrast, rho_lower=4.0, nu_upper=0.1, nu_lower=0.2,
                                 hydro="yes", method=method, viscous=viscous,
                                 viscosity=viscosity, zigzag=zigzag), contrast_times, exact))
    # Numerical viscosity: a shear layer with nu = 1e-4, the profile's spreading fitted
    for n in ([16] if fast else [32, 48]):
        for method, order, centring in (("godunov", 1, ""), ("godunov", 2, ""),
                                         ("godunov", 2, "hancock"), ("standard", 2, "")):
            scheme = f"{method}{order}{centring}" if method == "godunov" else method
            out.append(Case(f"numerical_viscosity_{scheme}_n{n}",
                            "numerical_viscosity", "two_layers/in.two_layers",
                            dict(n=n, nu_upper=1e-4, nu_lower=1e-4, hydro="yes", method=method,
                                 order=order, centring=centring or "inutsuka",
                                 viscous="single-sum", viscosity="local"),
                            [0.01] if fast else [0.01, 0.02], layers(1e-4, 1e-4)))
    return out


# ---- running ------------------------------------------------------------------------------

def lmp_command(nprocs):
    """The wheel's lmp beside this Python, under the mpich wheel's mpirun for nprocs > 1."""
    bindir = os.path.dirname(sys.executable)
    command = [os.path.join(bindir, "lmp")]
    if nprocs > 1:
        command = [os.path.join(bindir, "mpirun"), "-np", str(nprocs)] + command
    return command


def last_time(log):
    """t/t_nu of the last thermo line of a log (column 3 of the examples' thermo), or 0."""
    try:
        with open(log) as f:
            lines = f.readlines()[-40:]
    except OSError:
        return 0.0
    for line in reversed(lines):
        words = line.split()
        if len(words) >= 3 and words[0].isdigit():
            try:
                return float(words[2])
            except ValueError:
                continue
    return 0.0


def first_error(log):
    try:
        with open(log) as f:
            return next((line.strip() for line in f if line.startswith("ERROR")), "")
    except OSError:
        return ""


def run_case(case, examples, out, nprocs, index, total, stream=sys.stdout):
    """Run one case with a progress bar; returns (seconds, error text or '')."""
    folder = os.path.join(out, case.name)
    os.makedirs(folder, exist_ok=True)
    log = os.path.join(folder, "log.lammps")
    args = ["-in", os.path.basename(case.example), "-log", log, "-screen", "none", "-nocite",
            "-var", "out", folder, "-var", "tend", str(case.tend)]
    for name, value in case.variables.items():
        args += ["-var", name, str(value)]
    args += ["-var", "tout"] + [str(t) for t in case.times]
    start = time.time()
    process = subprocess.Popen(lmp_command(nprocs) + args,
                               cwd=os.path.join(examples, os.path.dirname(case.example)),
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    while process.poll() is None:
        time.sleep(0.5)
        progress(stream, index, total, case.name, last_time(log) / case.tend, time.time() - start)
    seconds = time.time() - start
    progress(stream, index, total, case.name, 1.0 if process.returncode == 0 else
             last_time(log) / case.tend, seconds, done=True)
    error = "" if process.returncode == 0 else (first_error(log) or process.stderr.read()[-300:])
    return seconds, error


def progress(stream, index, total, name, fraction, elapsed, done=False):
    fraction = min(max(fraction, 0.0), 1.0)
    bar = "#" * int(20 * fraction) + "-" * (20 - int(20 * fraction))
    remaining = elapsed * (1.0 - fraction) / fraction if fraction > 0.0 else float("nan")
    tail = f"{elapsed:6.0f} s" + ("" if done else f", ~{remaining:.0f} s to go")
    stream.write(f"\r[{index}/{total}] {name:48s} [{bar}] {100 * fraction:3.0f}% {tail}   ")
    if done:
        stream.write("\n")
    stream.flush()


# ---- scoring ------------------------------------------------------------------------------

def row_spread(profile, n):
    """rms of v - (the mean of v over its lattice row), both components, units of v0: zero
    for a flow that does not vary along x (the dispersion of Fig. 4)."""
    rows = np.floor(profile["y"] * n).astype(int)
    spread = []
    for component in ("vx", "vy"):
        values = profile[component]
        means = {row: values[rows == row].mean() for row in np.unique(rows)}
        spread.append(values - np.array([means[row] for row in rows]))
    return float(np.sqrt(np.mean(spread[0] ** 2 + spread[1] ** 2)) / V0)


def interface(profile, exact, t):
    """Within two smoothing lengths of the interface y = 0: the rms spread of v_x about eqs.
    (37)-(38) and of rho about its row mean (units of v0 and of the mean density), and the
    pressure's largest relative departure from 1/gamma (p = (gamma - 1) rho u, gamma 5/3)."""
    near = np.abs(profile["y"]) < 2.0 * np.median(profile["d_h"])
    rows = np.floor(profile["y"][near] * 1e6).astype(np.int64)   # one lattice row per y value
    rho = profile["d_rho"][near]
    rho_spread = np.concatenate([rho[rows == r] - rho[rows == r].mean() for r in np.unique(rows)])
    pressure = (2.0 / 3.0) * profile["d_rho"] * profile["d_u"]
    return {"interface_vx": float(np.std((profile["vx"] - exact(profile["y"], t))[near]) / V0),
            "interface_rho": float(np.sqrt(np.mean(rho_spread ** 2)) / np.mean(rho)),
            "pressure_blip": float(np.abs(pressure / 0.6 - 1.0).max())}


def fitted_viscosity(case, profile, t):
    """The nu that makes eqs. (37)-(38) fit the profile: the run starts from the profile of
    the input's nu at t0 = t_nu/200 and spreads with nu_fit from then on."""
    from scipy.optimize import minimize_scalar
    nu = case.variables["nu_upper"]
    t_nu = two_layer_time(nu, nu)
    t0 = t_nu / 200.0

    def misfit(log_nu):
        spread = nu * t0 + np.exp(log_nu) * (t * t_nu - t0)    # nu_eff t of the profile
        return np.mean((profile["vx"] - two_layer_velocity(profile["y"], spread, 1.0, 1.0)) ** 2)

    best = minimize_scalar(misfit, bounds=(np.log(1e-7), np.log(1e-1)), method="bounded")
    return float(np.exp(best.x))


def score(case, folder):
    """{t: {rms, max, spread, ...}} of the outputs the run wrote."""
    result = {}
    n = int(case.variables["n"])
    for t, profile in profiles(folder).items():
        entry = {"spread": row_spread(profile, n)}
        if case.exact is not None:
            error = profile["vx"] - case.exact(profile["y"], t)
            entry["rms"] = float(np.sqrt(np.mean(error ** 2)) / V0)
            entry["max"] = float(np.abs(error).max() / V0)
        if case.group == "density_contrast":
            entry.update(interface(profile, case.exact, t))
        if case.group == "numerical_viscosity":
            entry["nu_fit"] = fitted_viscosity(case, profile, t)
        result[t] = entry
    return result


COLUMNS = (("rms", "rms error"), ("max", "max error"), ("spread", "row spread"),
           ("interface_vx", "v_x spread at the interface"), ("interface_rho", "rho spread there"),
           ("pressure_blip", "pressure blip"), ("nu_fit", "fitted nu"))


def table(results):
    """The Markdown error table of all runs (errors in v0; empty cells do not apply)."""
    used = [(key, title) for key, title in COLUMNS
            if any(key in v for e in results.values() for v in e["outputs"].values())]
    lines = ["| run | t/t_nu | " + " | ".join(title for _, title in used) + " | wall (s) | ranks | note |",
             "|---|---|" + "---|" * len(used) + "---|---|---|"]
    for name, entry in results.items():
        note = entry["error"][:80] if entry["error"] else ""
        outputs = entry["outputs"] or {"-": {}}
        for t, values in outputs.items():
            cells = [f"{values[k]:.2e}" if k in values else "" for k, _ in used]
            lines.append(f"| {name} | {t} | " + " | ".join(cells)
                         + f" | {entry['seconds']:.0f} | {entry['ranks']} | {note} |")
            note = ""
    return "\n".join(lines) + "\n"


# ---- figures ------------------------------------------------------------------------------

def profile_figure(panels, png, xlabel=r"$v_x$"):
    """One panel per (title, folder, exact): v_x against y at every output, eq. drawn in."""
    from .plots import plt, save
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 4.0), squeeze=False)
    for ax, (title, folder, exact, ylim) in zip(axes[0], panels):
        y_line = np.linspace(*ylim, 400)
        for t, profile in profiles(folder).items():
            ax.plot(profile["vx"], profile["y"], "k.", ms=1.0)
            ax.plot(exact(y_line, t), y_line, "r-", lw=0.8)
        ax.set_title(title, fontsize=8)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(r"$y$")
        ax.set_ylim(*ylim)
    save(fig, png)


def velocity_gradient_xy(profile, box_x=1.0, reach=2.1):
    """dv_x/dy of every particle by a least-squares plane through its neighbours within
    reach * (its spacing) (periodic in x): what Fig. 4 plots against y."""
    from scipy.spatial import cKDTree
    x, y, vx = profile["x"] % box_x, profile["y"], profile["vx"]
    spacing = np.sqrt(box_x * (y.max() - y.min()) / len(x))
    tree = cKDTree(np.c_[x, y - y.min()], boxsize=[box_x, 10.0 * (y.max() - y.min()) + 1.0])
    gradient = np.empty(len(x))
    for i, neighbours in enumerate(tree.query_ball_point(np.c_[x, y - y.min()], reach * spacing)):
        dx = (x[neighbours] - x[i] + 0.5 * box_x) % box_x - 0.5 * box_x
        design = np.c_[np.ones(len(neighbours)), dx, y[neighbours] - y[i]]
        gradient[i] = np.linalg.lstsq(design, vx[neighbours], rcond=None)[0][2]
    return gradient


def figures(out, results):
    present = lambda name: name in results and results[name]["outputs"]
    folder = lambda name: os.path.join(out, name)
    n_max = max((c.variables["n"] for c in CASES_RUN if c.group == "couette"), default=None)
    for hydro, fig in (("no", "fig1"), ("yes", "fig2")):
        names = [f"couette_n{n_max}_nu{nu:g}_hydro{hydro}" for nu in (1.0, 0.1)]
        if all(present(n) for n in names):
            profile_figure([(f"Couette, {n}", folder(n), plates(nu), (0.0, 1.0))
                            for n, nu in zip(names, (1.0, 0.1))], os.path.join(out, f"couette_{fig}.png"))
    names = [c.name for c in CASES_RUN if c.group == "high_re" and "re1" not in c.name]
    panels = [(n, folder(n), plates(1e-3, counter=True), (0.0, 1.0)) for n in names if present(n)]
    if panels:
        profile_figure(panels, os.path.join(out, "high_re_fig3.png"))
    fig4 = [n for n in ("high_re_re1_hydro", "high_re_double-sum_hydro_order2") if present(n)]
    if fig4:
        from .plots import plt, save
        fig, (left, right) = plt.subplots(1, 2, figsize=(8.5, 4.0))
        for name, style in zip(fig4, ("r.", "k.")):
            t, profile = list(profiles(folder(name)).items())[-1]
            re = V0 / next(c for c in CASES_RUN if c.name == name).variables.get("nu", 1e-3)
            left.plot(profile["x"] % 1.0, profile["vx"], style, ms=1.5,
                      label=f"Re = {re:g}, t = {t} t_nu ({name})")
            right.plot(velocity_gradient_xy(profile), profile["y"], style, ms=1.5)
        left.set_xlabel(r"$x$"), left.set_ylabel(r"$v_x$")
        right.set_xlabel(r"$dv_x/dy$"), right.set_ylabel(r"$y$")
        save(fig, os.path.join(out, "high_re_fig4.png"), legend_axis=left)
    sweep = [c for c in CASES_RUN if c.group in ("re_sweep", "re_sweep_hydro") and c.name in results]
    if sweep:
        from .plots import plt, save
        fig, ax = plt.subplots(figsize=(8.0, 4.0))
        first = "0.2"
        def chosen(group, key, value):
            return lambda c: c.group == group and c.variables[key] == value
        curves = (("double sum, viscosity only", "ko-", chosen("re_sweep", "viscous", "double-sum")),
                  ("single sum, viscosity only", "bs-", chosen("re_sweep", "viscous", "single-sum")),
                  ("double sum + GSPH order 1", "g^--", chosen("re_sweep_hydro", "order", 1)),
                  ("double sum + GSPH order 2", "rv--", chosen("re_sweep_hydro", "order", 2)))
        for name, style, selected in curves:
            runs = sorted((c for c in sweep if selected(c)), key=lambda c: -c.variables["nu"])
            if not runs:
                continue
            viscous = f"{name}, n = {runs[0].variables['n']}"
            laminar = [(V0 / c.variables["nu"], results[c.name]["outputs"][first]["spread"])
                       for c in runs if first in results[c.name]["outputs"]]
            stopped = [V0 / c.variables["nu"] for c in runs if first not in results[c.name]["outputs"]]
            if laminar:
                ax.loglog(*zip(*laminar), style, label=f"{viscous}, at {first} t_nu")
            if stopped:
                ax.loglog(stopped, [1.0] * len(stopped), style[0] + "x", ms=8,
                          label=f"{viscous}: stopped before {first} t_nu")
        ax.set_xlabel(r"Re = L v$_0$/$\nu$ (paper's definition)")
        ax.set_ylabel("row spread of v / v0 (0: laminar)")
        ax.set_title(f"Couette flow between counter-moving plates: laminar or not at {first} t_nu",
                     fontsize=9)
        save(fig, os.path.join(out, "re_sweep.png"), legend_axis=ax, legend_outside=True)
    for fig, (nu_u, nu_l) in (("fig5", (0.1, 0.2)), ("fig6", (0.5, 0.1))):
        names = [c.name for c in CASES_RUN if c.name.startswith(f"two_layers_{fig}_") and present(c.name)
                 and c.name.endswith(("smoothed", "single-sum_harmonic"))]
        if names:
            profile_figure([(n, folder(n), layers(nu_u, nu_l), (-0.5, 0.5)) for n in names],
                           os.path.join(out, f"two_layers_{fig}.png"))


CASES_RUN = []


def main(argv=None, examples=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="planar_results", help="folder for every output")
    parser.add_argument("--fast", action="store_true", help="reduced resolution (minutes)")
    parser.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    parser.add_argument("--only", default=",".join(GROUPS), help="groups: " + ",".join(GROUPS))
    parser.add_argument("--cases", default="",
                        help="comma-separated run names: run only these of the chosen groups")
    parser.add_argument("--no-figures", action="store_true")
    parser.add_argument("--report", action="store_true",
                        help="run nothing: the table and figures of the runs already in --out")
    args = parser.parse_args(argv)
    groups = args.only.split(",")
    unknown = [g for g in groups if g not in GROUPS]
    if unknown:
        parser.error(f"--only: unknown group(s) {', '.join(unknown)}; use {', '.join(GROUPS)}")
    examples = examples or os.path.join(os.getcwd(), "examples")
    CASES_RUN[:] = [c for g in groups for c in cases(args.fast) if c.group == g]
    if args.cases:
        names = args.cases.split(",")
        missing = [n for n in names if n not in {c.name for c in CASES_RUN}]
        if missing:
            parser.error(f"--cases: no run named {', '.join(missing)} in the groups {args.only}")
        CASES_RUN[:] = [c for c in CASES_RUN if c.name in names]
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    results_file = os.path.join(out, "results.json")
    results = json.load(open(results_file)) if os.path.exists(results_file) else {}
    for index, case in enumerate([] if args.report else CASES_RUN, 1):
        seconds, error = run_case(case, examples, out, args.np, index, len(CASES_RUN))
        results[case.name] = {"variables": case.variables, "seconds": seconds, "error": error,
                              "ranks": args.np,
                              "outputs": {str(t): v for t, v in score(case, os.path.join(out, case.name)).items()}}
        with open(results_file, "w") as f:
            json.dump(results, f, indent=1)
    # the table and figures cover every run in the folder, of this and of earlier invocations
    CASES_RUN[:] = [c for c in cases(args.fast) if c.name in results]
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table({c.name: results[c.name] for c in CASES_RUN}))
    if not args.no_figures:
        figures(out, results)
    print(f"wrote {os.path.join(out, 'table.md')} and {results_file}")
    return results
