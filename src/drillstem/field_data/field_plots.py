"""Figures of a field analysis: box plots per formation, depth tracks, ROP against lateral RMS."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .._plotting import new_figure, save_figure
from ..case.errors import CaseError
from ..case.output_units import active_units
from .drilling_log import Formation
from .quantities import SI_UNITS

if TYPE_CHECKING:
    from .field_result import FieldAnalysis

M_PER_H = 1.0 / 3600.0  # m/s in one m/h

#: display factor and unit of the plots (SI value × factor)
_DISPLAY = {
    "wob": (1e-3, "kN"),
    "torque": (1e-3, "kN·m"),
    "rop": (3600.0, "m/h"),
    "flow_rate": (60000.0, "L/min"),
    "rpm_surface": (1.0, "rpm"),
    "gamma_ray": (1.0, "API"),
    "sonic": (1.0, "µs/ft"),
    "lateral_rms": (1.0, "g"),
    "lateral_peak": (1.0, "g"),
    "stick_slip": (1.0, "–"),
    "delta_rpm": (1.0, "rpm"),
    "mse": (1e-6, "MPa"),
    "rpm_downhole": (1.0, "rpm"),
    "ucs": (1e-6, "MPa"),
    "hook_load": (1e-3, "kN"),
    "depth": (1.0, "m"),
    "bit_depth": (1.0, "m"),
    "block_position": (1.0, "m"),
}

#: log quantity -> output quantity, for figures under ``--units field``
_FIELD_QUANTITY = {
    "wob": "force",
    "hook_load": "force",
    "torque": "torque",
    "rop": "rop",
    "flow_rate": "flow_rate",
    "mse": "stress",
    "ucs": "stress",
}

_CLASS_COLOURS = {"normal": "C2", "low": "C2", "moderate": "C1", "severe": "C3"}


def plot_boxplot(analysis: FieldAnalysis, quantity: str = "lateral_rms", path=None):
    """Box plot of ``quantity`` per formation (diss. Fig. 3.1: lateral RMS; Fig. 3.2:
    delta rpm); the whole log as one box without tops."""
    if quantity not in analysis.data.columns:
        raise CaseError(f"box plot: the analysis has no {quantity}")
    factor, unit = _display(analysis, quantity)
    groups, names = [], []
    for formation in analysis.tops or [Formation("whole log", -math.inf, math.inf)]:
        values = _in_formation(analysis, formation)[quantity].dropna().to_numpy() * factor
        if values.size:
            groups.append(values)
            names.append(formation.name)
    fig, (ax,) = new_figure(1, max(4.0, 1.2 * len(names) + 2), 4.5)
    if groups:
        ax.boxplot(groups, tick_labels=names)
    ax.set_ylabel(f"{_label(quantity)}, {unit}")
    ax.set_title(f"{_label(quantity)} per formation — {_name(analysis)}")
    if quantity in analysis.classes:
        _threshold_lines(analysis, ax, quantity, horizontal=True, factor=factor)
    return save_figure(fig, path)


def plot_depth_tracks(analysis: FieldAnalysis, path=None):
    """Depth tracks of the inputs, stick-slip, MSE and the severity classes (depth down), in
    the units of the log file where it gave them. Each curve is drawn through its own non-null
    rows, so that curves recorded on different rows (surface, MWD) are drawn across the gaps;
    severity thresholds are drawn only where they fall inside the data's range."""
    tracks = _tracks(analysis)
    states = "rig_state" in analysis.data.columns
    panels = len(tracks) + 1 + int(states)
    fig, axes = new_figure(panels, 2.0 * panels, 9.0, sharey=True)
    depth_factor, depth_unit = _depth_display(analysis)
    y = analysis.data.index.to_numpy(dtype=float)
    if analysis.index == "depth":
        y = y * depth_factor
    else:
        y = (y - (y.min() if y.size else 0.0)) / 3600.0  # hours from the first row
    for ax, (title, quantities) in zip(axes, tracks, strict=False):
        units = []
        for q in quantities:
            factor, unit = _display(analysis, q)
            units.append(unit)
            x = analysis.data[q].to_numpy(dtype=float) * factor
            ok = np.isfinite(x) & np.isfinite(y)
            ax.plot(x[ok], y[ok], lw=0.7, label=_label(q))
            if q in analysis.classes:
                _threshold_lines(analysis, ax, q, horizontal=False, factor=factor)
        ax.set_xlabel(f"{title}, {' / '.join(dict.fromkeys(units))}", fontsize=8)
        if len(quantities) > 1:
            ax.legend(fontsize=6)
    _class_track(analysis, axes[len(tracks)], y)
    if states:
        _state_track(analysis, axes[-1], y)
    finite = y[np.isfinite(y)]
    if finite.size:
        axes[0].set_ylim(finite.max(), finite.min())
    axes[0].set_ylabel(
        f"depth, {depth_unit}" if analysis.index == "depth" else "time from the first row, h"
    )
    for ax in axes:
        ax.tick_params(labelsize=7)
        _top_lines(analysis, ax, depth_factor)
    fig.suptitle(f"Field log — {_name(analysis)}")
    return save_figure(fig, path)


def _name(analysis: FieldAnalysis) -> str:
    name = Path(analysis.source).name
    if analysis.section is not None:
        name += f", section {analysis.section}"
    return name


def _display(analysis: FieldAnalysis, quantity: str) -> tuple[float, str]:
    """(factor from SI, unit) of a quantity in the figures: the file's unit where it gave one,
    else the default of ``_DISPLAY``."""
    from .log_units import is_unitless, unit_factor

    chosen = _FIELD_QUANTITY.get(quantity)
    if chosen is not None and active_units().is_field:  # --units field: oilfield units
        units = active_units()
        return units.factor(chosen), units.label(chosen)
    unit = analysis.units.get(quantity, "")
    if unit and not is_unitless(unit) and quantity in SI_UNITS and quantity != "gamma_ray":
        try:
            return 1.0 / unit_factor(quantity, unit, quantity), unit
        except CaseError:
            pass
    return _DISPLAY.get(quantity, (1.0, SI_UNITS.get(quantity, "")))


def _depth_display(analysis: FieldAnalysis) -> tuple[float, str]:
    from .log_units import is_unitless, unit_factor

    if active_units().is_field:
        return active_units().factor("length"), active_units().label("length")
    unit = analysis.units.get("depth", "")
    if unit and not is_unitless(unit):
        try:
            return 1.0 / unit_factor("depth", unit, "depth"), unit
        except CaseError:
            pass
    return 1.0, "m"


def plot_rop_vs_lateral(analysis: FieldAnalysis, path=None):
    """ROP (m/h) against lateral RMS (g), in the fit interval when one was given, with the
    linear fit (diss. Fig. 3.3b)."""
    data = analysis.analysed
    if analysis.rop_interval is not None:
        depth = data["depth_m"].to_numpy(dtype=float)
        data = data[(depth >= analysis.rop_interval[0]) & (depth <= analysis.rop_interval[1])]
    units = active_units()
    per_hour = units.to(M_PER_H, "rop")  # one m/h in the output unit of ROP
    fig, (ax,) = new_figure(1, 6.0, 4.5)
    ax.plot(data["lateral_rms"], data["rop"] / M_PER_H * per_hour, "o", ms=3, alpha=0.6)
    if analysis.rop_fit is not None:
        x = np.linspace(np.nanmin(data["lateral_rms"]), np.nanmax(data["lateral_rms"]), 2)
        fit = analysis.rop_fit
        slope, intercept = fit["slope"] * per_hour, fit["intercept"] * per_hour
        label = f"ROP = {slope:.2f} × RMS + {intercept:.2f}, R² = {fit['r2']:.2f}"
        ax.plot(x, slope * x + intercept, "k-", label=label)
        ax.legend(fontsize=8)
    where = ""
    if analysis.rop_interval is not None:
        top, bottom = (units.to(v, "length") for v in analysis.rop_interval)
        where = f" {top:g}–{bottom:g} {units.label('length')}"
    ax.set_xlabel("lateral RMS acceleration, g")
    ax.set_ylabel(units.axis("ROP", "rop"))
    ax.set_title(f"ROP against lateral vibration{where}")
    return save_figure(fig, path)


# ------------------------------------------------------------ plot helpers


def _depth(analysis: FieldAnalysis) -> np.ndarray:
    return analysis.data["depth_m"].to_numpy(dtype=float)


def _in_formation(analysis: FieldAnalysis, formation: Formation) -> pd.DataFrame:
    data = analysis.analysed  # the rows in the rig states analysed
    if not math.isfinite(formation.top_m) and not math.isfinite(formation.bottom_m):
        return data
    depth = data["depth_m"].to_numpy(dtype=float)
    return data[(depth >= formation.top_m) & (depth < formation.bottom_m)]


def _tracks(analysis: FieldAnalysis) -> list[tuple[str, tuple[str, ...]]]:
    candidates = [
        ("WOB", ("wob",)),
        ("rotary speed", ("rpm_surface", "rpm_downhole", "rpm_downhole_min", "rpm_downhole_max")),
        ("torque", ("torque",)),
        ("ROP", ("rop",)),
        ("gamma ray", ("gamma_ray",)),
        ("sonic", ("sonic",)),
        ("lateral RMS", ("lateral_rms",)),
        ("lateral peak", ("lateral_peak",)),
        ("stick-slip", ("stick_slip",)),
        ("flow", ("flow_rate",)),
        ("MSE", ("mse",)),
        ("hook load", ("hook_load",)),
        ("block position", ("block_position",)),
    ]
    if analysis.index == "time":  # the time → depth link: hole and bit depth against time
        candidates.insert(0, ("hole / bit depth", ("depth", "bit_depth")))
    present = set(analysis.data.columns)
    tracks = []
    for title, quantities in candidates:
        shown = tuple(q for q in quantities if q in present and analysis.data[q].notna().any())
        if shown:
            tracks.append((title, shown))
    return tracks


def _class_track(analysis: FieldAnalysis, ax, y: np.ndarray) -> None:
    names = [n for n in analysis.classes if f"{n}_class" in analysis.data.columns]
    for k, name in enumerate(names):
        labels = analysis.data[f"{name}_class"]
        for label in labels.cat.categories:
            rows = (labels == label).to_numpy()
            colour = _CLASS_COLOURS.get(label, "C7")
            ax.scatter(np.full(rows.sum(), k), y[rows], s=4, marker="s", lw=0, color=colour)
    ax.set_xticks(range(len(names)), [_label(n) for n in names], rotation=90, fontsize=7)
    ax.set_xlim(-0.5, max(len(names), 1) - 0.5)
    ax.set_xlabel("classes (green/orange/red)", fontsize=8)


_STATE_COLOURS = {
    "rotary_drilling": "C2",
    "slide_drilling": "C8",
    "reaming": "C1",
    "rotating_off_bottom": "C4",
    "circulating": "C9",
    "tripping_in": "C0",
    "tripping_out": "C6",
    "in_slips": "C3",
    "unknown": "C7",
}


def _state_track(analysis: FieldAnalysis, ax, y: np.ndarray) -> None:
    """The rig state of every row: one column per state, a mark where the row is in it."""
    from ..well.rig_state import STATES

    labels = analysis.data["rig_state"].astype(object).to_numpy()
    for k, state in enumerate(STATES):
        rows = labels == state
        ax.scatter(
            np.full(rows.sum(), k), y[rows], s=4, marker="s", lw=0, color=_STATE_COLOURS[state]
        )
    ax.set_xticks(
        range(len(STATES)), [s.replace("_", " ") for s in STATES], rotation=90, fontsize=6
    )
    ax.set_xlim(-0.5, len(STATES) - 0.5)
    ax.set_xlabel("rig state", fontsize=8)


def _threshold_lines(
    analysis: FieldAnalysis, ax, quantity: str, horizontal: bool, factor: float = 1.0
) -> None:
    """The class bounds as dashed lines, without changing the axis the data set: a bound
    beyond the data (15 g over a log peaking at 1.6 g) is not drawn."""
    limits = ax.get_ylim() if horizontal else ax.get_xlim()
    low, high = min(limits), max(limits)
    for upper, _ in analysis.classes[quantity][:-1]:
        value = upper * factor
        if low <= value <= high:
            line = ax.axhline if horizontal else ax.axvline
            line(value, color="C3", lw=0.6, ls="--")
    (ax.set_ylim if horizontal else ax.set_xlim)(limits)


def _top_lines(analysis: FieldAnalysis, ax, depth_factor: float = 1.0) -> None:
    if analysis.index != "depth":
        return
    for formation in analysis.tops:
        ax.axhline(formation.top_m * depth_factor, color="0.5", lw=0.5, ls=":")


_LABELS = {
    "depth": "hole depth",
    "wob": "WOB",
    "rpm_surface": "surface rpm",
    "rpm_downhole_min": "downhole rpm min",
    "rpm_downhole_max": "downhole rpm max",
    "rop": "ROP",
    "lateral_rms": "lateral RMS",
    "stick_slip": "stick-slip",
    "delta_rpm": "downhole ΔRPM (max − min)",
    "rpm_downhole": "downhole (collar) rpm",
    "mse": "MSE",
}


def _label(quantity: str) -> str:
    return _LABELS.get(quantity, quantity.replace("_", " "))
