// SPH-GODUNOV: fix sph/godunov/gravity (docs/fix_sph_godunov_gravity.rst).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "fix_sph_godunov_gravity.h"

#include "sph_hub_state.h"
#include "sph_point_mass.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

// Phantom's force criterion (Price et al. 2018, C_force = 0.25): dt <= 0.25 sqrt(h/|a|)
static constexpr double DEFAULT_CACC = 0.25;

using SPHGodunov::PointMass;

/* ----------------------------------------------------------------------
   remove owned atom i: the last owned atom takes its place in every
   per-atom field of the atom style and of the fixes that keep per-atom
   data (what AtomVec::copy(nlocal-1, i, 1) does; the host's public headers
   do not declare AtomVec). Atom styles with bonus data or bonds are refused
   in init.
------------------------------------------------------------------------- */

template <class T> static void copy_entry(void *array, int cols, int from, int to)
{
  if (cols == 0) {
    static_cast<T *>(array)[to] = static_cast<T *>(array)[from];
    return;
  }
  T **rows = static_cast<T **>(array);
  for (int c = 0; c < cols; ++c) rows[to][c] = rows[from][c];
}

static void remove_owned_atom(Atom *atom, Modify *modify, int i)
{
  const int last = atom->nlocal - 1;
  if (i != last) {
    for (const Atom::PerAtom &field : atom->peratom) {
      void *array = *static_cast<void **>(field.address);
      if (!array) continue;    // not a field of this atom style
      const int cols = field.cols >= 0 ? field.cols : *field.address_maxcols;
      if (field.cols < 0 && cols == 0) continue;
      if (field.datatype == Atom::DOUBLE)
        copy_entry<double>(array, cols, last, i);
      else if (field.datatype == Atom::INT)
        copy_entry<int>(array, cols, last, i);
      else
        copy_entry<bigint>(array, cols, last, i);
    }
    for (int k = 0; k < atom->nextra_grow; ++k)
      modify->fix[atom->extra_grow[k]]->copy_arrays(last, i, 1);
  }
  atom->nlocal--;
}

/* ---------------------------------------------------------------------- */

FixSPHGodunovGravity::FixSPHGodunovGravity(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gm_(0.0), centre_{0.0, 0.0, 0.0}, soft2_(0.0), accrete_radius_(0.0),
    cacc_(DEFAULT_CACC), potential_local_(0.0), inside_local_(0), tally_{}, hub_(nullptr)
{
  if (narg < 7) utils::missing_cmd_args(FLERR, "fix sph/godunov/gravity GM x y z", error);
  gm_ = utils::numeric(FLERR, arg[3], false, lmp);
  if (gm_ <= 0.0) error->all(FLERR, "Fix sph/godunov/gravity GM must be > 0, not {}", arg[3]);
  for (int a = 0; a < 3; ++a) centre_[a] = utils::numeric(FLERR, arg[4 + a], false, lmp);

  int iarg = 7;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/godunov/gravity " + key, error);
    const char *value = arg[iarg + 1];
    const double number = utils::numeric(FLERR, value, false, lmp);
    if (key == "soften") {
      if (number < 0.0)
        error->all(FLERR, "Fix sph/godunov/gravity soften must be >= 0, not {}", value);
      soft2_ = number * number;
    } else if (key == "accrete") {
      if (number < 0.0)
        error->all(FLERR, "Fix sph/godunov/gravity accrete must be >= 0, not {}", value);
      accrete_radius_ = number;
    } else if (key == "cacc") {
      if (number <= 0.0)
        error->all(FLERR, "Fix sph/godunov/gravity cacc must be > 0, not {}", value);
      cacc_ = number;
    } else {
      error->all(FLERR, "Unknown fix sph/godunov/gravity keyword: {}", key);
    }
    iarg += 2;
  }
  if (domain->dimension == 2) centre_[2] = 0.0;

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NTALLY;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  restart_global = 1;
  if (accrete_radius_ > 0.0) {
    force_reneighbor = 1;
    next_reneighbor = -1;
  }
}

int FixSPHGodunovGravity::setmask()
{
  int mask = POST_FORCE;
  if (accrete_radius_ > 0.0) mask |= PRE_EXCHANGE | END_OF_STEP;
  return mask;
}

void FixSPHGodunovGravity::init()
{
  // a point mass has no periodic images: positions are its distances as they stand
  const bool periodic = domain->xperiodic || domain->yperiodic ||
      (domain->dimension == 3 && domain->zperiodic);
  if (periodic)
    error->all(FLERR, "Fix sph/godunov/gravity needs a box that is not periodic in x, y{}: a "
               "point mass has no periodic images", domain->dimension == 3 ? " and z" : "");
  if (accrete_radius_ > 0.0 && (atom->molecular != Atom::ATOMIC || atom->ellipsoid_flag ||
                                 atom->line_flag || atom->tri_flag || atom->body_flag))
    error->all(FLERR, "Fix sph/godunov/gravity accrete needs an atom style without bonds or "
               "bonus data (atomic, sphere), not {}", atom->atom_style);
  hub_ = SPHHub::find_optional_hub(lmp, "Fix sph/godunov/gravity");
}

void FixSPHGodunovGravity::setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

double FixSPHGodunovGravity::offset(const double *x, double d[3]) const
{
  const int dim = domain->dimension;
  d[2] = 0.0;
  double r2 = 0.0;
  for (int a = 0; a < dim; ++a) {
    d[a] = x[a] - centre_[a];
    r2 += d[a] * d[a];
  }
  return r2;
}

/* ----------------------------------------------------------------------
   the point mass's force on every atom of the group (sph_point_mass.h), its
   potential energy, and the atoms inside the accretion radius
------------------------------------------------------------------------- */

void FixSPHGodunovGravity::post_force(int)
{
  double **x = atom->x;
  double **f = atom->f;
  int *mask = atom->mask;
  const double radius2 = accrete_radius_ * accrete_radius_;
  const PointMass star{gm_, soft2_};
  potential_local_ = 0.0;
  inside_local_ = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    double d[3];
    const double r2 = offset(x[i], d);
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    const double strength = m * star.acceleration_factor(r2);
    for (int a = 0; a < 3; ++a) f[i][a] += strength * d[a];
    potential_local_ += m * star.potential(r2);
    inside_local_ += r2 < radius2;
  }
}

/// a particle inside the accretion radius is removed at the next step's exchange
void FixSPHGodunovGravity::end_of_step()
{
  int inside = 0;
  MPI_Allreduce(&inside_local_, &inside, 1, MPI_INT, MPI_SUM, world);
  if (inside) next_reneighbor = update->ntimestep + 1;
}

/* ----------------------------------------------------------------------
   remove the owned atoms inside the accretion radius; their mass, momentum,
   angular momentum about the mass, total energy m (v^2/2 + u + phi) and
   number go to the sink's tallies. The exchange comes between the drift and
   the force of a step, where velocity Verlet (fix nve, and this fix's force
   under fix sph/godunov/integrate) has given v only the first half kick of
   this force: the tally adds the second, dt/2 a(x^n+1), so that it holds the
   state at the end of the step (an O(dt) energy error otherwise)
------------------------------------------------------------------------- */

void FixSPHGodunovGravity::pre_exchange()
{
  double **x = atom->x;
  double **v = atom->v;
  int *mask = atom->mask;
  const double *u = hub_ ? hub_->internal_energy() : nullptr;
  const double radius2 = accrete_radius_ * accrete_radius_;
  const PointMass star{gm_, soft2_};
  double local[NTALLY] = {};
  for (int i = atom->nlocal - 1; i >= 0; --i) {
    if (!(mask[i] & groupbit)) continue;
    double d[3];
    const double r2 = offset(x[i], d);
    if (r2 >= radius2) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    const double kick = 0.5 * update->dt * star.acceleration_factor(r2);
    const double vi[3] = {v[i][0] + kick * d[0], v[i][1] + kick * d[1], v[i][2] + kick * d[2]};
    local[MASS] += m;
    for (int a = 0; a < 3; ++a) local[PX + a] += m * vi[a];
    local[LX] += m * (d[1] * vi[2] - d[2] * vi[1]);
    local[LY] += m * (d[2] * vi[0] - d[0] * vi[2]);
    local[LZ] += m * (d[0] * vi[1] - d[1] * vi[0]);
    local[ENERGY] += m * (0.5 * (vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]) +
                          (u ? u[i] : 0.0) + star.potential(r2));
    local[COUNT] += 1.0;
    remove_owned_atom(atom, modify, i);
  }
  double global[NTALLY];
  MPI_Allreduce(local, global, NTALLY, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < NTALLY; ++k) tally_[k] += global[k];
  if (global[COUNT] > 0.0) {
    atom->natoms -= static_cast<bigint>(global[COUNT]);
    if (atom->map_style != Atom::MAP_NONE) {
      atom->map_init();
      atom->map_set();
    }
  }
  next_reneighbor = -1;
}

/* ----------------------------------------------------------------------
   the step limit of the acceleration, dt <= cacc sqrt(h/|a|), with h from
   fix sph/godunov (no limit without it)
------------------------------------------------------------------------- */

double FixSPHGodunovGravity::local_step_limit()
{
  double limit = std::numeric_limits<double>::infinity();
  if (!hub_) return limit;
  double **x = atom->x;
  int *mask = atom->mask;
  const double *h = hub_->smoothing_length();
  const PointMass star{gm_, soft2_};
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    double d[3];
    const double r2 = offset(x[i], d);
    limit = std::min(limit, SPHGodunov::acceleration_step_limit(cacc_, h[i], star.acceleration(r2)));
  }
  return limit;
}

/* ---------------------------------------------------------------------- */

double FixSPHGodunovGravity::compute_scalar()
{
  double total = 0.0;
  MPI_Allreduce(&potential_local_, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

/* ----------------------------------------------------------------------
   what the accretion radius took in: [1] mass, [2-4] momentum, [5-7]
   angular momentum about the mass, [8] energy m (v^2/2 + u + phi), [9] count
------------------------------------------------------------------------- */

double FixSPHGodunovGravity::compute_vector(int n)
{
  return tally_[n];
}

void FixSPHGodunovGravity::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const int size = NTALLY * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(tally_, sizeof(double), NTALLY, fp);
}

void FixSPHGodunovGravity::restart(char *buf)
{
  std::memcpy(tally_, buf, NTALLY * sizeof(double));
}
