/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: fix sph/godunov/block, a moving boundary block: particles
   whose velocity is prescribed every step (constants or equal-/atom-style
   variables of time and position), moved with it, never integrated as
   fluid, and still part of every SPH sum (no-slip walls, Cha & Wood Sec. 4.1).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/godunov/block,FixSPHGodunovBlock);
// clang-format on
#else

#ifndef LMP_FIX_SPH_GODUNOV_BLOCK_H
#define LMP_FIX_SPH_GODUNOV_BLOCK_H

#include "fix.h"
#include "sph_godunov_interfaces.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSPHGodunovBlock : public Fix,
                           public SPHHub::BoundaryVelocity,
                           public SPHHub::MovingBoundary {
 public:
  FixSPHGodunovBlock(class LAMMPS *, int, char **);
  ~FixSPHGodunovBlock() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void initial_integrate(int) override;
  void post_integrate() override;
  void *extract(const char *, int &) override;
  /// the prescribed velocity at the current time plus offset (the stages of rkl2 take the
  /// blocks at the middle of the step)
  void prescribe_velocity_at(double offset) override;
  void set_boundary_velocity(const SPHHub::NeighbourView &, bool refresh) override;

 private:
  enum class Source { Constant, EqualVariable, AtomVariable };
  struct Component {
    Source source = Source::Constant;
    double value = 0.0;
    std::string variable;
    int index = -1;
  };
  Component velocity_[3];
  class SPHHubState *hub_;
  int frozen_density_;    // 1: the hub keeps the block's d_rho and d_h (density fixed)
  bool noslip_;           // wall noslip: v = 2 v_prescribed - the fluid's kernel average
  int boundary_groupbit_;    // the atoms of every block: not fluid
  std::vector<double> prescribed_;    // wall noslip: the prescribed v of the owned atoms
  double *work_;
  int nmax_;

  void prescribe_velocity();
  template <class Kernel> void mirror_fluid_velocity(const Kernel &,
                                                     const SPHHub::NeighbourView &);
};

}    // namespace LAMMPS_NS

#endif
#endif
