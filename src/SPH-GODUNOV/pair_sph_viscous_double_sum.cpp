// SPH-GODUNOV: pair_style sph/viscous/double-sum (Cha & Wood, Sec. 3; docs/theory.md section 3).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_viscous_double_sum.h"

#include "fix_sph_godunov.h"
#include "sph_kernel.h"
#include "sph_viscous_stress.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "variable.h"

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using SPHGodunov::VolumeInterpolation;

using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
static constexpr int STRESS_COMPONENTS = 9;

/* ---------------------------------------------------------------------- */

PairSPHViscousDoubleSum::PairSPHViscousDoubleSum(LAMMPS *lmp) :
    PairSPHBase(lmp, "sph/viscous/double-sum", "nu"), gradient_form_(0),
    volume_(VolumeInterpolation::Linear), dynamic_(DynamicViscosity::Local), trace_3d_(1),
    nu_variable_index_(-1), nu_(nullptr), eta_(nullptr), sigma_(nullptr), nmax_(0),
    comm_stage_(CommStage::KinematicViscosity)
{
  comm_forward = 1;
  comm_reverse = 1;
}

PairSPHViscousDoubleSum::~PairSPHViscousDoubleSum()
{
  memory->destroy(nu_);
  memory->destroy(eta_);
  memory->destroy(sigma_);
}

/* ----------------------------------------------------------------------
   pair_style sph/viscous/double-sum keyword value ...
------------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, "pair_style sph/viscous/double-sum " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "gradient") {
      if (value == "symmetric")
        gradient_form_ = static_cast<int>(FixSPHGodunov::GradientForm::Symmetric);
      else if (value == "nonsymmetric")
        gradient_form_ = static_cast<int>(FixSPHGodunov::GradientForm::NonSymmetric);
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum gradient must be symmetric or "
                          "nonsymmetric, not {}", value);
    } else if (key == "volume") {
      if (value == "linear")
        volume_ = VolumeInterpolation::Linear;
      else if (value == "point")
        volume_ = VolumeInterpolation::Point;
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum volume must be linear or point, "
                          "not {}", value);
    } else if (key == "viscosity") {
      if (value == "local")
        dynamic_ = DynamicViscosity::Local;
      else if (value == "smoothed")
        dynamic_ = DynamicViscosity::Smoothed;
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum viscosity must be local or smoothed, "
                          "not {}", value);
    } else if (key == "trace") {
      if (value == "3d")
        trace_3d_ = 1;
      else if (value == "dim")
        trace_3d_ = 0;
      else
        error->all(FLERR, "Pair style sph/viscous/double-sum trace must be 3d or dim, not {}",
                   value);
    } else if (key == "nu") {
      if (!utils::strmatch(value, "^v_"))
        error->all(FLERR, "Pair style sph/viscous/double-sum nu takes an atom-style variable "
                          "v_name, not {}", value);
      nu_variable_ = value.substr(2);
    } else {
      error->all(FLERR, "Unknown pair style sph/viscous/double-sum keyword: {}", key);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I I nu : the kinematic viscosity of atom type(s) I
------------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::check_parameter(double value, const char *text)
{
  if (value < 0.0)
    error->all(FLERR, "Pair coeff for sph/viscous/double-sum: kinematic viscosity must be >= 0, "
                      "not {}", text);
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::add_requests(FixSPHGodunov &hub)
{
  hub.request_velocity_gradient(static_cast<FixSPHGodunov::GradientForm>(gradient_form_),
                                "Pair style sph/viscous/double-sum");
}

void PairSPHViscousDoubleSum::init_style()
{
  PairSPHBase::init_style();
  if (!nu_variable_.empty()) {
    nu_variable_index_ = input->variable->find(nu_variable_.c_str());
    if (nu_variable_index_ < 0)
      error->all(FLERR, "Pair style sph/viscous/double-sum: variable {} for nu does not exist",
                 nu_variable_);
    if (!input->variable->atomstyle(nu_variable_index_))
      error->all(FLERR, "Pair style sph/viscous/double-sum: variable {} for nu is not atom-style",
                 nu_variable_);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::grow_arrays()
{
  if (atom->nmax <= nmax_) return;
  nmax_ = atom->nmax;
  memory->grow(nu_, nmax_, "pair:nu");
  memory->grow(eta_, nmax_, "pair:eta");
  memory->grow(sigma_, nmax_, STRESS_COMPONENTS, "pair:sigma");
}

/* ----------------------------------------------------------------------
   nu and eta of every owned and ghost atom
------------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::update_viscosities()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *type = atom->type;

  if (nu_variable_index_ >= 0) {
    input->variable->compute_atom(nu_variable_index_, 0, nu_, 1, 0);
    for (int i = 0; i < nlocal; i++)
      if (!(nu_[i] >= 0.0))
        error->one(FLERR, "Pair style sph/viscous/double-sum: variable {} gives atom {} the "
                   "kinematic viscosity {}; it must be >= 0", nu_variable_, atom->tag[i], nu_[i]);
    comm_stage_ = CommStage::KinematicViscosity;
    comm->forward_comm(this, 1);
  } else {
    for (int i = 0; i < nall; i++) nu_[i] = type_parameter_[type[i]];
  }

  if (dynamic_ == DynamicViscosity::Smoothed) {
    SPHGodunov::with_kernel(hub_->kernel(), domain->dimension,
                            [&](auto kernel) { smooth_dynamic_viscosity(kernel); });
    comm_stage_ = CommStage::DynamicViscosity;
    comm->forward_comm(this, 1);
  } else {
    const double *rho = hub_->density();
    for (int i = 0; i < nall; i++) eta_[i] = rho[i] * nu_[i];
  }

  double scale = std::numeric_limits<double>::infinity();
  const double *h = hub_->smoothing_length();
  for (int i = 0; i < nlocal; i++)
    if (nu_[i] > 0.0) scale = std::min(scale, h[i] * h[i] / nu_[i]);
  hub_->report_viscous_timescale(scale);
}

/* ----------------------------------------------------------------------
   eta_i = sum_j m_j nu_j W(x_i - x_j, sqrt(2) h_ij), h_ij = (h_i + h_j)/2   eq. (34)
   the kernel is symmetric in i and j, so the half list adds to both
------------------------------------------------------------------------- */

template <class Kernel> void PairSPHViscousDoubleSum::smooth_dynamic_viscosity(const Kernel &kernel)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double *h = hub_->smoothing_length();
  const double s = hub_->mutual_smoothing_factor();

  for (int i = 0; i < nall; i++) eta_[i] = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double mi = hub_->particle_mass(i);
    eta_[i] += mi * nu_[i] * kernel.value(0.0, s * h[i]);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double rsq = 0.0;
      for (int b = 0; b < Kernel::dimension; b++) rsq += (x[i][b] - x[j][b]) * (x[i][b] - x[j][b]);
      const double w = kernel.value(rsq, s * 0.5 * (h[i] + h[j]));
      eta_[i] += hub_->particle_mass(j) * nu_[j] * w;
      if (newton_pair || j < nlocal) eta_[j] += mi * nu_[i] * w;
    }
  }
  if (newton_pair) comm->reverse_comm(this);
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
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

  SPHGodunov::with_kernel(hub_->kernel(), dim, [&](auto kernel) { add_viscous_forces(kernel); });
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

template <class Kernel> void PairSPHViscousDoubleSum::add_viscous_forces(const Kernel &)
{
  constexpr int DIM = Kernel::dimension;
  double **v = atom->v;
  double **f = hub_->sph_force();    // the SPH forces alone; the hub adds them to atom->f
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *rho = hub_->density();
  const double *h = hub_->smoothing_length();
  double *dedt = hub_->energy_rate();
  const double s = hub_->mutual_smoothing_factor();

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double *sigma_i = sigma_[i];
    const double mi = hub_->particle_mass(i);
    double force_i[3] = {0.0, 0.0, 0.0};
    double energy_rate_i = 0.0;

    const int nneigh = kernel_gradients_of_neighbours<Kernel>(i, s, h);
    for (int k = 0; k < nneigh; k++) {
      const double fi = work_fi_[k], fj = work_fj_[k];
      if (fi == 0.0 && fj == 0.0) continue;
      const int j = work_index_[k];
      const double *del = &work_del_[3 * k];

      const auto vol =
          SPHGodunov::pair_volumes(volume_, rho[i], rho[j], std::sqrt(work_rsq_[k]), h[i], h[j]);
      const double ci = eta_[i] * vol.at_hi * fi;
      const double cj = eta_[j] * vol.at_hj * fj;
      const double *sigma_j = sigma_[j];
      const double mj = hub_->particle_mass(j);
      double bracket[3], vstar_dot = 0.0;
      for (int a = 0; a < DIM; a++) {
        double si = 0.0, sj = 0.0;
        for (int b = 0; b < DIM; b++) {
          si += sigma_i[3 * a + b] * del[b];
          sj += sigma_j[3 * a + b] * del[b];
        }
        bracket[a] = ci * si + cj * sj;
        vstar_dot += 0.5 * (v[i][a] + v[j][a]) * bracket[a];
      }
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
}

/* ---------------------------------------------------------------------- */

int PairSPHViscousDoubleSum::pack_forward_comm(int n, int *list_send, double *buf, int, int *)
{
  const double *src = comm_stage_ == CommStage::KinematicViscosity ? nu_ : eta_;
  for (int k = 0; k < n; k++) buf[k] = src[list_send[k]];
  return n;
}

void PairSPHViscousDoubleSum::unpack_forward_comm(int n, int first, double *buf)
{
  double *dst = comm_stage_ == CommStage::KinematicViscosity ? nu_ : eta_;
  for (int k = 0; k < n; k++) dst[first + k] = buf[k];
}

// the smoothed viscosity that ghost atoms collected goes back to their owners
int PairSPHViscousDoubleSum::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = eta_[first + k];
  return n;
}

void PairSPHViscousDoubleSum::unpack_reverse_comm(int n, int *list_recv, double *buf)
{
  for (int k = 0; k < n; k++) eta_[list_recv[k]] += buf[k];
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousDoubleSum::write_restart_settings(FILE *fp)
{
  int settings[4] = {gradient_form_, static_cast<int>(volume_), static_cast<int>(dynamic_),
                     trace_3d_};
  fwrite(settings, sizeof(int), 4, fp);
  int len = nu_variable_.size();
  fwrite(&len, sizeof(int), 1, fp);
  if (len) fwrite(nu_variable_.data(), sizeof(char), len, fp);
}

void PairSPHViscousDoubleSum::read_restart_settings(FILE *fp)
{
  int settings[4], len = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, settings, sizeof(int), 4, fp, nullptr, error);
    utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(settings, 4, MPI_INT, 0, world);
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  std::string name(len, ' ');
  if (comm->me == 0 && len) utils::sfread(FLERR, &name[0], sizeof(char), len, fp, nullptr, error);
  MPI_Bcast(&name[0], len, MPI_CHAR, 0, world);
  gradient_form_ = settings[0];
  volume_ = static_cast<VolumeInterpolation>(settings[1]);
  dynamic_ = static_cast<DynamicViscosity>(settings[2]);
  trace_3d_ = settings[3];
  nu_variable_ = name;
}

/* ---------------------------------------------------------------------- */

double PairSPHViscousDoubleSum::memory_usage()
{
  return (double) nmax_ * (2 + STRESS_COMPONENTS) * sizeof(double);
}
