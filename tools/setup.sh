#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Creates .venv with the pinned host LAMMPS wheel, its MPICH, Eigen and the test tools
# (requirements.txt), then builds the plugin against that host and installs it into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "setup: $*"; }
if [ ! -x .venv/bin/python ]; then
  say "creating .venv with $(python3 --version)"
  python3 -m venv .venv
fi
say "installing the pinned host and tools (requirements.txt: lammps, mpich, cmeel-eigen, ...)"
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
say "building the plugin against the lammps wheel and installing it into .venv (about a minute)"
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-build-isolation --no-deps \
  --force-reinstall .
.venv/bin/python -c "import sphgodunov, os; assert os.path.exists(sphgodunov.plugin_file())"
say "done: $(.venv/bin/python -c 'import sphgodunov; print(sphgodunov.plugin_file())')"
