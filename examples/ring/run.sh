#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Sets up .venv (tools/setup.sh), makes the ring of Sec. 5, runs it and draws Fig. 8.
#   NU (3e-3) viscosity, PARTICLES (10410), NP (1) MPI ranks
# Writes examples/ring/ring.data, log.ring, out/ring_<tau>.dump, ring.png and ring_map.png.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bash "$top/tools/setup.sh"
cd "$top/examples/ring"
"$top/.venv/bin/python" -m sphgodunov.disc ring --out ring.data --particles "${PARTICLES:-10410}" \
  --nu "${NU:-3e-3}" --atom-style sphere
"$top/.venv/bin/mpirun" -np "${NP:-1}" "$top/.venv/bin/lmp" -in in.ring -log log.ring \
  -var nu "${NU:-3e-3}" -var data ring.data -var out out
"$top/.venv/bin/python" plot_ring.py --out out --png ring.png --map ring_map.png
