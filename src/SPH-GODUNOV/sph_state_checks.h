/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the checks of the state that fix sph/godunov's passes read:
   every step, finite and physical mass, x, v and u (one branch-free sweep,
   the culprit named only when it fails); at a run's start, atoms whose
   ideal gas has no pressure because nothing gave them an internal energy.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_STATE_CHECKS_H
#define LMP_SPH_STATE_CHECKS_H

#include "pointers.h"

namespace LAMMPS_NS {

class SPHStateChecks : protected Pointers {
 public:
  explicit SPHStateChecks(LAMMPS *lmp) : Pointers(lmp) {}
  /// owned atoms: mass finite and > 0, finite x, v and u, and u >= 0 where u_read (an
  /// equation of state reads it); stops with an error naming the atom and the value
  void check(const double *u, bool u_read);
  /// at a run's start, where u_read: a warning if every atom has u = 0, or if atoms created
  /// since the last run (created, this rank's count) start with h = 0 and u = 0
  void warn_of_unset_internal_energy(bigint created, const double *u, const double *h,
                                     bool u_read);
};

}    // namespace LAMMPS_NS

#endif
