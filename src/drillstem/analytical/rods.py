"""Exact natural frequencies of multi-section rods (axial or torsional vibration).

Each section obeys ``stiffness * u'' + inertia * omega**2 * u = 0`` and is described exactly by
``u = A cos(k s) + B sin(k s) / k`` with ``k = omega * sqrt(inertia / stiffness)`` (rad/m).
Section coefficients are coupled by boundary and joint conditions into one square matrix whose
determinant is an entire function of ``omega**2``; its zeros are the natural frequencies.
They are found by a sign-change scan on a fine grid followed by :func:`scipy.optimize.brentq`.

The root scanner :func:`scan_roots` is shared with :mod:`drillstem.analytical.beams`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

__all__ = ["RodSection", "rod_frequencies"]

_END_CONDITIONS = ("fixed", "free")

#: Largest change of the summed wave phase (rad) allowed between two scan samples.
MAX_PHASE_STEP = 0.05


@dataclass(frozen=True)
class RodSection:
    """Uniform rod section.

    Attributes:
        length: section length in m.
        stiffness: EA in N (axial) or GJ in N·m² (torsion).
        inertia: rho*A in kg/m (axial) or rho*J in kg·m (torsion).
    """

    length: float
    stiffness: float
    inertia: float

    def __post_init__(self) -> None:
        for name in ("length", "stiffness", "inertia"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"RodSection.{name} must be finite and > 0, got {value!r}")


# --------------------------------------------------------------------------------------------
# Shared root scanner
# --------------------------------------------------------------------------------------------

LogDet = Callable[[float], tuple[float, float]]
Phase = Callable[[float], np.ndarray]


def _safe_logdet(logdet: LogDet, omega: float, step: float) -> tuple[float, float]:
    """Evaluate ``logdet`` and nudge ``omega`` slightly if the determinant is exactly zero."""
    sign, value = logdet(omega)
    nudge = 0
    while sign == 0.0 and nudge < 8:
        nudge += 1
        sign, value = logdet(omega + 1e-9 * step * nudge)
    return sign, value


def _scaled_det(logdet: LogDet, ref: float) -> Callable[[float], float]:
    """Return ``omega -> sign * exp(logdet - ref)``: the determinant times a positive constant."""

    def f(omega: float) -> float:
        sign, value = logdet(omega)
        return float(sign * math.exp(min(value - ref, 700.0)))

    return f


def _bracketed_root(logdet: LogDet, a: float, b: float, la: float, lb: float) -> float:
    """Root of the determinant in the sign-change bracket [a, b] (rad/s)."""
    f = _scaled_det(logdet, max(la, lb))
    return float(brentq(f, a, b, xtol=1e-15 * b, rtol=1e-13, maxiter=400))


#: |det| at a dip, relative to the sample next to it, below which two roots are assumed
_DOUBLE_ROOT_DIP = 1e-10


def _pair_search(logdet: LogDet, a: float, b: float, sign: float, ref: float) -> list[float]:
    """Look for two close roots in [a, b] where the determinant dips without a sign change.

    Minimises ``sign * det`` on [a, b] (``ref`` is log|det| of the sample inside). If the minimum
    has the opposite sign, the determinant crosses zero twice and both crossings are returned
    (rad/s). If it keeps its sign but |det| has dropped below ``_DOUBLE_ROOT_DIP`` times the
    sample value, the pair is closer than round-off can resolve (relative split below ~1e-7) and
    the minimiser is returned twice as a double root.
    """
    f = _scaled_det(logdet, ref)

    def g(omega: float) -> float:
        return sign * f(omega)

    res = minimize_scalar(g, bounds=(a, b), method="bounded", options={"xatol": 1e-14 * b})
    mid = float(res.x)
    if not (a < mid < b):
        return []
    g_mid = g(mid)
    if g_mid >= 0.0:
        return [mid, mid] if g_mid < _DOUBLE_ROOT_DIP else []
    return [
        float(brentq(f, a, mid, xtol=1e-15 * b, rtol=1e-13, maxiter=400)),
        float(brentq(f, mid, b, xtol=1e-15 * b, rtol=1e-13, maxiter=400)),
    ]


def scan_roots(
    logdet: LogDet,
    phase: Phase,
    omega_start: float,
    step0: float,
    count: int,
    *,
    max_phase_step: float = MAX_PHASE_STEP,
    max_samples: int | None = None,
) -> np.ndarray:
    """Lowest ``count`` zeros (rad/s) above ``omega_start`` of a determinant given as logdet.

    ``logdet(omega)`` returns ``(sign, log|det|)`` of a matrix whose determinant is continuous in
    omega with no poles and changes sign only at its zeros. ``phase(omega)`` returns an array of
    shape (segments, wavenumbers) of wave phases (rad); the scan marches upward with a step
    adapted so that the sum over segments of the largest absolute phase change between two
    samples is at most ``max_phase_step``. Each sign change is refined with brentq. Where |det|
    has a local minimum at a sample without a sign change in the two neighbouring intervals, a
    bounded minimisation looks for a pair of close roots that the grid could not resolve (see
    :func:`_pair_search`).
    """
    if max_samples is None:
        max_samples = 100_000 + 5_000 * count
    roots: list[float] = []
    step = float(step0)
    w1 = float(omega_start)
    s1, l1 = _safe_logdet(logdet, w1, step)
    ph1 = np.asarray(phase(w1), dtype=float)
    prev: tuple[float, float, float] | None = None  # sample before (w1, s1, l1)
    samples = 0
    while len(roots) < count:
        samples += 1
        if samples > max_samples:
            raise RuntimeError(
                f"root scan gave up after {max_samples} samples with {len(roots)} of {count} "
                "roots found (unresolvable near-degenerate roots?)"
            )
        w2 = w1 + step
        ph2 = np.asarray(phase(w2), dtype=float)
        dphi = float(np.sum(np.max(np.abs(ph2 - ph1), axis=-1)))
        if dphi > max_phase_step:
            step *= max(0.1, 0.9 * max_phase_step / dphi)
            continue
        s2, l2 = _safe_logdet(logdet, w2, step)
        if prev is not None:
            w0, s0, l0 = prev
            if s0 == s1 == s2 and l1 < l0 and l1 < l2:
                roots.extend(_pair_search(logdet, w0, w2, s1, l1))
        if s2 != s1:
            roots.append(_bracketed_root(logdet, w1, w2, l1, l2))
        prev = (w1, s1, l1)
        w1, s1, l1, ph1 = w2, s2, l2, ph2
        step *= min(2.0, 0.95 * max_phase_step / max(dphi, 1e-300))
    return np.sort(np.asarray(roots, dtype=float))[:count]


# --------------------------------------------------------------------------------------------
# Rods
# --------------------------------------------------------------------------------------------


def _rod_matrix(
    sections: Sequence[RodSection],
    top: str,
    bottom: str,
    springs: Mapping[int, float],
    omega: float,
) -> np.ndarray:
    """Global 2n x 2n matrix of the rod at ``omega`` (rad/s); its determinant gives frequencies."""
    n = len(sections)
    mat = np.zeros((2 * n, 2 * n))
    s_ref = max(sec.stiffness for sec in sections)
    # end values per section: u and N (scaled by 1/s_ref) of the two basis functions
    u0 = np.array([1.0, 0.0])
    n0 = []
    ul = []
    nl = []
    for sec in sections:
        k = omega * math.sqrt(sec.inertia / sec.stiffness)
        kl = k * sec.length
        c = math.cos(kl)
        sfun = math.sin(kl) / k if k > 0.0 else sec.length
        scale = sec.stiffness / s_ref
        n0.append(np.array([0.0, scale]))
        ul.append(np.array([c, sfun]))
        nl.append(np.array([-k * k * sfun * scale, c * scale]))
    row = 0
    if top == "fixed":
        mat[row, 0:2] = u0
    else:
        mat[row, 0:2] = n0[0]
    row += 1
    for i in range(n - 1):
        left = slice(2 * i, 2 * i + 2)
        right = slice(2 * i + 2, 2 * i + 4)
        # force continuity
        mat[row, left] = nl[i]
        mat[row, right] = -n0[i + 1]
        row += 1
        # displacement: u_right(0) - u_left(l) - N / k_s = 0
        mat[row, left] = -ul[i]
        mat[row, right] = u0
        if i in springs:
            mat[row, left] -= nl[i] * (s_ref / springs[i])
        row += 1
    last = slice(2 * n - 2, 2 * n)
    if bottom == "fixed":
        mat[row, last] = ul[-1]
    else:
        mat[row, last] = nl[-1]
    return mat


def rod_frequencies(
    sections: Sequence[RodSection],
    *,
    top: str = "fixed",
    bottom: str = "fixed",
    count: int = 10,
    series_springs: Mapping[int, float] | None = None,
) -> np.ndarray:
    """Lowest ``count`` natural frequencies (Hz) of a multi-section rod, ascending.

    Args:
        sections: rod sections ordered from the top end to the bottom end.
        top, bottom: end conditions, ``"fixed"`` (u = 0) or ``"free"`` (force = 0).
        count: number of frequencies returned.
        series_springs: optional ``{joint_index: k_s}`` with k_s in N/m (axial) or N·m/rad
            (torsion); joint ``i`` lies between ``sections[i]`` and ``sections[i + 1]``. The force
            is continuous across it and the displacement jumps by ``F / k_s``
            (``u_below - u_above = F / k_s``). ``k_s = inf`` means a rigid joint.

    Plain joints have continuous displacement and force ``stiffness * u'``. When both ends are
    free, the first returned frequency is the 0 Hz rigid-body mode.

    Frequencies are zeros of an exact frequency determinant located by a sign-change scan whose
    step keeps the change of the summed phase ``sum(k_i * l_i)`` at most 0.05 rad, with a local
    search for close root pairs (``tests/analytical/test_rods.py`` checks counts against FE).
    """
    secs = list(sections)
    if not secs:
        raise ValueError("at least one section is required")
    for sec in secs:
        if not isinstance(sec, RodSection):
            raise TypeError(f"expected RodSection, got {type(sec).__name__}")
    if top not in _END_CONDITIONS or bottom not in _END_CONDITIONS:
        raise ValueError(f"top/bottom must be one of {_END_CONDITIONS}, got {top!r}, {bottom!r}")
    count = int(count)
    if count < 0:
        raise ValueError("count must be >= 0")
    springs: dict[int, float] = {}
    for idx, k_s in (series_springs or {}).items():
        if int(idx) != idx or not 0 <= idx < len(secs) - 1:
            raise ValueError(f"series spring joint index {idx!r} out of range")
        k_s = float(k_s)
        if not k_s > 0.0:
            raise ValueError(f"series spring stiffness must be > 0, got {k_s!r}")
        if math.isfinite(k_s):
            springs[int(idx)] = k_s
    if count == 0:
        return np.zeros(0)

    slowness = np.array([sec.length * math.sqrt(sec.inertia / sec.stiffness) for sec in secs])
    travel = float(np.sum(slowness))  # one-way wave travel time, s

    def logdet(omega: float) -> tuple[float, float]:
        sign, value = np.linalg.slogdet(_rod_matrix(secs, top, bottom, springs, omega))
        return float(sign), float(value)

    def phase(omega: float) -> np.ndarray:
        return (omega * slowness)[:, None]

    step = 0.95 * MAX_PHASE_STEP / travel
    found: list[float] = []
    start = 0.0
    if top == "free" and bottom == "free":
        found.append(0.0)  # rigid-body mode
        start = 1e-3 / travel  # det ~ omega**2 near 0: start just above it
    if count > len(found):
        omegas = scan_roots(logdet, phase, start, step, count - len(found))
        found.extend(omegas.tolist())
    return np.asarray(found[:count], dtype=float) / (2.0 * math.pi)
