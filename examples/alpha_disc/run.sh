#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Sets up .venv (tools/setup.sh), makes the steady alpha disc, runs it and draws its figure.
#   ALPHA (0.1), CS (0.1), PARTICLES (10000; 20000 in 3D), NP (1) MPI ranks,
#   DIMENSION (2; 3 for the disc in vertical balance, run with eta 0.8 and hcap 0.06),
#   SHOCK (yes; no: GSPH second order everywhere, as docs/disc.md's 3D figure)
# Writes examples/alpha_disc/disc.data, log.alpha_disc, out/ and alpha_disc.png.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bash "$top/tools/setup.sh"
cd "$top/examples/alpha_disc"
dimension="${DIMENSION:-2}"
if [ "$dimension" = 3 ]; then
  particles="${PARTICLES:-20000}"; shape=(-var dimension 3 -var eta 0.8 -var hcap 0.06)
else
  particles="${PARTICLES:-10000}"; shape=()
fi
"$top/.venv/bin/python" -m sphgodunov.disc alpha --out disc.data --particles "$particles" \
  --alpha "${ALPHA:-0.1}" --cs "${CS:-0.1}" --atom-style sphere --dimension "$dimension"
"$top/.venv/bin/mpirun" -np "${NP:-1}" "$top/.venv/bin/lmp" -in in.alpha_disc -log log.alpha_disc \
  -var alpha "${ALPHA:-0.1}" -var cs "${CS:-0.1}" -var data disc.data -var out out \
  -var shock "${SHOCK:-yes}" "${shape[@]}"
"$top/.venv/bin/python" plot_alpha_disc.py --out out --png alpha_disc.png
