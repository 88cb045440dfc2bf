// SPH-GODUNOV: what fix sph/godunov publishes to the styles and fixes (sph_hub_state.h).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "sph_hub_state.h"

#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

SPHHubState::SPHHubState(LAMMPS *lmp, SPHGradients &gradients, SPHSupportLists &lists) :
    Pointers(lmp), gradients_(gradients), lists_(lists),
    settings_{SPHGodunov::KernelKind::Gaussian, 0.0, 1.0, 0.0, false}, index_rho_(-1),
    index_u_(-1), index_h_(-1), sph_force_(nullptr), energy_rate_(nullptr), pressure_(nullptr),
    sound_speed_(nullptr), specific_volume_(nullptr), nmax_(0), nmax_hydro_(0),
    nmax_specific_volume_(0), specific_volume_requested_(false), time_centring_requested_(false),
    requester_viscous_(false), viscous_substeps_(false), in_viscous_stage_(false),
    pair_factor_readers_(0), density_passes_(0), pressure_source_(nullptr),
    evolves_internal_energy_(true), centring_dt_(0.0)
{
  std::fill(std::begin(local_scales_), std::end(local_scales_),
            std::numeric_limits<double>::infinity());
}

SPHHubState::~SPHHubState()
{
  memory->destroy(sph_force_);
  memory->destroy(energy_rate_);
  memory->destroy(pressure_);
  memory->destroy(sound_speed_);
  memory->destroy(specific_volume_);
}

void SPHHubState::set_pressure_source(SPHHub::PressureSource *source, const char *requester)
{
  if (pressure_source_ && pressure_source_ != source)
    error->all(FLERR, "{}: another hydrodynamic pair style in force already gives fix "
               "sph/godunov its equation of state; use one of them", requester);
  pressure_source_ = source;
}

void SPHHubState::clear_requests()
{
  gradients_.clear_requests();
  specific_volume_requested_ = false;
  time_centring_requested_ = false;
  pressure_source_ = nullptr;
  pair_factor_readers_ = 0;
}

SPHHub::StabilityScales SPHHubState::stability_scales(double effect) const
{
  double local[static_cast<int>(SPHHub::ScaleKind::Count)];
  std::copy(std::begin(local_scales_), std::end(local_scales_), local);
  double &effects = local[static_cast<int>(SPHHub::ScaleKind::Effect)];
  effects = std::min(effects, effect);
  SPHHub::StabilityScales global;
  MPI_Allreduce(local, global.by_kind, static_cast<int>(SPHHub::ScaleKind::Count), MPI_DOUBLE,
                MPI_MIN, world);
  return global;
}

double SPHHubState::centring_timestep() const
{
  return centring_dt_ > 0.0 ? centring_dt_ : update->dt;
}

void SPHHubState::grow()
{
  const int nmax = atom->nmax;
  if (nmax > nmax_) {
    nmax_ = nmax;
    memory->grow(energy_rate_, nmax_, "sphgodunov:energy_rate");
    memory->grow(sph_force_, nmax_, 3, "sphgodunov:sph_force");
  }
  if (pressure_source_ && nmax > nmax_hydro_) {
    nmax_hydro_ = nmax;
    memory->grow(pressure_, nmax_hydro_, "sphgodunov:pressure");
    memory->grow(sound_speed_, nmax_hydro_, "sphgodunov:sound_speed");
  }
  if (specific_volume_requested_ && nmax > nmax_specific_volume_) {
    nmax_specific_volume_ = nmax;
    memory->grow(specific_volume_, nmax_specific_volume_, "sphgodunov:specific_volume");
  }
}

void SPHHubState::update_specific_volume(int nall)
{
  if (specific_volume_requested_) {
    const double *rho = density();
    for (int i = 0; i < nall; ++i) specific_volume_[i] = 1.0 / rho[i];
  }
}

void SPHHubState::clear_pair_outputs()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) {
    energy_rate_[i] = 0.0;
    sph_force_[i][0] = sph_force_[i][1] = sph_force_[i][2] = 0.0;
  }
  std::fill(std::begin(local_scales_), std::end(local_scales_),
            std::numeric_limits<double>::infinity());
}

void SPHHubState::begin_viscous_stage(double **&stage_force, double *&stage_energy_rate)
{
  std::swap(sph_force_, stage_force);
  std::swap(energy_rate_, stage_energy_rate);
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) {
    energy_rate_[i] = 0.0;
    sph_force_[i][0] = sph_force_[i][1] = sph_force_[i][2] = 0.0;
  }
  in_viscous_stage_ = true;
}

void SPHHubState::end_viscous_stage(double **&stage_force, double *&stage_energy_rate)
{
  in_viscous_stage_ = false;
  std::swap(sph_force_, stage_force);
  std::swap(energy_rate_, stage_energy_rate);
}

double SPHHubState::memory_usage() const
{
  return (4.0 * nmax_ + 2.0 * nmax_hydro_ + nmax_specific_volume_) * sizeof(double) +
      kept_pairs_.first.capacity() * sizeof(std::size_t) +
      kept_pairs_.index.capacity() * sizeof(int) +
      (kept_pairs_.fi.capacity() + kept_pairs_.fj.capacity()) * sizeof(double);
}

/* ----------------------------------------------------------------------
   the hub hands out its state through Fix::extract, LAMMPS's way for
   styles to share data
------------------------------------------------------------------------- */

SPHHubState *SPHHub::find_optional_hub(LAMMPS *lmp, const char *caller)
{
  auto hubs = lmp->modify->get_fix_by_style("^sph/godunov$");
  if (hubs.empty()) return nullptr;
  if (hubs.size() > 1) lmp->error->all(FLERR, "{}: more than one fix sph/godunov", caller);
  int dim = 0;
  return static_cast<SPHHubState *>(hubs.front()->extract(SPHHubState::EXTRACT_NAME, dim));
}

SPHHubState &SPHHub::find_hub(LAMMPS *lmp, const char *caller)
{
  SPHHubState *hub = find_optional_hub(lmp, caller);
  if (!hub) lmp->error->all(FLERR, "{} requires fix sph/godunov", caller);
  return *hub;
}
