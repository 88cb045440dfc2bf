// SPH-GODUNOV: the checks of the state fix sph/godunov's passes read (sph_state_checks.h).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_state_checks.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {
double mass_of_atom(const Atom *atom, int i)
{
  return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
}
}    // namespace

/* ----------------------------------------------------------------------
   the state the passes read must be finite and physical: positive finite
   mass, finite x and v, finite u (>= 0 where the equation of state uses it);
   one branch-free sweep, and the culprit is named only when it fails
------------------------------------------------------------------------- */

void SPHStateChecks::check(const double *u, bool u_read)
{
  double **x = atom->x;
  double **v = atom->v;
  const int nlocal = atom->nlocal;
  bool all_good = true;
  for (int i = 0; i < nlocal; ++i) {
    const double m = mass_of_atom(atom, i);
    all_good &= (m > 0.0) & std::isfinite(m) & std::isfinite(u[i]) & !(u_read & (u[i] < 0.0)) &
        std::isfinite(x[i][0]) & std::isfinite(x[i][1]) & std::isfinite(x[i][2]) &
        std::isfinite(v[i][0]) & std::isfinite(v[i][1]) & std::isfinite(v[i][2]);
  }
  if (all_good) return;

  for (int i = 0; i < nlocal; ++i) {
    const tagint id = atom->tag[i];
    const bigint step = update->ntimestep;
    const double m = mass_of_atom(atom, i);
    if (!(m > 0.0) || !std::isfinite(m))
      error->one(FLERR, "Fix sph/godunov: atom {} has mass {} at step {}; it must be finite and "
                 "> 0", id, m, step);
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(x[i][a]))
        error->one(FLERR, "Fix sph/godunov: atom {} has position {} = {} at step {}; a force "
                   "diverged in the step before", id, "xyz"[a], x[i][a], step);
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(v[i][a]))
        error->one(FLERR, "Fix sph/godunov: atom {} has velocity v{} = {} at step {}; check the "
                   "input (velocity, set, variables) or a force that diverged", id, "xyz"[a],
                   v[i][a], step);
    if (!std::isfinite(u[i]))
      error->one(FLERR, "Fix sph/godunov: atom {} has internal energy d_u = {} at step {}; check "
                 "the input (set d_u, variables) or a force that diverged", id, u[i], step);
    if (u_read && u[i] < 0.0)
      error->one(FLERR, "Fix sph/godunov: atom {} has internal energy d_u = {} < 0 at step {}; "
                 "the ideal-gas pressure (gamma - 1) rho u needs u >= 0", id, u[i], step);
  }
}

/// at the start of a run, where an equation of state reads u (an ideal gas): atoms with u = 0
/// have no pressure, which an unset d_u gives (every atom, or those created since the last run)
void SPHStateChecks::warn_of_unset_internal_energy(bigint created, const double *u,
                                                   const double *h, bool u_read)
{
  if (!u_read) return;
  bigint local[3] = {0, 0, atom->nlocal}, global[3];    // cold new atoms, cold atoms, atoms
  for (int i = 0; i < atom->nlocal; ++i) {
    local[0] += h[i] == 0.0 && u[i] == 0.0;
    local[1] += u[i] == 0.0;
  }
  MPI_Allreduce(local, global, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me != 0) return;
  // (a run 0 may be what sums the densities from which the input then sets u)
  if (global[2] > 0 && global[1] == global[2] && update->nsteps > 0)
    error->warning(FLERR, "Fix sph/godunov: every atom has internal energy d_u = 0, so the ideal "
                   "gas has no pressure; give it its state with the set command (set group all "
                   "d_u value)");
  else if (created > 0 && global[0] > 0)
    error->warning(FLERR, "Fix sph/godunov: {} of the {} atoms created since the last run start "
                   "with internal energy d_u = 0, no pressure in an ideal gas; give them theirs "
                   "with the set command (set group NAME d_u value)", global[0], created);
}
