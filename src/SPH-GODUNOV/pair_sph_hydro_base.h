/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what the hydrodynamic pair styles share (not a style itself):
   gamma per atom type or an isothermal sound speed, the equation of state
   they give fix sph/godunov, and their restart data.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_HYDRO_BASE_H
#define LMP_PAIR_SPH_HYDRO_BASE_H

#include "fix_sph_godunov.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairSPHHydroBase : public Pair, public FixSPHGodunov::PressureSource {
 public:
  PairSPHHydroBase(class LAMMPS *, const char *style);
  ~PairSPHHydroBase() override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;

  void pressure_and_sound_speed(int n, const double *rho, const double *u, double *p,
                                double *c) override;

 protected:
  std::string style_;         // "pair style <name>", for messages
  FixSPHGodunov *hub_;
  double isothermal_cs_;      // > 0: isothermal gas with this sound speed, no energy equation
  double *gamma_;             // ratio of specific heats per atom type

  void allocate();
  /// parses `isothermal cs`; returns false for keys it does not know
  bool parse_common_keyword(const std::string &key, const std::string &value);
};

}    // namespace LAMMPS_NS

#endif
