/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the density unit of fix sph/godunov. The summation density and
   the smoothing length of every owned atom, by one of two strategies behind
   one call: an individual h = eta (m/rho)^(1/d) found by iteration over the
   own-support list (adaptive, the default), or one h for all atoms and one
   sum over the half list (hfixed), which also fills the pair styles' kept
   pairs from the same kernel evaluations. Keeps the pass's statistics for
   fix sph/godunov's output vector. docs/design.md.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_SPH_DENSITY_H
#define LMP_SPH_DENSITY_H

#include "atom.h"
#include "pointers.h"
#include "sph_godunov_interfaces.h"
#include "sph_kernel.h"

#include <functional>
#include <vector>

namespace LAMMPS_NS {

class SPHDensity : protected Pointers {
 public:
  /// the hub's keywords the pass reads
  struct Settings {
    SPHGodunov::KernelKind kernel;
    double cutoff;           // neighbour radius all kernel supports must fit into
    double eta;              // h = eta (m/rho)^(1/d)
    double mutual_factor;    // s of the pair styles' F(r, s h): their supports must fit too
    double htol;             // relative tolerance of the smoothing-length iteration
    int hiter_max;           // its cap of fixed-point passes
    bool hcap;               // hold h at the cutoff's largest instead of stopping
    double fixed_h;          // > 0 (hfixed): every h is this, one sum, no iteration
    double margin;           // lists support: how far a list reaches beyond a support
  };

  /// what one density pass reads and writes
  struct Pass {
    double *rho, *h;             // owned + ghost: written for the owned atoms
    int frozen_groupbit;         // atoms that keep the rho (and h) they were given
    SPHHub::NeighbourView full;  // adaptive: the own-support list
    /// lists support: atom i's list covers supports up to radius[i] + reach_offset;
    /// nullptr: every list covers the cutoff
    const double *radius;
    double reach_offset;
    SPHHub::NeighbourView half;    // hfixed: the half list of the one sum
    /// hfixed with pair styles that read pair factors: the kept pairs to fill (else nullptr),
    /// marked with this density pass's number, with F(r, H) for the gradient pass if asked
    SPHHub::KeptPairs *kept;
    bigint density_pass;
    bool keep_gradient_factors;
    /// hfixed with newton on: sends the ghosts' sums to their owners (pack_sums, unpack_sums)
    std::function<void()> reverse_sums;
  };

  /// the adaptive pass's counts for the output vector (this rank)
  struct Statistics {
    int iterations = 0;         // most smoothing-length passes of an atom
    bigint passes = 0, iterated = 0;    // passes and atoms iterated
    bigint capped = 0;          // atoms held at the largest h the cutoff allows
    bigint outgrown = 0;        // atoms held at the reach of their list
    bigint near_reach = 0;      // atoms whose support came within margin/2 of their reach
  };

  explicit SPHDensity(LAMMPS *);
  /// the settings of the hub's keywords, before the first pass; stops with an error where eta
  /// is too small for the kernel to find h, warns where it makes the density inaccurate
  void configure(const Settings &settings);

  /// hfixed: compare H with the spacing at the next pass (a run's first)
  void start_run() { check_fixed_h_ = settings_.fixed_h > 0.0; }
  void compute(const Pass &);

  const Statistics &statistics() const { return statistics_; }
  /// the statistics of the last pass over all ranks (collective; reduced only when asked for)
  enum class Count { MostIterations, PassesPerAtom, Capped, Outgrown };
  double global_count(Count) const;
  /// hfixed with newton on: the ghosts' sums sum_j m_j W_ij to their owners (the hub calls
  /// comm from Pass::reverse_sums, the unit packs)
  int pack_sums(int n, int first, double *buf) const
  {
    for (int k = 0; k < n; ++k) buf[k] = density_sum_[first + k];
    return n;
  }
  void unpack_sums(int n, const int *list, const double *buf)
  {
    for (int k = 0; k < n; ++k) density_sum_[list[k]] += buf[k];
  }
  /// hfixed: F(r, H) of each kept pair, for the gradient pass over them
  const double *kept_gradient_factors() const { return kept_gradient_factor_.data(); }
  double memory_usage() const;

 private:
  Settings settings_;
  bool check_fixed_h_;
  Statistics statistics_;
  const Pass *pass_;    // the pass being computed
  std::vector<double> density_sum_;
  std::vector<double> kept_gradient_factor_;
  // per-atom neighbour buffers of the kernel sums (squared distances, masses, kernel values),
  // with hfixed the pair factors F(r, s H) of one atom's batch and its F(r, H)
  std::vector<double> work_rsq_, work_mass_, work_kernel_, work_factor_, work_gradient_factor_;
  std::vector<int> work_index_;

  double particle_mass(int i) const
  {
    return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
  }
  /// the largest kernel support that atom i's list covers (owned or ghost)
  double list_reach(int i) const
  {
    return pass_->radius ? pass_->radius[i] + pass_->reach_offset : settings_.cutoff;
  }
  void reserve_work(int neighbours);
  void check_kept_density(int i) const;
  template <class Kernel> void compute_adaptive(const Kernel &);
  template <class Kernel> void compute_fixed_h(const Kernel &);
  template <class Kernel> void warn_if_fixed_h_is_small(const Kernel &);
  template <class Kernel>
  [[noreturn]] void stop_on_smoothing_length(int i, double h_needed, int neighbours);
};

}    // namespace LAMMPS_NS

#endif
