"""Head-on collision of two cold streams at Mach 10 (examples/collision/in.collision):
finite, energy-conserving, post-shock density at the Rankine-Hugoniot value."""

import os

import numpy as np
import pytest

from conftest import EXAMPLES, run_example
from sphgodunov.couette import read_dump
from sphgodunov.riemann import sample

INPUT = os.path.join(EXAMPLES, "collision", "in.collision")
GAMMA = 5.0 / 3.0
P0 = 0.1 ** 2 / GAMMA


@pytest.fixture(scope="module")
def collisions(tmp_path_factory):
    folder = tmp_path_factory.mktemp("collision")
    result = {}
    for scheme in ("gsph2", "gsph1", "sph"):
        last = run_example(INPUT, {"scheme": scheme, "out": folder})
        result[scheme] = (read_dump(str(folder / f"collision_{scheme}_100.dump")), last)
    return result


# Measured at n = 100, t = 0.2 (Rankine-Hugoniot density 3.9343 from the exact Riemann problem):
#            mean rho, 0.02 < |x| < 0.05   penetration of the contact plane x = 0
#   gsph2    3.8721 (-1.6%)                1.19e-2 (1.2 particle spacings)
#   gsph1    3.7869 (-3.7%)                1.22e-2
#   sph      3.9050 (-0.7%)                -1.1e-3 (none)
PLATEAU = {"gsph2": 3.8721, "gsph1": 3.7869, "sph": 3.9050}


@pytest.mark.parametrize("scheme", ["gsph2", "gsph1", "sph"])
def test_collision_post_shock_density(collisions, scheme):
    dump, last = collisions[scheme]
    assert np.all(np.isfinite(dump["vx"])) and np.all(np.isfinite(dump["d_u"]))
    exact = sample([1e-6], (1.0, 1.0, P0), (1.0, -1.0, P0), GAMMA)[0][0]
    assert exact == pytest.approx(3.93434, abs=1e-5)
    plateau = dump["d_rho"][(np.abs(dump["x"]) > 0.02) & (np.abs(dump["x"]) < 0.05)].mean()
    assert abs(plateau / exact - 1.0) < abs(PLATEAU[scheme] / exact - 1.0) + 0.005
    assert last["v_etot"] == pytest.approx(0.040728994, rel=1e-7)   # total energy, exact


def test_collision_contact_plane(collisions):
    """Artificial viscosity keeps the streams apart; GSPH lets the first layer through by about
    one spacing (the Gaussian pair force vanishes as two particles of a row meet)."""
    for scheme, limit in (("sph", 0.0), ("gsph2", 0.0125), ("gsph1", 0.0125)):
        dump, _ = collisions[scheme]
        left, right = dump["type"] == 1, dump["type"] == 2
        penetration = max(dump["x"][left].max(), -dump["x"][right].min())
        assert penetration < limit, scheme
    _, last = collisions["gsph2"]
    assert last["c_safeguards[1]"] == 0 and last["c_safeguards[2]"] == 0
