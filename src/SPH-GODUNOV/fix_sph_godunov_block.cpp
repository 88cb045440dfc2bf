// SPH-GODUNOV: fix sph/godunov/block, a boundary block with a prescribed velocity.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "fix_sph_godunov_block.h"

#include "sph_hub_state.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "sph_kernel.h"
#include "update.h"
#include "variable.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPHGodunovBlock::FixSPHGodunovBlock(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), hub_(nullptr), frozen_density_(1), noslip_(false), boundary_groupbit_(0),
    work_(nullptr), nmax_(0)
{
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/godunov/block " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "vx" || key == "vy" || key == "vz") {
      Component &c = velocity_[key[1] - 'x'];
      if (utils::strmatch(value, "^v_")) {
        c.variable = value.substr(2);
        c.source = Source::EqualVariable;    // decided in init() from the variable's style
      } else {
        c.value = utils::numeric(FLERR, value, false, lmp);
      }
    } else if (key == "wall") {
      if (value == "noslip")
        noslip_ = true;
      else if (value == "prescribed")
        noslip_ = false;
      else
        error->all(FLERR, "Fix sph/godunov/block wall must be prescribed or noslip, not {}",
                   value);
    } else if (key == "density") {
      if (value == "fixed")
        frozen_density_ = 1;
      else if (value == "summation")
        frozen_density_ = 0;
      else
        error->all(FLERR, "Fix sph/godunov/block density must be fixed or summation, not {}",
                   value);
    } else {
      error->all(FLERR, "Unknown fix sph/godunov/block keyword: {}", key);
    }
    iarg += 2;
  }
  if (domain->dimension == 2 &&
      (velocity_[2].source != Source::Constant || velocity_[2].value != 0.0))
    error->all(FLERR, "Fix sph/godunov/block: vz must be 0 in a 2d simulation");
  time_integrate = 1;
}

FixSPHGodunovBlock::~FixSPHGodunovBlock()
{
  memory->destroy(work_);
}

int FixSPHGodunovBlock::setmask()
{
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_EXCHANGE;
}

/* ---------------------------------------------------------------------- */

void FixSPHGodunovBlock::init()
{
  hub_ = &SPHHub::find_hub(lmp, "Fix sph/godunov/block");
  boundary_groupbit_ = 0;
  for (auto block : modify->get_fix_by_style("^sph/godunov/block$"))
    boundary_groupbit_ |= block->groupbit;

  for (auto &c : velocity_) {
    if (c.variable.empty()) continue;
    c.index = input->variable->find(c.variable.c_str());
    if (c.index < 0)
      error->all(FLERR, "Fix sph/godunov/block: variable {} does not exist", c.variable);
    if (input->variable->equalstyle(c.index))
      c.source = Source::EqualVariable;
    else if (input->variable->atomstyle(c.index))
      c.source = Source::AtomVariable;
    else
      error->all(FLERR, "Fix sph/godunov/block: variable {} is neither equal- nor atom-style",
                 c.variable);
  }
}

/* ----------------------------------------------------------------------
   the hub asks every fix at init whether its atoms keep their state
------------------------------------------------------------------------- */

void *FixSPHGodunovBlock::extract(const char *name, int &dim)
{
  dim = 0;
  return strcmp(name, "sph_godunov_frozen_state") == 0 ? &frozen_density_ : nullptr;
}

/* ----------------------------------------------------------------------
   velocities at the start of a run, before the ghost atoms are made
------------------------------------------------------------------------- */

void FixSPHGodunovBlock::setup_pre_exchange()
{
  prescribe_velocity();
}

/* ---------------------------------------------------------------------- */

void FixSPHGodunovBlock::initial_integrate(int)
{
  // wall noslip: v holds the mirrored velocity; the block moves with the prescribed one at the
  // step's start (`time` is already the step's end here)
  if (noslip_) prescribe_velocity_at(-update->dt);
  double **x = atom->x;
  double **v = atom->v;
  int *mask = atom->mask;
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int a = 0; a < 3; a++) x[i][a] += dt * v[i][a];
}

/* ----------------------------------------------------------------------
   the velocity at the new time and position, before the forces need it
   (wall noslip: the hub's boundary pass evaluates it, after the density pass)
------------------------------------------------------------------------- */

void FixSPHGodunovBlock::post_integrate()
{
  if (!noslip_) prescribe_velocity();
}

/// variables that read `time` see the current time plus offset
void FixSPHGodunovBlock::prescribe_velocity_at(double offset)
{
  const double now = update->atime;
  update->atime = now + offset;
  prescribe_velocity();
  update->atime = now;
}

/* ----------------------------------------------------------------------
   wall noslip (Adami, Hu & Adams 2012): v_i = 2 v_prescribed,i - v~_i with
   v~_i = sum_fluid v_j W(r_ij, h_i) / sum_fluid W(r_ij, h_i), so that the
   velocity interpolated across the wall takes the prescribed value at the
   wall for any fluid flow (docs/theory.md section 7)
------------------------------------------------------------------------- */

void FixSPHGodunovBlock::set_boundary_velocity(const SPHHub::NeighbourView &full,
                                               bool refresh)
{
  if (!noslip_) return;
  if (refresh) prescribe_velocity();
  SPHGodunov::with_kernel(hub_->kernel(), domain->dimension,
                          [&](auto kernel) { mirror_fluid_velocity(kernel, full); });
}

template <class Kernel>
void FixSPHGodunovBlock::mirror_fluid_velocity(const Kernel &kernel,
                                               const SPHHub::NeighbourView &full)
{
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const double *h = hub_->smoothing_length();
  // the average reads fluid atoms only and the loop writes block atoms only, so v can be set
  // in place
  for (int ii = 0; ii < full.inum; ++ii) {
    const int i = full.ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    double weight = 0.0, average[3] = {0.0, 0.0, 0.0};
    const int *jlist = full.firstneigh[i];
    for (int jj = 0; jj < full.numneigh[i]; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      if (mask[j] & boundary_groupbit_) continue;
      double rsq = 0.0;
      for (int b = 0; b < Kernel::dimension; ++b) rsq += (x[i][b] - x[j][b]) * (x[i][b] - x[j][b]);
      const double w = kernel.value(rsq, h[i]);
      weight += w;
      for (int a = 0; a < 3; ++a) average[a] += w * v[j][a];
    }
    for (int a = 0; a < 3; ++a)
      v[i][a] = weight > 0.0 ? 2.0 * prescribed_[3 * i + a] - average[a] / weight
                             : prescribed_[3 * i + a];
  }
}

void FixSPHGodunovBlock::prescribe_velocity()
{
  const int nlocal = atom->nlocal;
  if (atom->nmax > nmax_) {
    nmax_ = atom->nmax;
    memory->grow(work_, nmax_, "sphgodunov/block:work");
  }
  double **v = atom->v;
  int *mask = atom->mask;
  for (int a = 0; a < 3; a++) {
    const Component &c = velocity_[a];
    if (c.source == Source::AtomVariable) {
      input->variable->compute_atom(c.index, igroup, work_, 1, 0);
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) v[i][a] = work_[i];
    } else {
      const double value =
          c.source == Source::EqualVariable ? input->variable->compute_equal(c.index) : c.value;
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) v[i][a] = value;
    }
  }
  if (!noslip_) return;
  prescribed_.resize(3 * static_cast<size_t>(nlocal));
  for (int i = 0; i < nlocal; i++)
    for (int a = 0; a < 3; a++) prescribed_[3 * i + a] = v[i][a];
}
