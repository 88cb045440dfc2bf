# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Materials files (potentials/): pair_coeff * * FILE name ... gives each atom type the
parameter of its material, as the numbers would; units, names and missing values are checked."""

import os

import numpy as np
import pytest

from conftest import energy_rate, expect_error, lattice_commands, new_lammps, per_atom, REPO

PAPER = os.path.join(REPO, "potentials", "paper.lj.sph")
FLUIDS_SI = os.path.join(REPO, "potentials", "fluids.si.sph")


def fresh():
    return new_lammps()


def two_materials():
    """A disordered 16 x 16 lattice of two atom types (rows alternate) in a sheared flow."""
    return lattice_commands(16, eta=1.2, margin=1.3).replace("create_box 1 box", "create_box 2 box") + """
        displace_atoms all random 0.005 0.005 0 4471 units box
        variable odd atom (floor(y*16)%2)
        set type 1 type/fraction 2 0.5 9127
        mass 2 0.0039
        variable vx atom 0.2*sin(2*PI*y)
        velocity all set v_vx 0.05 0 units box
        set group all d_u 2.5
        pair_style hybrid/overlay godunov/sph order 2 sph/viscous/double-sum
    """


def forces(coefficients):
    lmp = fresh()
    lmp.commands_string(two_materials() + coefficients + "run 0")
    result = per_atom(lmp, "f"), energy_rate(lmp)
    lmp.close()
    return result


def test_file_gives_the_parameters_the_numbers_give():
    # layer_upper: gamma 5/3, nu 0.1; sod: gamma 1.4, nu 0 (paper.lj.sph); measured identical
    from_file = forces(f"pair_coeff * * godunov/sph {PAPER} layer_upper sod\n"
                       f"pair_coeff * * sph/viscous/double-sum {PAPER} layer_upper sod\n")
    by_hand = forces("pair_coeff * * godunov/sph 1.6666666666666667\npair_coeff 2 2 godunov/sph 1.4\n"
                     "pair_coeff * * sph/viscous/double-sum 0.1\npair_coeff 2 2 sph/viscous/double-sum 0.0\n")
    assert np.abs(from_file[0]).max() > 0.0
    assert np.array_equal(from_file[0], by_hand[0]) and np.array_equal(from_file[1], by_hand[1])


def test_si_file_gives_the_viscosity_of_water():
    # in si units: the viscous step limit 0.125 h^2/nu of a lattice of water is that of
    # nu = 1.0034e-6 m^2/s (measured to 1e-15 relative)
    lmp = fresh()
    dx = 1e-4
    lmp.commands_string(f"""
        units si
        dimension 2
        atom_style atomic
        comm_modify vel yes
        lattice sq {dx} origin 0.5 0.5 0
        region box block 0 {16 * dx} 0 {16 * dx} -0.5 0.5 units box
        create_box 1 box
        create_atoms 1 box
        mass 1 {998.21 * dx * dx}
        neighbor {0.3 * dx} bin
        fix sph all sph/godunov cutoff {3 * np.sqrt(2) * dx * 1.02}
        pair_style sph/viscous/double-sum
        pair_coeff * * {FLUIDS_SI} water
        fix int all sph/godunov/integrate
        run 0
    """)
    h = per_atom(lmp, "d_h")
    assert lmp.extract_fix("int", 0, 1, 1) == pytest.approx(0.125 * h.min() ** 2 / 1.0034e-6,
                                                            rel=1e-12)
    lmp.close()


def test_isothermal_sound_speed_per_material(tmp_path):
    # c_s 1 and 2 for the two types: the signal-speed limit ccfl min h/(c_i + c_j) is that of
    # two type-2 particles, 0.3 h/4 (measured to 1e-15 relative on the lattice at rest)
    path = tmp_path / "two.lj.sph"
    path.write_text("# DATE: 2026-12-16 UNITS: lj CONTRIBUTOR: test\nname gamma c_s nu\nslow 1.4 1.0 0.1\n"
                    "fast 1.4 2.0 0.1\n")
    lmp = fresh()
    lmp.commands_string(lattice_commands(16).replace("create_box 1 box", "create_box 2 box") + f"""
        set type 1 type/fraction 2 0.5 9127
        mass 2 0.0039
        pair_style godunov/sph isothermal 1.0
        pair_coeff * * {path} slow fast
        fix int all sph/godunov/integrate
        run 0
    """)
    h = per_atom(lmp, "d_h")
    assert lmp.extract_fix("int", 0, 1, 2) == pytest.approx(0.3 * h.min() / 4.0, rel=1e-12)
    # a pair_style command of the same style sets every type's sound speed again
    lmp.commands_string("pair_style godunov/sph isothermal 0.5\nrun 0")
    assert lmp.extract_fix("int", 0, 1, 2) == pytest.approx(0.3 * h.min() / 1.0, rel=1e-12)
    lmp.close()


def test_liquid_has_no_gamma_and_a_malformed_line_is_named(tmp_path, lmp):
    path = tmp_path / "bad.lj.sph"
    header = "# DATE: 2026-12-16 UNITS: lj CONTRIBUTOR: test\nname gamma c_s nu\n"
    path.write_text(header + "water - 1.0 1e-3\nbroken 1.4 1.0\n")
    lmp.commands_string(lattice_commands(8))
    expect_error(lmp, f"pair_style godunov/sph\npair_coeff * * {path} water",
                 f"Materials file {path} line 4: 3 words, where its columns (name gamma c_s nu) "
                 "are 4")
    path.write_text(header + "water - 1.0 1e-3\n")
    expect_error(lmp, f"pair_style godunov/sph\npair_coeff * * {path} water",
                 f"{path} gives material water no gamma")
    # a law whose column the file lacks, and a file without its line of column names
    expect_error(lmp, f"pair_style godunov/sph eos tait\npair_coeff * * {path} water",
                 f"materials file {path} has no column rho0")
    path.write_text("# DATE: 2026-12-16 UNITS: lj CONTRIBUTOR: test\nwater - 1.0 1e-3\n")
    expect_error(lmp, f"pair_style godunov/sph\npair_coeff * * {path} water",
                 f"Materials file {path} line 2: the first line after the comments names the "
                 "columns (name gamma c_s ...), not water")


def test_tait_and_polytropic_columns_give_the_numbers():
    # eos tait from rho0, c_s, tait_gamma (paper.lj.sph poiseuille: 1, 1, 7) and eos polytropic
    # from K, gamma (couette: 0.6, 5/3) give the forces of the same numbers: measured identical
    for law, material, numbers in (("tait", "poiseuille", "1.0 1.0 7.0"),
                                   ("polytropic", "couette", "0.6 1.6666666666666667")):
        from_file = forces(f"pair_style godunov/sph eos {law}\n"
                           f"pair_coeff * * {PAPER} {material} {material}\n")
        by_hand = forces(f"pair_style godunov/sph eos {law}\npair_coeff * * {numbers}\n")
        assert np.abs(from_file[0]).max() > 0.0
        assert np.array_equal(from_file[0], by_hand[0]) and np.array_equal(from_file[1], by_hand[1])
