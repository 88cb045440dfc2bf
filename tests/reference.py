# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""An independent numpy implementation of the SPH-GODUNOV viscous operator, written from
docs/theory.md sections 2-3 (O(N^2), 2D, periodic unit box with minimum images), to check
the C++ pair loops on disordered particle sets to round-off."""

import numpy as np
from scipy.special import erf


def gaussian(r2, h, dim=2):
    """Gaussian cut at 3h with value and slope brought to zero there, renormalised:
    W = A h^-d (exp(-q^2) - exp(-9) (10 - q^2)) for q = r/h < 3, and F = (1/r) dW/dr
      = -(2/h^2) A h^-d (exp(-q^2) - exp(-9))."""
    ball = {1: 6.0, 2: 9.0 * np.pi, 3: 36.0 * np.pi}[dim]          # volume of q < 3
    shift = ball * (10.0 - 9.0 * dim / (dim + 2.0))                 # integral of 10 - q^2 over it
    inside = {1: erf(3.0), 2: 1.0 - np.exp(-9.0),
              3: erf(3.0) - 6.0 / np.sqrt(np.pi) * np.exp(-9.0)}[dim]
    amplitude = 1.0 / (np.pi ** (dim / 2) * inside - np.exp(-9.0) * shift) / h ** dim
    q2 = r2 / (h * h)
    support = q2 < 9.0
    w = np.where(support, amplitude * (np.exp(-q2) - np.exp(-9.0) * (10.0 - q2)), 0.0)
    return w, np.where(support, -2.0 / (h * h) * amplitude * (np.exp(-q2) - np.exp(-9.0)), 0.0)


def separations(x):
    """x_i - x_j with minimum images in the periodic unit box, shape (N, N, 3)."""
    d = x[:, None, :] - x[None, :, :]
    d[..., :2] -= np.round(d[..., :2])
    return d


def dynamic_viscosity(r2, m, rho, h, nu, *, smoothed=False, harmonic=False, mutual=np.sqrt(2.0)):
    """The eta each pair uses for i and for j, shape (N, N) each: rho nu, eq. (34), or the
    pairwise harmonic mean 2 eta_i eta_j / (eta_i + eta_j) of rho nu for both."""
    if smoothed:
        hij = 0.5 * (h[:, None] + h[None, :])
        r2s = r2.copy()
        np.fill_diagonal(r2s, 0.0)
        w, _ = gaussian(r2s, mutual * hij)
        eta = np.sum(m[None, :] * nu[None, :] * w, axis=1)
    else:
        eta = rho * nu
    eta_i, eta_j = eta[:, None] + 0 * eta[None, :], eta[None, :] + 0 * eta[:, None]
    if harmonic:
        total = eta_i + eta_j
        mean = np.where(total > 0, 2 * eta_i * eta_j / np.where(total > 0, total, 1.0), 0.0)
        eta_i, eta_j = mean, mean
    return eta_i, eta_j


def single_sum_operator(x, v, m, rho, h, nu, *, smoothed=False, harmonic=False,
                        mutual=np.sqrt(2.0)):
    """Acceleration and de/dt of the single sum (docs/theory.md section 3):
    a_i = sum_j m_j (eta_i + eta_j)/(rho_i rho_j) (F_ij(h_i) + F_ij(h_j))/2 (v_i - v_j)."""
    d = separations(x)
    r2 = np.sum(d * d, axis=-1)
    np.fill_diagonal(r2, np.inf)
    eta_i, eta_j = dynamic_viscosity(r2, m, rho, h, nu, smoothed=smoothed, harmonic=harmonic,
                                     mutual=mutual)
    _, Fi = gaussian(r2, mutual * h[:, None])
    _, Fj = gaussian(r2, mutual * h[None, :])
    coefficient = m[None, :] * (eta_i + eta_j) / (rho[:, None] * rho[None, :]) * 0.5 * (Fi + Fj)
    term = coefficient[..., None] * (v[:, None, :] - v[None, :, :])
    vstar = 0.5 * (v[:, None, :] + v[None, :, :])
    return term.sum(axis=1), np.sum(vstar * term, axis=(1, 2))


def viscous_operator(x, v, m, rho, h, nu, *, symmetric=True, volume="linear",
                     smoothed=False, harmonic=False, zigzag=0.0, mutual=np.sqrt(2.0),
                     trace=2.0 / 3.0, corrected=False):
    """Acceleration (eqs. 15-18) and total-energy rate de/dt (docs/theory.md section 3); with
    zigzag c the pair term is (1 - c) (double sum) + c (single sum); corrected: G times the
    inverse of M^cb = -sum_j V_j d^c F d^b."""
    d = separations(x)
    r2 = np.sum(d * d, axis=-1)
    np.fill_diagonal(r2, np.inf)          # no self pair
    _, F = gaussian(r2, h[:, None])       # grad_i W(x_i - x_j, h_i) = F_ij d_ij
    dv = v[None, :, :] - (v[:, None, :] if symmetric else 0.0)   # v_j - v_i
    G = np.einsum("ij,ija,ijb->iab", (m / rho)[None, :] * F, dv, d)
    if corrected:    # the 2D block (z is 0 in these clouds)
        moment = -np.einsum("ij,ijc,ijb->icb", (m / rho)[None, :] * F, d[..., :2], d[..., :2])
        G[:, :2, :2] = np.einsum("iac,icb->iab", G[:, :2, :2], np.linalg.inv(moment))
    sigma = G + np.transpose(G, (0, 2, 1))
    div = np.trace(G, axis1=1, axis2=2)
    for a in range(2):
        sigma[:, a, a] -= trace * div

    eta_i, eta_j = dynamic_viscosity(r2, m, rho, h, nu, smoothed=smoothed, harmonic=harmonic,
                                     mutual=mutual)
    _, Fi = gaussian(r2, mutual * h[:, None])
    _, Fj = gaussian(r2, mutual * h[None, :])
    Vi, Vj = 1.0 / rho[:, None], 1.0 / rho[None, :]
    if volume == "point":
        V2i, V2j = Vi ** 2 + 0 * Vj, Vj ** 2 + 0 * Vi
    else:
        delta = np.sqrt(np.where(np.isinf(r2), 1.0, r2))
        C, D = (Vi - Vj) / delta, 0.5 * (Vi + Vj)
        V2i, V2j = D ** 2 + C ** 2 * h[:, None] ** 2 / 4, D ** 2 + C ** 2 * h[None, :] ** 2 / 4
    sig_d_i = np.einsum("iab,ijb->ija", sigma, d)
    sig_d_j = np.einsum("jab,ijb->ija", sigma, d)
    term = ((m[None, :] * eta_i * V2i * Fi)[..., None] * sig_d_i
            + (m[None, :] * eta_j * V2j * Fj)[..., None] * sig_d_j)
    single = (m[None, :] * (eta_i + eta_j) / (rho[:, None] * rho[None, :]) * 0.5 * (Fi + Fj))
    term = (1.0 - zigzag) * term + zigzag * single[..., None] * (v[:, None, :] - v[None, :, :])
    accel = term.sum(axis=1)
    vstar = 0.5 * (v[:, None, :] + v[None, :, :])
    dedt = np.sum(vstar * term, axis=(1, 2))
    return accel, dedt


def density(x, m, h):
    """rho_i = sum_j m_j W(x_i - x_j, h_i), self included."""
    d = separations(x)
    w, _ = gaussian(np.sum(d * d, axis=-1), h[:, None])
    return np.sum(m[None, :] * w, axis=1)
