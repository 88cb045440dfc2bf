"""The shock-tube set-ups of the examples and their error norms against the exact solution."""

import numpy as np

from .riemann import sample

SOD = {"left": (1.0, 0.0, 1.0), "right": (0.125, 0.0, 0.1), "gamma": 1.4}


def l1_errors(dump, t, problem=SOD, xmax=0.4):
    """Mean |q - exact| over the particles with |x| < xmax (the region the mirror tube of the
    periodic set-up does not reach), for rho, v_x and p = (gamma - 1) rho u."""
    x = dump["x"]
    inside = np.abs(x) < xmax
    rho, v, p = sample(x[inside] / t, problem["left"], problem["right"], problem["gamma"])
    pressure = (problem["gamma"] - 1.0) * dump["d_rho"] * dump["d_u"]
    return {"rho": float(np.mean(np.abs(dump["d_rho"][inside] - rho))),
            "v": float(np.mean(np.abs(dump["vx"][inside] - v))),
            "p": float(np.mean(np.abs(pressure[inside] - p)))}
