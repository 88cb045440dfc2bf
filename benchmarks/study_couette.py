# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Study (not a test): error against wall time on the start-up Couette flow (nu = 0.1,
v0 = 0.1, rms error against eq. (26) at t = 0.05 t_nu), our settings against LAMMPS's
sph/taitwater/morris (examples/couette/in.couette.lammps-sph), each over a factor 8 or more
in particle spacing, interleaved in one invocation on one rank, each time the median of
--repeat runs (one for runs over 20 s; LAMMPS's loop time: the set-up is not counted for
anyone). For our settings
the time step's own error (rms against a run whose time error is negligible: rkl2 2 at a
quarter of the explicit step, second order) is measured at the resolutions up to --dt-check.
Writes a Markdown table and the Pareto plot (docs/figures/couette_pareto.png).

usage: python benchmarks/study_couette.py [--repeat 3] [--quick] [--out DIR]
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "python"))
from sphgodunov.couette import l2_error, profiles  # noqa: E402

COUETTE = os.path.join(REPO, "examples", "couette")
LOOP = re.compile(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
T_OUT, NU = 0.05, 0.1

# name, input file, extra -var pairs, resolutions (fluid particles across the gap)
SETTINGS = [
    ("double sum, explicit (the paper)", "in.couette", {}, [16, 23, 32, 45, 64, 90]),
    # rkl2 with at most 32 stages of cvisc 0.5 and a step of at most 0.002 t_nu, the accuracy
    # limit of the start-up transient (time-step error 2% of the total at n = 32)
    ("double sum corrected, rkl2 32, dtmax 0.002 t_nu", "in.couette",
     {"gradient": "corrected", "rkl2": 32, "cvisc": 0.5, "dtmax": 0.02},
     [16, 23, 32, 45, 64, 90, 128, 181]),
    ("single sum, rkl2 32, dtmax 0.002 t_nu", "in.couette",
     {"viscous": "single-sum", "rkl2": 32, "cvisc": 0.5, "dtmax": 0.02},
     [16, 23, 32, 45, 64, 90, 128, 181]),
    ("LAMMPS sph/taitwater/morris", "in.couette.lammps-sph", {}, [25, 50, 100, 200]),
]
REFERENCE = {"rkl2": 2, "cvisc": 0.03125, "dtmax": 0}
LONG_RUN = 20.0    # seconds: runs longer than this are timed once (their noise is small)


def run(input_file, n, variables):
    """Loop seconds, atoms, steps and the fluid profile at T_OUT of one run."""
    lmp = os.path.join(os.path.dirname(sys.executable), "lmp")
    with tempfile.TemporaryDirectory() as out:
        cmd = [lmp, "-in", input_file, "-log", "none", "-nocite", "-var", "n", str(n),
               "-var", "nu", str(NU), "-var", "tout", str(T_OUT), "-var", "out", out]
        if input_file == "in.couette":
            cmd += ["-var", "tend", str(T_OUT)]
        for key, value in variables.items():
            cmd += ["-var", key, str(value)]
        text = subprocess.run(cmd, capture_output=True, text=True, check=True,
                              cwd=COUETTE).stdout
        profile = profiles(out)[T_OUT]
    loops = LOOP.findall(text)
    seconds = sum(float(loop[0]) for loop in loops)
    return seconds, int(loops[-1][3]), sum(int(loop[2]) for loop in loops), profile


def by_id(profile):
    order = np.argsort(profile["id"])
    return profile["vx"][order]


def study(repeat, quick, dt_check):
    rows = []
    # interleave the settings resolution by resolution, so that drift hits them alike
    for level in range(max(len(s[3]) for s in SETTINGS)):
        for name, input_file, variables, sizes in SETTINGS:
            if level >= len(sizes) or (quick and level > 2):
                continue
            n = sizes[level]
            times = []
            while len(times) < repeat:
                seconds, atoms, steps, profile = run(input_file, n, variables)
                times.append(seconds)
                if seconds > LONG_RUN:
                    break
            row = {"setting": name, "n": n, "atoms": atoms, "steps": steps,
                   "seconds": statistics.median(times), "error": l2_error(profile, T_OUT, NU)}
            if input_file == "in.couette" and n <= dt_check:
                reference = run(input_file, n, {**variables, **REFERENCE})[3]
                row["time_error"] = float(np.sqrt(np.mean((by_id(profile) - by_id(reference))
                                                          ** 2)) / 0.1)
            rows.append(row)
            print(json.dumps(row), flush=True)
    return rows


def interpolate_loglog(x, xs, ys):
    """y at x on the log-log polyline through (xs, ys), or None outside it."""
    order = np.argsort(xs)
    xs, ys = np.log(np.asarray(xs)[order]), np.log(np.asarray(ys)[order])
    if not xs[0] <= np.log(x) <= xs[-1]:
        return None
    return float(np.exp(np.interp(np.log(x), xs, ys)))


def table(rows):
    lines = ["| setting | n | atoms | steps | loop s | rms error / v0 | time-step error |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        dt_err = f"{r['time_error']:.1e}" if "time_error" in r else ""
        lines.append(f"| {r['setting']} | {r['n']} | {r['atoms']} | {r['steps']} | "
                     f"{r['seconds']:.3g} | {r['error']:.2e} | {dt_err} |")
    lammps = [r for r in rows if r["setting"].startswith("LAMMPS")]
    lt, le = [r["seconds"] for r in lammps], [r["error"] for r in lammps]
    lines += ["", "| setting | n | error ratio at equal time (LAMMPS / ours) | "
              "time ratio at equal error (LAMMPS / ours) |", "|---|---|---|---|"]
    for r in rows:
        if r["setting"].startswith("LAMMPS"):
            continue
        at_time = interpolate_loglog(r["seconds"], lt, le)
        # LAMMPS's error falls with time: interpolate its time as a function of its error
        at_error = interpolate_loglog(r["error"], le, lt)
        accuracy = f"{at_time / r['error']:.1f}" if at_time else "outside"
        speed = f"{at_error / r['seconds']:.0f}" if at_error else "outside"
        lines.append(f"| {r['setting']} | {r['n']} | {accuracy} | {speed} |")
    return "\n".join(lines)


def plot(rows, png):
    from sphgodunov.plots import plt, save
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for name, *_ in SETTINGS:
        mine = sorted((r for r in rows if r["setting"] == name), key=lambda r: r["seconds"])
        if not mine:
            continue
        style = "s--" if name.startswith("LAMMPS") else "o-"
        ax.loglog([r["seconds"] for r in mine], [r["error"] for r in mine], style, label=name)
        for r in mine:
            ax.annotate(str(r["n"]), (r["seconds"], r["error"]), fontsize=6,
                        textcoords="offset points", xytext=(3, 3))
    ax.set_xlabel("wall time of the run loop, one core (s)")
    ax.set_ylabel("rms error of v_x against eq. (26), in v0")
    ax.set_title("start-up Couette, nu = 0.1, t = 0.05 t_nu (labels: n)")
    ax.grid(True, which="both", alpha=0.3)
    save(fig, png, legend_axis=ax)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="the three coarsest of each")
    parser.add_argument("--dt-check", type=int, default=45,
                        help="measure the time-step error up to this n")
    parser.add_argument("--out", default=os.path.join(REPO, "docs", "figures"))
    parser.add_argument("--rows", help="a JSON-lines file of rows from an earlier run")
    args = parser.parse_args()
    if args.rows:
        with open(args.rows) as f:
            rows = [json.loads(line) for line in f if line.startswith("{")]
    else:
        rows = study(args.repeat, args.quick, args.dt_check)
    print(table(rows))
    plot(rows, os.path.join(args.out, "couette_pareto.png"))


if __name__ == "__main__":
    main()
