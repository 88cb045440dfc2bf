// SPH-GODUNOV: the shared part of the hydrodynamic pair styles.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_hydro_base.h"

#include "atom.h"
#include "comm.h"
#include "error.h"

#include <algorithm>

using namespace LAMMPS_NS;

PairSPHHydroBase::PairSPHHydroBase(LAMMPS *lmp, const char *style) :
    PairSPHBase(lmp, style), law_(Law::IdealGas), isothermal_cs_(0.0),
    previous_law_(Law::IdealGas), previous_keyword_(false)
{
}

/* ----------------------------------------------------------------------
   the parameters of each law, in pair_coeff and in a materials file
------------------------------------------------------------------------- */

std::vector<std::string> PairSPHHydroBase::parameter_names() const
{
  switch (law_) {
    case Law::IdealGas: return {"gamma"};
    case Law::Isothermal: return isothermal_cs_ > 0.0 ? std::vector<std::string>{}
                                                      : std::vector<std::string>{"c_s"};
    case Law::Polytropic: return {"K", "gamma"};
    case Law::Tait: return {"rho0", "c0", "gamma"};
  }
  return {};
}

std::vector<std::string> PairSPHHydroBase::material_columns() const
{
  switch (law_) {
    case Law::IdealGas: return {"gamma"};
    case Law::Isothermal: return {"c_s"};
    case Law::Polytropic: return {"K", "gamma"};
    case Law::Tait: return {"rho0", "c_s", "tait_gamma"};
  }
  return {};
}

std::vector<double> PairSPHHydroBase::default_parameters() const
{
  if (law_ == Law::Isothermal && isothermal_cs_ > 0.0) return {isothermal_cs_};
  return PairSPHBase::default_parameters();
}

void PairSPHHydroBase::check_parameter(int k, double value, const char *text)
{
  const std::string name = parameter_names().empty() ? "c_s" : parameter_names()[k];
  if (law_ == Law::IdealGas && value <= 1.0)
    error->all(FLERR, "Pair coeff for {}: gamma must be > 1, not {}", style_, text);
  if (law_ == Law::Isothermal && value <= 0.0)
    error->all(FLERR, "Pair coeff for {}: isothermal sound speed must be > 0, not {}", style_,
               text);
  // a polytrope or Tait's law with gamma < 1 has a sound speed that falls with the density
  if ((law_ == Law::Polytropic || law_ == Law::Tait) && name == "gamma" && value < 1.0)
    error->all(FLERR, "Pair coeff for {} eos {}: gamma must be >= 1, not {}", style_,
               law_ == Law::Tait ? "tait" : "polytropic", text);
  if ((law_ == Law::Polytropic || law_ == Law::Tait) && name != "gamma" && value <= 0.0)
    error->all(FLERR, "Pair coeff for {} eos {}: {} must be > 0, not {}", style_,
               law_ == Law::Tait ? "tait" : "polytropic", name, text);
}

/* ---------------------------------------------------------------------- */

bool PairSPHHydroBase::parse_common_keyword(const std::string &key, const std::string &value)
{
  if (key == "eos") {
    if (value == "ideal")
      law_ = Law::IdealGas;
    else if (value == "isothermal")
      law_ = Law::Isothermal;
    else if (value == "polytropic")
      law_ = Law::Polytropic;
    else if (value == "tait")
      law_ = Law::Tait;
    else
      error->all(FLERR, "Pair style {} eos must be ideal, isothermal, polytropic or tait, not {}",
                 style_, value);
    return true;
  }
  if (key != "isothermal") return false;
  isothermal_cs_ = utils::numeric(FLERR, value, false, lmp);
  if (isothermal_cs_ <= 0.0)
    error->all(FLERR, "Pair style {}: isothermal sound speed must be > 0, not {}", style_, value);
  law_ = Law::Isothermal;
  return true;
}

void PairSPHHydroBase::begin_common_settings()
{
  previous_law_ = law_;
  previous_keyword_ = isothermal_cs_ > 0.0;
  law_ = Law::IdealGas;
  isothermal_cs_ = 0.0;
}

void PairSPHHydroBase::end_common_settings()
{
  if (isothermal_cs_ > 0.0) {
    // every type's sound speed is the keyword's (a materials file given afterwards sets it
    // per type)
    if (allocated)
      for (int i = 1; i <= atom->ntypes; i++) set_type_parameters(i, &isothermal_cs_);
    return;
  }
  // the kept values are another law's, or the keyword's sound speeds where pair_coeff must
  // now give them: Pair::init stops with "All pair coeffs are not set" until it does
  if (law_ != previous_law_ || previous_keyword_) clear_type_parameters();
}

/* ----------------------------------------------------------------------
   the per-type tables the pair loops and the equation of state read
------------------------------------------------------------------------- */

void PairSPHHydroBase::init_style()
{
  PairSPHBase::init_style();
  const int n = atom->ntypes;
  gamma_.assign(n + 1, 0.0);
  shift_.assign(n + 1, 0.0);
  laws_.assign(n + 1, SPHGodunov::BarotropicLaw{0.0, 1.0, 0.0});
  for (int i = 1; i <= n; i++) {
    if (!setflag[i][i]) continue;
    switch (law_) {
      case Law::IdealGas:
        gamma_[i] = type_parameter(i, 0);
        continue;
      case Law::Isothermal:
        laws_[i] = SPHGodunov::BarotropicLaw::isothermal(type_parameter(i, 0));
        break;
      case Law::Polytropic:
        laws_[i] =
            SPHGodunov::BarotropicLaw::polytropic(type_parameter(i, 0), type_parameter(i, 1));
        break;
      case Law::Tait:
        laws_[i] = SPHGodunov::BarotropicLaw::tait(type_parameter(i, 0), type_parameter(i, 1),
                                                    type_parameter(i, 2));
        break;
    }
    gamma_[i] = laws_[i].gamma;
    shift_[i] = laws_[i].B;
  }
}

void PairSPHHydroBase::add_requests(SPHHubState &hub)
{
  hub.set_pressure_source(this, ("Pair style " + style_).c_str());
}

/* ----------------------------------------------------------------------
   the equation of state for the hub: ideal gas eq. (5), or the barotropic
   law p(rho) of the atom's type with c^2 = dp/drho (sph_eos.h)
------------------------------------------------------------------------- */

void PairSPHHydroBase::pressure_and_sound_speed(int n, const double *rho, const double *u,
                                                double *p, double *c)
{
  const int *type = atom->type;
  switch (law_) {
    case Law::IdealGas:
      for (int i = 0; i < n; i++) {
        const double g = gamma_[type[i]];
        p[i] = std::max(0.0, SPHGodunov::IdealGas::pressure(rho[i], u[i], g));
        c[i] = SPHGodunov::IdealGas::sound_speed(rho[i], p[i], g);
      }
      return;
    case Law::Isothermal:
      for (int i = 0; i < n; i++) {
        const double cs = type_parameter(type[i], 0);    // the sound speed of the atom's type
        p[i] = SPHGodunov::IsothermalGas::pressure(rho[i], cs);
        c[i] = cs;
      }
      return;
    case Law::Polytropic:
    case Law::Tait:
      for (int i = 0; i < n; i++) {
        const SPHGodunov::BarotropicLaw &law = laws_[type[i]];
        p[i] = law.pressure(rho[i]);
        c[i] = law.sound_speed(rho[i]);
      }
      return;
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHHydroBase::write_law(FILE *fp)
{
  const double values[2] = {static_cast<double>(law_), isothermal_cs_};
  fwrite(values, sizeof(double), 2, fp);
}

void PairSPHHydroBase::read_law(FILE *fp)
{
  double values[2];
  if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 2, fp, nullptr, error);
  MPI_Bcast(values, 2, MPI_DOUBLE, 0, world);
  law_ = static_cast<Law>(static_cast<int>(values[0]));
  isothermal_cs_ = values[1];
}
