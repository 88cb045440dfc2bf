/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: pair_style sph/viscous/single-sum, the shear viscosity of an
   incompressible flow, nu Laplacian v, by the single-sum difference operator
   of Brookshaw (1985) and Morris, Fox & Zhu (1997): one neighbour pass and no
   velocity gradient, with the energy-conserving heating of docs/theory.md
   section 3. Shares the viscosity model of sph/viscous/double-sum. With
   stress full it adds the rest of the divergence of eq. (10)'s stress as a
   body force (a disc's torque, where eta varies).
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
  ~PairSPHViscousSingleSum() override;
  double memory_usage() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  /// the pair factors and the specific volume 1/rho (h the hub always has); stress full:
  /// the velocity gradient
  void add_requests(SPHHubState &hub) override;
  void write_restart_settings(FILE *fp) override;
  void read_restart_settings(FILE *fp) override;

 private:
  /// laplacian: div(eta grad v) alone; full: the rest of the stress's divergence added
  enum class Stress { Laplacian, Full };
  Stress stress_;
  /// stress full: per atom (owned and ghost) the sums of w (eta_j - eta_i) x_ij and
  /// w (tr G_j - tr G_i) x_ij over its pairs (sph_viscous_stress.h's stress_remainder)
  double **stress_sums_;
  int nmax_stress_;
  void grow_stress_sums();
  /// RELATIVE: the pairs' relative-speed scale reported (reports_relative_speed);
  /// STRESS: the rest of the stress (stress full)
  template <class Kernel, bool RELATIVE, bool STRESS> void add_viscous_forces(const Kernel &);
};

}    // namespace LAMMPS_NS

#endif
#endif
