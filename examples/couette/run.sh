#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Sets up .venv (tools/setup.sh), runs the Couette example of Fig. 1 and draws it.
#   N (50) particles across the gap (the paper: 100), NU (0.1) viscosity, NP (2) MPI ranks,
#   TEND (0.5) in t_nu
# Writes examples/couette/log.couette, out/profile_<t>.dump and couette.png.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bash "$top/tools/setup.sh"
cd "$top/examples/couette"
"$top/.venv/bin/mpirun" -np "${NP:-2}" "$top/.venv/bin/lmp" -in in.couette -log log.couette \
  -var n "${N:-50}" -var nu "${NU:-0.1}" -var tend "${TEND:-0.5}" -var out out
"$top/.venv/bin/python" plot_couette.py --out out --png couette.png
