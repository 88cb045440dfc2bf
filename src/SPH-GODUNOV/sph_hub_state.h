/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what fix sph/godunov (the hub) publishes to the styles and
   fixes of the package. The per-atom fields of the passes (rho, u, h, p, c,
   1/rho, the gradients), the buffers the pair styles add their forces and
   de/dt to, the settings the pair loops share, the kept pairs, the reported
   stability scales, and the requests the pair styles make at init. The hub
   owns one and fills it; the others read it and call nothing of the hub, so
   that every arrow between them points here (docs/design.md, "The hub and
   its units"). Found by SPHHub::find_hub.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_HUB_STATE_H
#define LMP_SPH_HUB_STATE_H

#include "atom.h"
#include "pointers.h"
#include "sph_godunov_interfaces.h"
#include "sph_gradients.h"
#include "sph_support_lists.h"

#include <algorithm>
#include <iterator>
#include <limits>

namespace LAMMPS_NS {

class SPHHubState : protected Pointers {
 public:
  SPHHubState(LAMMPS *, SPHGradients &, SPHSupportLists &);
  ~SPHHubState() override;

  /// the hub's keywords the readers share
  struct Settings {
    SPHGodunov::KernelKind kernel;
    double cutoff;           // neighbour radius every kernel support fits into
    double mutual_factor;    // h of the mutually smoothed sums: s h, s = sqrt(2) or 1
    double fixed_h;          // > 0 (hfixed): every atom's h is this
    bool support_lists;      // lists support: lists sized by each atom's own support
  };
  void configure(const Settings &settings) { settings_ = settings; }
  /// the name under which the hub's Fix::extract hands out its state (SPHHub::find_hub)
  static constexpr const char *EXTRACT_NAME = "sph_godunov_hub_state";
  /// the columns of d_rho, d_u, d_h in atom->dvector (the hub's fix property/atom)
  void set_state_columns(int rho, int u, int h)
  {
    index_rho_ = rho;
    index_u_ = u;
    index_h_ = h;
  }

  // ---- the fields of the passes (owned and ghost atoms unless noted) -------------------
  double *density() const { return atom->dvector[index_rho_]; }
  double *internal_energy() const { return atom->dvector[index_u_]; }    // owned atoms
  double *smoothing_length() const { return atom->dvector[index_h_]; }
  /// the forces of the SPH pair styles alone; the hub adds them to atom->f
  double **sph_force() const { return sph_force_; }
  /// de/dt (total-energy form)
  double *energy_rate() const { return energy_rate_; }
  // the gradients the pair styles asked for (the gradient unit, sph_gradients.h)
  double **velocity_gradient() const { return gradients_.velocity_gradient(); }    // [i][3a+b]
  double **density_gradient() const { return gradients_.density_gradient(); }      // [i][a]
  double **pressure_gradient() const { return gradients_.pressure_gradient(); }    // [i][a]
  // p and c, with a PressureSource
  double *pressure() const { return pressure_; }
  double *sound_speed() const { return sound_speed_; }
  /// 1/rho, for the styles that asked (request_specific_volume)
  const double *specific_volume() const { return specific_volume_; }
  SPHHub::ParticleMasses particle_masses() const { return {atom->rmass, atom->mass, atom->type}; }
  /// one atom's mass; a loop over atoms takes particle_masses() once instead
  double particle_mass(int i) const { return particle_masses()(i); }
  /// false when no hydrodynamic pair style gives the equation of state
  bool hydrodynamic() const { return pressure_source_ != nullptr; }
  /// false when a barotropic equation of state makes u meaningless
  bool evolves_internal_energy() const { return evolves_internal_energy_; }

  // ---- the settings the pair loops share ------------------------------------------------
  SPHGodunov::KernelKind kernel() const { return settings_.kernel; }
  double cutoff() const { return settings_.cutoff; }
  bool support_lists() const { return settings_.support_lists; }
  /// lists support: the pairs (each once, newton on) that a pair term can need before the
  /// next build, r < max(W_i, W_j) + skin (docs/design.md)
  SPHHub::NeighbourView half_neighbours() const { return lists_.half(); }
  double mutual_smoothing_factor() const { return settings_.mutual_factor; }
  /// hfixed: every atom's h is the same number, so that F(r, s h_j) = F(r, s h_i)
  bool uniform_smoothing_length() const { return settings_.fixed_h > 0.0; }
  /// the pair factors are kept between the loops of one density pass (KeptPairs): two
  /// readers, or the rkl2 stages, or hfixed (whose density pass fills them)
  bool keeps_pair_factors() const
  {
    return pair_factor_readers_ > 1 || viscous_substeps_ ||
        (settings_.fixed_h > 0.0 && pair_factor_readers_ > 0);
  }
  SPHHub::KeptPairs &kept_pairs() { return kept_pairs_; }
  /// the number of density passes so far: x, h, rho and the lists stay the same between two
  /// of them, so a value kept with this count is valid while the count is unchanged
  bigint density_passes() const { return density_passes_; }

  // ---- stability scales and the step ---------------------------------------------------
  /// the pair styles report their stability scales while they compute, each of a kind
  void report_timescale(SPHHub::ScaleKind kind, double scale)
  {
    double &least = local_scales_[static_cast<int>(kind)];
    least = std::min(least, scale);
  }
  /// global minima of the scales reported during the last force evaluation, with effect the
  /// least step limit of the StepLimiter fixes on this rank (one allreduce)
  SPHHub::StabilityScales stability_scales(double effect) const;
  /// the step length that time-centred (second-order) states look ahead with: the length of
  /// the last step the integrator took, the step it plans for its first one, or update->dt
  /// without an integrator
  double centring_timestep() const;
  void set_centring_timestep(double dt) { centring_dt_ = dt; }
  /// true in the step's force evaluation when the viscous styles' forces come from the
  /// integrator's stages instead: they then only report their timescale
  bool defers_viscous_forces() const { return viscous_substeps_ && !in_viscous_stage_; }

  // ---- requests, made from SPHHub::Client::add_requests while the hub initialises --------
  void request_velocity_gradient(SPHHub::GradientForm form, const char *requester)
  {
    gradients_.request_velocity_gradient(form, requester, requester_viscous_);
  }
  void request_density_gradient() { gradients_.request_density_gradient(); }
  void request_pressure_gradient() { gradients_.request_pressure_gradient(); }
  /// 1/rho of owned and ghost atoms: one division per atom and density pass, where the pair
  /// loops would divide per pair
  void request_specific_volume() { specific_volume_requested_ = true; }
  /// second-order states look ahead by half a step: the first step of a run is planned first
  void request_time_centring() { time_centring_requested_ = true; }
  /// p and c every step, ghosts included, from this style's equation of state
  void set_pressure_source(SPHHub::PressureSource *, const char *requester);
  /// the style reads the kernel gradient factors F(r, s h_i), F(r, s h_j) of its pairs with
  /// the mutual factor s (PairSPHBase::supported_pairs)
  void request_pair_factors() { ++pair_factor_readers_; }

  // ---- what the hub does with it --------------------------------------------------------
  /// forgets the requests of the last init
  void clear_requests();
  void set_requester_viscous(bool viscous) { requester_viscous_ = viscous; }
  void set_viscous_substeps(bool substeps) { viscous_substeps_ = substeps; }
  bool viscous_substeps() const { return viscous_substeps_; }
  bool time_centring_requested() const { return time_centring_requested_; }
  int pair_factor_readers() const { return pair_factor_readers_; }
  SPHHub::PressureSource *pressure_source() const { return pressure_source_; }
  /// the buffers for atom->nmax atoms
  void grow();
  /// what the requests' pressure source says of u (after the requests)
  void set_evolves_internal_energy(bool evolves) { evolves_internal_energy_ = evolves; }
  /// after a density pass: its number, and 1/rho where asked
  void count_density_pass() { ++density_passes_; }
  void update_specific_volume(int nall);
  /// zero what the pair styles add to (SPH force, de/dt, owned + ghost) and the scales
  void clear_pair_outputs();
  /// the viscous styles add to the caller's stage buffers between these two calls (the
  /// integrator's rkl2 stages): the buffers are swapped in and zeroed, and swapped back
  void begin_viscous_stage(double **&stage_force, double *&stage_energy_rate);
  void end_viscous_stage(double **&stage_force, double *&stage_energy_rate);
  double memory_usage() const;

 private:
  SPHGradients &gradients_;
  SPHSupportLists &lists_;
  Settings settings_;
  int index_rho_, index_u_, index_h_;
  double **sph_force_;
  double *energy_rate_;
  double *pressure_, *sound_speed_;
  double *specific_volume_;
  int nmax_, nmax_hydro_, nmax_specific_volume_;
  bool specific_volume_requested_, time_centring_requested_;
  bool requester_viscous_;     // clear_requests .. : the client asking is viscous
  bool viscous_substeps_;      // the integrator substeps the viscous styles
  bool in_viscous_stage_;      // between begin_viscous_stage and end_viscous_stage
  int pair_factor_readers_;    // the styles that read pair factors (request_pair_factors)
  bigint density_passes_;
  SPHHub::KeptPairs kept_pairs_;
  SPHHub::PressureSource *pressure_source_;
  bool evolves_internal_energy_;
  double local_scales_[static_cast<int>(SPHHub::ScaleKind::Count)];    // this rank's minima
  double centring_dt_;    // 0 until the integrator plans or takes a step
};

namespace SPHHub {
/// the state of the one fix sph/godunov of the run; stops with an error naming the caller
/// without one
SPHHubState &find_hub(LAMMPS *lmp, const char *caller);
/// the same, or nullptr without one (for a fix that works without the hub)
SPHHubState *find_optional_hub(LAMMPS *lmp, const char *caller);
}    // namespace SPHHub

}    // namespace LAMMPS_NS

#endif
