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

#include "pair_sph_base.h"
#include "sph_volume.h"

namespace LAMMPS_NS {

class PairSPHViscousDoubleSum : public PairSPHBase {
 public:
  PairSPHViscousDoubleSum(class LAMMPS *);
  ~PairSPHViscousDoubleSum() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void init_style() override;
  void add_requests(FixSPHGodunov &hub) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  enum class CommStage { KinematicViscosity, DynamicViscosity };
  enum class DynamicViscosity { Local, Smoothed };    // eta = rho nu, or eq. (34)

  int gradient_form_;    // FixSPHGodunov::GradientForm as int, for restart files
  SPHGodunov::VolumeInterpolation volume_;
  DynamicViscosity dynamic_;
  int trace_3d_;                  // 1: trace factor 2/3 as in eq. (10), 0: 2/d
  std::string nu_variable_;       // atom-style variable for nu, or empty
  int nu_variable_index_;

  double *nu_;                    // kinematic viscosity of owned and ghost atoms
  double *eta_;                   // dynamic viscosity of owned and ghost atoms
  double **sigma_;                // shear stress eq. (10), [i][3a+b], owned and ghost atoms
  int nmax_;
  CommStage comm_stage_;

  void check_parameter(double value, const char *text) override;
  const char *material_column() const override { return "nu"; }
  void grow_arrays();
  void update_viscosities();
  template <class Kernel> void smooth_dynamic_viscosity(const Kernel &);
  template <class Kernel> void add_viscous_forces(const Kernel &);
};

}    // namespace LAMMPS_NS

#endif
#endif
