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
  // a pair_style command of the same style keeps the coefficients: the new sound speed is
  // every type's (a materials file given afterwards sets it per type)
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++) type_parameter_[i] = isothermal_cs_;
  return true;
}

void PairSPHHydroBase::begin_common_settings()
{
  was_isothermal_ = isothermal_cs_ > 0.0;
  isothermal_cs_ = 0.0;
}

void PairSPHHydroBase::end_common_settings()
{
  if (!allocated || !was_isothermal_ || isothermal_cs_ > 0.0) return;
  // the kept values are sound speeds: Pair::init stops with "All pair coeffs are not set"
  // unless pair_coeff gives the gammas after this line
  for (int i = 1; i <= atom->ntypes; i++) {
    type_parameter_[i] = 0.0;
    for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 0;
  }
}

void PairSPHHydroBase::check_parameter(double value, const char *text)
{
  if (isothermal_cs_ > 0.0 && value <= 0.0)
    error->all(FLERR, "Pair coeff for {}: isothermal sound speed must be > 0, not {}", style_, text);
  if (isothermal_cs_ == 0.0 && value <= 1.0)
    error->all(FLERR, "Pair coeff for {}: gamma must be > 1, not {}", style_, text);
}

void PairSPHHydroBase::add_requests(SPHHub::Requests &hub)
{
  hub.set_pressure_source(this, ("Pair style " + style_).c_str());
}

/* ----------------------------------------------------------------------
   the equation of state for the hub: ideal gas eq. (5), or isothermal
------------------------------------------------------------------------- */

void PairSPHHydroBase::pressure_and_sound_speed(int n, const double *rho, const double *u,
                                                double *p, double *c)
{
  const int *type = atom->type;
  if (isothermal_cs_ > 0.0) {
    for (int i = 0; i < n; i++) {
      const double cs = type_parameter_[type[i]];    // the sound speed of the atom's type
      p[i] = SPHGodunov::IsothermalGas::pressure(rho[i], cs);
      c[i] = cs;
    }
    return;
  }
  for (int i = 0; i < n; i++) {
    const double g = type_parameter_[type[i]];
    p[i] = std::max(0.0, SPHGodunov::IdealGas::pressure(rho[i], u[i], g));
    c[i] = SPHGodunov::IdealGas::sound_speed(rho[i], p[i], g);
  }
}
