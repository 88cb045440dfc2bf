/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the small interfaces between fix sph/godunov (the hub) and the
   styles and units around it: what the hub offers them (Hub: the fields and
   settings they read; Requests: what they ask for at init), what a pair
   style or a fix implements for the hub (Client, PressureSource,
   StepLimiter, BoundaryVelocity, StepPlanner) and for the integrator
   (MovingBoundary), and the plain types they exchange (NeighbourView,
   KeptPairs, GradientForm, StabilityScales). The pair styles, the fixes and
   the hub's units include this header, not the hub's, so that every arrow
   between them points here (docs/design.md).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_GODUNOV_INTERFACES_H
#define LMP_SPH_GODUNOV_INTERFACES_H

#include "lmptype.h"
#include "sph_kernel.h"

#include <cstddef>
#include <vector>

namespace LAMMPS_NS {

class LAMMPS;
class Force;
class Pair;

namespace SPHHub {

class Requests;
class Hub;

// eqs. (15) and (16); Corrected: eq. (15) times the inverse first moment (exact for a
// linear field on any arrangement; it serves a request for the symmetric form too)
enum class GradientForm { Symmetric, NonSymmetric, Corrected };

/// what a hydrodynamic pair style gives the hub: p and c of atoms 0..n-1 from rho and u
class PressureSource {
 public:
  virtual void pressure_and_sound_speed(int n, const double *rho, const double *u, double *p,
                                        double *c) = 0;
  /// false for an isothermal gas: its u is neither read nor evolved
  virtual bool uses_internal_energy() const = 0;

 protected:
  ~PressureSource() = default;    // never deleted through this interface
};

/// a pair style of the package: at every init the hub asks each pair style in force (a
/// hybrid's sub-styles included) what it needs, so that a redefined pair style never
/// leaves the requests of the one before
class Client {
 public:
  virtual void add_requests(Requests &hub) = 0;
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

/// a fix whose effect limits the step (central gravity: dt <= C sqrt(h/|a|)); the hub finds
/// every one at init, so that a new effect adds its limit without touching the integrator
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
  virtual double plan_first_step(Hub &hub) = 0;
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


/// what a Client asks the hub for in add_requests, renewed at every init
class Requests {
 public:
  /// grad v of the form given, owned + ghost; requester names the style in errors
  virtual void request_velocity_gradient(GradientForm, const char *requester) = 0;
  virtual void request_density_gradient() = 0;
  virtual void request_pressure_gradient() = 0;
  /// 1/rho of owned and ghost atoms: one division per atom and density pass, where the pair
  /// loops would divide per pair
  virtual void request_specific_volume() = 0;
  /// second-order states look ahead by half a step: the first step of a run is planned first
  virtual void request_time_centring() = 0;
  /// p and c every step, ghosts included, from this style's equation of state
  virtual void set_pressure_source(PressureSource *, const char *requester) = 0;
  /// the style reads the kernel gradient factors F(r, s h_i), F(r, s h_j) of its pairs with
  /// the mutual factor s (PairSPHBase::supported_pairs)
  virtual void request_pair_factors() = 0;

 protected:
  ~Requests() = default;
};

/// What fix sph/godunov offers the styles and fixes of the package: the per-atom fields of
/// the passes (owned and ghost atoms unless noted), the settings the pair loops share, and
/// the integrator's access to the stages. Read once per force evaluation, not per pair.
class Hub {
 public:
  virtual double *density() const = 0;
  virtual double *internal_energy() const = 0;    // owned atoms
  virtual double *smoothing_length() const = 0;
  /// the forces of the SPH pair styles alone; the hub adds them to atom->f
  virtual double **sph_force() const = 0;
  /// de/dt (total-energy form)
  virtual double *energy_rate() const = 0;
  // the gradients the pair styles asked for (the gradient unit, sph_gradients.h)
  virtual double **velocity_gradient() const = 0;    // [i][3a+b]
  virtual double **density_gradient() const = 0;     // [i][a]
  virtual double **pressure_gradient() const = 0;    // [i][a]
  // p and c, with a PressureSource
  virtual double *pressure() const = 0;
  virtual double *sound_speed() const = 0;
  /// 1/rho, for the styles that asked (request_specific_volume)
  virtual const double *specific_volume() const = 0;
  virtual ParticleMasses particle_masses() const = 0;
  /// one atom's mass; a loop over atoms takes particle_masses() once instead
  double particle_mass(int i) const { return particle_masses()(i); }
  /// false when no hydrodynamic pair style gives the equation of state
  virtual bool hydrodynamic() const = 0;
  /// false when an isothermal equation of state makes u meaningless
  virtual bool evolves_internal_energy() const = 0;

  virtual SPHGodunov::KernelKind kernel() const = 0;
  /// neighbour radius every kernel support fits into
  virtual double cutoff() const = 0;
  /// lists support: neighbour lists sized by each atom's own kernel support (atom->radius)
  virtual bool support_lists() const = 0;
  /// lists support: the pairs (each once, newton on) that a pair term can need before the
  /// next build, r < max(W_i, W_j) + skin (docs/design.md)
  virtual NeighbourView half_neighbours() const = 0;
  /// h of the kernel in the mutually smoothed sums: sqrt(2) h (Inutsuka 2002) or h (PySPH)
  virtual double mutual_smoothing_factor() const = 0;
  /// hfixed: every atom's h is the same number, so that F(r, s h_j) = F(r, s h_i)
  virtual bool uniform_smoothing_length() const = 0;
  /// the pair factors are kept between the loops of one density pass (KeptPairs)
  virtual bool keeps_pair_factors() const = 0;
  virtual KeptPairs &kept_pairs() = 0;

  /// the pair styles report their stability scales while they compute, each of a kind
  virtual void report_timescale(ScaleKind kind, double scale) = 0;
  /// global minima of the scales reported during the last force evaluation, and of the
  /// StepLimiter fixes' limits at the current positions (one allreduce)
  virtual StabilityScales stability_scales() const = 0;
  /// the step length that time-centred (second-order) states look ahead with
  virtual double centring_timestep() const = 0;
  virtual void set_centring_timestep(double dt) = 0;
  /// the number of density passes so far: x, h, rho and the lists stay the same between two
  /// of them, so a value kept with this count is valid while the count is unchanged
  virtual bigint density_passes() const = 0;

  // ---- viscous stages (an integrator that substeps the viscosity, StepPlanner) -------------
  /// true in the step's force evaluation when the viscous styles' forces come from the
  /// integrator's stages instead: they then only report their timescale
  virtual bool defers_viscous_forces() const = 0;
  /// the viscous styles' forces and de/dt at the current v, x, rho and h held fixed, into
  /// the caller's buffers of atom->nmax atoms (results on owned atoms)
  virtual void evaluate_viscous_rates(double **stage_force, double *stage_energy_rate) = 0;
  /// zero what the pair styles add to and the reported scales (after a dry evaluation)
  virtual void clear_pair_outputs() = 0;

 protected:
  ~Hub() = default;
};

/// the one fix sph/godunov of the run; stops with an error naming the caller without one
Hub &find_hub(LAMMPS *lmp, const char *caller);
/// the same, or nullptr without one (for a fix that works without the hub)
Hub *find_optional_hub(LAMMPS *lmp, const char *caller);
/// every pair style in force: the pair style itself or each sub-style of a hybrid
std::vector<class Pair *> pair_styles_in_force(class Force *force);

}    // namespace SPHHub
}    // namespace LAMMPS_NS

#endif
