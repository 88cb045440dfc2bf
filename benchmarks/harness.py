# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The one harness of the benchmarks and the error-against-time studies: running lmp (an input
file, a script given as text, an example in its folder; on N ranks), parsing its log (LOOP,
loop_totals, last_loop), the periodic shear lattice, the median of repeats, the rows of a study
(run or read back). Tables and plots are in pareto.py."""

import json
import os
import re
import statistics
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "python"))
LOOP = re.compile(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
LONG_RUN = 20.0    # seconds: runs longer than this are timed once (their noise is small)

# n x n particles at the cell centres of a periodic unit square, rho = 1, v_x = A sin(k y)
SHEAR_LATTICE = """
units lj
dimension {dimension}
boundary p p p
atom_style {atom_style}
comm_modify vel yes
lattice {lattice} {density} origin 0.5 0.5 {zorigin}
region box block 0 1 0 1 {zlo} {zhi} units box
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


def shear_lattice(n, atom_style="atomic", amplitude=0.01, k="2*PI", dims=2):
    """The fields of SHEAR_LATTICE for n^dims particles (a square lattice in the unit square,
    or a cubic one in the unit cube), with the hub's cutoff rc and a step (hub: more keywords
    of fix sph/godunov, none by default)."""
    dx = 1.0 / n
    flat = dims == 2
    return dict(atom_style=atom_style, dimension=dims, lattice="sq" if flat else "sc",
                density=n ** dims, zorigin=0.0 if flat else 0.5, zlo=-0.5 if flat else 0.0,
                zhi=0.5 if flat else 1.0, mass=dx ** dims, skin=0.3 * dx, amplitude=amplitude,
                k=k, rc=3.0 * 2 ** 0.5 * dx * 1.02, hub="")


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


def last_loop(text):
    """(seconds, procs, steps, atoms) of the last run in lmp's output."""
    seconds, procs, steps, atoms = LOOP.findall(text)[-1]
    return float(seconds), int(procs), int(steps), int(atoms)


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


def figure_legend(figure, axes):
    """One legend below a figure's panels for the lines of axes, each label once (the first
    line that has it), in two columns."""
    labels = {}
    for axis in axes:
        for line in axis.get_lines():
            labels.setdefault(line.get_label(), line)
    figure.legend(list(labels.values()), list(labels), loc="lower center", ncol=2, fontsize=9)
