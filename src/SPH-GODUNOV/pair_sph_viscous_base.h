/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what the viscous pair styles share (not a style itself): the
   viscosity model. Kinematic viscosity nu per atom type (pair_coeff) or per
   atom (an atom-style variable), the dynamic viscosity eta of every owned and
   ghost atom (local rho nu, smoothed eq. (34), or the pairwise harmonic mean),
   and the viscous timescale h^2/nu reported to fix sph/godunov.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_VISCOUS_BASE_H
#define LMP_PAIR_SPH_VISCOUS_BASE_H

#include "pair_sph_base.h"
#include "sph_viscous_stress.h"

#include <string>

namespace LAMMPS_NS {

class PairSPHViscousBase : public PairSPHBase {
 public:
  PairSPHViscousBase(class LAMMPS *, const char *style);
  ~PairSPHViscousBase() override;
  void init_style() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  bool viscous() const override { return true; }

 protected:
  /// local: eta = rho nu; smoothed: eq. (34); harmonic: eta = rho nu, and each pair takes
  /// 2 eta_i eta_j / (eta_i + eta_j) for both eta_i and eta_j (docs/theory.md section 3)
  enum class DynamicViscosity { Local, Smoothed, Harmonic };

  DynamicViscosity dynamic_;
  double *eta_;    // dynamic viscosity of owned and ghost atoms

  /// the defaults, at the start of every settings() (a repeated pair_style line starts afresh)
  void reset_viscosity_settings();
  /// parses `viscosity local|smoothed|harmonic` and `nu v_name`; false for other keys
  bool parse_viscosity_keyword(const std::string &key, const std::string &value);
  /// nu and eta of every owned and ghost atom; reports min h^2/nu to the hub
  void update_viscosities();
  /// viscosity alone: no signal speed limits the step, so the viscous styles report the
  /// relative-speed scale of their pairs (sph_relative_speed.h; with a hydrodynamic style its
  /// signal speed, which includes the pairs' approach, limits the step instead)
  bool reports_relative_speed() const { return !hub_->hydrodynamic(); }
  /// true when the integrator's stages compute the viscous forces (rkl2): nu is then
  /// updated and min h^2/nu reported, and the step's force evaluation does nothing more
  bool forces_left_to_stages();
  void write_viscosity_settings(FILE *);
  void read_viscosity_settings(FILE *);

  /// the two dynamic viscosities a pair uses for i and for j
  struct PairViscosity {
    double at_i, at_j;
  };
  PairViscosity pair_viscosity(int i, int j) const
  {
    if (dynamic_ != DynamicViscosity::Harmonic) return {eta_[i], eta_[j]};
    const double mean = SPHGodunov::harmonic_mean(eta_[i], eta_[j]);
    return {mean, mean};
  }

 private:
  enum class CommStage { KinematicViscosity, DynamicViscosity };

  std::string nu_variable_;    // atom-style variable for nu, or empty
  int nu_variable_index_;
  double *nu_;                 // kinematic viscosity of owned and ghost atoms
  int nmax_;
  CommStage comm_stage_;

  std::vector<std::string> parameter_names() const override { return {"nu"}; }
  std::vector<std::string> material_columns() const override { return {"nu"}; }
  void check_parameter(int, double value, const char *text) override;
  void grow_viscosity_arrays();
  void update_kinematic_viscosities();
  void report_viscous_timescale();
  template <class Kernel> void report_relative_speeds();
  template <class Kernel> void smooth_dynamic_viscosity(const Kernel &);
};

}    // namespace LAMMPS_NS

#endif
