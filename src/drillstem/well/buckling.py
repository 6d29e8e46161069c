"""Buckling limits of a string in an inclined or curved hole (WELLBORE.md §3), N.

- straight inclined: sinusoidal Dawson–Paslay 2√(EI w sin α / r), helical Chen–Cheatham
  2√2 √(EI w sin α / r);
- near vertical: the vertical limits 1.94 (EI w²)^⅓ (Lubinski, sinusoidal) and
  5.55 (EI w²)^⅓ (Wu, Juvkam-Wold and Lu 1993, helical); a section's limit is the larger;
- curved (build or drop): He and Kyllingstad (1995)
  F_s = (4 EI κ / r) [√(1 + r w sin α / (4 EI κ²)) ± 1], + in a build (the compression pushes
  the pipe to the low side, with gravity), − in a drop; helical √2 F_s (our choice: it keeps the
  Chen–Cheatham ratio and tends to it as κ → 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..case.model import Case
from .grid import StringGrid

VERTICAL_SINUSOIDAL = 1.94
VERTICAL_HELICAL = 5.55
CURVED_DLS = 0.05  # °/30 m: below this a point counts as straight
_DEG30 = np.pi / 180.0 / 30.0


def dawson_paslay(ei, w, r, inclination):
    """Sinusoidal buckling load in a straight inclined hole, N."""
    return 2.0 * np.sqrt(ei * w * np.sin(inclination) / r)


def chen_cheatham(ei, w, r, inclination):
    """Helical buckling load in a straight inclined hole (loading), N."""
    return 2.0 * np.sqrt(2.0) * np.sqrt(ei * w * np.sin(inclination) / r)


def mitchell_helical(ei, w, r, inclination):
    """Mitchell's helical loading value 2(2√2 − 1)√(EI w sin α / r), N (for reference)."""
    return 2.0 * (2.0 * np.sqrt(2.0) - 1.0) * np.sqrt(ei * w * np.sin(inclination) / r)


def vertical_limits(ei, w):
    """(sinusoidal, helical) onset of a long vertical string, N."""
    base = np.cbrt(ei * np.asarray(w, float) ** 2)
    return VERTICAL_SINUSOIDAL * base, VERTICAL_HELICAL * base


def he_kyllingstad(ei, w, r, inclination, curvature, build: bool | np.ndarray):
    """Sinusoidal buckling load in a curved hole, N (``build``: curving toward the high side)."""
    k = np.asarray(curvature, float)
    root = np.sqrt(1.0 + r * w * np.sin(inclination) / (4.0 * ei * k**2))
    return 4.0 * ei * k / r * np.where(build, root + 1.0, root - 1.0)


def mitchell_wall_force(ei, r, compression):
    """Extra wall force per length of a helically buckled pipe, r F² / (4 EI), N/m."""
    return r * np.asarray(compression, float) ** 2 / (4.0 * ei)


def buckle_wavelength(ei, w, r, inclination):
    """Wavelength of the sinusoidal buckle at the Dawson–Paslay load, m (inf without a lateral
    weight)."""
    lateral = w * np.sin(inclination)
    if not lateral > 0:
        return float("inf")
    return 2.0 * np.pi * (ei * r / lateral) ** 0.25


@dataclass(frozen=True)
class PointLimits:
    """Limits at the element middles of a grid (N) and the criterion that sets each."""

    sinusoidal: np.ndarray
    helical: np.ndarray
    criterion: np.ndarray  # strings


def point_limits(grid: StringGrid) -> PointLimits:
    """Sinusoidal and helical limits at every element middle of ``grid``."""
    ei, w, r = grid.bending_stiffness, grid.weight, grid.clearance
    points = grid.middles
    inc = points.inclination
    kappa = points.curvature
    # build: the curvature has a component toward the high side
    down = np.array([1.0, 0.0, 0.0])
    high = points.tangent[:, 0:1] * points.tangent - down
    build = np.sum(points.normal * high, axis=1) >= 0
    vert_s, vert_h = vertical_limits(ei, w)
    has_hole = np.isfinite(r) & (r > 0)
    safe_r = np.where(has_hole, r, 1.0)
    curved = kappa / _DEG30 > CURVED_DLS
    with np.errstate(divide="ignore", invalid="ignore"):
        straight_s = dawson_paslay(ei, w, safe_r, inc)
        straight_h = chen_cheatham(ei, w, safe_r, inc)
        safe_k = np.where(curved, kappa, 1.0)
        curved_s = he_kyllingstad(ei, w, safe_r, inc, safe_k, build)
    inclined_s = np.where(curved, curved_s, straight_s)
    inclined_h = np.where(curved, np.sqrt(2.0) * curved_s, straight_h)
    inclined_s = np.where(has_hole, inclined_s, 0.0)
    inclined_h = np.where(has_hole, inclined_h, 0.0)
    sinusoidal = np.maximum(inclined_s, vert_s)
    helical = np.maximum(inclined_h, vert_h)
    name = np.where(
        curved, np.where(build, "he-kyllingstad-build", "he-kyllingstad-drop"), "dawson-paslay"
    )
    criterion = np.where(inclined_s >= vert_s, name, "vertical")
    return PointLimits(sinusoidal, helical, criterion)


@dataclass(frozen=True)
class BucklingSection:
    """One section of constant component and hole kind (straight or curved)."""

    section: str
    md_top_m: float
    md_bottom_m: float
    sinusoidal_n: float
    helical_n: float
    criterion: str
    applies: bool  # False: a straight section shorter than one buckle wavelength
    max_compression_n: float | None = None
    state: str | None = None  # "none" | "sinusoidal" | "helical" against the given axial force

    def to_dict(self) -> dict:
        out = {
            "section": self.section,
            "md_top_m": self.md_top_m,
            "md_bottom_m": self.md_bottom_m,
            "sinusoidal_n": self.sinusoidal_n,
            "helical_n": self.helical_n,
            "criterion": self.criterion,
            "applies": self.applies,
        }
        if self.state is not None:
            out["max_compression_n"] = self.max_compression_n
            out["state"] = self.state
        return out


def _label(case: Case, index: int) -> str:
    component = case.string[index]
    return component.name or f"string[{index}] {component.kind}"


def buckling_sections(case: Case, grid: StringGrid, axial_force=None) -> list[BucklingSection]:
    """Per-section limits (the lowest along each section) and, with ``axial_force`` (a function
    of MD giving the effective axial force in N, tension > 0), the state of each section."""
    limits = point_limits(grid)
    mid = grid.middles.md
    curved_kind = np.char.startswith(limits.criterion.astype(str), "he-")
    key = np.stack([grid.component, curved_kind.astype(int)], axis=1)
    change = np.flatnonzero(np.any(np.diff(key, axis=0) != 0, axis=1)) + 1
    starts = np.concatenate([[0], change])
    stops = np.concatenate([change, [len(mid)]])
    sections = []
    force_nodes = None if axial_force is None else np.asarray(axial_force(grid.md), float)
    for a, b in zip(starts, stops, strict=True):
        sl = slice(a, b)
        low = a + int(np.argmin(limits.sinusoidal[sl]))
        top, bottom = float(grid.md[a]), float(grid.md[b])
        criterion = str(limits.criterion[low])
        applies = True
        if criterion == "dawson-paslay":
            inc = grid.middles.inclination[low]
            wave = buckle_wavelength(
                grid.bending_stiffness[low], grid.weight[low], grid.clearance[low], inc
            )
            applies = bool(bottom - top >= wave)
        state = compression = None
        if force_nodes is not None:
            compression = float(max(0.0, -np.min(force_nodes[a : b + 1])))
            s_lim = float(np.min(limits.sinusoidal[sl]))
            h_lim = float(np.min(limits.helical[sl]))
            state = (
                "helical"
                if compression > h_lim
                else ("sinusoidal" if compression > s_lim else "none")
            )
        sections.append(
            BucklingSection(
                section=_label(case, int(grid.component[a])),
                md_top_m=top,
                md_bottom_m=bottom,
                sinusoidal_n=float(limits.sinusoidal[low]),
                helical_n=float(np.min(limits.helical[sl])),
                criterion=criterion,
                applies=applies,
                max_compression_n=compression,
                state=state,
            )
        )
    return sections
