#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Sets up .venv (tools/setup.sh), makes the 3D ring, runs it and draws its figure.
#   NU (5e-4) viscosity, PARTICLES (100000), HCAP (0.035: 99% of h at 1e5 particles; about
#   0.05 (2e4/PARTICLES)^(1/3) at other counts), NP (1) MPI ranks
# Writes examples/ring3d/ring3d.data, log.ring3d, out/ring_<tau>.dump and ring3d.png.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bash "$top/tools/setup.sh"
cd "$top/examples/ring3d"
"$top/.venv/bin/python" -m sphgodunov.disc ring --dimension 3 --out ring3d.data \
  --particles "${PARTICLES:-100000}" --nu "${NU:-5e-4}" --cs 0.05
"$top/.venv/bin/mpirun" -np "${NP:-1}" "$top/.venv/bin/lmp" -in in.ring3d -log log.ring3d \
  -var nu "${NU:-5e-4}" -var data ring3d.data -var hcap "${HCAP:-0.035}" -var rkl2 8 \
  -var cvisc 0.5 -var out out -var tauout 0.016 0.03 0.054
"$top/.venv/bin/python" plot_ring3d.py --out out --png ring3d.png
