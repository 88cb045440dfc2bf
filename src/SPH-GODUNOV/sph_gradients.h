/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the gradient unit of fix sph/godunov. Owns the velocity,
   density and pressure gradients of owned and ghost atoms, what the pair
   styles asked of them, and the pairs the viscous stages keep between them;
   computes them in the step's pass and in the stages, and packs what its
   forward and reverse communications carry (the hub calls comm and hands
   the buffers here). docs/design.md.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_GRADIENTS_H
#define LMP_SPH_GRADIENTS_H

#include "pointers.h"
#include "sph_godunov_interfaces.h"
#include "sph_kernel.h"

#include <vector>

namespace LAMMPS_NS {

class SPHGradients : protected Pointers {
 public:
  static constexpr int VELOCITY_COMPONENTS = 9;    // G^{ab} at [3a + b]

  /// what a gradient pass reads besides x and v: rho, h, p (with a PressureSource) of owned
  /// and ghost atoms, the masses, the own-support list
  struct Fields {
    const double *rho, *h, *p;
    SPHHub::ParticleMasses mass;
    SPHHub::NeighbourView full;
  };

  explicit SPHGradients(LAMMPS *);
  ~SPHGradients() override;

  // ---- requests, renewed at every init (the hub's collect_requests) ----------
  void clear_requests();
  /// viscous: the requester is a viscous style (whose G the integrator's stages may compute)
  void request_velocity_gradient(SPHHub::GradientForm, const char *requester, bool viscous);
  void request_density_gradient() { density_requested_ = true; }
  void request_pressure_gradient() { pressure_requested_ = true; }
  /// the integrator substeps the viscous styles: the step's pass then computes G only for a
  /// hydro style that reads it
  void set_viscous_substeps(bool substeps) { viscous_substeps_ = substeps; }
  bool velocity_requested() const { return velocity_requested_; }
  /// an uncorrected gradient can walk the density pass's kept pairs (hfixed)
  bool sums_over_kept_pairs() const { return form_ != SPHHub::GradientForm::Corrected; }

  /// the arrays for nmax atoms, of the gradients asked for
  void grow(int nmax);

  // ---- passes ---------------------------------------------------------------------
  /// true if the step's force evaluation needs a gradient pass
  bool in_force_pass() const
  {
    return velocity_in_force_pass() || density_requested_ || pressure_requested_;
  }
  /// the step's pass over the own-support list (W(r, h_i)); or, where kept is given (hfixed,
  /// with kernel factors F(r, H) per kept pair, sums_over_kept_pairs()), over the density
  /// pass's kept pairs, each once: then, with newton on, the ghosts' sums must go to their
  /// owners (reverse communication of force_pass_components())
  void compute_force_pass(SPHGodunov::KernelKind, int dim, const Fields &,
                          const SPHHub::KeptPairs *kept, const double *kept_factor);
  /// G alone in a viscous stage: the first stage of a density pass keeps its pairs, the
  /// others (x, rho, h and the lists unchanged) sum over them with the stage's v
  void compute_stage_velocity_gradient(SPHGodunov::KernelKind, int dim, const Fields &,
                                       bigint density_pass);

  // ---- what the pair styles read (owned + ghost) -----------------------------------
  double **velocity_gradient() const { return velocity_gradient_; }    // [i][3a+b]
  double **density_gradient() const { return density_gradient_; }      // [i][a]
  double **pressure_gradient() const { return pressure_gradient_; }    // [i][a]

  // ---- communication (the hub calls comm with its CommStage, the unit packs) ----------
  /// values per atom of the step's pass: G, grad rho, grad p as computed
  int force_pass_components() const
  {
    return VELOCITY_COMPONENTS * velocity_in_force_pass() + 3 * density_requested_ +
        3 * pressure_requested_;
  }
  /// forward: what the step's pass computed, or in a stage (stage) G alone
  int pack_forward(bool stage, int n, const int *list, double *buf);
  void unpack_forward(bool stage, int n, int first, const double *buf);
  /// reverse (the pass over kept pairs with newton on): the ghosts' sums of the step's pass
  int pack_reverse(int n, int first, double *buf);
  void unpack_reverse(int n, const int *list, const double *buf);

  // ---- diagnostics ----------------------------------------------------------------
  /// gradient corrected: atoms of this rank left with eq. (15) in the last pass
  bigint last_uncorrected() const { return last_uncorrected_; }
  double memory_usage() const;

 private:
  /// visit(g) for each component of atom i that the step's pass computed, in the order of
  /// its communications: G, grad rho, grad p
  template <class Visit> void visit_force_pass(int i, Visit &&visit)
  {
    if (velocity_in_force_pass())
      for (int c = 0; c < VELOCITY_COMPONENTS; ++c) visit(velocity_gradient_[i][c]);
    if (density_requested_)
      for (int c = 0; c < 3; ++c) visit(density_gradient_[i][c]);
    if (pressure_requested_)
      for (int c = 0; c < 3; ++c) visit(pressure_gradient_[i][c]);
  }

  SPHHub::GradientForm form_;
  bool velocity_requested_, density_requested_, pressure_requested_;
  bool hydro_velocity_gradient_;    // a style other than the viscous ones reads G
  bool viscous_substeps_;
  double **velocity_gradient_, **density_gradient_, **pressure_gradient_;
  int nmax_velocity_, nmax_density_, nmax_pressure_;
  bigint last_uncorrected_;
  // the pairs of the viscous stages' G, kept from the first stage of a step (x, rho, h and the
  // lists are the step's in all its stages): per atom of the full list, its neighbours j
  // inside the support with m_j/rho_j F_ij, and with `gradient corrected` the inverse first
  // moment (9 values) and whether the moment could be inverted
  bigint stage_pass_;    // the density pass they belong to
  std::vector<std::size_t> stage_first_;
  std::vector<int> stage_index_;
  std::vector<double> stage_weight_, stage_inverse_;
  std::vector<char> stage_corrected_;
  // per-atom neighbour buffers of the batched kernel gradients
  std::vector<double> work_rsq_, work_factor_;
  std::vector<int> work_index_;

  bool velocity_in_force_pass() const
  {
    return velocity_requested_ && (!viscous_substeps_ || hydro_velocity_gradient_);
  }
  template <class Kernel, bool VELOCITY, bool DENSITY, bool PRESSURE, bool KEEP = false>
  void sum_over_supports(const Fields &);
  template <int DIM> void sum_over_stage_pairs(const Fields &);
  template <class Kernel, bool VELOCITY, bool DENSITY, bool PRESSURE>
  void sum_over_kept_pairs(const Fields &, const SPHHub::KeptPairs &, const double *factor);
};

}    // namespace LAMMPS_NS

#endif
