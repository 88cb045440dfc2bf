// SPH-GODUNOV: pair_style sph/standard (Monaghan 1992).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_standard.h"

#include "sph_kernel.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;

PairSPHStandard::PairSPHStandard(LAMMPS *lmp) :
    PairSPHHydroBase(lmp, "sph/standard"), alpha_(DEFAULT_ALPHA), beta_(DEFAULT_BETA)
{
}

void PairSPHStandard::settings(int narg, char **arg)
{
  alpha_ = DEFAULT_ALPHA;    // the defaults, also on a second pair_style line of this style
  beta_ = DEFAULT_BETA;
  begin_common_settings();
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/standard " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "alpha" || key == "beta") {
      const double number = utils::numeric(FLERR, value, false, lmp);
      if (number < 0.0)
        error->all(FLERR, "Pair style sph/standard {} must be >= 0, not {}", key, value);
      (key == "alpha" ? alpha_ : beta_) = number;
    } else if (!parse_common_keyword(key, value)) {
      error->all(FLERR, "Unknown pair style sph/standard keyword: {}", key);
    }
    iarg += 2;
  }
  end_common_settings();
}

void PairSPHStandard::compute(int eflag, int vflag)
{
  require_initialised();
  ev_init(eflag, vflag);
  SPHGodunov::with_kernel(hub_->kernel(), domain->dimension, [&](auto kernel) {
    if (uses_internal_energy())
      add_hydro_forces<decltype(kernel), true>(kernel);
    else
      add_hydro_forces<decltype(kernel), false>(kernel);
  });
}

/* ----------------------------------------------------------------------
   a_i = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
   de_i/dt = - sum_j m_j (P_i v_j/rho_i^2 + P_j v_i/rho_j^2 + Pi_ij vbar_ij) . grad_i W_ij
   (the total-energy form: with du/dt = de/dt - v_i . a_i it is Monaghan's
   du_i/dt = sum_j m_j (P_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij), with
   grad_i W_ij = (grad_i W(h_i) + grad_i W(h_j))/2 and
   Pi_ij = (-alpha cbar mu + beta mu^2)/rhobar for v_ij . x_ij < 0,
   mu = hbar v_ij . x_ij / (r^2 + 0.01 hbar^2).
------------------------------------------------------------------------- */

template <class Kernel, bool ENERGY> void PairSPHStandard::add_hydro_forces(const Kernel &)
{
  constexpr int DIM = Kernel::dimension;
  double **v = atom->v;
  double **f = hub_->sph_force();    // the SPH forces alone; the hub adds them to atom->f
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *rho = hub_->density();
  const double *h = hub_->smoothing_length();
  const double *p = hub_->pressure();
  const double *c = hub_->sound_speed();
  double *dedt = hub_->energy_rate();
  const auto particle_mass = hub_->particle_masses();
  double signal_scale = std::numeric_limits<double>::infinity();

  const SPHHub::NeighbourView pairs = start_pair_loop();
  for (int ii = 0; ii < pairs.inum; ii++) {
    const int i = pairs.ilist[ii];
    const double mi = particle_mass(i);
    const double pi_rho2 = p[i] / (rho[i] * rho[i]);
    double force_i[3] = {0.0, 0.0, 0.0};
    double energy_rate_i = 0.0;

    const int nneigh = kernel_gradients_of_neighbours<Kernel>(i, 1.0, h);
    const int *index = work_index_.data();
    const double *factor_i = work_fi_.data(), *factor_j = work_fj_.data();
    const double *separation = work_del_.data(), *distance_squared = work_rsq_.data();
    for (int k = 0; k < nneigh; k++) {
      const double grad = 0.5 * (factor_i[k] + factor_j[k]);
      if (grad == 0.0) continue;
      const int j = index[k];
      const double rsq = distance_squared[k];
      const double *del = &separation[3 * k];
      double vdotr = 0.0;
      for (int b = 0; b < DIM; b++) vdotr += (v[i][b] - v[j][b]) * del[b];
      const double pj_rho2 = p[j] / (rho[j] * rho[j]);
      const double hbar = 0.5 * (h[i] + h[j]);
      const double cbar = 0.5 * (c[i] + c[j]);
      double viscosity = 0.0, mu = 0.0;
      if (vdotr < 0.0) {
        mu = hbar * vdotr / (rsq + 0.01 * hbar * hbar);
        viscosity = (-alpha_ * cbar * mu + beta_ * mu * mu) / (0.5 * (rho[i] + rho[j]));
      }
      const double mj = particle_mass(j);
      const double fpair = mi * mj * (pi_rho2 + pj_rho2 + viscosity) * grad;
      double work = 0.0;    // (P_i v_j/rho_i^2 + P_j v_i/rho_j^2 + Pi vbar) . grad W
      for (int b = 0; b < DIM; b++) {
        force_i[b] -= fpair * del[b];
        if (ENERGY)
          work += (pi_rho2 * v[j][b] + pj_rho2 * v[i][b] + viscosity * 0.5 * (v[i][b] + v[j][b])) *
              grad * del[b];
      }
      if (ENERGY) energy_rate_i -= mj * work;
      if (newton_pair || j < nlocal) {
        for (int b = 0; b < DIM; b++) f[j][b] += fpair * del[b];
        if (ENERGY) dedt[j] += mi * work;
      }
      // Monaghan (1992): dt <= C h / (c + 1.2 (alpha c + beta max|mu|))
      signal_scale = std::min(signal_scale,
                              hbar / (cbar + 1.2 * (alpha_ * cbar + beta_ * std::fabs(mu))));
    }
    for (int b = 0; b < DIM; b++) f[i][b] += force_i[b];
    if (ENERGY) dedt[i] += energy_rate_i;
  }
  hub_->report_timescale(SPHHub::ScaleKind::Signal, signal_scale);
}

/* ---------------------------------------------------------------------- */

void PairSPHStandard::write_restart_settings(FILE *fp)
{
  const double values[2] = {alpha_, beta_};
  fwrite(values, sizeof(double), 2, fp);
  write_law(fp);
}

void PairSPHStandard::read_restart_settings(FILE *fp)
{
  double values[2];
  if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 2, fp, nullptr, error);
  MPI_Bcast(values, 2, MPI_DOUBLE, 0, world);
  alpha_ = values[0];
  beta_ = values[1];
  read_law(fp);
}
