"""Contact discontinuity with density contrast 4 in pressure balance (examples/contact):
the pressure blip and the spurious velocities of GSPH against standard SPH."""

import os

import pytest

from conftest import EXAMPLES, run_example

INPUT = os.path.join(EXAMPLES, "contact", "in.contact")


@pytest.fixture(scope="module")
def contacts(tmp_path_factory):
    folder = tmp_path_factory.mktemp("contact")
    result = {}
    for scheme in ("gsph2", "gsph2cubic", "gsph1", "sph"):
        result[scheme] = run_example(INPUT, {"scheme": scheme, "out": folder})
    return result


# Measured at n = 32, t = 0.5 (about 0.65 sound crossings of the light layer):
#            pressure blip   kinetic energy   largest speed     largest speed
#            max|p - 1|      at t = 0.5       over the run      at t = 0.5
#   gsph2    3.97e-2         1.800e-4         1.441e-1          2.83e-2
#   cubic    3.81e-2         6.488e-5         8.30e-2           2.15e-2    (gsph2, volume cubic)
#   gsph1    3.39e-2         1.230e-4         1.224e-1          2.12e-2
#   sph      1.686e-1        3.169e-4         1.666e-1          2.47e-2
# The spurious velocities start at the two contacts in the first steps (the summation density
# smooths the jump, and at uniform p neither scheme's pressure force vanishes there) and then
# run off as sound waves. GSPH's blip is 4x smaller, its kinetic energy (rms spurious speed)
# and the largest speed of the run smaller; the largest single speed left at t = 0.5 is, for
# second-order GSPH with linear V^2, 14% above standard SPH's (it sits in the dense rows next to
# the contacts). The cubic V^2, which follows the density across the jump, is below standard
# SPH in every measure: kinetic energy 4.9x, peak speed 2.0x, final largest speed 1.15x.
# Thresholds: the measured values + 2%.
def blip(last):
    return max(last["c_pmax"] - 1.0, 1.0 - last["c_pmin"])


def test_gsph_pressure_blip_is_smaller(contacts):
    assert blip(contacts["gsph2"]) < 0.0405
    assert blip(contacts["gsph1"]) < 0.0346
    assert blip(contacts["sph"]) > 0.165
    assert blip(contacts["gsph2"]) < 0.3 * blip(contacts["sph"])
    assert blip(contacts["gsph2cubic"]) < 0.0389


def test_gsph_spurious_kinetic_energy_is_smaller(contacts):
    assert contacts["gsph2"]["KinEng"] < 1.84e-4
    assert contacts["gsph1"]["KinEng"] < 1.26e-4
    assert contacts["gsph2"]["KinEng"] < 0.6 * contacts["sph"]["KinEng"]
    assert contacts["gsph2"]["c_vmax"] < 2.9e-2 and contacts["sph"]["c_vmax"] < 2.55e-2
    cubic, standard = contacts["gsph2cubic"], contacts["sph"]
    assert cubic["KinEng"] < 6.7e-5 and cubic["c_vmax"] < 2.2e-2
    assert cubic["KinEng"] < 0.25 * standard["KinEng"] and cubic["c_vmax"] < 0.88 * standard["c_vmax"]


def test_gsph_peak_spurious_speed_is_smaller(contacts):
    assert contacts["gsph2"]["v_vpeak"] < 1.46e-1
    assert contacts["gsph1"]["v_vpeak"] < 1.25e-1
    assert contacts["sph"]["v_vpeak"] > 1.64e-1
    assert contacts["gsph2"]["v_vpeak"] < 0.9 * contacts["sph"]["v_vpeak"]
    assert contacts["gsph2cubic"]["v_vpeak"] < 8.5e-2
    assert contacts["gsph2cubic"]["v_vpeak"] < 0.55 * contacts["sph"]["v_vpeak"]


def test_contact_conserves_energy(contacts):
    for last in contacts.values():
        # ke 0 + sum m u at t = 0 (u from the summation density), exact
        assert last["v_etot"] == pytest.approx(1.4826698172, rel=1e-10)
