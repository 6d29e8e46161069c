"""Element matrices, vectorised over elements (docs/theory/model.md, Element matrices).

Bending matrices are for one plane with element DOFs ``(w1, φ1, w2, φ2)`` and come from
Gauss–Legendre quadrature of the interdependent-interpolation (IIE) shape functions; ``Φ = 0``
gives the Hermite cubics of Euler–Bernoulli. Every function returns arrays of shape
``(n_elements, k, k)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

GAUSS_POINTS = 4  # exact for every product here (degree ≤ 7)
_xi, _wt = np.polynomial.legendre.leggauss(GAUSS_POINTS)
XI = 0.5 * (_xi + 1.0)  # points on [0, 1]
WEIGHTS = 0.5 * _wt


def shear_parameter(EI: np.ndarray, kGA: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Φ = 12 EI / (k_s G A l²) of the Timoshenko element (dimensionless)."""
    return 12.0 * EI / (kGA * length**2)


@dataclass(frozen=True)
class ShapeFunctions:
    """Shape functions and their s-derivatives at the quadrature points, ``(ne, ng, 4)``."""

    Nw: np.ndarray
    dNw: np.ndarray
    Nphi: np.ndarray
    dNphi: np.ndarray


def shape_functions(length: np.ndarray, phi: np.ndarray, xi: np.ndarray = XI) -> ShapeFunctions:
    """IIE shape functions (docs/theory/model.md, Element matrices) at points ``xi`` of each
    element; derivatives in 1/m."""
    l = length[:, None]
    p = phi[:, None]
    x = xi[None, :]
    d = 1.0 + p
    Nw = (
        np.stack(
            [
                2 * x**3 - 3 * x**2 - p * x + 1 + p,
                l * (x**3 - (2 + p / 2) * x**2 + (1 + p / 2) * x),
                -(2 * x**3 - 3 * x**2 - p * x),
                l * (x**3 - (1 - p / 2) * x**2 - (p / 2) * x),
            ],
            axis=-1,
        )
        / d[..., None]
    )
    dNw = (
        np.stack(
            [
                (6 * x**2 - 6 * x - p) / l,
                3 * x**2 - (4 + p) * x + (1 + p / 2),
                -(6 * x**2 - 6 * x - p) / l,
                3 * x**2 - (2 - p) * x - p / 2,
            ],
            axis=-1,
        )
        / d[..., None]
    )
    Nphi = (
        np.stack(
            [
                6 * (x**2 - x) / l,
                3 * x**2 - (4 + p) * x + 1 + p,
                -6 * (x**2 - x) / l,
                3 * x**2 - (2 - p) * x,
            ],
            axis=-1,
        )
        / d[..., None]
    )
    dNphi = (
        np.stack(
            [
                6 * (2 * x - 1) / l**2 * np.ones_like(p),
                (6 * x - (4 + p)) / l,
                -6 * (2 * x - 1) / l**2 * np.ones_like(p),
                (6 * x - (2 - p)) / l,
            ],
            axis=-1,
        )
        / d[..., None]
    )
    return ShapeFunctions(Nw, dNw, Nphi, dNphi)


def _integrate(length: np.ndarray, a: np.ndarray, b: np.ndarray, weight=None) -> np.ndarray:
    """∫ aᵀ b ds over each element: ``a``, ``b`` of shape (ne, ng, 4); ``weight`` (ne, ng)."""
    w = WEIGHTS[None, :] * length[:, None]
    if weight is not None:
        w = w * weight
    return np.einsum("eg,egi,egj->eij", w, a, b)


@dataclass(frozen=True)
class BendingMatrices:
    """Per-element bending matrices of one plane, ``(ne, 4, 4)``.

    ``geometric_top``/``geometric_bottom`` give K_G for an axial force that is 1 N at the upper
    (lower) node and 0 at the other, so that K_G = N_top·Kt + N_bottom·Kb for a linear N(s).
    ``translational_mass`` is ∫ NwᵀNw ds (the pattern of the lateral added mass, m),
    ``polar_mass`` ∫ ρJ NφᵀNφ ds (the gyroscopic matrix per unit spin, kg·m²),
    ``coriolis`` ∫ NwᵀNw' ds (the pattern of the flow Coriolis term).
    """

    stiffness: np.ndarray
    mass: np.ndarray
    polar_mass: np.ndarray
    geometric_top: np.ndarray
    geometric_bottom: np.ndarray
    translational_mass: np.ndarray
    coriolis: np.ndarray


def bending_matrices(
    length: np.ndarray,
    EI: np.ndarray,
    rhoA: np.ndarray,
    rhoI: np.ndarray,
    rhoJ: np.ndarray,
    kGA: np.ndarray | None,
) -> BendingMatrices:
    """Bending matrices of Euler–Bernoulli (``kGA=None``) or Timoshenko IIE elements."""
    phi = np.zeros_like(length) if kGA is None else shear_parameter(EI, kGA, length)
    sf = shape_functions(length, phi)
    K = _integrate(length, sf.dNphi, sf.dNphi) * EI[:, None, None]
    if kGA is not None:
        gamma = sf.dNw - sf.Nphi
        K = K + _integrate(length, gamma, gamma) * kGA[:, None, None]
    NN = _integrate(length, sf.Nw, sf.Nw)
    PP = _integrate(length, sf.Nphi, sf.Nphi)
    M = NN * rhoA[:, None, None] + PP * rhoI[:, None, None]
    Gp = PP * rhoJ[:, None, None]
    xi = np.broadcast_to(XI[None, :], (len(length), len(XI)))
    Kt = _integrate(length, sf.dNw, sf.dNw, weight=1.0 - xi)
    Kb = _integrate(length, sf.dNw, sf.dNw, weight=xi)
    C = _integrate(length, sf.Nw, sf.dNw)
    return BendingMatrices(K, M, Gp, Kt, Kb, NN, C)


def bar_matrices(stiffness_over_length: np.ndarray, inertia_times_length: np.ndarray):
    """Two-node bar (axial or torsion): K = k [[1,−1],[−1,1]], M = m/6 [[2,1],[1,2]]."""
    unit_k = np.array([[1.0, -1.0], [-1.0, 1.0]])
    unit_m = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6.0
    K = stiffness_over_length[:, None, None] * unit_k
    M = inertia_times_length[:, None, None] * unit_m
    return K, M


def series_stiffness(body: np.ndarray, spring: np.ndarray) -> np.ndarray:
    """Stiffness of a body in series with a spring, ``(1/k_spring + 1/k_body)⁻¹`` (inf: none)."""
    out = body.copy()
    has = np.isfinite(spring)
    out[has] = 1.0 / (1.0 / spring[has] + 1.0 / body[has])
    return out
