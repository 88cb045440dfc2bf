# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""What the benchmarks and the error-against-time studies share: running lmp and timing its
loop, the periodic shear lattice, the median of repeats, the rows of a study (run or read back),
the side-by-side ratios against a reference curve, the orders of convergence, and the Pareto
plot with the error against resolution beside it."""

import json
import os
import re
import statistics
import subprocess
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "python"))
LOOP = re.compile(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
LONG_RUN = 20.0    # seconds: runs longer than this are timed once (their noise is small)

# n x n particles at the cell centres of a periodic unit square, rho = 1, v_x = A sin(k y)
SHEAR_LATTICE = """
units lj
dimension 2
boundary p p p
atom_style {atom_style}
comm_modify vel yes
lattice sq {density} origin 0.5 0.5 0.0
region box block 0 1 0 1 -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
mass 1 {mass}
neighbor {skin} bin
variable vx atom {amplitude}*sin({k}*y)
velocity all set v_vx 0 0 units box
"""
# our styles on it at a fixed step: the hub at the mutually smoothed Gaussian's support
FIXED_STEP_RUN = """
fix sph all sph/godunov cutoff {rc} eta 1.0 {hub}
set group all d_u 0.9
{pair}
fix int all sph/godunov/integrate adapt no
{extra}
timestep {dt}
thermo {steps}
run {steps}
"""


def shear_lattice(n, atom_style="atomic", amplitude=0.01, k="2*PI"):
    """The fields of SHEAR_LATTICE for n x n particles, with the hub's cutoff rc and a step
    (hub: more keywords of fix sph/godunov, none by default)."""
    dx = 1.0 / n
    return dict(atom_style=atom_style, density=n * n, mass=dx * dx, skin=0.3 * dx,
                amplitude=amplitude, k=k, rc=3.0 * 2 ** 0.5 * dx * 1.02, hub="")


def run_script(text, ranks=1):
    """Run an input script given as text; returns lmp's output."""
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "in.script")
        with open(path, "w") as f:
            f.write(text)
        return lmp(["-in", path, "-log", "none", "-nocite"], folder, ranks=ranks)


def study_rows(rows_file, cells, measure, repeat):
    """The rows of a study: read back from rows_file (JSON lines) if given, else measured,
    each of cells (setting, n) as measure(setting, n) -> (seconds, row fields), the median
    of repeat timings, printed as JSON lines as they come."""
    if rows_file:
        with open(rows_file) as f:
            return [json.loads(line) for line in f if line.startswith("{")]
    rows = []
    for setting, n in cells:
        seconds, fields = timed(lambda: measure(setting, n), repeat)
        row = {"setting": setting, "n": n, "seconds": seconds, **fields}
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows


def lmp(arguments, cwd, ranks=1):
    """The output of the wheel's lmp with these arguments (under mpirun for ranks > 1)."""
    cmd = [os.path.join(os.path.dirname(sys.executable), "lmp")] + list(arguments)
    if ranks > 1:
        cmd = [os.path.join(os.path.dirname(sys.executable), "mpirun"), "-np", str(ranks)] + cmd
    return subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=cwd).stdout


def run_example(folder, input_file, variables, out, ranks=1):
    """lmp's output of an example input run in its folder on ranks MPI ranks, its output
    folder -var out set to out and the other -var NAME VALUE pairs from variables."""
    arguments = ["-in", input_file, "-log", "none", "-nocite", "-var", "out", out]
    for key, value in variables.items():
        arguments += ["-var", key, str(value)]
    return lmp(arguments, folder, ranks)


def loop_totals(text):
    """Loop seconds (all runs of the input), atoms, steps."""
    loops = LOOP.findall(text)
    return (sum(float(loop[0]) for loop in loops), int(loops[-1][3]),
            sum(int(loop[2]) for loop in loops))


def timed(run, repeat):
    """run() -> (seconds, result); the median seconds of up to repeat calls (one call if it
    takes longer than LONG_RUN) and the last result."""
    times = []
    while len(times) < repeat:
        seconds, result = run()
        times.append(seconds)
        if seconds > LONG_RUN:
            break
    return statistics.median(times), result


def interpolate_loglog(x, xs, ys):
    """y at x on the log-log polyline through (xs, ys), or None outside it."""
    order = np.argsort(xs)
    xs, ys = np.log(np.asarray(xs)[order]), np.log(np.asarray(ys)[order])
    if not xs[0] <= np.log(x) <= xs[-1]:
        return None
    return float(np.exp(np.interp(np.log(x), xs, ys)))


def ratio_table(rows, reference):
    """Markdown: for each row not of the reference setting, the reference's error at the row's
    time over the row's error, and the reference's time at the row's error over the row's."""
    ref = [r for r in rows if r["setting"] == reference]
    if not ref:
        return f"(no rows of {reference})"
    rt, re_ = [r["seconds"] for r in ref], [r["error"] for r in ref]
    lines = [f"| setting | n | error ratio at equal time ({reference} / ours) | "
             f"time ratio at equal error |", "|---|---|---|---|"]
    for r in rows:
        if r["setting"] == reference:
            continue
        at_time = interpolate_loglog(r["seconds"], rt, re_)
        at_error = interpolate_loglog(r["error"], re_, rt)
        accuracy = f"{at_time / r['error']:.2g}" if at_time else "beyond"
        speed = f"{at_error / r['seconds']:.2g}" if at_error else "beyond"
        lines.append(f"| {r['setting']} | {r['n']} | {accuracy} | {speed} |")
    return "\n".join(lines)


def convergence_table(rows, spacing=lambda n: 1.0 / n):
    """Markdown: for each setting over resolution, the order of convergence between successive
    resolutions, log(e1/e2) / log(dx1/dx2) with dx = spacing(n), and the least-squares order
    over all of them."""
    lines = ["| setting | resolutions | order between successive ones | fitted order |",
             "|---|---|---|---|"]
    for name in dict.fromkeys(r["setting"] for r in rows):
        mine = sorted((r for r in rows if r["setting"] == name), key=lambda r: r["n"])
        if len(mine) < 2:
            continue
        dx = np.log([spacing(r["n"]) for r in mine])
        error = np.log([r["error"] for r in mine])
        steps = ", ".join(f"{(error[k] - error[k + 1]) / (dx[k] - dx[k + 1]):.2f}"
                          for k in range(len(mine) - 1))
        fitted = np.polyfit(dx, error, 1)[0]
        lines.append(f"| {name} | {mine[0]['n']} to {mine[-1]['n']} | {steps} | {fitted:.2f} |")
    return "\n".join(lines)


def pareto_plot(rows, settings, png, ylabel, title, reference_prefix="LAMMPS",
                spacing=lambda n: 1.0 / n, spacing_label="particle spacing dx"):
    """Error against wall time (left) and against resolution (right), log-log, one curve per
    setting over resolution."""
    from matplotlib.ticker import NullFormatter
    from sphgodunov.plots import plt, save
    fig, (ax, by_dx) = plt.subplots(1, 2, figsize=(13.0, 4.6),
                                    gridspec_kw={"width_ratios": [1.25, 1.0]})
    for name in settings:
        mine = sorted((r for r in rows if r["setting"] == name), key=lambda r: r["seconds"])
        if not mine:
            continue
        style = "s--" if name.startswith(reference_prefix) else "o-"
        line, = ax.loglog([r["seconds"] for r in mine], [r["error"] for r in mine], style,
                          label=name)
        for r in mine:
            ax.annotate(str(r["n"]), (r["seconds"], r["error"]), fontsize=6,
                        textcoords="offset points", xytext=(3, 3))
        mine.sort(key=lambda r: r["n"])
        by_dx.loglog([spacing(r["n"]) for r in mine], [r["error"] for r in mine], style,
                     color=line.get_color())
    ax.set_xlabel("wall time of the run loop, one core (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    by_dx.xaxis.set_minor_formatter(NullFormatter())    # the minor labels run together
    by_dx.set_xlabel(spacing_label)
    by_dx.set_title("error against resolution", fontsize=9)
    for axis in (ax, by_dx):
        axis.grid(True, which="both", alpha=0.3)
    by_dx.legend(*ax.get_legend_handles_labels(), fontsize=7, loc="upper left",
                 bbox_to_anchor=(1.01, 1.0))
    save(fig, png)


def report(rows, columns, reference, settings, png, ylabel, title, reference_prefix="LAMMPS",
           spacing=lambda n: 1.0 / n, spacing_label="particle spacing dx"):
    """Print the rows as a Markdown table (columns: (header, key, format)), the ratios against
    the reference setting and the orders of convergence, and draw the Pareto plot (dashed: the
    settings whose names start with reference_prefix)."""
    print("| " + " | ".join(header for header, _, _ in columns) + " |")
    print("|" + "---|" * len(columns))
    for r in rows:
        print("| " + " | ".join(format(r[key], spec) for _, key, spec in columns) + " |")
    print()
    print(ratio_table(rows, reference))
    print()
    print(convergence_table(rows, spacing))
    pareto_plot(rows, settings, png, ylabel, title, reference_prefix, spacing, spacing_label)
