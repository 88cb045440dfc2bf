// SPH-GODUNOV: the gradient unit of fix sph/godunov (sph_gradients.h).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_gradients.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "sph_gradient_correction.h"

#include <algorithm>
#include <type_traits>

using namespace LAMMPS_NS;
using SPHHub::GradientForm;

SPHGradients::SPHGradients(LAMMPS *lmp) :
    Pointers(lmp), form_(GradientForm::Symmetric), velocity_requested_(false),
    density_requested_(false), pressure_requested_(false), hydro_velocity_gradient_(false),
    viscous_substeps_(false), velocity_gradient_(nullptr), density_gradient_(nullptr),
    pressure_gradient_(nullptr), nmax_velocity_(0), nmax_density_(0), nmax_pressure_(0),
    last_uncorrected_(0), stage_pass_(-1)
{
}

SPHGradients::~SPHGradients()
{
  memory->destroy(velocity_gradient_);
  memory->destroy(density_gradient_);
  memory->destroy(pressure_gradient_);
}

void SPHGradients::clear_requests()
{
  velocity_requested_ = density_requested_ = pressure_requested_ = false;
  hydro_velocity_gradient_ = false;
  form_ = GradientForm::Symmetric;
}

void SPHGradients::request_velocity_gradient(GradientForm form, const char *requester,
                                             bool viscous)
{
  auto name = [](GradientForm f) {
    return f == GradientForm::Symmetric ? "the symmetric one (eq. 15)"
        : f == GradientForm::NonSymmetric ? "the nonsymmetric one (eq. 16)"
                                           : "the corrected one";
  };
  // the corrected gradient is the symmetric one made exact for linear fields: it serves both
  auto serves = [](GradientForm have, GradientForm want) {
    return have == want || (have == GradientForm::Corrected && want == GradientForm::Symmetric);
  };
  if (velocity_requested_ && !serves(form_, form) && !serves(form, form_))
    error->all(FLERR, "{} needs {} of the velocity gradient, another pair style in force needs "
               "{}; fix sph/godunov computes one", requester, name(form), name(form_));
  if (!velocity_requested_ || form == GradientForm::Corrected) form_ = form;
  velocity_requested_ = true;
  if (!viscous) hydro_velocity_gradient_ = true;
}

/// gradients cost memory only in runs whose pair styles ask for them; each array has its own
/// size, as the requests change when pair styles are redefined
void SPHGradients::grow(int nmax)
{
  auto grow = [&](bool requested, double **&array, int &size, int columns, const char *name) {
    if (requested && nmax > size) {
      size = nmax;
      memory->grow(array, size, columns, name);
    }
  };
  grow(velocity_requested_, velocity_gradient_, nmax_velocity_, VELOCITY_COMPONENTS,
       "sphgodunov:velocity_gradient");
  grow(density_requested_, density_gradient_, nmax_density_, 3, "sphgodunov:density_gradient");
  grow(pressure_requested_, pressure_gradient_, nmax_pressure_, 3,
       "sphgodunov:pressure_gradient");
}

/* ---------------------------------------------------------------------- */

void SPHGradients::compute_force_pass(SPHGodunov::KernelKind kind, int dim, const Fields &fields,
                                      const SPHHub::KeptPairs *kept, const double *kept_factor)
{
  const bool velocity = velocity_in_force_pass();
  SPHGodunov::with_kernel(kind, dim, [&](auto kernel) {
    using K = decltype(kernel);
    // one instance of the sums per combination of the gradients asked for
    auto pass = [&](auto velocity_on, auto density_on, auto pressure_on) {
      constexpr bool V = decltype(velocity_on)::value, D = decltype(density_on)::value,
                     P = decltype(pressure_on)::value;
      if (kept)
        sum_over_kept_pairs<K, V, D, P>(fields, *kept, kept_factor);
      else
        sum_over_supports<K, V, D, P>(fields);
    };
    using yes = std::true_type;
    using no = std::false_type;
    switch (4 * velocity + 2 * density_requested_ + pressure_requested_) {
      case 1: pass(no{}, no{}, yes{}); break;
      case 2: pass(no{}, yes{}, no{}); break;
      case 3: pass(no{}, yes{}, yes{}); break;
      case 4: pass(yes{}, no{}, no{}); break;
      case 5: pass(yes{}, no{}, yes{}); break;
      case 6: pass(yes{}, yes{}, no{}); break;
      default: pass(yes{}, yes{}, yes{}); break;
    }
  });
}

void SPHGradients::compute_stage_velocity_gradient(SPHGodunov::KernelKind kind, int dim,
                                                   const Fields &fields, bigint density_pass)
{
  SPHGodunov::with_kernel(kind, dim, [&](auto kernel) {
    using Kernel = decltype(kernel);
    if (stage_pass_ != density_pass) {
      stage_pass_ = density_pass;
      sum_over_supports<Kernel, true, false, false, true>(fields);
    } else {
      sum_over_stage_pairs<Kernel::dimension>(fields);
    }
  });
}

/* ----------------------------------------------------------------------
   one pass for the gradients that were asked for, all with W(x_i - x_j, h_i):
   G_i^{ab} = sum_j (m_j/rho_j) (v_j^a - v_i^a) dW/dx_i^b   eq. (15), eq. (16) without - v_i
              (corrected: eq. 15 times the inverse first moment, sph_gradient_correction.h)
   grad rho_i = sum_j m_j grad_i W                         docs/theory.md section 2
   grad p_i = sum_j (m_j/rho_j) (p_j - p_i) grad_i W
   KEEP: the pairs and weights are kept for the later stages (sum_over_stage_pairs)
------------------------------------------------------------------------- */

template <class Kernel, bool VELOCITY, bool DENSITY, bool PRESSURE, bool KEEP>
void SPHGradients::sum_over_supports(const Fields &fields)
{
  constexpr int DIM = Kernel::dimension;
  double **x = atom->x;
  double **v = atom->v;
  const double *rho = fields.rho;
  const double *h = fields.h;
  const double *p = fields.p;
  const double symmetric = form_ != GradientForm::NonSymmetric ? 1.0 : 0.0;
  const bool corrected = VELOCITY && form_ == GradientForm::Corrected;

  const SPHHub::NeighbourView &neighbours = fields.full;
  const int inum = neighbours.inum;
  const int *ilist = neighbours.ilist;
  const int *numneigh = neighbours.numneigh;
  int *const *firstneigh = neighbours.firstneigh;
  bigint uncorrected = 0;
  if (KEEP) {
    stage_first_.resize(inum + 1);
    stage_index_.clear();
    stage_weight_.clear();
    if (corrected) {
      stage_inverse_.resize(9 * static_cast<std::size_t>(inum));
      stage_corrected_.resize(inum);
    }
  }

  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    if (KEEP) stage_first_[ii] = stage_index_.size();
    double g[VELOCITY_COMPONENTS] = {0.0};
    double moment[9] = {0.0};    // -sum_j V_j del (x) F del, the corrected gradient's
    double grho[3] = {0.0, 0.0, 0.0}, gp[3] = {0.0, 0.0, 0.0};
    double vi[3] = {0.0, 0.0, 0.0};
    if (VELOCITY)
      for (int a = 0; a < DIM; ++a) vi[a] = symmetric * v[i][a];
    const double hi = h[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    if (static_cast<int>(work_index_.size()) < jnum) {
      work_index_.resize(jnum);
      work_rsq_.resize(jnum);
      work_factor_.resize(jnum);
    }
    // the neighbours inside the support, then their kernel gradients in one batch
    const double limit = Kernel::support * Kernel::support * hi * hi;
    const int ninside = SPHHub::gather_inside<DIM>(x, x[i], jlist, jnum, limit,
                                                   [&](int k, int j, double rsq) {
                                                     work_rsq_[k] = rsq;
                                                     work_index_[k] = j;
                                                   });
    Kernel::gradient_factors(work_rsq_.data(), ninside, hi, work_factor_.data());
    for (int k = 0; k < ninside; ++k) {
      const int j = work_index_[k];
      const double f = work_factor_[k];
      if (f == 0.0) continue;
      double del[3];
      for (int b = 0; b < DIM; ++b) del[b] = x[i][b] - x[j][b];
      const double mj = fields.mass(j);
      const double weight = mj / rho[j] * f;
      if (KEEP) {
        stage_index_.push_back(j);
        stage_weight_.push_back(weight);
      }
      if (VELOCITY)
        for (int a = 0; a < DIM; ++a) {
          const double dv = weight * (v[j][a] - vi[a]);
          for (int b = 0; b < DIM; ++b) g[3 * a + b] += dv * del[b];
        }
      if (corrected)
        for (int c = 0; c < DIM; ++c)
          for (int b = 0; b < DIM; ++b) moment[3 * c + b] -= weight * del[c] * del[b];
      if (DENSITY)
        for (int b = 0; b < DIM; ++b) grho[b] += mj * f * del[b];
      if (PRESSURE)
        for (int b = 0; b < DIM; ++b) gp[b] += weight * (p[j] - p[i]) * del[b];
    }
    if (corrected) {
      // a neighbourhood that does not span DIM dimensions keeps eq. (15), counted
      double inverse[9];
      const bool invertible = SPHGodunov::invert_moment(moment, DIM, inverse);
      if (invertible) SPHGodunov::correct_gradient(g, inverse, DIM);
      uncorrected += !invertible;
      if (KEEP) {
        stage_corrected_[ii] = invertible;
        std::copy(inverse, inverse + 9, &stage_inverse_[9 * static_cast<std::size_t>(ii)]);
      }
    }
    if (VELOCITY)
      for (int c = 0; c < VELOCITY_COMPONENTS; ++c) velocity_gradient_[i][c] = g[c];
    if (DENSITY)
      for (int b = 0; b < 3; ++b) density_gradient_[i][b] = grho[b];
    if (PRESSURE)
      for (int b = 0; b < 3; ++b) pressure_gradient_[i][b] = gp[b];
  }
  if (KEEP) stage_first_[inum] = stage_index_.size();
  if (corrected) last_uncorrected_ = uncorrected;
}

/// G of a later viscous stage from the pairs the first one kept: the sums of
/// sum_over_supports in the same order, with the stage's v
template <int DIM> void SPHGradients::sum_over_stage_pairs(const Fields &fields)
{
  double **x = atom->x;
  double **v = atom->v;
  const double symmetric = form_ != GradientForm::NonSymmetric ? 1.0 : 0.0;
  const bool corrected = form_ == GradientForm::Corrected;
  const SPHHub::NeighbourView &neighbours = fields.full;
  const int *index = stage_index_.data();
  const double *weights = stage_weight_.data();
  for (int ii = 0; ii < neighbours.inum; ++ii) {
    const int i = neighbours.ilist[ii];
    double g[VELOCITY_COMPONENTS] = {0.0};
    double vi[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < DIM; ++a) vi[a] = symmetric * v[i][a];
    for (std::size_t k = stage_first_[ii]; k < stage_first_[ii + 1]; ++k) {
      const int j = index[k];
      double del[3];
      for (int b = 0; b < DIM; ++b) del[b] = x[i][b] - x[j][b];
      for (int a = 0; a < DIM; ++a) {
        const double dv = weights[k] * (v[j][a] - vi[a]);
        for (int b = 0; b < DIM; ++b) g[3 * a + b] += dv * del[b];
      }
    }
    if (corrected && stage_corrected_[ii])
      SPHGodunov::correct_gradient(g, &stage_inverse_[9 * static_cast<std::size_t>(ii)], DIM);
    for (int c = 0; c < VELOCITY_COMPONENTS; ++c) velocity_gradient_[i][c] = g[c];
  }
}

/* ----------------------------------------------------------------------
   hfixed: the gradients of sum_over_supports over the kept pairs of the
   density pass, each pair once. With one h, F_ij = F(r, H) = F_ji, and the
   pair (i, j) adds to both atoms (del = x_i - x_j):
     G_i += V_j F (v_j - v_i) (x) del,   G_j += V_i F (v_i - v_j) (x) (-del)
   (eq. (15); eq. (16) drops the -v_i and -v_j), grad rho_i += m_j F del,
   grad rho_j -= m_i F del, grad p_i += V_j F (p_j - p_i) del, grad p_j +=
   V_i F (p_j - p_i) del; the ghosts' sums go to their owners (newton on)
------------------------------------------------------------------------- */

template <class Kernel, bool VELOCITY, bool DENSITY, bool PRESSURE>
void SPHGradients::sum_over_kept_pairs(const Fields &fields, const SPHHub::KeptPairs &kept,
                                       const double *factor)
{
  constexpr int DIM = Kernel::dimension;
  double **x = atom->x;
  double **v = atom->v;
  const double *rho = fields.rho;
  const double *p = fields.p;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double symmetric = form_ != GradientForm::NonSymmetric ? 1.0 : 0.0;
  const auto mass = fields.mass;
  for (int i = 0; i < nall; ++i) {
    if (VELOCITY)
      std::fill(velocity_gradient_[i], velocity_gradient_[i] + VELOCITY_COMPONENTS, 0.0);
    if (DENSITY) std::fill(density_gradient_[i], density_gradient_[i] + 3, 0.0);
    if (PRESSURE) std::fill(pressure_gradient_[i], pressure_gradient_[i] + 3, 0.0);
  }

  for (int ii = 0; ii < kept.list.inum; ++ii) {
    const int i = kept.list.ilist[ii];
    const double mi = mass(i), vol_i = mi / rho[i];
    double g[VELOCITY_COMPONENTS] = {0.0}, grho[3] = {0.0, 0.0, 0.0}, gp[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = kept.first[ii]; k < kept.first[ii + 1]; ++k) {
      const double f = factor[k];
      if (f == 0.0) continue;
      const int j = kept.index[k];
      const bool to_j = newton_pair || j < nlocal;
      double del[3];
      for (int b = 0; b < DIM; ++b) del[b] = x[i][b] - x[j][b];
      const double mj = mass(j), weight_i = mj / rho[j] * f, weight_j = vol_i * f;
      if (VELOCITY)
        for (int a = 0; a < DIM; ++a) {
          const double dv_i = weight_i * (v[j][a] - symmetric * v[i][a]);
          const double dv_j = weight_j * (v[i][a] - symmetric * v[j][a]);
          for (int b = 0; b < DIM; ++b) {
            g[3 * a + b] += dv_i * del[b];
            if (to_j) velocity_gradient_[j][3 * a + b] -= dv_j * del[b];
          }
        }
      if (DENSITY)
        for (int b = 0; b < DIM; ++b) {
          grho[b] += mj * f * del[b];
          if (to_j) density_gradient_[j][b] -= mi * f * del[b];
        }
      if (PRESSURE)
        for (int b = 0; b < DIM; ++b) {
          gp[b] += weight_i * (p[j] - p[i]) * del[b];
          if (to_j) pressure_gradient_[j][b] += weight_j * (p[j] - p[i]) * del[b];
        }
    }
    if (VELOCITY)
      for (int c = 0; c < VELOCITY_COMPONENTS; ++c) velocity_gradient_[i][c] += g[c];
    if (DENSITY)
      for (int b = 0; b < 3; ++b) density_gradient_[i][b] += grho[b];
    if (PRESSURE)
      for (int b = 0; b < 3; ++b) pressure_gradient_[i][b] += gp[b];
  }
}

/* ---------------------------------------------------------------------- */

int SPHGradients::pack_forward(bool stage, int n, const int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    if (stage)
      for (int c = 0; c < VELOCITY_COMPONENTS; ++c) buf[m++] = velocity_gradient_[list[k]][c];
    else
      visit_force_pass(list[k], [&](double &g) { buf[m++] = g; });
  }
  return m;
}

void SPHGradients::unpack_forward(bool stage, int n, int first, const double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (stage)
      for (int c = 0; c < VELOCITY_COMPONENTS; ++c) velocity_gradient_[i][c] = buf[m++];
    else
      visit_force_pass(i, [&](double &g) { g = buf[m++]; });
  }
}

int SPHGradients::pack_reverse(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) visit_force_pass(i, [&](double &g) { buf[m++] = g; });
  return m;
}

void SPHGradients::unpack_reverse(int n, const int *list, const double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) visit_force_pass(list[k], [&](double &g) { g += buf[m++]; });
}

double SPHGradients::memory_usage() const
{
  return ((double) VELOCITY_COMPONENTS * nmax_velocity_ + 3.0 * (nmax_density_ + nmax_pressure_) +
          stage_weight_.capacity() + stage_inverse_.capacity() + work_rsq_.capacity() +
          work_factor_.capacity()) *
      sizeof(double) +
      stage_first_.capacity() * sizeof(std::size_t) +
      (stage_index_.capacity() + work_index_.capacity()) * sizeof(int) +
      stage_corrected_.capacity();
}
