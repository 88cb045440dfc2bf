/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what every pair style of the package shares (not a style
   itself): the hub, the half neighbour list with the hub's cutoff, and a
   table of parameters per atom type (at most MAX_PARAMETERS; which ones, the
   style says) set by pair_coeff I I values, or by pair_coeff * * FILE
   name ... from the columns of a materials file (potentials/), and kept in
   restarts.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_BASE_H
#define LMP_PAIR_SPH_BASE_H

#include "sph_hub_state.h"

#include "atom.h"
#include "error.h"
#include "neigh_list.h"
#include "pair.h"

#include <algorithm>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairSPHBase : public Pair, public SPHHub::Client {
 public:
  PairSPHBase(class LAMMPS *, const char *style);
  ~PairSPHBase() override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void check_type_pairs() const override;
  bool acts_on(int i, int j) const override
  {
    return initialised_pairs_[std::min(i, j) * (atom->ntypes + 1) + std::max(i, j)] != 0;
  }

 protected:
  static constexpr int MAX_PARAMETERS = 3;
  std::string style_;        // the style name, for messages
  SPHHubState *hub_;
  /// parameter k of atom type i (1..ntypes), k < parameter_names().size()
  double type_parameter(int i, int k) const { return type_parameters_[MAX_PARAMETERS * i + k]; }
  /// the type pairs init_one was called for: all of them, except in a hybrid, which calls a
  /// sub-style only for the pairs pair_coeff gave it
  std::vector<char> initialised_pairs_;

  /// per-i neighbour buffers, filled by kernel_gradients_of_neighbours()
  std::vector<int> work_index_;
  std::vector<double> work_rsq_, work_h_, work_fi_, work_fj_, work_del_;
  bool reading_kept_pairs_ = false;    // this pair loop reads the hub's kept pairs
  // what the per-atom helpers of the current pair loop read, kept by start_pair_loop
  SPHHub::NeighbourView loop_pairs_{0, nullptr, nullptr, nullptr};
  bool loop_uniform_h_ = false;
  const SPHHub::KeptPairs *loop_kept_ = nullptr;

  /// call first in compute: a pair style defined after the last run's set-up and run with
  /// `run N pre no` was never initialised (no hub, no list), which LAMMPS does not check
  void require_initialised() const
  {
    if (!hub_)
      error->all(FLERR, "Pair style {} was defined after the last run's set-up, which run N pre "
                 "no skips, so it has no neighbour list or fix sph/godunov: use run N (pre yes) "
                 "after a new pair_style", style_);
  }

  /// the half list of the pair terms: LAMMPS's, or the hub's trimmed one with lists support
  SPHHub::NeighbourView neighbour_pairs() const
  {
    if (hub_->support_lists()) return hub_->half_neighbours();
    return {list->inum, list->ilist, list->numneigh, list->firstneigh};
  }
  /// Call at the start of a pair loop that reads kernel_gradients_of_neighbours: its half
  /// list, which it keeps with the hub's settings that the per-atom helpers read (one call to
  /// the hub per loop, not per atom). A loop over supported_pairs calls
  /// prepare_supported_pairs instead, which calls this.
  SPHHub::NeighbourView start_pair_loop()
  {
    loop_pairs_ = neighbour_pairs();
    loop_uniform_h_ = hub_->uniform_smoothing_length();
    reading_kept_pairs_ = false;
    return loop_pairs_;
  }

  /// The neighbours j of atom i in the half list inside the kernel support of s h_i or s h_j,
  /// in work_index_, with x_i - x_j in work_del_[3k..3k+2] (unless SEPARATIONS is false, for
  /// a style that needs none), their squared distances in work_rsq_ and the kernel gradient
  /// factors F(r, s h_i), F(r, s h_j) (grad_i W = F (x_i - x_j)) in work_fi_, work_fj_, all
  /// of a batch at once; returns their number.
  template <class Kernel, bool SEPARATIONS = true>
  int kernel_gradients_of_neighbours(int i, double s, const double *h)
  {
    double **x = atom->x;
    const int *jlist = loop_pairs_.firstneigh[i];
    const int jnum = loop_pairs_.numneigh[i];
    if (static_cast<int>(work_index_.size()) < jnum) {
      work_index_.resize(jnum);
      for (auto *buffer : {&work_rsq_, &work_h_, &work_fi_, &work_fj_}) buffer->resize(jnum);
      work_del_.resize(3 * jnum);
    }
    const double reach = Kernel::support * s;
    int n = 0;
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      double del[3] = {0.0, 0.0, 0.0};
      double rsq = 0.0;
      for (int b = 0; b < Kernel::dimension; ++b) {
        del[b] = x[i][b] - x[j][b];
        rsq += del[b] * del[b];
      }
      const double hmax = reach * std::max(h[i], h[j]);
      if (rsq >= hmax * hmax) continue;
      if constexpr (SEPARATIONS)
        for (int b = 0; b < 3; ++b) work_del_[3 * n + b] = del[b];
      work_index_[n] = j;
      work_rsq_[n] = rsq;
      work_h_[n++] = s * h[j];
    }
    Kernel::gradient_factors(work_rsq_.data(), n, s * h[i], work_fi_.data());
    if (loop_uniform_h_)    // hfixed: F(r, s h_j) = F(r, s h_i)
      std::copy(work_fi_.begin(), work_fi_.begin() + n, work_fj_.begin());
    else
      Kernel::gradient_factors(work_rsq_.data(), work_h_.data(), n, work_fj_.data());
    return n;
  }

  /// The pairs of atom i, at position ii of neighbour_pairs(), inside the kernel supports,
  /// with their gradient factors F(r, s h_i) and F(r, s h_j) (kernel_gradients_of_neighbours)
  struct SupportedPairs {
    int n;
    const int *index;
    const double *fi, *fj;
  };
  /// Call at the start of each pair loop that reads supported_pairs with the hub's mutual
  /// factor s (and request_pair_factors in add_requests); returns the loop's half list
  /// (start_pair_loop). Where the hub keeps pair factors, the first loop after a density pass
  /// computes them for every pair and keeps them, and the loops after it read them, as long as
  /// they walk the same list (LAMMPS gives the sub-styles of a hybrid one list unless their
  /// type pairs differ); elsewhere each loop computes its own (docs/design.md).
  template <class Kernel> SPHHub::NeighbourView prepare_supported_pairs(double s, const double *h)
  {
    const SPHHub::NeighbourView pairs = start_pair_loop();
    if (!hub_->keeps_pair_factors()) return pairs;
    SPHHub::KeptPairs &kept = hub_->kept_pairs();
    loop_kept_ = &kept;
    if (kept.pass == hub_->density_passes()) {
      reading_kept_pairs_ = kept.list.inum == pairs.inum && kept.list.ilist == pairs.ilist &&
          kept.list.firstneigh == pairs.firstneigh;
      return pairs;
    }
    kept.start(hub_->density_passes(), pairs);
    for (int ii = 0; ii < pairs.inum; ++ii) {
      kept.first[ii] = kept.index.size();
      const int n = kernel_gradients_of_neighbours<Kernel, false>(pairs.ilist[ii], s, h);
      kept.index.insert(kept.index.end(), work_index_.begin(), work_index_.begin() + n);
      kept.fi.insert(kept.fi.end(), work_fi_.begin(), work_fi_.begin() + n);
      kept.fj.insert(kept.fj.end(), work_fj_.begin(), work_fj_.begin() + n);
    }
    kept.first[pairs.inum] = kept.index.size();
    reading_kept_pairs_ = true;
    return pairs;
  }
  template <class Kernel> SupportedPairs supported_pairs(int ii, int i, double s, const double *h)
  {
    if (reading_kept_pairs_) {
      const SPHHub::KeptPairs &kept = *loop_kept_;
      const std::size_t first = kept.first[ii];
      const double *fi = kept.fi.data() + first;
      return {static_cast<int>(kept.first[ii + 1] - first), kept.index.data() + first, fi,
              kept.fj.empty() ? fi : kept.fj.data() + first};    // empty: hfixed, F_j = F_i
    }
    const int n = kernel_gradients_of_neighbours<Kernel, false>(i, s, h);
    return {n, work_index_.data(), work_fi_.data(), work_fj_.data()};
  }

  /// The pairs of `supported` whose kernel factors are not both zero and that keep(j, r^2)
  /// accepts, in order: j, F_i, F_j, x_i - x_j (DIM per pair) and r^2 into the arrays given;
  /// returns their number. A pair loop that works in passes calls this first, so that what it
  /// computes from r (square roots, divisions) runs as a loop of its own, where their long
  /// latencies overlap instead of holding up each pair's other work.
  template <int DIM, class Keep>
  int gather_separations(const SupportedPairs &supported, const double *xi, int *index,
                         double *fi, double *fj, double *del, double *rsq, Keep keep) const
  {
    double **x = atom->x;
    int n = 0;
    for (int k = 0; k < supported.n; ++k) {
      if (supported.fi[k] == 0.0 && supported.fj[k] == 0.0) continue;
      const int j = supported.index[k];
      const double *xj = x[j];
      double r2 = 0.0;
      for (int b = 0; b < DIM; ++b) {
        const double d = xi[b] - xj[b];
        del[DIM * n + b] = d;
        r2 += d * d;
      }
      if (!keep(j, r2)) continue;
      index[n] = j;
      fi[n] = supported.fi[k];
      fj[n] = supported.fj[k];
      rsq[n++] = r2;
    }
    return n;
  }

  /// The per-atom arrays of a pair loop that works in passes: j, and `columns` columns of
  /// doubles, column c at values + c * stride, each at least n long. They grow with the
  /// largest neighbourhood seen and are kept, so a step allocates nothing.
  struct PairArrays {
    int *index;
    double *values;
    std::size_t stride;
    double *column(int c) const { return values + c * stride; }
  };
  PairArrays pair_arrays(int n, int columns)
  {
    if (pair_index_.size() < static_cast<std::size_t>(n)) pair_index_.resize(n);
    const std::size_t stride = pair_index_.size();
    if (pair_values_.size() < columns * stride) pair_values_.resize(columns * stride);
    return {pair_index_.data(), pair_values_.data(), stride};
  }

  void allocate();
  /// the per-type parameters pair_coeff takes after I J, in order; none: pair_coeff I J
  /// alone, which gives the types default_parameters()
  virtual std::vector<std::string> parameter_names() const = 0;
  /// the columns of a materials file that give the parameters a type keeps, in order (those
  /// of parameter_names(), or the one a style keyword gives when pair_coeff takes none)
  virtual std::vector<std::string> material_columns() const = 0;
  /// one value per column of material_columns(): by default 0
  virtual std::vector<double> default_parameters() const;
  /// stops with an error naming the value when parameter k is out of range
  virtual void check_parameter(int k, double value, const char *text) = 0;
  /// the names of parameter_names(), joined by spaces, for messages
  std::string parameter_list() const;
  /// sets atom type i's parameters, one per column of material_columns()
  void set_type_parameters(int i, const double *values);
  /// forgets every type's parameters (a new law needs others): pair_coeff must give them
  void clear_type_parameters();

 private:
  std::vector<double> type_parameters_;    // (ntypes + 1) x MAX_PARAMETERS, row i type i
  std::vector<int> pair_index_;        // pair_arrays()
  std::vector<double> pair_values_;
  void coeff_from_file(char **arg);
};

}    // namespace LAMMPS_NS

#endif
