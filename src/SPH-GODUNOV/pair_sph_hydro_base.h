/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what the hydrodynamic pair styles share (not a style itself):
   gamma per atom type or an isothermal sound speed, and the equation of
   state they give fix sph/godunov.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_HYDRO_BASE_H
#define LMP_PAIR_SPH_HYDRO_BASE_H

#include "pair_sph_base.h"

namespace LAMMPS_NS {

class PairSPHHydroBase : public PairSPHBase, public SPHHub::PressureSource {
 public:
  PairSPHHydroBase(class LAMMPS *, const char *style);
  void add_requests(SPHHub::Requests &hub) override;

  void pressure_and_sound_speed(int n, const double *rho, const double *u, double *p,
                                double *c) override;
  bool uses_internal_energy() const override { return isothermal_cs_ == 0.0; }

 protected:
  double isothermal_cs_;    // > 0: isothermal gas with this sound speed, no energy equation
  bool was_isothermal_ = false;    // the previous line's gas, while settings() runs

  /// the per-type parameter: gamma of an ideal gas, or the isothermal sound speed, which
  /// `pair_coeff * *` sets to the value of the isothermal keyword for every type
  bool parameter_expected() const override { return isothermal_cs_ == 0.0; }
  double default_parameter() const override { return isothermal_cs_ > 0.0 ? isothermal_cs_ : 1.0; }
  void check_parameter(double value, const char *text) override;
  const char *material_column() const override { return isothermal_cs_ > 0.0 ? "c_s" : "gamma"; }
  /// parses `isothermal cs`; returns false for keys it does not know
  bool parse_common_keyword(const std::string &key, const std::string &value);
  /// Call at the start and at the end of settings(): a pair_style line starts from the
  /// defaults (an ideal gas), as LAMMPS's styles do. A line of the same style keeps the
  /// pair_coeff values, except where it turns an isothermal gas into an ideal one: its values
  /// were sound speeds, so pair_coeff must then give the gammas again.
  void begin_common_settings();
  void end_common_settings();
  const double *gamma() const { return type_parameter_; }
};

}    // namespace LAMMPS_NS

#endif
