/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the exact Riemann solver (Newton iteration on the Lagrangian
   wave curves, van Leer 1997), the paper's. Dependency free; its weak-jump
   batch is compiled in sph_riemann_batch.cpp.
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_RIEMANN_EXACT_H
#define SPH_GODUNOV_RIEMANN_EXACT_H

#include "sph_riemann_common.h"

namespace SPHGodunov {

/// The shock of a gas with an energy equation (ideal gas, Rankine-Hugoniot with the
/// energy jump) or of a barotropic law P = K rho^gamma, whose shocks keep p(rho) (no energy
/// equation: the Hugoniot is W^2 = (P* - P) / (1/rho - 1/rho*), rho* = rho (P*/P)^(1/gamma)).
/// Their rarefactions are the same isentrope; at gamma = 1 their shocks coincide too.
enum class ShockCurve { Adiabatic, Barotropic };

namespace detail {

  /// Lagrangian wave speed W and |dp/du*| Z of one side for a trial p* (van Leer 1997,
  /// Cha & Whitworth 2003 eqs. A1-A4); shock for p* >= p_s, rarefaction below it.
  /// gamma = 1 is the isothermal limit of both branches.
  template <ShockCurve SHOCK = ShockCurve::Adiabatic>
  inline void wave(double pstar, const FluidState &s, double gamma, double &W, double &Z)
  {
    const double C = std::sqrt(gamma * s.p * s.rho);
    const double x = pstar / s.p;
    if (x >= 1.0) {
      if (SHOCK == ShockCurve::Adiabatic || gamma == 1.0) {
        W = C * std::sqrt(1.0 + 0.5 * (gamma + 1.0) / gamma * (x - 1.0));
        Z = 2.0 * W * W * W / (W * W + C * C);
      } else if (x - 1.0 < 1.0e-8) {
        W = C;    // the weak-shock limit, where the formula below divides 0 by 0
        Z = C;
      } else {
        // du = sqrt((P* - P) q), q = 1/rho - 1/rho*: W = (P* - P)/du, and
        // 1/Z = d(du)/dP* = (q + (P* - P)/(gamma P* rho*)) / (2 du), dln rho*/dP* = 1/(gamma P*)
        const double rho_star = s.rho * std::pow(x, 1.0 / gamma);
        const double jump = pstar - s.p;
        const double q = 1.0 / s.rho - 1.0 / rho_star;
        const double du = std::sqrt(jump * q);
        W = jump / du;
        Z = 2.0 * du / (q + jump / (gamma * pstar * rho_star));
      }
    } else if (1.0 - x < 1.0e-8) {
      W = C;    // both branches meet at x = 1
      Z = C;
    } else if (gamma == 1.0) {
      W = C * (1.0 - x) / -std::log(x);
      Z = C * x;
    } else {
      const double a = 0.5 * (gamma - 1.0) / gamma;
      const double xa = std::pow(x, a);
      W = C * a * (1.0 - x) / (1.0 - xa);
      Z = C * x / xa;    // C x^(1-a)
    }
  }

  /// The acoustic (linearised) star state p, u, ExactRiemannSolver::solve's first guess, and
  /// whether it is solve's answer: it differs from the exact one by O(jump^2), below the
  /// tolerance when the relative jump J = max(|dp|/max p, |du|/min c) is below its square
  /// root (tested as dp^2 < tol max(p)^2 and du^2 rho < tol gamma p on both sides, without
  /// divisions). Such a jump opens no vacuum, which needs (gamma - 1) du >= 2 (cL + cR)
  /// >= 4 min c, as long as (gamma - 1)^2 tol < 16. CL, CR: the Lagrangian sound speeds
  /// rho c = sqrt(gamma p rho). Without branches, so that a loop of it vectorises.
  inline bool acoustic_star_state(const FluidState &L, const FluidState &R, double gamma,
                                  double tolerance, double &CL, double &CR, double &p,
                                  double &u)
  {
    CL = std::sqrt(gamma * L.p * L.rho);
    CR = std::sqrt(gamma * R.p * R.rho);
    const double inv_CLR = 1.0 / (CL + CR);
    p = (CR * L.p + CL * R.p - CL * CR * (R.u - L.u)) * inv_CLR;
    u = (CL * L.u + CR * R.u + L.p - R.p) * inv_CLR;
    const double dp = R.p - L.p, du = R.u - L.u, du2 = du * du;
    const double pmax = std::max(L.p, R.p);
    return (dp * dp < tolerance * pmax * pmax) & (du2 * L.rho < tolerance * gamma * L.p) &
        (du2 * R.rho < tolerance * gamma * R.p) & (p > RIEMANN_PRESSURE_FLOOR * pmax) &
        ((gamma - 1.0) * (gamma - 1.0) * tolerance < 16.0);
  }

  /// ExactRiemannSolver::solve past its weak-jump test: the vacuum test, the two-rarefaction
  /// guess when the acoustic one p is below both pressures, and Newton steps. Kept out of
  /// line, so that solve, whose weak-jump test decides most pairs of a smooth flow, stays
  /// small where it is inlined (the pair loop's pairs that the batch left).
  template <ShockCurve SHOCK>
  [[gnu::noinline]] inline RiemannResult riemann_exact_iterated(const FluidState &L,
                                                                const FluidState &R,
                                                                double gamma, double tolerance,
                                                                int max_iterations, double CL,
                                                                double CR, double p)
  {
    const double floor = RIEMANN_PRESSURE_FLOOR * std::max(L.p, R.p);
    const double cL = CL / L.rho, cR = CR / R.rho;
    if (opens_vacuum(L, R, gamma, cL, cR)) return vacuum(L, R, gamma, cL, cR);
    if (p < std::min(L.p, R.p)) {
      // both waves are rarefactions: this guess is then the exact solution
      if (gamma == 1.0) {
        p = std::exp((L.u - R.u + cL * std::log(L.p) + cR * std::log(R.p)) / (cL + cR));
      } else {
        const double a = 0.5 * (gamma - 1.0) / gamma;
        p = std::pow((cL + cR - 0.5 * (gamma - 1.0) * (R.u - L.u)) /
                         (cL / std::pow(L.p, a) + cR / std::pow(R.p, a)),
                     1.0 / a);
      }
    }
    p = std::max(p, floor);

    // Newton steps; u* is formed with the wave speeds of the last step (an O(tolerance) change)
    RiemannResult result{p, 0.0, 0, false, false, false};
    for (int k = 0; k < max_iterations; ++k) {
      double WL, ZL, WR, ZR;
      wave<SHOCK>(p, L, gamma, WL, ZL);
      wave<SHOCK>(p, R, gamma, WR, ZR);
      const double uL = L.u - (p - L.p) / WL;
      const double uR = R.u + (p - R.p) / WR;
      const double pnew = std::max(p - ZL * ZR * (uR - uL) / (ZL + ZR), floor);
      result.iterations = k + 1;
      result.u = (ZL * uL + ZR * uR) / (ZL + ZR);
      // Newton converges quadratically: the error of pnew is about (pnew - p)^2 / p* (the
      // wave curves' relative curvature is below 1), so a step of sqrt(tolerance/4) suffices
      const double step = std::fabs(pnew - p) / pnew;
      const bool done = step * step <= 0.25 * tolerance;
      p = pnew;
      if (done) {
        result.converged = true;
        break;
      }
    }
    result.p = p;
    result.floored = p <= floor;
    return result;
  }

}    // namespace detail

/// the acoustic branch of ExactRiemannSolver::solve for n pairs at once: weak[k] = 1.0 where
/// the jump is weak, and p[k], u[k] are then solve's answer to the last bit; the other pairs
/// need solve itself. One loop without branches, so that the compiler vectorises it and the
/// pairs' square roots and divisions overlap (sph_riemann_batch.cpp).
void acoustic_star_states(const RiemannPairBatch &batch, int n, double tolerance, double *p,
                          double *u, double *weak);

/// Exact solver by Newton iteration on the Lagrangian wave curves (van Leer 1997): acoustic
/// first guess, which is the answer for a weak jump; else detail::riemann_exact_iterated.
/// Iterates until the relative step of p* is below sqrt(tolerance/4), at most max_iterations.
struct ExactRiemannSolver {
  double tolerance;
  int max_iterations;

  /// with a barotropic law, p and gamma are those of its polytrope P = K rho^gamma
  /// (BarotropicLaw: P = p + B), and p* is P*
  template <ShockCurve SHOCK = ShockCurve::Adiabatic>
  RiemannResult solve(const FluidState &L, const FluidState &R, double gamma) const
  {
    double CL, CR, p, u;
    if (detail::acoustic_star_state(L, R, gamma, tolerance, CL, CR, p, u))
      return {p, u, 0, true, false, false};
    return detail::riemann_exact_iterated<SHOCK>(L, R, gamma, tolerance, max_iterations, CL,
                                                 CR, p);
  }

  void weak_star_states(const RiemannPairBatch &batch, int n, double *p, double *u,
                        double *weak) const
  {
    acoustic_star_states(batch, n, tolerance, p, u, weak);
  }
};

}    // namespace SPHGodunov

#endif
