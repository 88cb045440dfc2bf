// SPH-GODUNOV: the viscosity model the viscous pair styles share (docs/theory.md section 3).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_viscous_base.h"

#include "sph_kernel.h"
#include "sph_relative_speed.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "neigh_list.h"
#include "variable.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;

PairSPHViscousBase::PairSPHViscousBase(LAMMPS *lmp, const char *style) :
    PairSPHBase(lmp, style), dynamic_(DynamicViscosity::Local), eta_(nullptr),
    nu_variable_index_(-1), nu_(nullptr), nmax_(0), comm_stage_(CommStage::KinematicViscosity)
{
  comm_forward = 1;
  comm_reverse = 1;
}

PairSPHViscousBase::~PairSPHViscousBase()
{
  memory->destroy(nu_);
  memory->destroy(eta_);
}

void PairSPHViscousBase::reset_viscosity_settings()
{
  dynamic_ = DynamicViscosity::Local;
  nu_variable_.clear();
  nu_variable_index_ = -1;
}

bool PairSPHViscousBase::parse_viscosity_keyword(const std::string &key, const std::string &value)
{
  if (key == "viscosity") {
    if (value == "local")
      dynamic_ = DynamicViscosity::Local;
    else if (value == "smoothed")
      dynamic_ = DynamicViscosity::Smoothed;
    else if (value == "harmonic")
      dynamic_ = DynamicViscosity::Harmonic;
    else
      error->all(FLERR, "Pair style {} viscosity must be local, smoothed or harmonic, not {}",
                 style_, value);
    return true;
  }
  if (key == "nu") {
    if (!utils::strmatch(value, "^v_"))
      error->all(FLERR, "Pair style {} nu takes an atom-style variable v_name, not {}", style_,
                 value);
    nu_variable_ = value.substr(2);
    return true;
  }
  return false;
}

/* ----------------------------------------------------------------------
   pair_coeff I I nu : the kinematic viscosity of atom type(s) I
------------------------------------------------------------------------- */

void PairSPHViscousBase::check_parameter(int, double value, const char *text)
{
  if (value < 0.0)
    error->all(FLERR, "Pair coeff for {}: kinematic viscosity must be >= 0, not {}", style_, text);
}

void PairSPHViscousBase::init_style()
{
  PairSPHBase::init_style();
  if (!nu_variable_.empty()) {
    nu_variable_index_ = input->variable->find(nu_variable_.c_str());
    if (nu_variable_index_ < 0)
      error->all(FLERR, "Pair style {}: variable {} for nu does not exist", style_, nu_variable_);
    if (!input->variable->atomstyle(nu_variable_index_))
      error->all(FLERR, "Pair style {}: variable {} for nu is not atom-style", style_,
                 nu_variable_);
  }
}

void PairSPHViscousBase::grow_viscosity_arrays()
{
  if (atom->nmax <= nmax_) return;
  nmax_ = atom->nmax;
  memory->grow(nu_, nmax_, "pair:nu");
  memory->grow(eta_, nmax_, "pair:eta");
}

/* ----------------------------------------------------------------------
   nu and eta of every owned and ghost atom
------------------------------------------------------------------------- */

void PairSPHViscousBase::update_viscosities()
{
  update_kinematic_viscosities();
  if (dynamic_ == DynamicViscosity::Smoothed) {
    SPHGodunov::with_kernel(hub_->kernel(), domain->dimension,
                            [&](auto kernel) { smooth_dynamic_viscosity(kernel); });
    comm_stage_ = CommStage::DynamicViscosity;
    comm->forward_comm(this, 1);
  } else {
    const double *rho = hub_->density();
    const int nall = atom->nlocal + atom->nghost;
    for (int i = 0; i < nall; i++) eta_[i] = rho[i] * nu_[i];
  }
  report_viscous_timescale();
}

bool PairSPHViscousBase::forces_left_to_stages()
{
  if (!hub_->defers_viscous_forces()) return false;
  update_kinematic_viscosities();
  report_viscous_timescale();
  if (reports_relative_speed())
    SPHGodunov::with_kernel(hub_->kernel(), domain->dimension,
                            [&](auto kernel) { report_relative_speeds<decltype(kernel)>(); });
  return true;
}

/* ----------------------------------------------------------------------
   the relative-speed scale of the pairs inside the supports, for a step whose
   viscous forces come from the integrator's stages (the pair loops report it
   themselves); the pairs found here are kept for the first stage (viscosity
   alone: reports_relative_speed)
------------------------------------------------------------------------- */

template <class Kernel> void PairSPHViscousBase::report_relative_speeds()
{
  constexpr int DIM = Kernel::dimension;
  double **v = atom->v;
  const double *h = hub_->smoothing_length();
  const double s = hub_->mutual_smoothing_factor();
  const SPHHub::NeighbourView pairs = prepare_supported_pairs<Kernel>(s, h);
  SPHGodunov::RelativeSpeedScale relative;
  for (int ii = 0; ii < pairs.inum; ii++) {
    const int i = pairs.ilist[ii];
    const SupportedPairs supported = supported_pairs<Kernel>(ii, i, s, h);
    for (int k = 0; k < supported.n; k++) {
      const int j = supported.index[k];
      double dv2 = 0.0;
      for (int a = 0; a < DIM; a++) dv2 += (v[i][a] - v[j][a]) * (v[i][a] - v[j][a]);
      relative.add(std::min(h[i], h[j]), dv2);
    }
  }
  hub_->report_timescale(SPHHub::ScaleKind::RelativeSpeed, relative.timescale());
}

void PairSPHViscousBase::update_kinematic_viscosities()
{
  grow_viscosity_arrays();
  const int nlocal = atom->nlocal;
  if (nu_variable_index_ >= 0) {
    input->variable->compute_atom(nu_variable_index_, 0, nu_, 1, 0);
    for (int i = 0; i < nlocal; i++)
      if (!(nu_[i] >= 0.0))
        error->one(FLERR, "Pair style {}: variable {} gives atom {} the kinematic viscosity {}; "
                   "it must be >= 0", style_, nu_variable_, atom->tag[i], nu_[i]);
    comm_stage_ = CommStage::KinematicViscosity;
    comm->forward_comm(this, 1);
  } else {
    const int nall = nlocal + atom->nghost;
    const int *type = atom->type;
    for (int i = 0; i < nall; i++) nu_[i] = type_parameter(type[i], 0);
  }
}

void PairSPHViscousBase::report_viscous_timescale()
{
  double scale = std::numeric_limits<double>::infinity();
  const double *h = hub_->smoothing_length();
  for (int i = 0; i < atom->nlocal; i++)
    if (nu_[i] > 0.0) scale = std::min(scale, h[i] * h[i] / nu_[i]);
  hub_->report_timescale(SPHHub::ScaleKind::Parabolic, scale);
}

/* ----------------------------------------------------------------------
   eta_i = sum_j m_j nu_j W(x_i - x_j, sqrt(2) h_ij), h_ij = (h_i + h_j)/2   eq. (34)
   the kernel is symmetric in i and j, so the half list adds to both
------------------------------------------------------------------------- */

template <class Kernel> void PairSPHViscousBase::smooth_dynamic_viscosity(const Kernel &kernel)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const double *h = hub_->smoothing_length();
  const double s = hub_->mutual_smoothing_factor();

  for (int i = 0; i < nall; i++) eta_[i] = 0.0;
  const SPHHub::ParticleMasses particle_mass = hub_->particle_masses();
  const SPHHub::NeighbourView pairs = neighbour_pairs();
  for (int ii = 0; ii < pairs.inum; ii++) {
    const int i = pairs.ilist[ii];
    const double mi = particle_mass(i);
    eta_[i] += mi * nu_[i] * kernel.value(0.0, s * h[i]);
    const int *jlist = pairs.firstneigh[i];
    for (int jj = 0; jj < pairs.numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double rsq = 0.0;
      for (int b = 0; b < Kernel::dimension; b++) rsq += (x[i][b] - x[j][b]) * (x[i][b] - x[j][b]);
      const double w = kernel.value(rsq, s * 0.5 * (h[i] + h[j]));
      eta_[i] += particle_mass(j) * nu_[j] * w;
      if (newton_pair || j < nlocal) eta_[j] += mi * nu_[i] * w;
    }
  }
  if (newton_pair) comm->reverse_comm(this);
}

/* ---------------------------------------------------------------------- */

int PairSPHViscousBase::pack_forward_comm(int n, int *list_send, double *buf, int, int *)
{
  const double *src = comm_stage_ == CommStage::KinematicViscosity ? nu_ : eta_;
  for (int k = 0; k < n; k++) buf[k] = src[list_send[k]];
  return n;
}

void PairSPHViscousBase::unpack_forward_comm(int n, int first, double *buf)
{
  double *dst = comm_stage_ == CommStage::KinematicViscosity ? nu_ : eta_;
  for (int k = 0; k < n; k++) dst[first + k] = buf[k];
}

// the smoothed viscosity that ghost atoms collected goes back to their owners
int PairSPHViscousBase::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = eta_[first + k];
  return n;
}

void PairSPHViscousBase::unpack_reverse_comm(int n, int *list_recv, double *buf)
{
  for (int k = 0; k < n; k++) eta_[list_recv[k]] += buf[k];
}

/* ---------------------------------------------------------------------- */

void PairSPHViscousBase::write_viscosity_settings(FILE *fp)
{
  const int dynamic = static_cast<int>(dynamic_);
  fwrite(&dynamic, sizeof(int), 1, fp);
  const int len = nu_variable_.size();
  fwrite(&len, sizeof(int), 1, fp);
  if (len) fwrite(nu_variable_.data(), sizeof(char), len, fp);
}

void PairSPHViscousBase::read_viscosity_settings(FILE *fp)
{
  int dynamic = 0, len = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &dynamic, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&dynamic, 1, MPI_INT, 0, world);
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  std::string name(len, ' ');
  if (comm->me == 0 && len) utils::sfread(FLERR, &name[0], sizeof(char), len, fp, nullptr, error);
  MPI_Bcast(&name[0], len, MPI_CHAR, 0, world);
  dynamic_ = static_cast<DynamicViscosity>(dynamic);
  nu_variable_ = name;
}

double PairSPHViscousBase::memory_usage()
{
  return 2.0 * nmax_ * sizeof(double);
}
