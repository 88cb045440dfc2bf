#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# Creates .venv with the pinned host LAMMPS wheel, its MPICH, Eigen and the test tools
# (requirements.txt), then builds the plugin against that host and installs it into .venv.
# Each step runs again only when what it depends on changed since it last ran (a checksum of
# its inputs kept in .venv), so that a second call takes a second.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { echo "setup: $*"; }
checksum() { find "$@" -type f ! -name '*.pyc' -print0 | sort -z | xargs -0 sha256sum | sha256sum | cut -d' ' -f1; }
if [ ! -x .venv/bin/python ]; then
  say "creating .venv with $(python3 --version)"
  python3 -m venv .venv
fi

tools_sum=$(checksum requirements.txt)
if [ "$(cat .venv/.tools-checksum 2>/dev/null)" != "$tools_sum" ]; then
  say "installing the pinned host and tools (requirements.txt: lammps, mpich, cmeel-eigen, ...)"
  .venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
  echo "$tools_sum" > .venv/.tools-checksum
else
  say "the pinned host and tools are installed (requirements.txt unchanged)"
fi

plugin_sum=$(checksum requirements.txt pyproject.toml CMakeLists.txt src python)
plugin=$(.venv/bin/python -c 'import sphgodunov; print(sphgodunov.plugin_file())' 2>/dev/null || true)
if [ "$(cat .venv/.plugin-checksum 2>/dev/null)" != "$plugin_sum" ] || [ ! -f "$plugin" ]; then
  say "building the plugin against the lammps wheel and installing it into .venv (about a minute)"
  .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-build-isolation \
    --no-deps --force-reinstall .
  .venv/bin/python -c "import sphgodunov, os; assert os.path.exists(sphgodunov.plugin_file())"
  echo "$plugin_sum" > .venv/.plugin-checksum
else
  say "the plugin is up to date with the sources (src, python, CMakeLists.txt unchanged)"
fi
say "done: $(.venv/bin/python -c 'import sphgodunov; print(sphgodunov.plugin_file())')"
