#!/usr/bin/env bash
# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
# The test command: set up .venv from scratch if needed (tools/setup.sh), then run the suite,
# MPI tests on 2 and 3 ranks included, on 2 pytest workers (pytest-xdist; one test file stays
# on one worker, so the files' shared set-ups run once). Extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
exec .venv/bin/python -m pytest -ra -n 2 --dist loadfile "$@"
