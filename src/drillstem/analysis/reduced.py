"""The rotating lateral problem in a basis of its non-rotating modes (Campbell diagrams).

Only the gyroscopic term depends on the spin: M ẍ + (C + Ω G) ẋ + K x = 0 (K with Greenhill's
torque term and, about the wall-contact state, the wall's supports: both symmetric and
independent of the spin). In the basis Φ of
the lowest ``m`` undamped two-plane modes (Φᵀ M Φ = I, Φᵀ K Φ = diag ω²) the problem is
``q̈ + (c + Ω g) q̇ + diag(ω²) q = 0`` with c = Φᵀ C Φ, g = Φᵀ G Φ: a dense first-order problem of
size 2m, solved in a millisecond or two at each speed, with no assembly. The basis is checked
against the full (sparse shift-invert) solve at the highest speed asked for and enlarged until
the lowest roots agree to ``CHECK_RTOL``; the truncation error is then far below it at every
lower speed too (it grows with Ω, and the damping part does not depend on it).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la

from .eigen import OSCILLATORY, first_order_modes, undamped_modes

#: relative agreement of the lowest roots with the full solve that the basis must reach (ten
#: times inside the 1e-6 the diagram promises)
CHECK_RTOL = 1e-7
MIN_BASIS = 40


class ReducedLateral:
    """Lateral roots of one system at any spin, in a checked basis of non-rotating modes."""

    def __init__(self, system, count: int, top_spin: float):
        force = system.axial_force()
        K, M, C = system.lateral_block(force, 0.0)  # with Greenhill's torque term, if any
        self.cons = system.lateral_constraints(planes=2)
        support = system.support  # about the wall-contact state: its supports and constraints
        if support is not None:
            K, self.cons = K + support.stiffness, support.constraints
        self.K, self.M, self.C = (self.cons.reduce(a) for a in (K, M, C))
        self.G = self.cons.reduce(system.fe.lateral_gyroscopic())
        self.weights = system.translational_mass_weights()
        n = self.K.shape[0]
        size = min(n, max(MIN_BASIS, 2 * count + 16))
        while True:
            self._basis(size)
            if size >= n or self._agrees(top_spin, count):
                break
            size = min(n, 2 * size)
        self.size = size

    def _basis(self, size: int) -> None:
        w2, phi = undamped_modes(self.K, self.M, size)
        self.phi = phi
        self.w2 = w2
        self.c = phi.T @ (self.C @ phi)
        self.g = phi.T @ (self.G @ phi)

    def _agrees(self, spin: float, count: int) -> bool:
        lam, _ = self.solve(spin, count)
        exact, _ = first_order_modes(self.K, self.C + spin * self.G, self.M, count)
        if len(lam) != len(exact):
            return False
        return bool(np.all(np.abs(lam - exact) <= CHECK_RTOL * np.abs(exact)))

    def solve(self, spin: float, count: int) -> tuple[np.ndarray, np.ndarray]:
        """Lowest ``count`` oscillatory roots λ (rad/s) at spin ``spin`` (rad/s) and their shapes
        on the reduced DOFs (as :func:`~.eigen.first_order_modes`)."""
        m = self.phi.shape[1]
        A = np.zeros((2 * m, 2 * m))
        A[:m, m:] = np.eye(m)
        A[m:, :m] = -np.diag(self.w2)
        A[m:, m:] = -(self.c + spin * self.g)
        vals, vecs = la.eig(A, check_finite=False, overwrite_a=True)
        keep = vals.imag > OSCILLATORY * np.maximum(np.abs(vals), 1e-300)
        vals, vecs = vals[keep], vecs[:m, keep]
        order = np.argsort(vals.imag)[:count]
        return vals[order], self.phi @ vecs[:, order]
