"""Bad input stops with a LAMMPS error that names the command and the value, never a crash."""

import pytest

from conftest import periodic_lattice


def expect_error(lmp, commands, message):
    with pytest.raises(Exception) as caught:
        lmp.commands_string(commands)
    assert message in str(caught.value), str(caught.value)


PAIR = "pair_style sph/viscous/double-sum\npair_coeff * * 0.1\n"

# 20 random atoms in a 2d box, no SPH styles yet
RANDOM_ATOMS = """
units lj
dimension 2
atom_style atomic
comm_modify vel yes
region box block 0 1 0 1 -0.5 0.5
create_box 1 box
create_atoms 1 random 20 4711 box
mass 1 1.0
"""


@pytest.mark.parametrize("commands, message", [
    ("pair_style sph/viscous/double-sum\npair_coeff * * -0.1",
     "kinematic viscosity must be >= 0, not -0.1"),
    ("pair_style sph/viscous/double-sum\npair_coeff * *", "takes I J nu, got 2 arguments"),
    ("pair_style sph/viscous/double-sum gradient", "Illegal pair_style sph/viscous/double-sum gradient"),
    ("pair_style sph/viscous/double-sum colour red", "Unknown pair style sph/viscous/double-sum keyword: colour"),
    ("pair_style sph/viscous/double-sum volume cubic", "volume must be linear or point, not cubic"),
    ("pair_style sph/viscous/double-sum nu 0.3", "nu takes an atom-style variable v_name, not 0.3"),
    ("fix int all sph/godunov/integrate cvisc -1", "cvisc must be > 0, not -1"),
    ("fix int all sph/godunov/integrate speed 2", "Unknown fix sph/godunov/integrate keyword: speed"),
    ("fix b all sph/godunov/block vz 0.1", "vz must be 0 in a 2d simulation"),
    ("fix b all sph/godunov/block density none", "density must be fixed or summation, not none"),
])
def test_bad_arguments(lmp, commands, message):
    periodic_lattice(lmp, 8)
    expect_error(lmp, commands, message)


@pytest.mark.parametrize("commands, message", [
    ("fix s all sph/godunov", "requires the cutoff keyword"),
    ("fix s all sph/godunov cutoff", "Illegal fix sph/godunov cutoff"),
    ("fix s all sph/godunov cutoff 0.1 kernel cubic", "kernel must be gaussian or spline, not cubic"),
    ("fix s all sph/godunov cutoff -0.1", "cutoff must be > 0, not -0.1"),
    ("group half id <= 10\nfix s half sph/godunov cutoff 0.1", "must use group all, not half"),
])
def test_bad_hub_arguments(lmp, commands, message):
    lmp.commands_string(RANDOM_ATOMS)
    expect_error(lmp, commands, message)


def test_smoothing_length_beyond_cutoff(lmp):
    periodic_lattice(lmp, 16)
    # h = 2 dx needs a support of 3 sqrt(2) 2 dx = 0.53 > the cutoff 0.27 of eta = 1
    expect_error(lmp, "fix sph all sph/godunov cutoff 0.27 eta 2.0\n" + PAIR + "run 0",
                 "raise the cutoff of fix sph/godunov")


def test_pair_style_without_hub(lmp):
    lmp.commands_string(RANDOM_ATOMS)
    expect_error(lmp, PAIR + "run 0", "Pair style sph/viscous/double-sum requires fix sph/godunov")


def test_integrator_without_hub(lmp):
    lmp.commands_string(RANDOM_ATOMS + "pair_style zero 0.1\npair_coeff * *\n"
                        "fix int all sph/godunov/integrate\n")
    expect_error(lmp, "run 0", "Fix sph/godunov/integrate requires fix sph/godunov")


def test_ghost_velocities_required(lmp):
    periodic_lattice(lmp, 8)
    expect_error(lmp, "comm_modify vel no\n" + PAIR + "run 0", "use comm_modify vel yes")


def test_unknown_and_wrong_nu_variable(lmp):
    periodic_lattice(lmp, 8)
    expect_error(lmp, "pair_style sph/viscous/double-sum nu v_missing\npair_coeff * * 0.1\nrun 0",
                 "variable missing for nu does not exist")
    expect_error(lmp, "variable c equal 0.1\npair_style sph/viscous/double-sum nu v_c\n"
                      "pair_coeff * * 0.1\nrun 0", "variable c for nu is not atom-style")


def test_negative_nu_from_variable(lmp):
    periodic_lattice(lmp, 8)
    expect_error(lmp, "variable nuv atom 0.1-x\npair_style sph/viscous/double-sum nu v_nuv\n"
                      "pair_coeff * * 0.1\nrun 0", "it must be >= 0")


def test_pair_coeff_must_name_one_type(lmp):
    lmp.commands_string("""
        units lj
        dimension 2
        atom_style atomic
        region box block 0 1 0 1 -0.5 0.5
        create_box 2 box
        fix s all sph/godunov cutoff 0.1
    """)
    expect_error(lmp, "pair_style sph/viscous/double-sum\npair_coeff 1 2 0.1",
                 "I and J must name the same types, not 1 2")


def test_block_atoms_are_not_fluid(lmp):
    periodic_lattice(lmp, 8)
    expect_error(lmp, PAIR + "fix int all sph/godunov/integrate\n"
                      "fix wall all sph/godunov/block vx 0.0\nset group all d_rho 1.0\nrun 0",
                 "block atoms must not be integrated as fluid")


def test_frozen_block_needs_a_density(lmp):
    periodic_lattice(lmp, 8)
    expect_error(lmp, PAIR + "fix wall all sph/godunov/block vx 0.0\nrun 0",
                 "keeps its density but has d_rho = 0")
