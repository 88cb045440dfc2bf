// SPH-GODUNOV: the shared part of the hydrodynamic pair styles.

#include "pair_sph_hydro_base.h"

#include "sph_eos.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"

using namespace LAMMPS_NS;

PairSPHHydroBase::PairSPHHydroBase(LAMMPS *lmp, const char *style) :
    Pair(lmp), style_(std::string("Pair style ") + style), hub_(nullptr), isothermal_cs_(0.0),
    gamma_(nullptr)
{
  single_enable = 0;
  restartinfo = 1;
  no_virial_fdotr_compute = 1;
}

PairSPHHydroBase::~PairSPHHydroBase()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(gamma_);
  }
}

void PairSPHHydroBase::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(gamma_, n + 1, "pair:gamma");
  for (int i = 0; i <= n; i++) gamma_[i] = 0.0;
}

bool PairSPHHydroBase::parse_common_keyword(const std::string &key, const std::string &value)
{
  if (key != "isothermal") return false;
  isothermal_cs_ = utils::numeric(FLERR, value, false, lmp);
  if (isothermal_cs_ <= 0.0)
    error->all(FLERR, "{}: isothermal sound speed must be > 0, not {}", style_, value);
  return true;
}

/* ----------------------------------------------------------------------
   pair_coeff I I gamma (ideal gas), pair_coeff I I (isothermal)
------------------------------------------------------------------------- */

void PairSPHHydroBase::coeff(int narg, char **arg)
{
  const int expected = isothermal_cs_ > 0.0 ? 2 : 3;
  if (narg != expected)
    error->all(FLERR, "Pair coeff for {} takes {}, got {} arguments", style_.substr(11),
               expected == 3 ? "I J gamma" : "I J (isothermal: no gamma)", narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR, "Pair coeff for {}: gamma belongs to an atom type, so I and J must name "
                      "the same types, not {} {}", style_.substr(11), arg[0], arg[1]);
  double gamma = 1.0;
  if (expected == 3) {
    gamma = utils::numeric(FLERR, arg[2], false, lmp);
    if (gamma <= 1.0)
      error->all(FLERR, "Pair coeff for {}: gamma must be > 1, not {}", style_.substr(11), arg[2]);
  }
  for (int i = ilo; i <= ihi; i++) {
    gamma_[i] = gamma;
    for (int j = i; j <= ihi; j++) setflag[i][j] = 1;
  }
}

void PairSPHHydroBase::init_style()
{
  hub_ = FixSPHGodunov::find(lmp, style_.c_str());
  hub_->set_pressure_source(this, style_.c_str());
  neighbor->add_request(this);
}

double PairSPHHydroBase::init_one(int, int)
{
  return hub_->cutoff();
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
    const double gamma = gamma_[type[i]];
    p[i] = std::max(0.0, SPHGodunov::IdealGas::pressure(rho[i], u[i], gamma));
    c[i] = SPHGodunov::IdealGas::sound_speed(rho[i], p[i], gamma);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHHydroBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  fwrite(&isothermal_cs_, sizeof(double), 1, fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (setflag[i][i]) fwrite(&gamma_[i], sizeof(double), 1, fp);
  }
}

void PairSPHHydroBase::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  if (me == 0) utils::sfread(FLERR, &isothermal_cs_, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&isothermal_cs_, 1, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) utils::sfread(FLERR, &setflag[i][i], sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&setflag[i][i], 1, MPI_INT, 0, world);
    if (setflag[i][i]) {
      if (me == 0) utils::sfread(FLERR, &gamma_[i], sizeof(double), 1, fp, nullptr, error);
      MPI_Bcast(&gamma_[i], 1, MPI_DOUBLE, 0, world);
      for (int j = i + 1; j <= atom->ntypes; j++) setflag[i][j] = 1;
    }
  }
}
