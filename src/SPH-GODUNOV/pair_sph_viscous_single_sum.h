/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: pair_style sph/viscous/single-sum, the shear viscosity of an
   incompressible flow, nu Laplacian v, by the single-sum difference operator
   of Brookshaw (1985) and Morris, Fox & Zhu (1997): one neighbour pass and no
   velocity gradient, with the energy-conserving heating of docs/theory.md
   section 3. Shares the viscosity model of sph/viscous/double-sum.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/viscous/single-sum,PairSPHViscousSingleSum);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_VISCOUS_SINGLE_SUM_H
#define LMP_PAIR_SPH_VISCOUS_SINGLE_SUM_H

#include "pair_sph_viscous_base.h"

namespace LAMMPS_NS {

class PairSPHViscousSingleSum : public PairSPHViscousBase {
 public:
  PairSPHViscousSingleSum(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  /// the pair factors and the specific volume 1/rho (h the hub always has)
  void add_requests(FixSPHGodunov &hub) override
  {
    hub.request_pair_factors();
    hub.request_specific_volume();
  }
  void write_restart_settings(FILE *fp) override { write_viscosity_settings(fp); }
  void read_restart_settings(FILE *fp) override { read_viscosity_settings(fp); }

 private:
  /// RELATIVE: the pairs' relative-speed scale reported (reports_relative_speed)
  template <class Kernel, bool RELATIVE> void add_viscous_forces(const Kernel &);
};

}    // namespace LAMMPS_NS

#endif
#endif
