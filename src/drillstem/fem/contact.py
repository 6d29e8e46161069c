"""Unilateral node-to-wall contact of the lateral DOFs, vectorised over nodes
(docs/theory/wellbore.md, The BHA on the wall).

A contact node ``i`` has a radial clearance ``c_i`` = R_hole − r_out (m) and a stiffness ``k_i``
(N/m). With the lateral displacement ``u_i = (v_i, w_i)`` from the hole axis, r = |u_i| and the
penetration δ = r − c_i, the wall pushes back with F = −k_i ⟨δ⟩₊ u_i / r (the penalty form of
the unilateral law; no tensile force). Its energy is ½ k_i ⟨δ⟩₊² and its tangent

    ∂F/∂u = −k_i [ n nᵀ + (δ / r) (I − n nᵀ) ],   n = u_i / r,

so a node lying on the wall is stiff along the normal and carries the tangential "trough"
stiffness F_n / r ≈ F_n / (R_h − r_out) across it: the string lying in a round hole.

Two-plane DOFs are ``(v, φv, w, φw)`` per node (index ``4 i + {0, 1, 2, 3}``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


@dataclass(frozen=True)
class WallContact:
    """The contact nodes of a mesh: node indices, clearances (m) and stiffnesses (N/m)."""

    nodes: np.ndarray
    clearance: np.ndarray
    stiffness: np.ndarray

    def displacement(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(v, w) at the contact nodes from the two-plane vector ``u``, m."""
        return u[4 * self.nodes], u[4 * self.nodes + 2]

    def penetration(self, u: np.ndarray) -> np.ndarray:
        """δ = |u_i| − c_i per contact node, m (negative: a gap)."""
        v, w = self.displacement(u)
        return np.hypot(v, w) - self.clearance

    def energy(self, u: np.ndarray) -> float:
        """Σ ½ k ⟨δ⟩₊², J."""
        delta = np.maximum(self.penetration(u), 0.0)
        return float(0.5 * np.sum(self.stiffness * delta**2))

    def normal_force(self, u: np.ndarray) -> np.ndarray:
        """F_n = k ⟨δ⟩₊ per contact node (the force of the string on the wall), N."""
        return self.stiffness * np.maximum(self.penetration(u), 0.0)

    def force(self, u: np.ndarray) -> np.ndarray:
        """The wall's force on the string as a two-plane vector (N on the v, w DOFs)."""
        v, w = self.displacement(u)
        r = np.hypot(v, w)
        fn = self.normal_force(u)
        scale = np.where(fn > 0, fn / np.where(r > 0, r, 1.0), 0.0)
        out = np.zeros_like(u)
        out[4 * self.nodes] = -scale * v
        out[4 * self.nodes + 2] = -scale * w
        return out

    def tangent_blocks(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Stiffness k_vv, k_ww, k_vw (N/m) per contact node: −∂F/∂u (0 where not touching)."""
        v, w = self.displacement(u)
        r = np.hypot(v, w)
        delta = r - self.clearance
        on = delta > 0
        safe = np.where(r > 0, r, 1.0)
        nv, nw = v / safe, w / safe
        k = np.where(on, self.stiffness, 0.0)
        trough = np.where(on, delta / safe, 0.0)
        kvv = k * (nv * nv + trough * (1 - nv * nv))
        kww = k * (nw * nw + trough * (1 - nw * nw))
        kvw = k * (nv * nw) * (1 - trough)
        return kvv, kww, kvw


def support_stiffness(
    n_nodes: int,
    nodes: np.ndarray,
    direction: np.ndarray,
    normal_stiffness: np.ndarray,
    tangential_stiffness: np.ndarray,
) -> sp.csr_matrix:
    """Two-plane stiffness (N/m) of supports at ``nodes``: ``normal_stiffness`` along the unit
    ``direction`` (n, 2) in the (v, w) plane and ``tangential_stiffness`` across it."""
    nv, nw = direction[:, 0], direction[:, 1]
    kn, kt = normal_stiffness, tangential_stiffness
    kvv = kn * nv * nv + kt * nw * nw
    kww = kn * nw * nw + kt * nv * nv
    kvw = (kn - kt) * nv * nw
    iv, iw = 4 * nodes, 4 * nodes + 2
    rows = np.concatenate([iv, iw, iv, iw])
    cols = np.concatenate([iv, iw, iw, iv])
    data = np.concatenate([kvv, kww, kvw, kvw])
    size = 4 * n_nodes
    return sp.coo_matrix((data, (rows, cols)), shape=(size, size)).tocsr()
