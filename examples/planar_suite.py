#!/usr/bin/env python3
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The planar validation suite of Cha & Wood Sec. 4 (docs/validation.md): every Couette,
high-Re and two-layer run, scored against eqs. (26), (33), (37)-(38), with figures and a
Markdown table in one folder.

usage: .venv/bin/python examples/planar_suite.py --out results [--fast] [--np 2]
       [--only couette,high_re,re_sweep,two_layers,density_contrast,numerical_viscosity]
       [--report]
  --fast: reduced resolution, a few minutes (what the test suite runs)
  --report: run nothing; the table and figures of the runs already in --out
"""

import os

from sphgodunov.planar_suite import main

if __name__ == "__main__":
    main(examples=os.path.dirname(os.path.abspath(__file__)))
