#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Sets up .venv (tools/setup.sh), runs the Poiseuille example and its LAMMPS twin, draws both.
#   N (32) particles across the gap, NU (0.1) viscosity, NP (1) MPI ranks, TEND (1.0) in t_nu
# Writes log.poiseuille, log.lammps-sph, out/ and out_lammps-sph/, poiseuille.png and
# poiseuille-lammps-sph.png.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bash "$top/tools/setup.sh"
cd "$top/examples/poiseuille"
settings=(-var n "${N:-32}" -var nu "${NU:-0.1}" -var tend "${TEND:-1.0}")
"$top/.venv/bin/mpirun" -np "${NP:-1}" "$top/.venv/bin/lmp" -in in.poiseuille -log log.poiseuille \
  "${settings[@]}" -var out out
"$top/.venv/bin/mpirun" -np "${NP:-1}" "$top/.venv/bin/lmp" -in in.poiseuille.lammps-sph \
  -log log.lammps-sph "${settings[@]}" -var out out_lammps-sph
"$top/.venv/bin/python" plot_poiseuille.py --out out --png poiseuille.png
"$top/.venv/bin/python" plot_poiseuille.py --out out_lammps-sph --png poiseuille-lammps-sph.png
