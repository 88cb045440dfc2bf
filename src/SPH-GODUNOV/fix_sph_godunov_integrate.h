/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: fix sph/godunov/integrate, the GSPH step of Inutsuka (2002)
   for x, v and the internal energy (docs/design.md), with the timestep set
   every step from the stability limits of the pair styles and of the fixes
   that limit it. The work of the SPH pair forces is exchanged with u, that
   of every other force (fixes, other pair styles) goes to the kinetic
   energy alone; those other forces kick by velocity Verlet (second order).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/godunov/integrate,FixSPHGodunovIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_SPH_GODUNOV_INTEGRATE_H
#define LMP_FIX_SPH_GODUNOV_INTEGRATE_H

#include "fix_sph_godunov.h"

namespace LAMMPS_NS {

class FixSPHGodunovIntegrate : public Fix, public FixSPHGodunov::StepPlanner {
 public:
  FixSPHGodunovIntegrate(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double last_step() const override { return last_dt_; }
  double planned_step(const FixSPHGodunov::StabilityScales &) const override;

 private:
  class FixSPHGodunov *hub_;
  double cvisc_, ccfl_, dtmax_;
  bool adapt_;
  double until_;                     // end time of the run, or infinity
  double dt_viscous_, dt_signal_, dt_effects_;    // the limits of the last step
  bool verlet_external_;     // external verlet: the other forces kick half at each end
  double last_dt_;                   // length of the last step taken, 0 before the first
  double run_start_wall_, run_start_time_;    // wall clock and simulated time at setup

  void set_timestep();
  double current_time() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
