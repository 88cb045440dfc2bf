/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what the hydrodynamic pair styles share (not a style itself):
   the equation of state they give fix sph/godunov, one law for the style
   (the eos keyword) with its parameters per atom type: an ideal gas (gamma)
   with its energy equation, or a barotropic law p(rho) without one:
   isothermal (c_s), polytropic (K, gamma) or Tait (rho0, c0, gamma).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_HYDRO_BASE_H
#define LMP_PAIR_SPH_HYDRO_BASE_H

#include "pair_sph_base.h"
#include "sph_eos.h"

namespace LAMMPS_NS {

class PairSPHHydroBase : public PairSPHBase, public SPHHub::PressureSource {
 public:
  PairSPHHydroBase(class LAMMPS *, const char *style);
  void init_style() override;
  void add_requests(SPHHubState &hub) override;

  void pressure_and_sound_speed(int n, const double *rho, const double *u, double *p,
                                double *c) override;
  bool uses_internal_energy() const override { return law_ == Law::IdealGas; }

 protected:
  enum class Law { IdealGas, Isothermal, Polytropic, Tait };
  Law law_;
  double isothermal_cs_;    // > 0: the isothermal keyword's sound speed, every type's
  Law previous_law_;        // the previous line's law, while settings() runs
  bool previous_keyword_;   // the previous line gave the isothermal keyword

  std::vector<std::string> parameter_names() const override;
  std::vector<std::string> material_columns() const override;
  std::vector<double> default_parameters() const override;
  void check_parameter(int k, double value, const char *text) override;
  /// parses `eos law` and `isothermal cs`; returns false for keys it does not know
  bool parse_common_keyword(const std::string &key, const std::string &value);
  /// Call at the start and at the end of settings(): a pair_style line starts from the
  /// defaults (an ideal gas), as LAMMPS's styles do. A line of the same style and law keeps
  /// the pair_coeff values; a line with another law forgets them, so that pair_coeff must
  /// give the new law's.
  void begin_common_settings();
  void end_common_settings();
  void write_law(FILE *fp);
  void read_law(FILE *fp);

  /// per atom type (init_style): the ideal gas's gamma or the barotropic law's, and the
  /// law's shift B (p + B = K rho^gamma; sph_eos.h), 0 for an ideal gas
  const double *gamma() const { return gamma_.data(); }
  const double *pressure_shift() const { return shift_.data(); }

 private:
  std::vector<double> gamma_, shift_;
  std::vector<SPHGodunov::BarotropicLaw> laws_;    // per atom type, for a barotropic law
};

}    // namespace LAMMPS_NS

#endif
