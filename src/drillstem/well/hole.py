"""Hole geometry along the well: open-hole and casing diameters, cased or open, friction."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..case.errors import CaseError
from ..case.model import Case
from .caliper_io import FIELD_CALIPER, caliper_curve, check_fits_caliper, uncovered_open_hole


def _caliper(case: Case) -> tuple[np.ndarray, np.ndarray]:
    """Depth (m) and hole diameter (m) of the caliper curve (``caliper_io``); an open-hole
    interval of the string beyond the log is refused unless ``caliper.beyond: nominal``."""
    curve = caliper_curve(case)
    spec = case.wellbore.caliper
    gaps = uncovered_open_hole(case)
    if gaps and spec.beyond == "refuse":
        depth = curve[0]
        spans = ", ".join(f"{top:.1f}–{bottom:.1f} m" for top, bottom in gaps)
        raise CaseError(
            f"{FIELD_CALIPER}: {spec.curve} in {Path(spec.log).name} covers md "
            f"{depth[0]:.1f}–{depth[-1]:.1f} m; the open hole at {spans} (deepest shoe to the "
            "bit) has no reading — extend the log, give hole intervals, or set "
            "caliper.beyond: nominal to take the nominal diameter there"
        )
    check_fits_caliper(case, *curve)  # the string in this log's hole (a few comparisons)
    return curve


def open_hole_diameter(case: Case, md) -> np.ndarray:
    """Open-hole diameter at each MD (m): hole intervals, caliper, or the nominal diameter.

    NaN where nothing gives one. Below the last hole interval the nominal diameter
    (``wellbore.diameter``, else the bit) applies.
    """
    depth = np.asarray(md, float)
    nominal = case.wellbore.diameter or case.bit.diameter
    out = np.full(np.shape(depth), np.nan if nominal is None else nominal, dtype=float)
    wellbore = case.wellbore
    if wellbore.hole:
        bottoms = np.array([h.md_bottom for h in wellbore.hole])
        diameters = np.array([h.diameter for h in wellbore.hole])
        index = np.searchsorted(bottoms, depth, side="left")
        inside = index < len(bottoms)
        out = np.where(inside, diameters[np.minimum(index, len(bottoms) - 1)], out)
    elif wellbore.caliper is not None:
        cal_depth, cal_diameter = _caliper(case)
        # the log's readings inside its depth range; the nominal diameter beyond it (no reading
        # is stretched past the log's ends)
        inside = (depth >= cal_depth[0]) & (depth <= cal_depth[-1])
        out = np.where(inside, np.interp(depth, cal_depth, cal_diameter), out)
    return out


def casing_diameter(case: Case, md) -> np.ndarray:
    """Inner diameter of the innermost casing at each MD, m (NaN where no casing covers it).

    A casing runs from surface to its shoe (a depth above the shoe is cased, the shoe itself is
    open hole); where several cover a depth the smallest ID is the innermost one.
    """
    depth = np.asarray(md, float)
    out = np.full(np.shape(depth), np.nan)
    for casing in case.wellbore.casing:
        covers = depth < casing.shoe_depth
        out = np.where(covers, np.fmin(out, casing.id), out)
    return out


def hole_diameter(case: Case, md) -> np.ndarray:
    """Diameter of the wall at each MD, m: the innermost casing's ID inside a casing, else the
    open hole (hole intervals, caliper or the nominal diameter); NaN where neither is given.

    Inside a casing the wall is the casing, whatever the open hole below it: the bit that drilled
    the next section is smaller than the casing it went through, and a hole interval or a caliper
    reading at a cased depth is the hole behind the casing, not the wall the string meets (a
    caliper log inside casing is ignored in favour of the casing ID).
    """
    depth = np.asarray(md, float)
    cased = casing_diameter(case, depth)
    return np.where(np.isfinite(cased), cased, open_hole_diameter(case, depth))


def wall_friction(case: Case, md) -> np.ndarray:
    """Friction factor of the wall at each MD: the innermost casing's, or the open hole's."""
    depth = np.asarray(md, float)
    friction = case.wellbore.contact.friction
    out = np.full(np.shape(depth), friction.open, dtype=float)
    inner_id = np.full(np.shape(depth), np.inf)
    for casing in case.wellbore.casing:
        mu = friction.cased if casing.friction is None else casing.friction
        covers = (depth < casing.shoe_depth) & (casing.id <= inner_id)
        out = np.where(covers, mu, out)
        inner_id = np.where(covers, casing.id, inner_id)
    return out


def is_cased(case: Case, md) -> np.ndarray:
    """True where a casing covers the MD."""
    depth = np.asarray(md, float)
    shoe = max((c.shoe_depth for c in case.wellbore.casing), default=0.0)
    return depth < shoe
