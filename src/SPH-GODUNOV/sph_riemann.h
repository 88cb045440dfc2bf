/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: the Riemann solver for the pair axis of GSPH. Dependency free.

   The left state is the neighbour j, the right state the host i; velocities
   are the components along e_ij = (x_i - x_j)/|x_i - x_j|. The solver
   return the star pressure and velocity and never a NaN or a negative p*
   (for positive input densities and pressures).
   Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
------------------------------------------------------------------------- */

#ifndef SPH_GODUNOV_RIEMANN_H
#define SPH_GODUNOV_RIEMANN_H

#include <algorithm>
#include <cmath>

namespace SPHGodunov {

/// density, velocity along the axis, pressure
struct FluidState {
  double rho, u, p;
};

struct RiemannResult {
  double p, u;        // star pressure and velocity
  int iterations;
  bool converged;     // false: the iteration cap was reached (the last iterate is returned)
  bool vacuum;        // the states separate fast enough to open a vacuum: p* = 0
  bool floored;       // p* was held at the pressure floor
};

/// relative pressure floor: p* >= floor_fraction max(p_L, p_R)
constexpr double RIEMANN_PRESSURE_FLOOR = 1.0e-12;

namespace detail {

  /// Lagrangian wave speed W and |dp/du*| Z of one side for a trial p* (van Leer 1997,
  /// Cha & Whitworth 2003 eqs. A1-A4); shock for p* >= p_s, rarefaction below it.
  /// gamma = 1 is the isothermal limit of both branches.
  inline void wave(double pstar, const FluidState &s, double gamma, double &W, double &Z)
  {
    const double C = std::sqrt(gamma * s.p * s.rho);
    const double x = pstar / s.p;
    if (x >= 1.0) {
      W = C * std::sqrt(1.0 + 0.5 * (gamma + 1.0) / gamma * (x - 1.0));
      Z = 2.0 * W * W * W / (W * W + C * C);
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

  inline double sound_speed(const FluidState &s, double gamma)
  {
    return std::sqrt(gamma * s.p / s.rho);
  }

  /// the two states part fast enough to leave a vacuum between them (gamma > 1)
  inline bool opens_vacuum(const FluidState &L, const FluidState &R, double gamma, double cL,
                           double cR)
  {
    return gamma > 1.0 && (R.u - L.u) * (gamma - 1.0) >= 2.0 * (cL + cR);
  }

  /// p* = 0 there, u* midway between the two rarefactions' tails
  inline RiemannResult vacuum(const FluidState &L, const FluidState &R, double gamma, double cL,
                              double cR)
  {
    const double u = 0.5 * (L.u + 2.0 * cL / (gamma - 1.0) + R.u - 2.0 * cR / (gamma - 1.0));
    return {0.0, u, 0, true, true, false};
  }

  /// The acoustic (linearised) star state p, u, riemann_exact's first guess, and whether it
  /// is riemann_exact's answer: it differs from the exact one by O(jump^2), below the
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

  /// riemann_exact past its weak-jump test: the vacuum test, the two-rarefaction guess when
  /// the acoustic one p is below both pressures, and Newton steps. Kept out of line, so that
  /// riemann_exact, whose weak-jump test decides most pairs of a smooth flow, stays small
  /// where it is inlined (the pair loop's pairs that the batch left).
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
      wave(p, L, gamma, WL, ZL);
      wave(p, R, gamma, WR, ZR);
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

/// Exact solver by Newton iteration on the Lagrangian wave curves (van Leer 1997): acoustic
/// first guess, which is the answer for a weak jump; else detail::riemann_exact_iterated.
inline RiemannResult riemann_exact(const FluidState &L, const FluidState &R, double gamma,
                                   double tolerance, int max_iterations)
{
  double CL, CR, p, u;
  if (detail::acoustic_star_state(L, R, gamma, tolerance, CL, CR, p, u))
    return {p, u, 0, true, false, false};
  return detail::riemann_exact_iterated(L, R, gamma, tolerance, max_iterations, CL, CR, p);
}

namespace detail {

  /// HLLC's weak jump: pressures within a factor 2, |u_R - u_L| below (c_L + c_R)/4
  inline bool hllc_weak_jump(const FluidState &L, const FluidState &R, double cL, double cR)
  {
    return (std::max(L.p, R.p) < 2.0 * std::min(L.p, R.p)) &
        (std::fabs(R.u - L.u) < 0.25 * (cL + cR));
  }

  /// the acoustic p* with each side's impedance rho c (the exact solver's first guess), which
  /// suffices for the waves' speeds of a weak jump, without pow or log; PVRS, with the mean
  /// rho c of the two sides, fails across a large density jump
  inline double hllc_acoustic_estimate(const FluidState &L, const FluidState &R, double cL,
                                       double cR)
  {
    const double CL = L.rho * cL, CR = R.rho * cR;
    return std::max((CR * L.p + CL * R.p - CL * CR * (R.u - L.u)) / (CL + CR), 0.0);
  }

  /// the star state between HLLC's two waves for the estimate of p*: a shock moves at its
  /// Rankine-Hugoniot speed at that p*, a rarefaction's head at the sound speed; p* is the
  /// mean of the two sides' (Toro 2009 eq. 10.75). Without branches, so that a loop of it
  /// vectorises: the shock factor's square 1 + k (p*/p - 1) is at most 1 exactly where
  /// p* <= p (k <= 1), so sqrt(max(1 + k (p*/p - 1), 1)) is 1 for a rarefaction.
  inline void hllc_star_state(const FluidState &L, const FluidState &R, double gamma, double cL,
                              double cR, double estimate, double &p, double &u)
  {
    const double k = 0.5 * (gamma + 1.0) / gamma;
    const double SL = L.u - cL * std::sqrt(std::max(1.0 + k * (estimate / L.p - 1.0), 1.0));
    const double SR = R.u + cR * std::sqrt(std::max(1.0 + k * (estimate / R.p - 1.0), 1.0));
    const double mL = L.rho * (SL - L.u), mR = R.rho * (SR - R.u);    // mass fluxes, mL < 0 < mR
    const double ustar = (R.p - L.p + mL * L.u - mR * R.u) / (mL - mR);
    p = 0.5 * (L.p + R.p + mL * (ustar - L.u) + mR * (ustar - R.u));
    u = ustar;
  }

  /// riemann_hllc's answer p, u for a weak jump above the pressure floor, and whether the
  /// pair is one (else riemann_hllc takes it). Such a jump opens no vacuum, which needs
  /// (gamma - 1) du >= 2 (cL + cR), 8 times a weak du, as long as gamma < 5. Without branches.
  inline bool hllc_weak_star_state(const FluidState &L, const FluidState &R, double gamma,
                                   double &p, double &u)
  {
    const double cL = sound_speed(L, gamma), cR = sound_speed(R, gamma);
    hllc_star_state(L, R, gamma, cL, cR, hllc_acoustic_estimate(L, R, cL, cR), p, u);
    return hllc_weak_jump(L, R, cL, cR) & (p > RIEMANN_PRESSURE_FLOOR * std::max(L.p, R.p)) &
        (gamma < 5.0);
  }

}    // namespace detail

/// HLLC (Toro, Spruce & Speares 1994; Toro 2009, Sec. 10.6) without iteration. The waves'
/// speeds come from an estimate of p* (as Toro 2009, Sec. 10.5.2): for a weak jump
/// (detail::hllc_weak_jump) the acoustic solution, else, from the linearised (PVRS) estimate,
/// the two-rarefaction solution where that lies below both pressures and the two-shock
/// approximation above. p* and u* are the star state between the two waves
/// (detail::hllc_star_state): exact for an isolated contact, off the exact star state where a
/// rarefaction is averaged (tests/unit gives the measured errors). gamma = 1 is the isothermal
/// gas.
inline RiemannResult riemann_hllc(const FluidState &L, const FluidState &R, double gamma)
{
  const double floor = RIEMANN_PRESSURE_FLOOR * std::max(L.p, R.p);
  const double cL = detail::sound_speed(L, gamma), cR = detail::sound_speed(R, gamma);
  if (detail::opens_vacuum(L, R, gamma, cL, cR)) return detail::vacuum(L, R, gamma, cL, cR);
  const double du = R.u - L.u;
  const double pmin = std::min(L.p, R.p), pmax = std::max(L.p, R.p);
  double estimate = 0.5 * (L.p + R.p) - 0.125 * du * (L.rho + R.rho) * (cL + cR);    // PVRS
  if (detail::hllc_weak_jump(L, R, cL, cR)) {
    estimate = detail::hllc_acoustic_estimate(L, R, cL, cR);
  } else if (estimate < pmin) {    // two rarefactions: their exact solution
    if (gamma == 1.0) {
      estimate = std::exp((-du + cL * std::log(L.p) + cR * std::log(R.p)) / (cL + cR));
    } else {
      const double a = 0.5 * (gamma - 1.0) / gamma;
      estimate = std::pow((cL + cR - 0.5 * (gamma - 1.0) * du) /
                              (cL / std::pow(L.p, a) + cR / std::pow(R.p, a)),
                          1.0 / a);
    }
  } else if (pmax > 2.0 * pmin || estimate > pmax) {    // two shocks (Toro eq. 9.42)
    const double p0 = std::max(estimate, 0.0);
    auto g = [&](const FluidState &s) {
      return std::sqrt(2.0 / ((gamma + 1.0) * s.rho) / (p0 + (gamma - 1.0) / (gamma + 1.0) * s.p));
    };
    const double gL = g(L), gR = g(R);
    estimate = std::max((gL * L.p + gR * R.p - du) / (gL + gR), 0.0);
  }
  double pstar, ustar;
  detail::hllc_star_state(L, R, gamma, cL, cR, estimate, pstar, ustar);
  const bool floored = pstar <= floor;
  return {floored ? floor : pstar, ustar, 0, true, false, floored};
}

enum class RiemannSolverKind { Exact, HLLC };

/// the solver a pair style chose: one function per solver, this the one place that picks
inline RiemannResult solve_riemann(RiemannSolverKind kind, const FluidState &L,
                                   const FluidState &R, double gamma, double tolerance,
                                   int max_iterations)
{
  if (kind == RiemannSolverKind::HLLC) return riemann_hllc(L, R, gamma);
  return riemann_exact(L, R, gamma, tolerance, max_iterations);
}

}    // namespace SPHGodunov

#endif
