// SPH-GODUNOV: the shared part of the hydrodynamic pair styles.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_hydro_base.h"

#include "sph_eos.h"

#include "atom.h"
#include "error.h"

using namespace LAMMPS_NS;

PairSPHHydroBase::PairSPHHydroBase(LAMMPS *lmp, const char *style) :
    PairSPHBase(lmp, style, "gamma"), isothermal_cs_(0.0)
{
}

bool PairSPHHydroBase::parse_common_keyword(const std::string &key, const std::string &value)
{
  if (key != "isothermal") return false;
  isothermal_cs_ = utils::numeric(FLERR, value, false, lmp);
  if (isothermal_cs_ <= 0.0)
    error->all(FLERR, "Pair style {}: isothermal sound speed must be > 0, not {}", style_, value);
  return true;
}

void PairSPHHydroBase::check_parameter(double value, const char *text)
{
  if (value <= 1.0) error->all(FLERR, "Pair coeff for {}: gamma must be > 1, not {}", style_, text);
}

void PairSPHHydroBase::add_requests(FixSPHGodunov &hub)
{
  hub.set_pressure_source(this, ("Pair style " + style_).c_str());
}

/* ----------------------------------------------------------------------
   the equation of state for the hub: ideal gas eq. (5), or isothermal
------------------------------------------------------------------------- */

void PairSPHHydroBase::pressure_and_sound_speed(int n, const double *rho, const double *u,
                                                double *p, double *c)
{
  if (isothermal_cs_ > 0.0) {
    for (int i = 0; i < n; i++) {
      p[i] = SPHGodunov::IsothermalGas::pressure(rho[i], isothermal_cs_);
      c[i] = isothermal_cs_;
    }
    return;
  }
  const int *type = atom->type;
  for (int i = 0; i < n; i++) {
    const double g = type_parameter_[type[i]];
    p[i] = std::max(0.0, SPHGodunov::IdealGas::pressure(rho[i], u[i], g));
    c[i] = SPHGodunov::IdealGas::sound_speed(rho[i], p[i], g);
  }
}
