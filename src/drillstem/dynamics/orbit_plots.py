"""Orbit plots of a time run: the lateral orbit (y, z) of each probe inside its hole circle.

Each probe gets one square axis (equal aspect) with the orbit in mm, measured from the hole axis,
and the circle that the node's centre reaches when the string touches the wall: radius = hole
radius − outer radius = the clearance, centred on the hole axis. The clearance is written on the
axis. The limits take in both the circle and the whole orbit, so an excursion past the wall
(penetration) stays visible.
"""

from __future__ import annotations

import math
from pathlib import Path

from .series_checks import finite_number, finite_series, same_length

MM_PER_M = 1e3
PLOTS_PER_ROW = 4
MARGIN = 1.1  # axis half-width / largest of clearance and orbit radius


def plot_orbits(probes, path: str | Path | None = None):
    """Draw one orbit plot per probe; save it to ``path`` (PNG, atomically) where given.

    ``probes``: a non-empty list of objects or dicts with ``depth_m`` (m), ``y_m`` and ``z_m``
    (lateral displacements from the hole axis, m, series of one length) and ``clearance_m``
    (hole radius − outer radius, m, > 0). Returns the matplotlib figure (closed once saved).
    """
    checked = [_checked_probe(i, probe) for i, probe in enumerate(_as_list(probes))]

    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    from .._plotting import save_figure

    ncols = min(len(checked), PLOTS_PER_ROW)
    nrows = math.ceil(len(checked) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.0 * ncols, 4.0 * nrows), squeeze=False)
    flat = axes.ravel()
    for ax, (depth, y, z, clearance) in zip(flat, checked, strict=False):
        y_mm, z_mm, clearance_mm = y * MM_PER_M, z * MM_PER_M, clearance * MM_PER_M
        ax.plot(y_mm, z_mm, lw=0.8, color="C0", label="orbit")
        hole = Circle((0.0, 0.0), clearance_mm, fill=False, color="k", ls="--", lw=1.0, zorder=3)
        hole.set_label("hole")  # dashed and on top: an orbit riding the wall does not hide it
        ax.add_patch(hole)
        ax.plot([0.0], [0.0], "+", color="0.5", label="hole axis")
        reach = max(clearance_mm, float(max(abs(y_mm).max(), abs(z_mm).max()))) * MARGIN
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("y (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_title(f"{depth:g} m")
        ax.text(
            0.03,
            0.97,
            f"clearance {clearance_mm:.3g} mm",
            transform=ax.transAxes,
            va="top",
            fontsize=8,
        )
    for ax in flat[len(checked) :]:
        ax.remove()
    fig.tight_layout()
    try:
        return save_figure(fig, path)
    except BaseException:
        plt.close(fig)  # a failed save leaves no open figure behind
        raise


def _as_list(probes) -> list:
    if isinstance(probes, dict) or not hasattr(probes, "__len__"):
        raise ValueError(f"probes: expected a list of probes, got {type(probes).__name__}")
    if len(probes) == 0:
        raise ValueError("probes: expected at least one probe, got none")
    return list(probes)


def _field(i: int, probe, name: str):
    if isinstance(probe, dict):
        if name not in probe:
            raise ValueError(f"probes[{i}].{name}: missing")
        return probe[name]
    if not hasattr(probe, name):
        raise ValueError(f"probes[{i}].{name}: missing")
    return getattr(probe, name)


def _checked_probe(i: int, probe):
    depth = finite_number(f"probes[{i}].depth_m", _field(i, probe, "depth_m"), unit="m")
    y = finite_series(f"probes[{i}].y_m", _field(i, probe, "y_m"), unit="m")
    z = finite_series(f"probes[{i}].z_m", _field(i, probe, "z_m"), unit="m")
    same_length(**{f"probes[{i}].y_m": y, f"probes[{i}].z_m": z})
    clearance = finite_number(f"probes[{i}].clearance_m", _field(i, probe, "clearance_m"), unit="m")
    if clearance <= 0.0:
        raise ValueError(f"probes[{i}].clearance_m: {clearance:g} m; expected > 0 m")
    return depth, y, z, clearance
