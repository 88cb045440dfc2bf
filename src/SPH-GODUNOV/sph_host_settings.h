/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the settings of the host LAMMPS that the SPH passes cannot
   honour, refused (or warned about) when fix sph/godunov initialises:
   rRESPA, neighbour-list exclusions, type pairs left out of the lists, and
   list builds so rare that a kernel sum could miss a neighbour (docs/fix_sph_godunov.rst, Restrictions).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_HOST_SETTINGS_H
#define LMP_SPH_HOST_SETTINGS_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace SPHGodunov {

/// stops with an error naming the command at fault where the host's settings would make the
/// SPH passes wrong (the density misses pairs, a force evaluation the hub does not drive);
/// cutoff: the hub's, which the neighbour lists of every type pair must cover
void check_host_settings(LAMMPS_NS::LAMMPS *lmp, double cutoff);

}    // namespace SPHGodunov

#endif
