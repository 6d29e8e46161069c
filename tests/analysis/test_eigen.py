"""The first-order shift-invert operator on the n × n factorisation, against the 2n × 2n pencil
it replaces (exact algebra: to rounding, 1e-10 of the result's size)."""

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from drillstem.analysis.eigen import SHIFT, _shift_invert


def test_shift_invert_equals_the_pencil_solve():
    rng = np.random.default_rng(11)
    n = 60
    k = sp.diags(
        [rng.uniform(1, 2, n - 1), rng.uniform(5, 9, n), rng.uniform(1, 2, n - 1)], [-1, 0, 1]
    )
    m = sp.diags(rng.uniform(0.5, 1.5, n))
    skew = sp.diags([rng.normal(size=n - 1)], [1])
    d = 0.05 * k + (skew - skew.T)  # damping plus a gyroscopic (skew) part
    eye, zero = sp.identity(n), sp.csr_matrix((n, n))
    a = sp.bmat([[zero, eye], [-k, -d]], format="csc")
    b = sp.bmat([[eye, zero], [zero, m]], format="csc")
    x = rng.normal(size=2 * n)
    expected = spla.spsolve(a - SHIFT * b, b @ x)
    got = _shift_invert(k, d, m) @ x
    assert np.max(np.abs(got - expected)) <= 1e-10 * np.max(np.abs(expected))
