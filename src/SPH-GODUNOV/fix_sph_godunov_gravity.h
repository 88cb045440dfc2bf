/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: fix sph/godunov/gravity, the gravity of a point mass GM at a
   fixed position (a central star), with optional Plummer softening, an
   accretion radius whose swallowed particles are tallied as a sink's mass,
   momentum, angular momentum and energy, its potential energy for thermo
   (fix_modify energy yes), and the step limit dt <= C sqrt(h/|a|).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/godunov/gravity,FixSPHGodunovGravity);
// clang-format on
#else

#ifndef LMP_FIX_SPH_GODUNOV_GRAVITY_H
#define LMP_FIX_SPH_GODUNOV_GRAVITY_H

#include "fix.h"
#include "sph_godunov_interfaces.h"

namespace LAMMPS_NS {

class FixSPHGodunovGravity : public Fix, public SPHHub::StepLimiter {
 public:
  FixSPHGodunovGravity(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void pre_exchange() override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double local_step_limit() override;

 private:
  /// what the accretion radius has taken in: the sink's tallies (global vector 1-9)
  enum Tally { MASS, PX, PY, PZ, LX, LY, LZ, ENERGY, COUNT, NTALLY };

  double gm_, centre_[3];
  double soft2_;            // Plummer softening length squared
  double accrete_radius_;   // 0: no accretion
  double cacc_;             // dt <= cacc sqrt(h/|a|)
  double potential_local_;  // sum m phi of the owned atoms at the last force evaluation
  int inside_local_;        // owned atoms inside the accretion radius at the last evaluation
  double tally_[NTALLY];
  class SPHHubState *hub_;    // optional: h for the step limit, u for the energy tally

  /// displacement from the mass, its squared length (softened) and the potential there
  double offset(const double *x, double d[3]) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
