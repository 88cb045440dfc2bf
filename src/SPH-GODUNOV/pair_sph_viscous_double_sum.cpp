// SPH-GODUNOV: pair_style sph/viscous/double-sum (Cha & Wood, Sec. 3; docs/theory.md section 3).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_viscous_double_sum.h"

#include "sph_kernel.h"
#include "sph_relative_speed.h"
#include "sph_viscous_stress.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

using namespace LAMMPS_NS;
using SPHGodunov::VolumeInterpolation;

using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
static constexpr int STRESS_COMPONENTS = 9;

/* ---------------------------------------------------------------------- */

PairSPHViscousDoubleSum::PairSPHViscousDoubleSum(LAMMPS *lmp) :
    PairSPHViscousBase(lmp, "sph/viscous/double-sum"), gradient_form_(0),
    volume_(VolumeInterpolation::Linear), trace_3d_(1), zigzag_(0.0), sigma_(nullptr), nmax_(0)
{
}

PairSPHViscousDoubleSum::~PairSPHViscousDoubleSum()
{
  memory->destroy(sigma_);
}

/* ----------------------------------------------------------------------
   pair_style sph/viscous/double-sum keyword value ...
------------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::settings(int narg, char **arg)
{
  reset_viscosity_settings();
  gradient_form_ = static_cast<int>(SPHHub::GradientForm::Symmetric);
  volume_ = VolumeInterpolation::Linear;
  trace_3d_ = 1;
  zigzag_ = 0.0;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, "pair_style sph/viscous/double-sum " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "gradient") {
      if (value == "symmetric")
        gradient_form_ = static_cast<int>(SPHHub::GradientForm::Symmetric);
      else if (value == "nonsymmetric")
        gradient_form_ = static_cast<int>(SPHHub::GradientForm::NonSymmetric);
      else if (value == "corrected")
        gradient_form_ = static_cast<int>(SPHHub::GradientForm::Corrected);
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum gradient must be symmetric, "
                          "nonsymmetric or corrected, not {}", value);
    } else if (key == "volume") {
      if (value == "linear")
        volume_ = VolumeInterpolation::Linear;
      else if (value == "point")
        volume_ = VolumeInterpolation::Point;
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum volume must be linear or point, "
                          "not {}", value);
    } else if (key == "trace") {
      if (value == "3d")
        trace_3d_ = 1;
      else if (value == "dim")
        trace_3d_ = 0;
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum trace must be 3d or dim, not {}",
                   value);
    } else if (key == "zigzag") {
      zigzag_ = utils::numeric(FLERR, value, false, lmp);
      if (zigzag_ < 0.0 || zigzag_ > 1.0)
        error->all(FLERR, "Pair style sph/viscous/double-sum zigzag must be a fraction in [0, 1], "
                          "not {}", value);
    } else if (!parse_viscosity_keyword(key, value)) {
      error->all(FLERR, "Unknown pair style sph/viscous/double-sum keyword: {}", key);
    }
    iarg += 2;
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::add_requests(SPHHubState &hub)
{
  hub.request_pair_factors();
  hub.request_specific_volume();
  hub.request_velocity_gradient(static_cast<SPHHub::GradientForm>(gradient_form_),
                                "Pair style sph/viscous/double-sum");
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::grow_arrays()
{
  if (atom->nmax <= nmax_) return;
  nmax_ = atom->nmax;
  memory->grow(sigma_, nmax_, STRESS_COMPONENTS, "pair:sigma");
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::compute(int eflag, int vflag)
{
  require_initialised();
  ev_init(eflag, vflag);
  if (forces_left_to_stages()) return;
  grow_arrays();
  update_viscosities();

  // sigma from the hub's velocity gradient, ghosts included                eq. (10)
  const int nall = atom->nlocal + atom->nghost;
  const int dim = domain->dimension;
  const double trace_fac = SPHGodunov::trace_factor(trace_3d_, dim);
  double **grad = hub_->velocity_gradient();
  for (int i = 0; i < nall; i++) {
    Eigen::Map<RowMatrix3> sigma_i(sigma_[i]);
    sigma_i = SPHGodunov::shear_stress(Eigen::Map<const RowMatrix3>(grad[i]), trace_fac, dim);
  }

  // zigzag 0 (the paper's double sum) compiles without the blend, and each V^2 form on its own
  // and a run with hydrodynamics pays nothing for the relative-speed scale
  SPHGodunov::with_kernel(hub_->kernel(), dim, [&](auto kernel) {
    using K = decltype(kernel);
    using VI = VolumeInterpolation;
    auto with_form = [&](auto blend, auto relative) {    // the two forms the double sum has
      constexpr bool BLEND = decltype(blend)::value, RELATIVE = decltype(relative)::value;
      if (volume_ == VI::Point)
        add_viscous_forces<K, BLEND, VI::Point, RELATIVE>(kernel);
      else
        add_viscous_forces<K, BLEND, VI::Linear, RELATIVE>(kernel);
    };
    auto with_blend = [&](auto blend) {
      if (reports_relative_speed())
        with_form(blend, std::true_type());
      else
        with_form(blend, std::false_type());
    };
    if (zigzag_ > 0.0)
      with_blend(std::true_type());
    else
      with_blend(std::false_type());
  });
}

/* ----------------------------------------------------------------------
   a_i = sum_j m_j [ eta_i V2_ij(h_i) sigma_i . grad_i W(sqrt2 h_i)
                   + eta_j V2_ij(h_j) sigma_j . grad_i W(sqrt2 h_j) ]        eqs. (17)-(18)
   with the sign of the convention of eq. (6) (docs/theory.md section 3), and
   de_i/dt = the same sum with v*_ij . sigma, v*_ij = (v_i + v_j)/2; the
   integrator subtracts xdot*_i . a_i to obtain du/dt (docs/theory.md section 3).
   The bracket P_ij is antisymmetric, so a half list visits each pair once:
   a_i += m_j P_ij, a_j -= m_i P_ij.
------------------------------------------------------------------------- */

template <class Kernel, bool BLEND, VolumeInterpolation VOLUME, bool RELATIVE>
void PairSPHViscousDoubleSum::add_viscous_forces(const Kernel &)
{
  constexpr int DIM = Kernel::dimension;
  double **v = atom->v;
  double **f = hub_->sph_force();    // the SPH forces alone; the hub adds them to atom->f
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *vol = hub_->specific_volume();
  const double *h = hub_->smoothing_length();
  double *dedt = hub_->energy_rate();
  const double s = hub_->mutual_smoothing_factor();
  const double double_sum_share = 1.0 - zigzag_;
  const auto particle_mass = hub_->particle_masses();
  double **x = atom->x;

  const SPHHub::NeighbourView pairs = prepare_supported_pairs<Kernel>(s, h);
  SPHGodunov::RelativeSpeedScale relative;
  for (int ii = 0; ii < pairs.inum; ii++) {
    const int i = pairs.ilist[ii];
    const double *xi = x[i];
    const double h_i = h[i];
    // the host's sigma and v in locals: the stores to f and de/dt would otherwise make the
    // compiler load them again for every pair
    double sigma_i[STRESS_COMPONENTS], v_i[3];
    std::copy(sigma_[i], sigma_[i] + STRESS_COMPONENTS, sigma_i);
    std::copy(v[i], v[i] + 3, v_i);
    const double mi = particle_mass(i);
    double force_i[3] = {0.0, 0.0, 0.0};
    double energy_rate_i = 0.0;

    const SupportedPairs supported = supported_pairs<Kernel>(ii, i, s, h);
    // the pairs and their separations first, and 1/r^2 for V^2_ij in a loop of its own, where
    // the divisions overlap
    // (columns: x_i - x_j in 0-2, F_i, F_j, 1/r^2)
    const PairArrays arrays = pair_arrays(supported.n, 6);
    const int *pair_index = arrays.index;
    double *pair_del = arrays.column(0), *pair_fi = arrays.column(3), *pair_fj = arrays.column(4),
           *pair_inv_rsq = arrays.column(5);
    const int n = gather_separations<DIM>(supported, xi, arrays.index, pair_fi, pair_fj, pair_del,
                                          pair_inv_rsq, [](int, double) { return true; });
    for (int k = 0; k < n; k++)    // pair_inv_rsq held r^2
      pair_inv_rsq[k] = SPHGodunov::inverse_square_separation(pair_inv_rsq[k]);

    for (int k = 0; k < n; k++) {
      const int j = pair_index[k];
      const double fi = pair_fi[k], fj = pair_fj[k];
      const double *del = pair_del + DIM * k;
      const auto v2 = SPHGodunov::point_or_linear_volumes(VOLUME, vol[i], vol[j],
                                                          pair_inv_rsq[k], h_i, h[j]);
      const auto eta = pair_viscosity(i, j);
      const double ci = eta.at_i * v2.at_hi * fi;
      const double cj = eta.at_j * v2.at_hj * fj;
      // zigzag c: the share c of the single-sum operator, which damps the odd-even mode
      const double single_sum =
          BLEND ? zigzag_ * SPHGodunov::single_sum_coefficient(eta.at_i, eta.at_j, vol[i], vol[j], fi, fj)
                : 0.0;
      const double *sigma_j = sigma_[j];
      const double mj = particle_mass(j);
      double bracket[3], vstar_dot = 0.0, dv2 = 0.0;
      for (int a = 0; a < DIM; a++) {
        const double dv = v_i[a] - v[j][a];
        dv2 += dv * dv;
        double si = 0.0, sj = 0.0;
        for (int b = 0; b < DIM; b++) {
          si += sigma_i[3 * a + b] * del[b];
          sj += sigma_j[3 * a + b] * del[b];
        }
        bracket[a] = ci * si + cj * sj;
        if constexpr (BLEND)
          bracket[a] = double_sum_share * bracket[a] + single_sum * (v_i[a] - v[j][a]);
        vstar_dot += 0.5 * (v_i[a] + v[j][a]) * bracket[a];
      }
      if constexpr (RELATIVE) relative.add(std::min(h_i, h[j]), dv2);
      const double mimj = mi * mj;
      for (int a = 0; a < DIM; a++) force_i[a] += mimj * bracket[a];
      energy_rate_i += mj * vstar_dot;
      if (newton_pair || j < nlocal) {
        for (int a = 0; a < DIM; a++) f[j][a] -= mimj * bracket[a];
        dedt[j] -= mi * vstar_dot;
      }
    }

    for (int a = 0; a < DIM; a++) f[i][a] += force_i[a];
    dedt[i] += energy_rate_i;
  }
  if constexpr (RELATIVE)
    hub_->report_timescale(SPHHub::ScaleKind::RelativeSpeed, relative.timescale());
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::write_restart_settings(FILE *fp)
{
  int settings[3] = {gradient_form_, static_cast<int>(volume_), trace_3d_};
  fwrite(settings, sizeof(int), 3, fp);
  fwrite(&zigzag_, sizeof(double), 1, fp);
  write_viscosity_settings(fp);
}

void PairSPHViscousDoubleSum::read_restart_settings(FILE *fp)
{
  int settings[3];
  if (comm->me == 0) {
    utils::sfread(FLERR, settings, sizeof(int), 3, fp, nullptr, error);
    utils::sfread(FLERR, &zigzag_, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(settings, 3, MPI_INT, 0, world);
  MPI_Bcast(&zigzag_, 1, MPI_DOUBLE, 0, world);
  gradient_form_ = settings[0];
  volume_ = static_cast<VolumeInterpolation>(settings[1]);
  trace_3d_ = settings[2];
  read_viscosity_settings(fp);
}

/* ---------------------------------------------------------------------- */

double PairSPHViscousDoubleSum::memory_usage()
{
  return PairSPHViscousBase::memory_usage() + (double) nmax_ * STRESS_COMPONENTS * sizeof(double);
}
