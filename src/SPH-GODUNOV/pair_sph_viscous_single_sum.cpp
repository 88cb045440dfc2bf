// SPH-GODUNOV: pair_style sph/viscous/single-sum (docs/theory.md section 3).
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_viscous_single_sum.h"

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

using namespace LAMMPS_NS;

PairSPHViscousSingleSum::PairSPHViscousSingleSum(LAMMPS *lmp) :
    PairSPHViscousBase(lmp, "sph/viscous/single-sum"), stress_(Stress::Laplacian),
    stress_sums_(nullptr), nmax_stress_(0)
{
}

PairSPHViscousSingleSum::~PairSPHViscousSingleSum()
{
  memory->destroy(stress_sums_);
}

void PairSPHViscousSingleSum::grow_stress_sums()
{
  if (atom->nmax <= nmax_stress_) return;
  nmax_stress_ = atom->nmax;
  memory->grow(stress_sums_, nmax_stress_, 6, "pair:stress_sums");
}

double PairSPHViscousSingleSum::memory_usage()
{
  return PairSPHViscousBase::memory_usage() + (double) nmax_stress_ * 6 * sizeof(double);
}

/* ----------------------------------------------------------------------
   pair_style sph/viscous/single-sum keyword value ...
------------------------------------------------------------------------- */

void PairSPHViscousSingleSum::settings(int narg, char **arg)
{
  reset_viscosity_settings();
  stress_ = Stress::Laplacian;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, "pair_style sph/viscous/single-sum " + key, error);
    if (key == "stress") {
      const std::string value = arg[iarg + 1];
      if (value == "laplacian")
        stress_ = Stress::Laplacian;
      else if (value == "full")
        stress_ = Stress::Full;
      else
        error->all(FLERR, "Pair style sph/viscous/single-sum stress must be laplacian or full, "
                   "not {}", value);
    } else if (!parse_viscosity_keyword(key, arg[iarg + 1]))
      error->all(FLERR, "Unknown pair style sph/viscous/single-sum keyword: {}", key);
  }
}

void PairSPHViscousSingleSum::add_requests(SPHHubState &hub)
{
  hub.request_pair_factors();
  hub.request_specific_volume();
  if (stress_ == Stress::Full)
    hub.request_velocity_gradient(SPHHub::GradientForm::Symmetric,
                                  "Pair style sph/viscous/single-sum stress full");
}

void PairSPHViscousSingleSum::write_restart_settings(FILE *fp)
{
  const int stress = static_cast<int>(stress_);
  fwrite(&stress, sizeof(int), 1, fp);
  write_viscosity_settings(fp);
}

void PairSPHViscousSingleSum::read_restart_settings(FILE *fp)
{
  int stress = 0;
  if (comm->me == 0) utils::sfread(FLERR, &stress, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&stress, 1, MPI_INT, 0, world);
  stress_ = static_cast<Stress>(stress);
  read_viscosity_settings(fp);
}

void PairSPHViscousSingleSum::compute(int eflag, int vflag)
{
  require_initialised();
  ev_init(eflag, vflag);
  if (forces_left_to_stages()) return;
  update_viscosities();
  SPHGodunov::with_kernel(hub_->kernel(), domain->dimension, [&](auto kernel) {
    using Kernel = decltype(kernel);
    if (stress_ == Stress::Full) {
      if (reports_relative_speed())
        add_viscous_forces<Kernel, true, true>(kernel);
      else
        add_viscous_forces<Kernel, false, true>(kernel);
    } else if (reports_relative_speed()) {
      add_viscous_forces<Kernel, true, false>(kernel);
    } else {
      add_viscous_forces<Kernel, false, false>(kernel);
    }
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
   stress full adds the rest of the divergence of eq. (10)'s stress,
   grad(eta) . G^T - (2/3) tr(G) grad(eta) + (1/3) eta grad(tr G), a body force
   from SPH gradients of eta and tr G over the same pairs (summed per atom,
   ghosts included, then times the atom's velocity gradient G of eq. 15 from
   the hub: sph_viscous_stress.h), with
   that part's heating nu (tr(G G) - (2/3) tr(G)^2) (docs/theory.md section 3).
------------------------------------------------------------------------- */

template <class Kernel, bool RELATIVE, bool STRESS>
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
  double **x = atom->x;
  double **grad = STRESS ? hub_->velocity_gradient() : nullptr;    // [i][3a+b] = dv_a/dx_b
  const double trace_fac = SPHGodunov::trace_factor(true, DIM);    // 2/3, as the double sum's
  auto divergence = [](const double *g) { return g[0] + g[4] + (DIM == 3 ? g[8] : 0.0); };

  if constexpr (STRESS) {
    grow_stress_sums();
    const int nall = nlocal + atom->nghost;
    for (int k = 0; k < nall; k++)
      for (int a = 0; a < 6; a++) stress_sums_[k][a] = 0.0;
  }
  const SPHHub::NeighbourView pairs = prepare_supported_pairs<Kernel>(s, h);
  SPHGodunov::RelativeSpeedScale relative;
  for (int ii = 0; ii < pairs.inum; ii++) {
    const int i = pairs.ilist[ii];
    const double mi = particle_mass(i), vol_i = vol[i], h_i = h[i];
    // the host's velocity in locals, which the stores to f would make the compiler load per pair
    double vi[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < DIM; a++) vi[a] = v[i][a];
    double force_i[3] = {0.0, 0.0, 0.0};
    double energy_rate_i = 0.0;
    double sums_i[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const double div_i = STRESS ? divergence(grad[i]) : 0.0;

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
      if constexpr (STRESS) {
        // the sums of the gradients of eta and tr G that the body force takes (stress_remainder)
        const double w = mimj * vol_i * vol[j] * 0.5 * (fi[k] + fj[k]);
        const double eta_w = w * (eta_[j] - eta_[i]);
        const double div_w = w * (divergence(grad[j]) - div_i);
        for (int a = 0; a < DIM; a++) {
          const double x_ij = x[i][a] - x[j][a];
          sums_i[a] += eta_w * x_ij;
          sums_i[3 + a] += div_w * x_ij;
          if (newton_pair || j < nlocal) {
            stress_sums_[j][a] += eta_w * x_ij;
            stress_sums_[j][3 + a] += div_w * x_ij;
          }
        }
      }
      if (newton_pair || j < nlocal) {
        for (int a = 0; a < DIM; a++) f[j][a] -= mimj * term[a];
        dedt[j] -= mi * vstar_dot;
      }
    }

    if constexpr (STRESS)
      for (int a = 0; a < 6; a++) stress_sums_[i][a] += sums_i[a];
    for (int a = 0; a < DIM; a++) f[i][a] += force_i[a];
    dedt[i] += energy_rate_i;
  }
  if constexpr (STRESS) {
    // the body force of every atom that gathered pairs (ghosts with newton on, which the hub
    // sends back to their owners), its work in de/dt, and the owned atoms' heating
    const int nbody = newton_pair ? nlocal + atom->nghost : nlocal;
    for (int k = 0; k < nbody; k++) {
      double body[3];
      SPHGodunov::stress_remainder(grad[k], eta_[k], stress_sums_[k], stress_sums_[k] + 3,
                                   trace_fac, DIM, body);
      const double mk = particle_mass(k);
      for (int a = 0; a < DIM; a++) {
        f[k][a] += body[a];
        dedt[k] += v[k][a] * body[a] / mk;
      }
      if (k < nlocal)
        dedt[k] += SPHGodunov::stress_remainder_heating(grad[k], eta_[k] * vol[k], trace_fac, DIM);
    }
  }
  if constexpr (RELATIVE)
    hub_->report_timescale(SPHHub::ScaleKind::RelativeSpeed, relative.timescale());
}
