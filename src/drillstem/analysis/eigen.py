"""Eigen solvers: shift-invert Lanczos for the undamped problem, Arnoldi for the first-order form.

Start vectors are fixed, so that repeated runs (and runs on other workers) give the same modes.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

DENSE_LIMIT = 400  # DOFs: below this a dense solver is faster and exact
#: first-order size 2n up to which QZ is used; above it shift-invert Arnoldi on the few lowest
#: roots (converged to machine precision) is far faster (a 360 × 360 QZ costs ~0.4 s)
FIRST_ORDER_DENSE_LIMIT = 100
SHIFT = -1e-3  # (rad/s)²: a small negative shift keeps the factorisation definite
#: Im λ / |λ| below this (damping ratio above 0.999) is an overdamped root: left out
OSCILLATORY = float(np.sqrt(1 - 0.999**2))


def _start_vector(n: int) -> np.ndarray:
    return np.random.default_rng(12345).standard_normal(n)


def undamped_modes(K: sp.spmatrix, M: sp.spmatrix, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Lowest ``count`` solutions of K φ = ω² M φ: (ω² in (rad/s)², mass-normalised shapes)."""
    n = K.shape[0]
    count = min(count, n)
    if count <= 0:
        return np.zeros(0), np.zeros((n, 0))
    if n <= DENSE_LIMIT or count >= n - 1:
        vals, vecs = la.eigh(K.toarray(), M.toarray(), subset_by_index=[0, count - 1])
    else:
        vals, vecs = spla.eigsh(
            K.tocsc(), k=count, M=M.tocsc(), sigma=SHIFT, which="LM", v0=_start_vector(n)
        )
    order = np.argsort(vals)
    return vals[order], vecs[:, order]


def first_order_modes(
    K: sp.spmatrix, D: sp.spmatrix, M: sp.spmatrix, count: int
) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues λ = σ + iω of M ẍ + D ẋ + K x = 0 with Im λ > 0, lowest ``count`` by ω.

    Returns (λ in rad/s, displacement shapes). Overdamped roots (damping ratio above 0.999,
    no oscillation) are left out; more roots are sought until ``count`` oscillatory ones are found
    or the system has no more.
    """
    n = K.shape[0]
    if n == 0 or count <= 0:
        return np.zeros(0, complex), np.zeros((n, 0), complex)
    eye = sp.identity(n, format="csr")
    zero = sp.csr_matrix((n, n))
    A = sp.bmat([[zero, eye], [-K, -D]], format="csc")
    B = sp.bmat([[eye, zero], [zero, M]], format="csc")
    wanted = min(2 * count + 4, 2 * n)
    dense_limit = FIRST_ORDER_DENSE_LIMIT
    lu = spla.splu((A - SHIFT * B).tocsc()) if 2 * n > dense_limit else None
    while True:
        if 2 * n <= dense_limit or wanted >= 2 * n - 2:
            vals, vecs = la.eig(A.toarray(), B.toarray())
            dense = True
        else:
            op = spla.LinearOperator((2 * n, 2 * n), matvec=lambda x: lu.solve(B @ x), dtype=float)  # noqa: B023
            try:
                mu, vecs = spla.eigs(op, k=wanted, which="LM", v0=_start_vector(2 * n))
            except (spla.ArpackNoConvergence, spla.ArpackError):
                # clustered roots (heavy damping) or a stalled restart: QZ instead
                dense_limit = 2 * n
                continue
            vals = SHIFT + 1.0 / mu
            dense = False
        finite = np.isfinite(vals)
        vals, vecs = vals[finite], vecs[:, finite]
        # oscillatory roots only: overdamped (near-real) roots carry no frequency
        keep = vals.imag > OSCILLATORY * np.maximum(np.abs(vals), 1e-300)
        if dense or np.count_nonzero(keep) >= count or wanted >= 2 * n - 2:
            break
        wanted = min(2 * wanted, 2 * n)
    vals, vecs = vals[keep], vecs[:n, keep]
    order = np.argsort(vals.imag)
    return vals[order][:count], vecs[:, order][:, :count]
