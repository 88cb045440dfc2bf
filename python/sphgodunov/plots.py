# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Figures of the examples: matplotlib without a display, and one way to write them."""

try:
    import matplotlib
except ImportError as missing:
    raise SystemExit('the plot scripts need matplotlib: pip install "sphgodunov[plot]" (or '
                     'pip install ".[plot]" in the checkout)') from missing

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the examples draw with it)


# the readable names of the schemes of examples/sod, collision and contact (-var scheme)
SCHEME_NAMES = {
    "gsph2": "GSPH order 2", "gsph1": "GSPH order 1", "gph": "GPH (point volumes)",
    "gsph2cubic": "GSPH order 2, cubic volumes", "gsph2pairwise": "GSPH order 2, pairwise limiter",
    "gsph2minmod": "GSPH order 2, minmod limiter", "gsph2hllc": "GSPH order 2, HLLC",
    "gsph1hllc": "GSPH order 1, HLLC", "sph": "standard SPH (alpha 1, beta 2)",
    "lammps-sph": "LAMMPS sph/idealgas",
}


def series_name(dump, prefix):
    """'GSPH order 2, n = 200' for the snapshot PREFIX<scheme>_<n>.dump of an example"""
    import os
    scheme, _, n = os.path.basename(dump)[len(prefix):-len(".dump")].rpartition("_")
    return f"{SCHEME_NAMES.get(scheme, scheme)}, n = {n}"


def save(fig, png, legend_axis=None, dpi=130, legend_outside=False, legend_below=False):
    """Lay the figure out, add the legend of legend_axis (if given: in it, beside it with
    legend_outside, or under all the panels with legend_below, where it cannot cover the
    data), write it to png."""
    rect = (0.0, 0.0, 1.0, 1.0)
    if legend_axis is not None and legend_below:
        handles, labels = legend_axis.get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=min(len(labels), 4))
        rect = (0.0, 0.09, 1.0, 1.0)
    elif legend_axis is not None and legend_outside:
        legend_axis.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    elif legend_axis is not None:
        legend_axis.legend(fontsize=8)
    fig.tight_layout(rect=rect)
    fig.savefig(png, dpi=dpi)
    print(f"wrote {png}")


def velocity_profiles(data, exact, title, vmax, png, score):
    """v_x against y of the fluid particles of each snapshot {t: dump} (points) with the
    exact solution exact(y, t) (lines), y from 0 to 1, v_x from 0 to vmax; prints each
    snapshot's score(profile, t) line."""
    import numpy as np
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    y_line = np.linspace(0.0, 1.0, 400)
    for t, profile in data.items():
        ax.plot(profile["vx"], profile["y"], "k.", ms=1.5)
        ax.plot(exact(y_line, t), y_line, "r-", lw=1)
        print(score(profile, t))
    ax.set_xlabel(r"$v_x$")
    ax.set_ylabel(r"$y$")
    ax.set_title(title + "\n" + r"particles (points), exact (lines) at $t/t_\nu$ = "
                 + ", ".join(f"{t:g}" for t in data), fontsize=9)
    ax.set_xlim(0.0, vmax)
    ax.set_ylim(0.0, 1.0)
    save(fig, png, dpi=150)
