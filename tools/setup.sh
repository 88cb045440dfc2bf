#!/usr/bin/env bash
# Creates .venv with the pinned host LAMMPS wheel, its MPICH, Eigen and the test tools
# (requirements.txt), then builds the plugin against that host and installs it into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-build-isolation --no-deps \
  --force-reinstall .
.venv/bin/python -c "import sphgodunov, os; assert os.path.exists(sphgodunov.plugin_file())"
