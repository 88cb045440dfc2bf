/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: pair_style sph/viscous/double-sum, the physical shear
   viscosity of Cha & Wood by the double summation, eqs. (10), (15)-(18),
   with the energy-conserving heating of docs/theory.md section 3.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/viscous/double-sum,PairSPHViscousDoubleSum);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_VISCOUS_DOUBLE_SUM_H
#define LMP_PAIR_SPH_VISCOUS_DOUBLE_SUM_H

#include "pair_sph_viscous_base.h"
#include "sph_volume.h"

namespace LAMMPS_NS {

class PairSPHViscousDoubleSum : public PairSPHViscousBase {
 public:
  PairSPHViscousDoubleSum(class LAMMPS *);
  ~PairSPHViscousDoubleSum() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void add_requests(SPHHubState &hub) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

 private:
  int gradient_form_;    // SPHHub::GradientForm as int, for restart files
  SPHGodunov::VolumeInterpolation volume_;
  int trace_3d_;         // 1: trace factor 2/3 as in eq. (10), 0: 2/d
  double zigzag_;        // the share of the single-sum operator (docs/theory.md section 3)
  double **sigma_;       // shear stress eq. (10), [i][3a+b], owned and ghost atoms
  int nmax_;

  void grow_arrays();
  /// BLEND: zigzag > 0, the pair term blended with the single sum's; RELATIVE: the pairs'
  /// relative-speed scale reported (reports_relative_speed)
  template <class Kernel, bool BLEND, SPHGodunov::VolumeInterpolation VOLUME, bool RELATIVE>
  void add_viscous_forces(const Kernel &);
};

}    // namespace LAMMPS_NS

#endif
#endif
