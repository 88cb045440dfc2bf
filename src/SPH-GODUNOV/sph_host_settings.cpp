// SPH-GODUNOV: the host settings the SPH passes cannot honour (sph_host_settings.h).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_host_settings.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

void SPHGodunov::check_host_settings(LAMMPS *lmp, double cutoff)
{
  Error *error = lmp->error;
  // rRESPA computes the pair forces in levels the hub's passes do not follow
  if (utils::strmatch(lmp->update->integrate_style, "^respa"))
    error->all(FLERR, "Fix sph/godunov does not support run_style {}: the density, gradient and "
               "force passes of one step must run in the order of run_style verlet; use "
               "run_style verlet (the SPH step is fix sph/godunov/integrate's, not rRESPA's "
               "levels)", lmp->update->integrate_style);

  // the density sums every neighbour inside the kernel support; a list without some pairs
  // gives a wrong density (measured: 0.763 to 1.004 for 1.00027 with two types excluded)
  Neighbor *neighbor = lmp->neighbor;
  if (neighbor->nex_type || neighbor->nex_group || neighbor->nex_mol)
    error->all(FLERR, "Fix sph/godunov: neigh_modify exclude removes pairs from the neighbour "
               "lists, which the summation density and every SPH pair sum must see (the density "
               "of an excluded pair's atoms would miss its neighbours); use neigh_modify exclude "
               "none, and keep particles that must not interact out of the SPH styles with "
               "pair_style hybrid/overlay and pair_coeff NULL types instead");
  // LAMMPS lists a pair of types only out to the pair style's cutoff for them (0 for
  // pair_coeff I J none in a hybrid)
  const int ntypes = lmp->atom->ntypes;
  for (int i = 1; i <= ntypes; ++i)
    for (int j = i; j <= ntypes; ++j)
      if (lmp->force->pair->cutsq[i][j] < cutoff * cutoff * (1.0 - 1.0e-12))
        error->all(FLERR, "Fix sph/godunov: pair style {} gives the atom types {} {} a cutoff of "
                   "{}, below fix sph/godunov's {}, so the neighbour lists miss their pairs, which "
                   "the summation density must see (pair_coeff {} {} none leaves them out); give "
                   "every type pair to a style of SPH-GODUNOV", lmp->force->pair_style, i, j,
                   std::sqrt(lmp->force->pair->cutsq[i][j]), cutoff, i, j);
  if (lmp->atom->molecular != Atom::ATOMIC && lmp->atom->nbonds > 0)
    for (int k = 1; k <= 3; ++k)
      if (lmp->force->special_lj[k] == 0.0 && lmp->force->special_coul[k] == 0.0)
        error->all(FLERR, "Fix sph/godunov: special_bonds lj/coul 0 for 1-{} neighbours removes "
                   "bonded pairs from the neighbour lists, which the summation density must see; "
                   "give the 1-2, 1-3 and 1-4 weights a value above 0 (e.g. special_bonds lj/coul "
                   "1e-100 1e-100 1e-100 keeps the pairs in the lists)", k + 1);

  // a list older than its check can miss a pair that entered the support
  if (!neighbor->dist_check && neighbor->every > 1)
    error->all(FLERR, "Fix sph/godunov: neigh_modify every {} check no builds the lists every {} "
               "steps whatever the atoms' motion, and a kernel sum misses the neighbours that "
               "entered its support in between (measured: the density 3% off with every 100); "
               "use neigh_modify every 1 delay 0 check yes", neighbor->every, neighbor->every);
  if (neighbor->dist_check && (neighbor->every > 1 || neighbor->delay > 0) &&
      lmp->comm->me == 0)
    error->warning(FLERR, "Fix sph/godunov: neigh_modify every {} delay {} checks the atoms' "
                   "motion only every {} steps after a build; a kernel sum may miss a neighbour "
                   "in between (LAMMPS's 'Dangerous builds'); use neigh_modify every 1 delay 0 "
                   "check yes", neighbor->every, neighbor->delay,
                   neighbor->every > neighbor->delay ? neighbor->every : neighbor->delay);
}
