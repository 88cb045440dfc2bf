// SPH-GODUNOV: the shared part of the package's pair styles.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_base.h"

#include "fix_sph_godunov.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"

using namespace LAMMPS_NS;

PairSPHBase::PairSPHBase(LAMMPS *lmp, const char *style, const char *parameter) :
    Pair(lmp), style_(style), parameter_(parameter), hub_(nullptr), type_parameter_(nullptr)
{
  single_enable = 0;
  restartinfo = 1;
  no_virial_fdotr_compute = 1;
}

PairSPHBase::~PairSPHBase()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(type_parameter_);
  }
}

void PairSPHBase::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(type_parameter_, n + 1, "pair:type_parameter");
  for (int i = 0; i <= n; i++) type_parameter_[i] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_coeff I I value: the parameter belongs to an atom type, no mixing
------------------------------------------------------------------------- */

void PairSPHBase::coeff(int narg, char **arg)
{
  const int expected = parameter_expected() ? 3 : 2;
  if (narg != expected)
    error->all(FLERR, "Pair coeff for {} takes {}, got {} arguments", style_,
               expected == 3 ? "I J " + parameter_ : std::string("I J (no ") + parameter_ + ")",
               narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR, "Pair coeff for {}: {} belongs to an atom type, so I and J must name the "
                      "same types, not {} {}", style_, parameter_, arg[0], arg[1]);
  double value = 1.0;
  if (expected == 3) {
    value = utils::numeric(FLERR, arg[2], false, lmp);
    check_parameter(value, arg[2]);
  }
  for (int i = ilo; i <= ihi; i++) {
    type_parameter_[i] = value;
    for (int j = i; j <= ihi; j++) setflag[i][j] = 1;
  }
}

void PairSPHBase::init_style()
{
  hub_ = FixSPHGodunov::find(lmp, ("Pair style " + style_).c_str());
  neighbor->add_request(this);    // half list: every pair term is antisymmetric
}

double PairSPHBase::init_one(int, int)
{
  return hub_->cutoff();
}

/* ---------------------------------------------------------------------- */

void PairSPHBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (setflag[i][i]) fwrite(&type_parameter_[i], sizeof(double), 1, fp);
  }
}

void PairSPHBase::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) utils::sfread(FLERR, &setflag[i][i], sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&setflag[i][i], 1, MPI_INT, 0, world);
    if (setflag[i][i]) {
      if (me == 0) utils::sfread(FLERR, &type_parameter_[i], sizeof(double), 1, fp, nullptr, error);
      MPI_Bcast(&type_parameter_[i], 1, MPI_DOUBLE, 0, world);
      for (int j = i + 1; j <= atom->ntypes; j++) setflag[i][j] = 1;
    }
  }
}
