"""Exact natural frequencies of multi-span, multi-section beams in one bending plane.

Every segment (uniform piece between joints and supports) is solved exactly for the
Euler-Bernoulli, Rayleigh or Timoshenko equations. For frequency omega (rad/s) the wavenumbers
follow from ``p = r**2`` with

    EI p**2 + p (EI a + rhoI omega**2) + a (rhoI omega**2 - kGA) = 0,   a = rhoA omega**2 / kGA

(``a = 0`` without shear deformation). The root ``p1 < 0`` gives ``cos``/``sin`` waves, the root
``p2`` gives decaying exponentials ``exp(-beta s)`` and ``exp(-beta (l - s))`` while
``beta l = sqrt(p2) l > 1``; for smaller ``|p2| l**2`` (and above the Timoshenko cut-off
``sqrt(kGA / rhoI)`` where ``p2 < 0``) the entire functions ``cosh(sqrt(p) s)`` and
``p sinh(sqrt(p) s) / sqrt(p)`` are used, which continue analytically into ``cos``/``sin``.
No basis function grows along a segment, so spans with ``beta l`` in the thousands are safe, and
the frequency determinant is continuous in omega, without poles, and changes sign only at the
natural frequencies (basis changes multiply it by positive factors).

Sign conventions: slope ``phi`` (rad), moment ``M = EI phi'`` (N·m) and shear force
``V = kGA (w' - phi) = -(EI phi'' + rhoI omega**2 phi)`` (N); for Rayleigh/Euler-Bernoulli
``phi = w'`` and ``V = -(EI w''' + rhoI omega**2 w')``, so sections of different theories can be
joined.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .rods import scan_roots

__all__ = ["BeamSection", "beam_frequencies"]

_END_CONDITIONS = ("clamped", "pinned", "free")
#: rows imposed by each end condition (indices into w, phi, M, V)
_END_ROWS = {"clamped": (0, 1), "pinned": (0, 2), "free": (2, 3)}
#: switch the p2 > 0 pair to decaying exponentials above this value of beta * l
_EXP_SWITCH = 1.0
#: phase (rad) summed over segments and both wavenumbers where the scan starts
_START_PHASE = 1e-3


@dataclass(frozen=True)
class BeamSection:
    """Uniform beam section.

    Attributes:
        length: section length in m.
        bending_stiffness: EI in N·m².
        mass_per_length: rho*A in kg/m.
        rotary_inertia: rho*I in kg·m; 0 gives Euler-Bernoulli, > 0 (with no shear) Rayleigh.
        shear_stiffness: k_s*G*A in N; None neglects shear deformation, a value gives Timoshenko.
    """

    length: float
    bending_stiffness: float
    mass_per_length: float
    rotary_inertia: float = 0.0
    shear_stiffness: float | None = None

    def __post_init__(self) -> None:
        for name in ("length", "bending_stiffness", "mass_per_length"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"BeamSection.{name} must be finite and > 0, got {value!r}")
        if not (math.isfinite(self.rotary_inertia) and self.rotary_inertia >= 0.0):
            raise ValueError(f"BeamSection.rotary_inertia must be >= 0, got {self.rotary_inertia}")
        if self.shear_stiffness is not None and not (
            math.isfinite(self.shear_stiffness) and self.shear_stiffness > 0.0
        ):
            raise ValueError(
                f"BeamSection.shear_stiffness must be None or > 0, got {self.shear_stiffness!r}"
            )


@dataclass(frozen=True)
class _Segment:
    length: float
    section: BeamSection


def _wavenumbers(sec: BeamSection, omega: float) -> tuple[float, float, float]:
    """Return ``(p1, p2, a)``: the roots p = r**2 (1/m²) with p1 < 0, and a (1/m²)."""
    w2 = omega * omega
    rA = sec.mass_per_length * w2
    rI = sec.rotary_inertia * w2
    a = rA / sec.shear_stiffness if sec.shear_stiffness is not None else 0.0
    EI = sec.bending_stiffness
    b = EI * a + rI
    c = a * rI - rA
    t = -0.5 * (b + math.sqrt(b * b - 4.0 * EI * c))
    if t == 0.0:  # omega == 0
        return 0.0, 0.0, a
    return t / EI, c / t, a


def _signed_sqrt(p: float) -> float:
    return math.copysign(math.sqrt(abs(p)), p)


def _pair_values(
    p: float, q: float, EI: float, rA: float, length: float, kappa: float
) -> tuple[list[list[float]], list[list[float]]]:
    """(w, phi, M, V) of the two basis functions of root ``p`` at s = 0 and s = l.

    ``q = p + a``, ``rA = rhoA omega**2``; ``kappa`` (1/m) scales the second function. Returns two
    4x2 nested lists (rows w, phi, M, V).
    """
    if p > 0.0 and math.sqrt(p) * length > _EXP_SWITCH:
        beta = math.sqrt(p)
        e = math.exp(-beta * length)
        # exp(-beta s):       w = 1, phi = -q/beta, M = EI q, V = rA/beta   (times the exponential)
        # exp(-beta (l - s)): w = 1, phi = q/beta,  M = EI q, V = -rA/beta
        phi, mom, shear = q / beta, EI * q, rA / beta
        v0 = [[1.0, e], [-phi, phi * e], [mom, mom * e], [shear, -shear * e]]
        vl = [[e, 1.0], [-phi * e, phi], [mom * e, mom], [shear * e, -shear]]
        return v0, vl
    # entire functions C = cosh(sqrt(p) s), S = sinh(sqrt(p) s)/sqrt(p) (cos/sin for p < 0)
    if p > 0.0:
        r = math.sqrt(p)
        C = math.cosh(r * length)
        S = math.sinh(r * length) / r
    elif p < 0.0:
        r = math.sqrt(-p)
        C = math.cos(r * length)
        S = math.sin(r * length) / r
    else:
        C, S = 1.0, length
    # B1: w = C, phi = q S, M = EI q C, V = -rA S
    # B2 (divided by kappa): w = p S, phi = q C, M = EI q p S, V = -rA C
    v0 = [[1.0, 0.0], [0.0, q / kappa], [EI * q, 0.0], [0.0, -rA / kappa]]
    vl = [
        [C, p * S / kappa],
        [q * S, q * C / kappa],
        [EI * q * C, EI * q * p * S / kappa],
        [-rA * S, -rA * C / kappa],
    ]
    return v0, vl


def _segment_values(seg: _Segment, omega: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(w, phi, M, V) of the 4 basis functions at both ends (4x4 each) and wavenumber scale."""
    sec = seg.section
    p1, p2, a = _wavenumbers(sec, omega)
    kappa = math.sqrt(max(abs(p1), abs(p2)))
    rA = sec.mass_per_length * omega * omega
    EI = sec.bending_stiffness
    a0, al = _pair_values(p1, p1 + a, EI, rA, seg.length, kappa)
    b0, bl = _pair_values(p2, p2 + a, EI, rA, seg.length, kappa)
    v0 = np.array([x + y for x, y in zip(a0, b0, strict=True)])
    vl = np.array([x + y for x, y in zip(al, bl, strict=True)])
    return v0, vl, kappa


def _row_scales(kappa: float, EI: float) -> np.ndarray:
    """Positive scales for rows of w, phi, M, V that make them dimensionless."""
    return np.array([1.0, 1.0 / kappa, 1.0 / (EI * kappa**2), 1.0 / (EI * kappa**3)])


def _beam_matrix(
    segments: Sequence[_Segment],
    is_support: Sequence[bool],
    top: str,
    bottom: str,
    omega: float,
) -> np.ndarray:
    """Global 4n x 4n frequency matrix at ``omega`` (rad/s)."""
    n = len(segments)
    mat = np.zeros((4 * n, 4 * n))
    vals = [_segment_values(seg, omega) for seg in segments]
    row = 0
    # top end
    v0, _, kap = vals[0]
    sc = _row_scales(kap, segments[0].section.bending_stiffness)
    for k in _END_ROWS[top]:
        mat[row, 0:4] = v0[k] * sc[k]
        row += 1
    # interior points
    for i in range(n - 1):
        _, vl, kap_l = vals[i]
        v0, _, kap_r = vals[i + 1]
        ei = max(segments[i].section.bending_stiffness, segments[i + 1].section.bending_stiffness)
        sc = _row_scales(max(kap_l, kap_r), ei)
        left = slice(4 * i, 4 * i + 4)
        right = slice(4 * i + 4, 4 * i + 8)
        if is_support[i]:
            mat[row, left] = vl[0]
            row += 1
            mat[row, right] = v0[0]
            row += 1
            quantities: tuple[int, ...] = (1, 2)
        else:
            quantities = (0, 1, 2, 3)
        for k in quantities:
            mat[row, left] = vl[k] * sc[k]
            mat[row, right] = -v0[k] * sc[k]
            row += 1
    # bottom end
    _, vl, kap = vals[-1]
    sc = _row_scales(kap, segments[-1].section.bending_stiffness)
    for k in _END_ROWS[bottom]:
        mat[row, 4 * n - 4 : 4 * n] = vl[k] * sc[k]
        row += 1
    return mat


def _split(
    sections: Sequence[BeamSection], supports: Sequence[float]
) -> tuple[list[_Segment], list[bool], float, list[float]]:
    """Split sections at supports.

    Returns the segments, a support flag per interior point, the total length (m) and the sorted
    support positions (m).
    """
    lengths = np.array([sec.length for sec in sections])
    ends = np.cumsum(lengths)
    total = float(ends[-1])
    tol = 1e-9 * total
    sup = sorted(float(x) for x in supports)
    for x in sup:
        if not math.isfinite(x) or x < -tol or x > total + tol:
            raise ValueError(f"support at {x} m lies outside the beam [0, {total}] m")
        if x <= tol or x >= total - tol:
            raise ValueError(f"support at {x} m coincides with an end; use the end condition")
    for x0, x1 in zip(sup, sup[1:], strict=False):
        if x1 - x0 <= tol:
            raise ValueError(f"duplicate support at {x0} m")
    joints = [float(x) for x in ends[:-1]]
    points: list[tuple[float, bool]] = []
    for x in joints:
        points.append((x, any(abs(x - s) <= tol for s in sup)))
    for s in sup:
        if not any(abs(x - s) <= tol for x in joints):
            points.append((s, True))
    points.sort()
    cuts = [0.0] + [x for x, _ in points] + [total]
    segments = []
    for x0, x1 in zip(cuts, cuts[1:], strict=False):
        idx = int(np.searchsorted(ends, 0.5 * (x0 + x1)))
        segments.append(_Segment(x1 - x0, sections[min(idx, len(sections) - 1)]))
    return segments, [flag for _, flag in points], total, sup


def _rigid_body_modes(top: str, bottom: str, supports: Sequence[float], total: float) -> int:
    """Number of zero-frequency modes w = c0 + c1 x allowed by the constraints."""
    rows: list[list[float]] = []
    for end, x in ((top, 0.0), (bottom, 1.0)):
        if end in ("clamped", "pinned"):
            rows.append([1.0, x])
        if end == "clamped":
            rows.append([0.0, 1.0])
    rows.extend([1.0, s / total] for s in supports)
    if not rows:
        return 2
    return 2 - int(np.linalg.matrix_rank(np.array(rows)))


def beam_frequencies(
    sections: Sequence[BeamSection],
    *,
    supports: Sequence[float] = (),
    top: str = "clamped",
    bottom: str = "pinned",
    count: int = 5,
) -> np.ndarray:
    """Lowest ``count`` natural bending frequencies (Hz) of a multi-span beam, ascending.

    Args:
        sections: beam sections ordered from the top end (x = 0) to the bottom end.
        supports: positions (m from the top) of intermediate pinned supports: w = 0 there while
            slope and moment are continuous and the reaction is free. A support may coincide
            with a section joint; one at an end raises ValueError.
        top, bottom: ``"clamped"`` (w = 0, phi = 0), ``"pinned"`` (w = 0, M = 0) or ``"free"``
            (M = 0, V = 0).
        count: number of frequencies returned.

    Rigid-body modes (e.g. free-free, or pinned-free with no support) are returned as 0 Hz
    entries first. Elastic frequencies are zeros of the exact frequency determinant, found by a
    sign-change scan (step keeping the sum over segments of the larger of the changes of
    ``sqrt|p1| l`` and ``sqrt|p2| l`` at most 0.05 rad), brentq refinement and a local search
    for close root pairs (pairs closer than round-off resolves come back as a double root). The
    scan starts where ``sum((sqrt|p1| + sqrt|p2|) l)`` is 1e-3 rad; elastic modes below that
    are not found. ``tests/analytical/test_beams.py`` checks counts and values against an
    independent finite-element model.
    """
    secs = list(sections)
    if not secs:
        raise ValueError("at least one section is required")
    for sec in secs:
        if not isinstance(sec, BeamSection):
            raise TypeError(f"expected BeamSection, got {type(sec).__name__}")
    if top not in _END_CONDITIONS or bottom not in _END_CONDITIONS:
        raise ValueError(f"top/bottom must be one of {_END_CONDITIONS}, got {top!r}, {bottom!r}")
    count = int(count)
    if count < 0:
        raise ValueError("count must be >= 0")
    segments, is_support, total, sup = _split(secs, supports)
    n_rigid = _rigid_body_modes(top, bottom, sup, total)
    if count <= n_rigid:
        return np.zeros(count)

    def logdet(omega: float) -> tuple[float, float]:
        sign, value = np.linalg.slogdet(_beam_matrix(segments, is_support, top, bottom, omega))
        return float(sign), float(value)

    def phase(omega: float) -> np.ndarray:
        out = np.empty((len(segments), 2))
        for j, seg in enumerate(segments):
            p1, p2, _ = _wavenumbers(seg.section, omega)
            out[j, 0] = seg.length * _signed_sqrt(p1)
            out[j, 1] = seg.length * _signed_sqrt(p2)
        return out

    # low-frequency asymptote: both |p| ~ omega sqrt(rhoA / EI), so the phase ~ sqrt(omega)
    rate = 2.0 * sum(
        seg.length * (seg.section.mass_per_length / seg.section.bending_stiffness) ** 0.25
        for seg in segments
    )
    omega_start = (_START_PHASE / rate) ** 2
    elastic = scan_roots(logdet, phase, omega_start, omega_start, count - n_rigid)
    out = np.concatenate((np.zeros(n_rigid), elastic))
    return out / (2.0 * math.pi)
