// SPH-GODUNOV: pair_style sph/viscous/single-sum (docs/theory.md section 3).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_viscous_single_sum.h"

#include "fix_sph_godunov.h"
#include "sph_kernel.h"
#include "sph_relative_speed.h"
#include "sph_viscous_stress.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"

using namespace LAMMPS_NS;

PairSPHViscousSingleSum::PairSPHViscousSingleSum(LAMMPS *lmp) :
    PairSPHViscousBase(lmp, "sph/viscous/single-sum")
{
}

/* ----------------------------------------------------------------------
   pair_style sph/viscous/single-sum keyword value ...
------------------------------------------------------------------------- */

void PairSPHViscousSingleSum::settings(int narg, char **arg)
{
  reset_viscosity_settings();
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, "pair_style sph/viscous/single-sum " + key, error);
    if (!parse_viscosity_keyword(key, arg[iarg + 1]))
      error->all(FLERR, "Unknown pair style sph/viscous/single-sum keyword: {}", key);
  }
}

void PairSPHViscousSingleSum::compute(int eflag, int vflag)
{
  require_initialised();
  ev_init(eflag, vflag);
  if (forces_left_to_stages()) return;
  update_viscosities();
  SPHGodunov::with_kernel(hub_->kernel(), domain->dimension, [&](auto kernel) {
    if (reports_relative_speed())
      add_viscous_forces<decltype(kernel), true>(kernel);
    else
      add_viscous_forces<decltype(kernel), false>(kernel);
  });
}

/* ----------------------------------------------------------------------
   a_i = sum_j m_j (eta_i + eta_j)/(rho_i rho_j) F_ij (v_i - v_j),
   F_ij = (F(r, s h_i) + F(r, s h_j))/2, grad_i W = F (x_i - x_j)
   (Morris, Fox & Zhu 1997; docs/theory.md section 3: nu Laplacian v for a
   uniform eta, to second order in h). de_i/dt takes v*_ij . (the pair term),
   v*_ij = (v_i + v_j)/2, as the double sum does: the pair conserves the total
   energy, and du_i/dt gains -(m_j/2) C_ij |v_i - v_j|^2 >= 0, C_ij the
   coefficient (eta_i + eta_j) F_ij/(rho_i rho_j) <= 0.
------------------------------------------------------------------------- */

template <class Kernel, bool RELATIVE>
void PairSPHViscousSingleSum::add_viscous_forces(const Kernel &)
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
  const auto particle_mass = hub_->particle_masses();

  prepare_supported_pairs<Kernel>(s, h);
  SPHGodunov::RelativeSpeedScale relative;
  const FixSPHGodunov::NeighbourView pairs = neighbour_pairs();
  for (int ii = 0; ii < pairs.inum; ii++) {
    const int i = pairs.ilist[ii];
    const double mi = particle_mass(i), vol_i = vol[i], h_i = h[i];
    // the host's velocity in locals, which the stores to f would make the compiler load per pair
    double vi[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < DIM; a++) vi[a] = v[i][a];
    double force_i[3] = {0.0, 0.0, 0.0};
    double energy_rate_i = 0.0;

    const SupportedPairs supported = supported_pairs<Kernel>(ii, i, s, h);
    const double *fi = supported.fi, *fj = supported.fj;
    for (int k = 0; k < supported.n; k++) {
      const int j = supported.index[k];
      const double *vj = v[j];
      double dv[3], dv2 = 0.0;
      for (int a = 0; a < DIM; a++) {
        dv[a] = vi[a] - vj[a];
        dv2 += dv[a] * dv[a];
      }
      if constexpr (RELATIVE) relative.add(std::min(h_i, h[j]), dv2);
      const auto eta = pair_viscosity(i, j);
      const double coefficient =
          SPHGodunov::single_sum_coefficient(eta.at_i, eta.at_j, vol_i, vol[j], fi[k], fj[k]);
      if (coefficient == 0.0) continue;
      const double mj = particle_mass(j);
      double term[3], vstar_dot = 0.0;
      for (int a = 0; a < DIM; a++) {
        term[a] = coefficient * dv[a];
        vstar_dot += 0.5 * (vi[a] + vj[a]) * term[a];
      }
      const double mimj = mi * mj;
      for (int a = 0; a < DIM; a++) force_i[a] += mimj * term[a];
      energy_rate_i += mj * vstar_dot;
      if (newton_pair || j < nlocal) {
        for (int a = 0; a < DIM; a++) f[j][a] -= mimj * term[a];
        dedt[j] -= mi * vstar_dot;
      }
    }

    for (int a = 0; a < DIM; a++) f[i][a] += force_i[a];
    dedt[i] += energy_rate_i;
  }
  if constexpr (RELATIVE) hub_->report_relative_speed_timescale(relative.timescale());
}
