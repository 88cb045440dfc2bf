# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""The usage lines of README.md run as written, from examples/couette as the README says (in a
copy of it, so that their output stays out of the checkout)."""

import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import EXAMPLES, REPO, mpirun


def usage_section():
    text = open(os.path.join(REPO, "README.md")).read()
    return text.split("## Using it")[1].split("\n## ")[0]


def shell_lines():
    """The indented command lines of the section, without their trailing comments."""
    return [line.split("#")[0].strip() for line in usage_section().splitlines()
            if re.match(r"    (lmp|mpirun) ", line)]


def python_snippet():
    return usage_section().split("```python\n")[1].split("```")[0]


@pytest.fixture
def couette_folder(tmp_path):
    folder = tmp_path / "couette"
    shutil.copytree(os.path.join(EXAMPLES, "couette"), folder,
                    ignore=shutil.ignore_patterns("out", "log.*", "*.png"))
    return folder


def test_the_section_has_the_lines_this_test_runs():
    assert len(shell_lines()) == 2 and "lmp.file(" in python_snippet()


@pytest.mark.mpi
@pytest.mark.parametrize("index", [0, 1])
def test_readme_command_runs_as_written(couette_folder, index):
    words = shell_lines()[index].split()
    programs = {"lmp": os.path.join(os.path.dirname(sys.executable), "lmp"), "mpirun": mpirun()}
    command = [programs.get(word, word) for word in words]
    result = subprocess.run(command, cwd=couette_folder, capture_output=True, text=True,
                            timeout=600)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    assert "WARNING" not in result.stdout
    assert os.path.exists(couette_folder / "out" / "profile_0.15.dump")


def test_readme_python_snippet_runs_as_written(couette_folder):
    result = subprocess.run([sys.executable, "-c", python_snippet()], cwd=couette_folder,
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    assert os.path.exists(couette_folder / "out" / "profile_0.5.dump")
