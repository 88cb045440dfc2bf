# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Builds and runs the C++ unit tests of the physics headers (no LAMMPS involved)."""

import os
import subprocess
from importlib import metadata

from conftest import REPO


def eigen_include():
    for f in metadata.files("cmeel-eigen") or []:
        if str(f).endswith("Eigen/Core"):
            return os.path.dirname(os.path.dirname(str(f.locate())))
    return "/usr/include/eigen3"


def test_physics_headers(tmp_path):
    exe = tmp_path / "test_physics_headers"
    include = ["-I", os.path.join(REPO, "src", "SPH-GODUNOV")]
    # the batch exp is built as the plugin builds it (CMakeLists.txt), the tests without
    # -ffast-math
    batch = tmp_path / "sph_exp_batch.o"
    subprocess.run(["g++", "-std=c++17", "-O2", "-ffast-math", "-fopenmp-simd", "-c"] + include +
                   [os.path.join(REPO, "src", "SPH-GODUNOV", "sph_exp_batch.cpp"), "-o", str(batch)],
                   check=True)
    # and the rest as the plugin builds them (-fno-math-errno -fno-trapping-math, which let the
    # Riemann batches and the kernel sums vectorise)
    fp_options = ["-fno-math-errno", "-fno-trapping-math"]
    riemann_batch = tmp_path / "sph_riemann_batch.o"
    subprocess.run(["g++", "-std=c++17", "-O2", "-c"] + fp_options + include +
                   [os.path.join(REPO, "src", "SPH-GODUNOV", "sph_riemann_batch.cpp"), "-o",
                    str(riemann_batch)], check=True)
    compile_cmd = (["g++", "-std=c++17", "-O2", "-Wall", "-Wextra", "-Werror"] + fp_options +
                   include + ["-isystem", eigen_include(),
                              os.path.join(REPO, "tests", "unit", "test_physics_headers.cpp"),
                              str(batch), str(riemann_batch), "-o", str(exe)])
    subprocess.run(compile_cmd, check=True)
    result = subprocess.run([str(exe)], capture_output=True, text=True)
    print(result.stdout)
    assert result.returncode == 0, result.stdout
    assert result.stdout.strip().endswith("0 failed")
