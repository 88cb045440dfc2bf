/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the small interfaces between fix sph/godunov (the hub) and the
   styles and units around it: what a pair style or a fix implements for the
   hub (Client, PressureSource, BoundaryVelocity, StepPlanner) or for the
   integrator (StepLimiter, MovingBoundary), and the plain types they
   exchange (NeighbourView, KeptPairs, GradientForm, StabilityScales). What
   the hub offers them is its state (sph_hub_state.h). The pair styles, the
   fixes and the hub's units include these headers, not the hub's, so that
   every arrow between them points down (docs/design.md).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_GODUNOV_INTERFACES_H
#define LMP_SPH_GODUNOV_INTERFACES_H

#include "lmptype.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace LAMMPS_NS {

class LAMMPS;
class Force;
class Pair;
class SPHHubState;

namespace SPHHub {

// eqs. (15) and (16); Corrected: eq. (15) times the inverse first moment (exact for a
// linear field on any arrangement; it serves a request for the symmetric form too)
enum class GradientForm { Symmetric, NonSymmetric, Corrected };

/// what a hydrodynamic pair style gives the hub: p and c of atoms 0..n-1 from rho and u
class PressureSource {
 public:
  virtual void pressure_and_sound_speed(int n, const double *rho, const double *u, double *p,
                                        double *c) = 0;
  /// false for a barotropic law (isothermal, polytropic, Tait): its u is neither read nor
  /// evolved
  virtual bool uses_internal_energy() const = 0;

 protected:
  ~PressureSource() = default;    // never deleted through this interface
};

/// a pair style of the package: at every init the hub asks each pair style in force (a
/// hybrid's sub-styles included) what it needs, so that a redefined pair style never
/// leaves the requests of the one before
class Client {
 public:
  virtual void add_requests(SPHHubState &hub) = 0;
  /// stops with an error if the pair style will skip pairs it must see (asked after the
  /// pair styles' init, so that a hybrid has handed out its type pairs)
  virtual void check_type_pairs() const {}
  /// true if the style computes the pairs of atom types i and j (in a hybrid: those that
  /// pair_coeff gave it)
  virtual bool acts_on(int i, int j) const = 0;
  /// true for a viscous style: its forces depend on v at fixed x and rho, so an integrator
  /// may evaluate them in stages of its own (fix sph/godunov/integrate rkl2)
  virtual bool viscous() const { return false; }

 protected:
  ~Client() = default;
};

/// a fix whose effect limits the step (central gravity: dt <= C sqrt(h/|a|)); the integrator
/// finds every one at init, so that a new effect adds its limit without touching it
class StepLimiter {
 public:
  /// the longest stable step for the owned atoms of this rank (infinity: no limit)
  virtual double local_step_limit() = 0;

 protected:
  ~StepLimiter() = default;
};

/// the mass of atom i for the pair loops: a local copy keeps the three pointers in registers,
/// where the loop's stores to f would make the compiler load them again for every pair
struct ParticleMasses {
  const double *rmass, *mass;
  const int *type;
  double operator()(int i) const { return rmass ? rmass[i] : mass[type[i]]; }
};

/// The neighbours j in jlist closer to xi than sqrt(limit): keep(k, j, rsq) for the k-th of
/// them; returns their number (the gather of the batched kernel sums)
template <int DIM, class Keep>
inline int gather_inside(double *const *x, const double *xi, const int *jlist, int jnum,
                         double limit, Keep &&keep)
{
  int n = 0;
  for (int jj = 0; jj < jnum; ++jj) {
    const int j = jlist[jj] & NEIGHMASK;
    double rsq = 0.0;
    for (int b = 0; b < DIM; ++b) rsq += (xi[b] - x[j][b]) * (xi[b] - x[j][b]);
    if (rsq < limit) keep(n++, j, rsq);
  }
  return n;
}

/// a neighbour list as the passes read it: LAMMPS's own, or one the hub trimmed from it
struct NeighbourView {
  int inum;
  const int *ilist;
  const int *numneigh;
  int *const *firstneigh;
};

/// a fix whose particles take their velocity from the fluid around them (fix
/// sph/godunov/block wall noslip); the hub calls it after the density pass and in every
/// viscous stage, with the fluid's v forwarded, and forwards v again after it
class BoundaryVelocity {
 public:
  /// full: the own-support list of the density pass; refresh: evaluate the prescribed
  /// velocities anew (in the step's passes; the stages keep those of mid-step)
  virtual void set_boundary_velocity(const NeighbourView &full, bool refresh) = 0;

 protected:
  ~BoundaryVelocity() = default;
};

/// a fix that moves its particles with a prescribed velocity (fix sph/godunov/block): an
/// integrator that evaluates forces inside its step (fix sph/godunov/integrate rkl2) takes
/// them at the middle of the step, and runs before them
class MovingBoundary {
 public:
  /// the prescribed velocity of the fix's particles at the current time plus offset
  virtual void prescribe_velocity_at(double offset) = 0;

 protected:
  ~MovingBoundary() = default;
};

/// the kinds of stability scale a style reports while it computes; the integrator turns each
/// kind into a step limit with its own factor
enum class ScaleKind {
  Parabolic,        // h^2/D of a diffusive term (viscosity: D = nu); cvisc, rkl2 stages
  Signal,           // h/v_sig of a hydrodynamic style; ccfl
  RelativeSpeed,    // h_ij/|v_i - v_j| over the pairs of every style; ccfl
  Effect,           // the StepLimiter fixes' limits (already a time)
  Count
};

/// the global stability scales of one force evaluation, by kind (infinity: none reported)
struct StabilityScales {
  double by_kind[static_cast<int>(ScaleKind::Count)];
  double operator[](ScaleKind kind) const { return by_kind[static_cast<int>(kind)]; }
};

/// the integrator, as the hub sees it: the step that time-centred states look ahead with
class StepPlanner {
 public:
  /// the step that the first force evaluation of a run looks ahead with: the last step taken,
  /// or before the first one the step planned from a dry force evaluation of the hub's
  /// passes as they stand (called at the end of the hub's setup_pre_force)
  virtual double plan_first_step(SPHHubState &hub) = 0;
  /// the hub's evaluation of the viscous styles' forces and de/dt at the current v with x,
  /// rho and h held (into the two buffers given, of atom->nmax atoms), which an integrator
  /// that substeps the viscosity calls in its stages; handed over at every init
  virtual void set_viscous_stage(std::function<void(double **, double *)> evaluate) = 0;
  /// true when it advances the viscous terms in stages of its own (super-time-stepping):
  /// the viscous styles then leave the force evaluation of the step to those stages
  virtual bool substeps_viscosity() const = 0;

 protected:
  ~StepPlanner() = default;
};

/// The pair factors of one density pass, kept where more than one pair loop reads them
/// between two density passes (two styles in hybrid/overlay, or the rkl2 stages): the first
/// loop fills them, the others read them (PairSPHBase::prepare_supported_pairs). Per atom of
/// the half list it was filled from, its pairs inside the supports, j, F_i, F_j. With
/// hfixed the density pass fills them, with the exps of its own sum, and F_j = F_i (fj stays
/// empty).
struct KeptPairs {
  bigint pass = -1;    // the density pass they belong to
  NeighbourView list{0, nullptr, nullptr, nullptr};
  std::vector<std::size_t> first;
  std::vector<int> index;
  std::vector<double> fi, fj;
  /// empty, to be filled for this density pass over this list
  void start(bigint density_pass, const NeighbourView &pairs)
  {
    pass = density_pass;
    list = pairs;
    first.resize(pairs.inum + 1);
    index.clear();
    fi.clear();
    fj.clear();
  }
};


/// every pair style in force: the pair style itself or each sub-style of a hybrid
std::vector<class Pair *> pair_styles_in_force(class Force *force);

}    // namespace SPHHub
}    // namespace LAMMPS_NS

#endif
