# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Figures of the examples: matplotlib without a display, and one way to write them."""

try:
    import matplotlib
except ImportError as missing:
    raise SystemExit('the plot scripts need matplotlib: pip install "sphgodunov[plot]" (or '
                     'pip install ".[plot]" in the checkout)') from missing

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the examples draw with it)


def save(fig, png, legend_axis=None, dpi=130):
    """Lay the figure out, add the legend to legend_axis (if given), write it to png."""
    if legend_axis is not None:
        legend_axis.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=dpi)
    print(f"wrote {png}")
