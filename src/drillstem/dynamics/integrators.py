"""Time integration of the sparse second-order system M ẍ + D ẋ + K x = f(t, x, ẋ) (MODEL.md §10).

Generic integrators that know nothing about drill strings: M, D and K are scipy.sparse matrices of
one consistent unit system (SI throughout the package: kg, N·s/m, N/m and their rotational
counterparts), the force callable returns the dense load vector (N, N·m) and times are in seconds.
D may be non-symmetric (damping + gyroscopic + Coriolis); M and K are taken as symmetric.

Methods
-------
``"central-difference"``
    The implicit-velocity form: the velocity ``ẋ_n = (x_{n+1} − x_{n−1})/(2Δt)`` appears in the D
    term, so each step solves ``(M/Δt² + D/(2Δt)) x_{n+1} = f_n − (K − 2M/Δt²) x_n
    − (M/Δt² − D/(2Δt)) x_{n−1}`` with one sparse LU made at set-up. Stable for
    ``Δt ≤ 2/ω_max`` whatever the damping; skew (gyroscopic, Coriolis) terms are neutral. A larger
    Δt is refused with :class:`StabilityLimitError`. For Timoshenko elements ω_max is bounded below
    by the shear frequency ``√(k_s G A/(ρ I))`` whatever the mesh, so the limit is small.
``"newmark"``
    Average acceleration (β = 1/4, γ = 1/2): unconditionally stable, no numerical damping, period
    elongation ≈ (ωΔt)²/12; one LU of ``K + γ/(βΔt) D + 1/(βΔt²) M``.
``"runge-kutta"``
    :func:`scipy.integrate.solve_ivp` on the first-order form ``y = [x, v]``,
    ``ẏ = [v, M⁻¹(f − D v − K x)]`` (M⁻¹ by one sparse LU), explicit (RK45, DOP853) or implicit
    (Radau, BDF, LSODA, given the Jacobian) methods.

Loads and their lag
-------------------
``force(t, x, v)`` gets the full state. In central difference and Newmark a load that uses the
state is explicit, i.e. lagged by one step: central difference evaluates ``f_n`` at ``t_n`` with
``x_n`` and the backward-difference velocity ``(x_n − x_{n−1})/Δt``; Newmark evaluates
``f_{n+1}`` at ``t_{n+1}`` with ``x_n, v_n`` (the state at the start of the step). That is the
one-step lag MODEL.md accepts for the bit rotation angle. Runge–Kutta evaluates it at the true
state (its Jacobian is not passed to the implicit methods). The x and v handed to ``force`` are
the integrator's work arrays: read them, copy them if they are to be kept, never modify them.

A steep scalar law at one DOF (the bit torque on the bit twist) is ``nonlinear_force(t, x_j, v_j)
-> (value, d value/d v_j)`` (an optional third entry ``d value/d x_j`` is used when given). Central
difference and Newmark solve it implicitly: with ``z = A⁻¹ e_j`` solved once at set-up, a step is
``x_{n+1} = x* + Δ z`` where ``x*`` is the step without the law and the scalar Δ solves
``Δ = F(t, x_j(Δ), v_j(Δ))`` by a safeguarded Newton iteration (in central difference at ``t_n``
with the central velocity, in Newmark at ``t_{n+1}`` with ``x_{n+1}, v_{n+1}``). An explicit lag
would need a time step below ``m_j/|dF/dv|``. In Runge–Kutta the law is part of the right-hand side.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import BDF, DOP853, LSODA, RK45, Radau

from .stepping import KnownLoads, two_step_run

__all__ = [
    "KnownLoads",
    "METHODS",
    "RK_METHODS",
    "Solution",
    "StabilityLimitError",
    "central_difference_limit",
    "integrate",
    "max_frequency",
]

METHODS = ("central-difference", "newmark", "runge-kutta")
RK_METHODS = ("RK45", "DOP853", "Radau", "BDF", "LSODA")
_IMPLICIT_RK = ("Radau", "BDF", "LSODA")
_SOLVERS = {"RK45": RK45, "DOP853": DOP853, "Radau": Radau, "BDF": BDF, "LSODA": LSODA}

DENSE_LIMIT = 200  # DOFs: up to this size max_frequency uses a dense generalized eigensolver
AUTO_FRACTION = 0.9  # dt="auto" is this fraction of the central-difference limit
DENSE_JACOBIAN_LIMIT = 1500  # DOFs: a consistent (non-diagonal) M gives an exact dense Jacobian
SMALL_DENSE = 32  # DOFs: mat-vecs of smaller systems use dense arrays (less call overhead)
NEWTON_RTOL = 1e-12  # relative residual of the scalar Newton iteration
NEWTON_STEP_RTOL = 1e-10  # a Newton step below this (relative) ends the iteration
NEWTON_MAX_ITER = 100
PROGRESS_CALLS = 100  # progress() is called about this many times

# Newmark average acceleration
_BETA = 0.25
_GAMMA = 0.5

ForceFn = Callable[[float, np.ndarray, np.ndarray], np.ndarray]
LawFn = Callable[[float, float, float], Sequence[float]]


class StabilityLimitError(ValueError):
    """A time step above the central-difference stability limit 2/ω_max was asked for."""


@dataclass
class Solution:
    """Sampled time history of an integration.

    ``x``, ``v``, ``a`` have one row per sample and one column per output DOF, in the units of the
    system (m, m/s, m/s² for translations; rad, rad/s, rad/s² for rotations).
    """

    t: np.ndarray  # sample times, s
    x: np.ndarray  # (n_samples, n_out) displacements at the requested output DOFs
    v: np.ndarray  # (n_samples, n_out) velocities there
    a: np.ndarray  # (n_samples, n_out) accelerations there
    dt: float  # time step (central difference, Newmark) or sample spacing / output_every (RK), s
    steps: int  # time steps taken (RK: the adaptive solver's accepted steps)
    method: str  # "central-difference", "newmark" or "runge-kutta:<rk_method>"
    final: tuple[np.ndarray, np.ndarray] | None = None  # full (x, v) at the end, all DOFs


# --------------------------------------------------------------------------------------------
# stability limit


def _csc(A: Any, n: int | None = None) -> sp.csc_matrix:
    """A square matrix as CSC (None → zeros of size n)."""
    if A is None:
        if n is None:
            raise ValueError("matrix missing")
        return sp.csc_matrix((n, n))
    A = sp.csc_matrix(A, dtype=float)
    if A.shape[0] != A.shape[1]:
        raise ValueError(f"matrix must be square, got shape {A.shape}")
    return A


def max_frequency(K: Any, M: Any) -> float:
    """Largest natural frequency ω_max (rad/s) of K φ = ω² M φ.

    Dense (scipy.linalg.eigh) for n ≤ 200 DOFs, otherwise a Lanczos run for the largest eigenvalue
    (scipy eigsh, which='LA', with M), falling back to Arnoldi on the operator M⁻¹K (one sparse LU
    of M) if Lanczos does not converge. K is symmetrised, M must be positive definite. Returns 0
    when no eigenvalue is positive.
    """
    K = _csc(K)
    M = _csc(M)
    n = K.shape[0]
    if M.shape != K.shape:
        raise ValueError(f"K {K.shape} and M {M.shape} differ in size")
    if n == 0:
        return 0.0
    Ks = ((K + K.T) * 0.5).tocsc()
    if n <= DENSE_LIMIT:
        Md = M.toarray()
        lam = la.eigh(
            Ks.toarray(), 0.5 * (Md + Md.T), eigvals_only=True, subset_by_index=[n - 1, n - 1]
        )
        lam_max = float(lam[-1])
    else:
        v0 = np.random.default_rng(20240601).standard_normal(n)
        try:
            lam = spla.eigsh(Ks, k=1, M=M, which="LA", v0=v0, ncv=min(n, 40), maxiter=20 * n)[0]
            lam_max = float(lam[0])
        except spla.ArpackNoConvergence:
            lu = spla.splu(M)
            op = spla.LinearOperator((n, n), matvec=lambda u: lu.solve(Ks @ u), dtype=float)
            lam = spla.eigs(op, k=1, which="LR", v0=v0, ncv=min(n, 80), maxiter=50 * n)[0]
            lam_max = float(lam[0].real)
    return math.sqrt(lam_max) if lam_max > 0 else 0.0


def central_difference_limit(K: Any, M: Any) -> float:
    """Central-difference stability limit Δt_cr = 2/ω_max (s); inf when ω_max = 0."""
    w = max_frequency(K, M)
    return 2.0 / w if w > 0 else math.inf


def _fmt(value: float, digits: int = 4) -> str:
    return f"{value:.{digits}g}"


def _fmt_floor(value: float, digits: int = 4) -> str:
    """``value`` rounded down to ``digits`` significant digits (a safe 'use dt ≤ …')."""
    if not math.isfinite(value) or value <= 0:
        return _fmt(value, digits)
    e = math.floor(math.log10(value)) - digits + 1
    return _fmt(math.floor(value / 10.0**e) * 10.0**e, digits)


def _stability_message(dt: float, limit: float, w_max: float) -> str:
    return (
        f"Δt = {_fmt(dt)} s is above the central-difference stability limit {_fmt(limit)} s "
        f"(2/ω_max, ω_max = {_fmt(w_max)} rad/s); use dt ≤ {_fmt_floor(limit)} s or dt: auto"
    )


# --------------------------------------------------------------------------------------------
# helpers


class _Progress:
    """Calls ``callback(fraction)`` at most about PROGRESS_CALLS + 1 times."""

    def __init__(self, callback: Callable[[float], Any] | None, total: float) -> None:
        self.callback = callback
        self.total = total
        self.next = 0.0

    def __call__(self, done: float) -> None:
        if self.callback is None or done < self.next:
            return
        frac = min(1.0, done / self.total) if self.total > 0 else 1.0
        self.callback(frac)
        self.next = done + self.total / PROGRESS_CALLS

    def finish(self) -> None:
        if self.callback is not None:
            self.callback(1.0)


def _force_fn(force: Any, n: int) -> tuple[ForceFn | None, np.ndarray | None]:
    """(callable, None) for a callable load, (None, constant vector) otherwise."""
    if force is None:
        return None, np.zeros(n)
    if callable(force):
        return force, None
    f = np.asarray(force, dtype=float).reshape(-1)
    if f.shape != (n,):
        raise ValueError(f"force vector has {f.size} entries, the system {n} DOFs")
    return None, f


def _eval_force(fn: ForceFn | None, const: np.ndarray | None, t: float, x, v, n: int) -> np.ndarray:
    if fn is None:
        return const  # type: ignore[return-value]
    f = np.asarray(fn(t, x, v), dtype=float)
    if f.shape != (n,):
        f = f.reshape(-1)
        if f.shape != (n,):
            raise ValueError(f"force(t, x, v) returned {f.size} entries, the system has {n} DOFs")
    return f


def _law(fn: LawFn, t: float, x: float, v: float) -> tuple[float, float, float]:
    """Evaluate the scalar law: (value, d/dv, d/dx)."""
    out = fn(t, x, v)
    value = float(out[0])
    sv = float(out[1])
    sx = float(out[2]) if len(out) > 2 else 0.0
    return value, sv, sx


def _newton(fn: LawFn, t: float, xa: float, cx: float, va: float, cv: float, guess: float) -> float:
    """Root Δ of r(Δ) = Δ − F(t, xa + cx Δ, va + cv Δ): two plain Newton steps from ``guess``,
    and the safeguarded iteration of :func:`_newton_safeguarded` when they do not converge."""
    d = guess
    for _ in range(2):
        out = fn(t, xa + cx * d, va + cv * d)
        val = out[0]
        slope = 1.0 - out[1] * cv - (out[2] * cx if len(out) > 2 else 0.0)
        if not slope > 0:  # also NaN
            break
        dn = d - (d - val) / slope
        if abs(dn - d) <= NEWTON_STEP_RTOL * (abs(dn) + abs(val)):
            return dn  # a Newton step this small leaves an error of its square
        d = dn
    return _newton_safeguarded(fn, t, xa, cx, va, cv, guess)


def _newton_safeguarded(
    fn: LawFn, t: float, xa: float, cx: float, va: float, cv: float, guess: float
) -> float:
    """Root Δ of r(Δ) = Δ − F(t, xa + cx Δ, va + cv Δ), safeguarded Newton with bisection.

    For bounded or dissipative laws r is increasing, so r > 0 means the root is below Δ. The
    iteration keeps a bracket [lo, hi]. A Newton step that leaves it, has a non-positive slope or
    does not halve the step before last (Newton cycling on a tanh-like law) is replaced by
    bisection once the root is bracketed, and by the fixed-point step Δ ← F(Δ) before that.
    """
    inf = math.inf
    lo, hi = -inf, inf
    d = guess
    step_old = inf
    r = math.nan
    for _ in range(NEWTON_MAX_ITER):
        out = fn(t, xa + cx * d, va + cv * d)  # (value, d/dv[, d/dx]), inlined for speed
        val = out[0]
        r = d - val
        if not math.isfinite(r):
            raise FloatingPointError(
                f"solution diverged at t = {t:.6g} s: non-linear force returned {val!r}"
            )
        if r == 0.0 or abs(r) <= NEWTON_RTOL * (abs(d) + abs(val)):
            return d
        if r > 0:
            if d < hi:
                hi = d
        elif d > lo:
            lo = d
        bracketed = lo > -inf and hi < inf
        if bracketed and hi - lo <= 4e-16 * (abs(lo) + abs(hi)):
            return 0.5 * (lo + hi)
        slope = 1.0 - out[1] * cv - (out[2] * cx if len(out) > 2 else 0.0)
        dn = d - r / slope if slope > 0 else math.nan
        if not (lo < dn < hi) or (bracketed and abs(dn - d) > 0.5 * abs(step_old)):
            dn = 0.5 * (lo + hi) if bracketed else val
        elif abs(dn - d) <= NEWTON_STEP_RTOL * (abs(dn) + abs(val)):
            return dn  # a Newton step this small leaves an error of its square
        step_old = dn - d
        d = dn
    raise RuntimeError(
        f"Newton iteration of the non-linear force did not converge at t = {t:.6g} s "
        f"(residual {r:.3g})"
    )


def _diverged(t: float) -> FloatingPointError:
    return FloatingPointError(
        f"solution diverged at t = {t:.6g} s: non-finite displacement (NaN or inf); "
        "check the time step, the loads and the system's stability"
    )


# --------------------------------------------------------------------------------------------
# integrate


def integrate(
    M: Any,
    D: Any,
    K: Any,
    force: ForceFn | np.ndarray | None,
    x0: Any,
    v0: Any,
    *,
    duration: float,
    dt: float | str,
    method: str = "newmark",
    output_every: int = 1,
    output_dofs: Sequence[int] | np.ndarray | None = None,
    nonlinear_dof: int | None = None,
    nonlinear_force: LawFn | None = None,
    progress: Callable[[float], Any] | None = None,
    rk_method: str = "RK45",
    rtol: float = 1e-6,
    atol: float = 1e-9,
    max_step: float = math.inf,
) -> Solution:
    """Integrate M ẍ + D ẋ + K x = f(t, x, ẋ) [+ e_j F(t, x_j, ẋ_j)] from x0, v0 over ``duration``.

    Parameters
    ----------
    M, D, K:
        Mass, damping (may be non-symmetric, None for zero) and stiffness matrices, scipy.sparse
        or dense, consistent units (SI).
    force:
        ``force(t, x, v) -> ndarray`` (n,) load vector (N, N·m); a constant vector or None (zero)
        also do. In central difference / Newmark the state it gets lags one step (module docs).
        Loads known in advance (:class:`~.stepping.KnownLoads`, a constant, None) run central
        difference and Newmark in their two-step form (:mod:`.stepping`), several times faster
        per step and equal to the one-step form to round-off.
    x0, v0:
        Initial displacement and velocity (n,).
    duration:
        Simulated time (s); the run takes ``ceil(duration/Δt)`` steps, so it ends at
        ``steps·Δt ≥ duration``.
    dt:
        Time step (s), or ``"auto"``: 0.9 of the central-difference limit 2/ω_max (for every
        method). Central difference refuses Δt > 2/ω_max (:class:`StabilityLimitError`). For
        Runge–Kutta Δt only sets the output grid (the solver adapts its own steps).
    method:
        ``"central-difference"``, ``"newmark"`` (average acceleration) or ``"runge-kutta"``.
    output_every:
        Store every k-th step, plus t = 0.
    output_dofs:
        Indices of the DOFs stored (default all).
    nonlinear_dof, nonlinear_force:
        A scalar law at one DOF, ``F(t, x_j, v_j) -> (value, dF/dv[, dF/dx])`` (N or N·m; per m/s
        or per rad/s), solved implicitly by Newton in central difference and Newmark.
    progress:
        ``progress(fraction_done)``, called about 100 times (Runge–Kutta: as the solver's steps
        pass output samples, never per right-hand-side evaluation).
    rk_method, rtol, atol, max_step:
        Runge–Kutta only: the solve_ivp method (RK45, DOP853, Radau, BDF, LSODA), its relative
        and absolute tolerances and largest step (s). The implicit methods get the Jacobian:
        exact and sparse for a diagonal M, exact and dense for a consistent M up to 1500 DOFs,
        from the lumped M beyond that (LSODA: dense, and none above 1500 DOFs).

    Raises
    ------
    StabilityLimitError
        Central difference with Δt above 2/ω_max.
    FloatingPointError
        NaN or inf in the state; the message gives the time at which the solution diverged.
    """
    M = _csc(M)
    n = M.shape[0]
    K = _csc(K)
    D = _csc(D, n)
    if K.shape != (n, n) or D.shape != (n, n):
        raise ValueError(f"M {M.shape}, D {D.shape} and K {K.shape} must be the same size")
    x0 = np.array(x0, dtype=float).reshape(-1)
    v0 = np.array(v0, dtype=float).reshape(-1)
    if x0.shape != (n,) or v0.shape != (n,):
        raise ValueError(f"x0 and v0 must have {n} entries")
    method = method.lower().replace("_", "-")
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; use one of {', '.join(METHODS)}")
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"duration must be positive and finite, got {duration!r}")
    output_every = int(output_every)
    if output_every < 1:
        raise ValueError("output_every must be ≥ 1")
    if output_dofs is None:
        out = np.arange(n)
    else:
        out = np.asarray(output_dofs, dtype=int).reshape(-1)
        if out.size and (out.min() < -n or out.max() >= n):
            raise ValueError(f"output_dofs out of range for {n} DOFs")
        out = np.where(out < 0, out + n, out)
    if (nonlinear_dof is None) != (nonlinear_force is None):
        raise ValueError("give nonlinear_dof and nonlinear_force together")
    if nonlinear_dof is not None:
        nonlinear_dof = int(nonlinear_dof)
        if not -n <= nonlinear_dof < n:
            raise ValueError(f"nonlinear_dof {nonlinear_dof} out of range for {n} DOFs")
        nonlinear_dof %= n

    # time step
    if isinstance(dt, str):
        if dt.strip().lower() != "auto":
            raise ValueError(f"dt must be a number of seconds or 'auto', got {dt!r}")
        limit = central_difference_limit(K, M)
        if not math.isfinite(limit):
            raise ValueError("dt: auto needs a positive ω_max (K has no positive eigenvalue)")
        dt = AUTO_FRACTION * limit
    else:
        dt = float(dt)
        if not (dt > 0 and math.isfinite(dt)):
            raise ValueError(f"dt must be positive, got {dt!r}")
        if method == "central-difference":
            w_max = max_frequency(K, M)
            limit = 2.0 / w_max if w_max > 0 else math.inf
            if dt > limit * (1 + 1e-12):
                raise StabilityLimitError(_stability_message(dt, limit, w_max))
    steps = max(1, math.ceil(duration / dt - 1e-9))

    known = force if isinstance(force, KnownLoads) else None
    if known is not None and method == "runge-kutta":
        force, known = known.as_function(dt), None
    if known is None and method != "runge-kutta" and not callable(force):
        constant = _force_fn(force, n)[1]  # None or a constant vector: known in advance
        known = KnownLoads(lambda i0, i1: np.broadcast_to(constant, (i1 - i0, n)))
    fn, fconst = _force_fn(None if known is not None else force, n)
    prog = _Progress(progress, steps)
    common = dict(
        M=M,
        D=D,
        K=K,
        fn=fn,
        fconst=fconst,
        x0=x0,
        v0=v0,
        dt=dt,
        steps=steps,
        every=output_every,
        out=out,
        j=nonlinear_dof,
        law=nonlinear_force,
        prog=prog,
    )
    if known is not None:
        common["method"] = method
    if method == "runge-kutta" and rk_method not in RK_METHODS:
        raise ValueError(f"unknown rk_method {rk_method!r}; use one of {', '.join(RK_METHODS)}")
    # overflow on the way to inf/NaN is reported as FloatingPointError, not as numpy warnings
    with np.errstate(over="ignore", invalid="ignore"):
        if method == "runge-kutta":
            from .runge_kutta import runge_kutta  # its helpers come from this module

            return runge_kutta(
                **common, rk_method=rk_method, rtol=rtol, atol=atol, max_step=max_step
            )
        if known is not None:
            return _two_step(known, **common)
        if method == "newmark":
            return _newmark(**common)
        return _central_difference(**common)


def _two_step(known, M, D, K, x0, v0, dt, steps, every, out, j, law, prog, method, **_):
    """Loads known in advance: the two-step form of :mod:`.stepping`."""
    f0 = known.at_start(v0)
    lu_M = spla.splu(M)  # for a0 here and the sampled accelerations of Newmark
    a0, f_nl = _initial_acceleration(M, D, K, None, f0, x0, v0, j, law, lu_M)
    t, x, v, a, final = two_step_run(
        M,
        D,
        K,
        known,
        x0,
        v0,
        a0,
        f_nl,
        dt=dt,
        steps=steps,
        every=every,
        out=out,
        method=method,
        j=j,
        law=law,
        newton=_newton,
        diverged=_diverged,
        prog=prog,
        mass=lu_M,
    )
    return Solution(t, x, v, a, dt, steps, method, final)


def _initial_acceleration(
    M, D, K, fn, fconst, x0, v0, j, law, lu_M=None
) -> tuple[np.ndarray, float]:
    """a0 from M a0 = f(0) − D v0 − K x0 (+ e_j F(0)); returns (a0, F(0))."""
    n = M.shape[0]
    r = _eval_force(fn, fconst, 0.0, x0, v0, n) - D @ v0 - K @ x0
    f_nl = 0.0
    if law is not None:
        f_nl = _law(law, 0.0, float(x0[j]), float(v0[j]))[0]
        r = r.copy()
        r[j] += f_nl
    if lu_M is None:
        lu_M = spla.splu(M)
    a0 = lu_M.solve(r)
    if not np.all(np.isfinite(a0)):
        raise _diverged(0.0)
    return a0, f_nl


def _operator(A: sp.spmatrix) -> sp.csr_matrix | np.ndarray:
    """A for repeated mat-vecs: dense below SMALL_DENSE DOFs (less call overhead), else CSR."""
    return A.toarray() if A.shape[0] <= SMALL_DENSE else A.tocsr()


def _is_diagonal(A: sp.spmatrix) -> bool:
    coo = A.tocoo()
    return bool(np.all((coo.row == coo.col) | (coo.data == 0)))


def _matvec(A: sp.spmatrix) -> Callable[[np.ndarray], np.ndarray]:
    """u ↦ A u as fast as the structure allows: diagonal, small dense or CSR."""
    if A.shape[0] > SMALL_DENSE and _is_diagonal(A):
        diag = A.diagonal().copy()
        return lambda u: diag * u
    op = _operator(A)
    return op.__matmul__


def _allocate(steps: int, every: int, out: np.ndarray) -> tuple[np.ndarray, ...]:
    ns = steps // every + 1
    t = np.zeros(ns)
    return t, np.empty((ns, out.size)), np.empty((ns, out.size)), np.empty((ns, out.size))


def _unit_response(lu, n: int, j, law):
    """z = A⁻¹ e_j and z_j for the scalar Newton step at DOF j (MODEL.md §10); (None, 0) without
    a non-linear law."""
    if law is None:
        return None, 0.0
    e = np.zeros(n)
    e[j] = 1.0
    z = lu.solve(e)
    return z, float(z[j])


def _central_difference(M, D, K, fn, fconst, x0, v0, dt, steps, every, out, j, law, prog):
    """Implicit-velocity central difference (MODEL.md §10)."""
    n = M.shape[0]
    a0, f_nl = _initial_acceleration(M, D, K, fn, fconst, x0, v0, j, law)
    idt2 = 1.0 / (dt * dt)
    i2dt = 0.5 / dt
    A = (M * idt2 + D * i2dt).tocsc()
    lu = spla.splu(A)
    B1 = _matvec(M * (2.0 * idt2) - K)  # multiplies x_n
    B0 = _matvec(D * i2dt - M * idt2)  # multiplies x_{n−1}
    z, zj = _unit_response(lu, n, j, law)

    ts, xs_out, vs_out, as_out = _allocate(steps, every, out)
    ts[0] = 0.0
    xs_out[0], vs_out[0], as_out[0] = x0[out], v0[out], a0[out]
    x_prev = x0 - dt * v0 + 0.5 * dt * dt * a0
    x_cur = x0.copy()
    # x_{n+1} is needed for the velocity of step n: one extra solve at the end
    final = None
    delta = f_nl
    k = 1
    for step in range(steps + 1):
        t = step * dt
        if fn is None:
            f = fconst
        else:
            v_lag = v0 if step == 0 else (x_cur - x_prev) * (1.0 / dt)
            f = _eval_force(fn, None, t, x_cur, v_lag, n)
        rhs = B1(x_cur)
        rhs += B0(x_prev)
        rhs += f
        x_new = lu.solve(rhs)
        if z is not None:
            va = (x_new[j] - x_prev[j]) * i2dt
            delta = _newton(law, t, float(x_cur[j]), 0.0, float(va), zj * i2dt, delta)
            x_new += delta * z
        if not math.isfinite(np.add.reduce(x_new)):
            raise _diverged(t + dt)
        if step == steps:
            final = (x_cur.copy(), (x_new - x_prev) * i2dt)
        if step > 0 and step % every == 0:
            ts[k] = t
            xs_out[k] = x_cur[out]
            vs_out[k] = (x_new[out] - x_prev[out]) * i2dt
            as_out[k] = (x_new[out] - 2.0 * x_cur[out] + x_prev[out]) * idt2
            k += 1
        x_prev, x_cur = x_cur, x_new
        prog(step)
    prog.finish()
    return Solution(ts, xs_out, vs_out, as_out, dt, steps, "central-difference", final)


def _newmark(M, D, K, fn, fconst, x0, v0, dt, steps, every, out, j, law, prog):
    """Newmark average acceleration, displacement form, one LU of the effective stiffness.

    With the predictors p = c0 x_n + c2 v_n + c3 a_n and q = c1 x_n + c4 v_n + c5 a_n a step is
    (K + c0 M + c1 D) x_{n+1} = f_{n+1} + M p + D q, then a_{n+1} = c0 x_{n+1} − p and
    v_{n+1} = c1 x_{n+1} − q: a dozen vector operations besides the solve and two mat-vecs.
    """
    n = M.shape[0]
    a_cur, f_nl = _initial_acceleration(M, D, K, fn, fconst, x0, v0, j, law)
    beta, gamma = _BETA, _GAMMA
    c0 = 1.0 / (beta * dt * dt)
    c1 = gamma / (beta * dt)
    c2 = 1.0 / (beta * dt)
    c3 = 1.0 / (2.0 * beta) - 1.0
    c4 = gamma / beta - 1.0
    c5 = dt * (gamma / (2.0 * beta) - 1.0)
    lu = spla.splu((K + M * c0 + D * c1).tocsc())
    M_mul = _matvec(M)
    D_mul = _matvec(D) if D.nnz > 0 else None
    z, zj = _unit_response(lu, n, j, law)

    ts, xs_out, vs_out, as_out = _allocate(steps, every, out)
    xs_out[0], vs_out[0], as_out[0] = x0[out], v0[out], a_cur[out]
    x_cur = x0.copy()
    v_cur, v_next = v0.copy(), np.empty(n)
    a_cur, a_next = a_cur.copy(), np.empty(n)
    p, q, tmp = np.empty(n), np.empty(n), np.empty(n)
    delta = f_nl
    k = 1
    for step in range(steps):
        t1 = (step + 1) * dt
        f = fconst if fn is None else _eval_force(fn, None, t1, x_cur, v_cur, n)
        np.multiply(x_cur, c0, out=p)
        np.multiply(v_cur, c2, out=tmp)
        p += tmp
        if c3 != 0.0:
            np.multiply(a_cur, c3, out=tmp)
            p += tmp
        np.multiply(x_cur, c1, out=q)
        if c4 != 0.0:
            np.multiply(v_cur, c4, out=tmp)
            q += tmp
        if c5 != 0.0:
            np.multiply(a_cur, c5, out=tmp)
            q += tmp
        rhs = M_mul(p)
        rhs += f
        if D_mul is not None:
            rhs += D_mul(q)
        x_new = lu.solve(rhs)
        if z is not None:
            vs = c1 * x_new[j] - q[j]
            delta = _newton(law, t1, float(x_new[j]), zj, float(vs), c1 * zj, delta)
            x_new += delta * z
        if not math.isfinite(np.add.reduce(x_new)):
            raise _diverged(t1)
        np.multiply(x_new, c0, out=a_next)
        a_next -= p
        np.multiply(x_new, c1, out=v_next)
        v_next -= q
        x_cur = x_new
        a_cur, a_next = a_next, a_cur
        v_cur, v_next = v_next, v_cur
        if (step + 1) % every == 0:
            ts[k] = t1
            xs_out[k], vs_out[k], as_out[k] = x_cur[out], v_cur[out], a_cur[out]
            k += 1
        prog(step)
    prog.finish()
    return Solution(ts, xs_out, vs_out, as_out, dt, steps, "newmark", (x_cur.copy(), v_cur.copy()))
