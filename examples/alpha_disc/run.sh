#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Sets up .venv (tools/setup.sh), makes the steady alpha disc, runs it and draws its figure.
#   ALPHA (0.1), CS (0.1), PARTICLES (10000), NP (1) MPI ranks
# Writes examples/alpha_disc/disc.data, log.alpha_disc, out/ and alpha_disc.png.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bash "$top/tools/setup.sh"
cd "$top/examples/alpha_disc"
"$top/.venv/bin/python" -m sphgodunov.disc alpha --out disc.data --particles "${PARTICLES:-10000}" \
  --alpha "${ALPHA:-0.1}" --cs "${CS:-0.1}" --atom-style sphere
"$top/.venv/bin/mpirun" -np "${NP:-1}" "$top/.venv/bin/lmp" -in in.alpha_disc -log log.alpha_disc \
  -var alpha "${ALPHA:-0.1}" -var cs "${CS:-0.1}" -var data disc.data -var out out
"$top/.venv/bin/python" plot_alpha_disc.py --out out --png alpha_disc.png
