/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: pair_style sph/standard, standard SPH (Monaghan 1992) with the
   artificial viscosity alpha, beta, on the density, smoothing lengths,
   kernel and integrator of fix sph/godunov: the reference that GSPH is
   compared with (Cha & Wood Sec. 4.5).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/standard,PairSPHStandard);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_STANDARD_H
#define LMP_PAIR_SPH_STANDARD_H

#include "pair_sph_hydro_base.h"

namespace LAMMPS_NS {

class PairSPHStandard : public PairSPHHydroBase {
 public:
  PairSPHStandard(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

 private:
  static constexpr double DEFAULT_ALPHA = 1.0, DEFAULT_BETA = 2.0;
  double alpha_, beta_;    // artificial viscosity coefficients

  template <class Kernel, bool ENERGY> void add_hydro_forces(const Kernel &);
};

}    // namespace LAMMPS_NS

#endif
#endif
