/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: fix sph/godunov, the hub of an SPH run.

   Owns the per-particle SPH state, its keywords, finding its collaborators
   and the order of the passes before the pair styles add their forces
   (docs/design.md, "The hub and its units"):
     0. check of the state it reads (finite, physical)
     1. density and smoothing length (the density unit, sph_density.h)
     2. p and c from the hydro style's equation of state, 1/rho where asked
     3. velocity, density and pressure gradients, when a pair style asked for
        them (the gradient unit, sph_gradients.h)
   each followed by forward communication to the ghost atoms; after the pair
   styles, the SPH forces and de/dt of ghost atoms go back to their owners and
   the SPH forces join atom->f. With lists support, the list unit
   (sph_support_lists.h) sizes and trims the neighbour lists.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/godunov,FixSPHGodunov);
// clang-format on
#else

#ifndef LMP_FIX_SPH_GODUNOV_H
#define LMP_FIX_SPH_GODUNOV_H

#include "atom.h"
#include "fix.h"

#include <algorithm>
#include <vector>
#include "sph_godunov_interfaces.h"
#include "sph_density.h"
#include "sph_gradients.h"
#include "sph_kernel.h"
#include "sph_state_checks.h"
#include "sph_support_lists.h"

namespace LAMMPS_NS {

class FixSPHGodunov final : public Fix, public SPHHub::Hub, public SPHHub::Requests {
 public:
  FixSPHGodunov(class LAMMPS *, int, char **);
  ~FixSPHGodunov() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void setup_pre_reverse(int, int) override;
  void pre_reverse(int, int) override;
  void set_arrays(int) override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  /// ID of the fix property/atom that holds d_rho, d_u, d_h: one name for every hub, so that
  /// a restart file gives its state to a hub of any ID
  static constexpr const char *STATE_FIX_ID = "SPH_GODUNOV_STATE";

  // ---- SPHHub::Hub: what the other styles of the package read --------------------------
  double *density() const override;
  double *internal_energy() const override;
  double *smoothing_length() const override;
  double **sph_force() const override { return sph_force_; }
  double *energy_rate() const override { return energy_rate_; }
  double **velocity_gradient() const override { return gradients_.velocity_gradient(); }
  double **density_gradient() const override { return gradients_.density_gradient(); }
  double **pressure_gradient() const override { return gradients_.pressure_gradient(); }
  double *pressure() const override { return pressure_; }
  double *sound_speed() const override { return sound_speed_; }
  const double *specific_volume() const override { return specific_volume_; }
  SPHHub::ParticleMasses particle_masses() const override
  {
    return {atom->rmass, atom->mass, atom->type};
  }
  bool hydrodynamic() const override { return pressure_source_ != nullptr; }
  bool evolves_internal_energy() const override
  {
    return !pressure_source_ || pressure_source_->uses_internal_energy();
  }
  SPHGodunov::KernelKind kernel() const override { return kernel_; }
  double cutoff() const override { return cutoff_; }
  bool support_lists() const override { return support_lists_; }
  SPHHub::NeighbourView half_neighbours() const override { return lists_.half(); }
  double mutual_smoothing_factor() const override { return mutual_factor_; }
  bool uniform_smoothing_length() const override { return fixed_h_ > 0.0; }
  /// two readers, or the rkl2 stages, or hfixed (whose density pass fills them)
  bool keeps_pair_factors() const override
  {
    return pair_factor_readers_ > 1 || viscous_substeps_ ||
        (fixed_h_ > 0.0 && pair_factor_readers_ > 0);
  }
  SPHHub::KeptPairs &kept_pairs() override { return kept_pairs_; }
  void report_timescale(SPHHub::ScaleKind kind, double scale) override
  {
    double &least = local_scales_[static_cast<int>(kind)];
    least = std::min(least, scale);
  }
  SPHHub::StabilityScales stability_scales() const override;
  /// the length of the last step the integrator took, the step it plans for its first one,
  /// or update->dt without an integrator
  double centring_timestep() const override;
  void set_centring_timestep(double dt) override { centring_dt_ = dt; }
  bigint density_passes() const override { return density_passes_; }
  bool defers_viscous_forces() const override { return viscous_substeps_ && !in_viscous_stage_; }
  /// forward v, the velocity gradient when asked for (forwarded), the viscous pair styles,
  /// reverse comm
  void evaluate_viscous_rates(double **stage_force, double *stage_energy_rate) override;
  void clear_pair_outputs() override;

  // ---- SPHHub::Requests, made from SPHHub::Client::add_requests while the hub initialises --
  void request_velocity_gradient(SPHHub::GradientForm, const char *requester) override;
  void request_density_gradient() override { gradients_.request_density_gradient(); }
  void request_pressure_gradient() override { gradients_.request_pressure_gradient(); }
  void request_specific_volume() override { specific_volume_requested_ = true; }
  void request_time_centring() override { time_centring_requested_ = true; }
  void set_pressure_source(SPHHub::PressureSource *, const char *requester) override;
  void request_pair_factors() override { ++pair_factor_readers_; }

 private:
  enum class CommStage {
    DensityAndSmoothing, Gradients, Velocity, VelocityGradient, DensitySums, GradientSums
  };

  SPHGodunov::KernelKind kernel_;
  double cutoff_;          // neighbour radius all kernel supports must fit into
  double eta_;             // h = eta (m/rho)^(1/d)
  double mutual_factor_;
  int frozen_groupbit_;    // atoms that keep the rho and h they were given (blocks)
  double fixed_h_;         // > 0 (hfixed): every h is this, the density one sum, no iteration
  bool support_lists_;     // lists support: size-based lists that follow each atom's support
  double margin_;          // lists support: W = (1 + margin) s h mutual

  int index_rho_, index_u_, index_h_;

  double **sph_force_;
  double *energy_rate_;
  double *pressure_, *sound_speed_;
  double *specific_volume_;
  bool specific_volume_requested_;
  bool time_centring_requested_;
  bool requester_viscous_;     // collect_requests: the client asking is viscous
  SPHSupportLists lists_;      // the list unit (lists support): radii, trimmed lists
  SPHDensity density_;         // the density unit: rho and h of every pass, its statistics
  SPHGradients gradients_;     // the gradient unit: G, grad rho, grad p and their passes
  SPHStateChecks state_checks_;    // the checks of the state the passes read
  bool viscous_substeps_;      // the integrator substeps the viscous styles
  bool in_viscous_stage_;      // inside evaluate_viscous_rates
  bigint density_passes_;      // density passes so far (density_passes())
  std::vector<class Pair *> viscous_styles_;    // the viscous pair styles in force
  int pair_factor_readers_;    // the styles that read pair factors (request_pair_factors)
  SPHHub::KeptPairs kept_pairs_;
  SPHHub::PressureSource *pressure_source_;
  SPHHub::StepPlanner *planner_;
  std::vector<SPHHub::StepLimiter *> limiters_;
  std::vector<SPHHub::BoundaryVelocity *> boundaries_;
  int nmax_;
  int nmax_hydro_, nmax_specific_volume_;
  CommStage comm_stage_;
  class NeighList *list_;
  class NeighList *half_list_;    // hfixed: the half list of the density sum
  class NeighRequest *half_request_;    // hfixed: its request, which init_list tells apart

  double local_scales_[static_cast<int>(SPHHub::ScaleKind::Count)];    // this rank's minima
  bigint created_atoms_;         // atoms created on this rank since the last run
  double centring_dt_;           // 0 until the integrator plans or takes a step

  void collect_requests();
  void grow_work_arrays();
  void update_state();
  double kernel_support() const;
  SPHHub::NeighbourView full_neighbours() const;
  bool gradients_over_kept_pairs() const;
  SPHDensity::Pass density_pass();
  SPHGradients::Fields gradient_fields() const;
  void update_boundary_velocities(bool refresh);
};

}    // namespace LAMMPS_NS

#endif
#endif
