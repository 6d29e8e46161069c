"""The statistics of a field analysis's rows: the measures and classes per row, per-formation
statistics, Welch's t-test between two depth intervals, ROP against lateral RMS."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..case.errors import CaseError
from .drilling_log import DrillingLog, Formation
from .field_plots import M_PER_H
from .field_result import _STAT_QUANTITIES, _number
from .severity import (
    _RPM,
    Classes,
    _need,
    classify_series,
    delta_rpm,
    stick_slip_severity,
)


def _class_counts(labels: pd.Series) -> dict[str, int]:
    counts = labels.value_counts(dropna=True)
    return {str(label): int(counts.get(label, 0)) for label in labels.cat.categories}


def _measure(
    data: pd.DataFrame, name: str, stats: tuple[str, ...], classes: Classes
) -> dict | None:
    """{stat: value or None, "classes": counts} of one measure; None without its curve."""
    if name not in data.columns:
        return None  # no curve, no classes
    labels = data.get(f"{name}_class")
    result: dict = {}
    for stat in stats:
        if name not in data.columns or data[name].notna().sum() == 0:
            result[stat] = None
        else:
            result[stat] = _number(getattr(data[name], stat)())
    if labels is None:
        return {**result, "classes": {label: 0 for _, label in classes}}
    return {**result, "classes": _class_counts(labels)}


def _build_data(log: DrillingLog, classes: dict[str, Classes]) -> pd.DataFrame:
    """The log's rows with depth_m, stick_slip, delta_rpm and the <measure>_class columns. The
    log's columns are shared, not copied (a shallow copy: only columns are added to it)."""
    data = log.frame.copy(deep=False)
    if log.index == "depth":
        data["depth_m"] = data.index.to_numpy(dtype=float)
    elif "depth" in data.columns:
        data["depth_m"] = data["depth"].to_numpy(dtype=float)
    if set(_RPM) <= set(data.columns):
        data["stick_slip"] = stick_slip_severity(data)
    elif {"rpm_downhole_p2p", "rpm_surface"} <= set(data.columns):
        # the vendor's peak-to-peak rpm is max − min downhole rpm (log_columns.CONVERSIONS)
        surface = data["rpm_surface"].where(data["rpm_surface"] > 0)
        spread = data["rpm_downhole_p2p"]
        data["stick_slip"] = spread.where(spread >= 0) / surface
    elif "stick_slip_index" in data.columns:
        # SSI = (max − min) / (2 mean downhole rpm), mean taken as the surface rpm
        data["stick_slip"] = 2.0 * data["stick_slip_index"].where(data["stick_slip_index"] >= 0)
    if set(_RPM[1:]) <= set(data.columns):
        data["delta_rpm"] = delta_rpm(data)
    elif "rpm_downhole_p2p" in data.columns:
        data["delta_rpm"] = data["rpm_downhole_p2p"].where(data["rpm_downhole_p2p"] >= 0)
    for name, spec in classes.items():
        if name in data.columns:
            data[f"{name}_class"] = classify_series(data[name], spec)
    return data


def _formation_stats(data: pd.DataFrame, formation: Formation) -> dict:
    depth = data["depth_m"].to_numpy(dtype=float)
    rows = data[(depth >= formation.top_m) & (depth < formation.bottom_m)]
    present = [q for q in _STAT_QUANTITIES if q in data.columns]
    return {
        "name": formation.name,
        "top_m": formation.top_m,
        "bottom_m": formation.bottom_m,
        "rows": len(rows),
        "mean": {q: _number(rows[q].mean()) if len(rows) else None for q in present},
        "median": {q: _number(rows[q].median()) if len(rows) else None for q in present},
    }


def _interval_pair(interval, name: str) -> tuple[float, float]:
    try:
        top, bottom = (float(v) for v in interval)
    except (TypeError, ValueError):
        raise CaseError(f"{name}: {interval!r} — expected (top, bottom) in m") from None
    if not (math.isfinite(top) and math.isfinite(bottom) and bottom > top):
        raise CaseError(f"{name}: {interval!r} — expected finite (top, bottom) with bottom > top")
    return top, bottom


def welch_test(log: DrillingLog, compare, quantity: str = "lateral_rms") -> dict:
    """Welch's t-test (unequal variances) of ``quantity`` between two depth intervals
    ((top, bottom), (top, bottom)) in m: {t, p}, t positive when the first mean is higher."""
    from scipy import stats

    try:
        first, second = compare
    except (TypeError, ValueError):
        raise CaseError(f"compare: {compare!r} — expected two (top, bottom) intervals") from None
    if quantity not in log.frame.columns:
        raise CaseError(f"compare: the log has no {quantity} curve to compare")
    samples = []
    for interval in (first, second):
        top, bottom = _interval_pair(interval, "compare")
        values = log.interval(top, bottom).frame[quantity].dropna().to_numpy()
        if values.size < 2:
            raise CaseError(
                f"compare interval {top:g}–{bottom:g} m: {values.size} row(s) with {quantity}; "
                f"Welch's t-test needs at least 2 on each side"
            )
        samples.append(values)
    if all(np.ptp(s) == 0 for s in samples):
        raise CaseError(f"compare: {quantity} is constant in both intervals; no t-test possible")
    result = stats.ttest_ind(samples[0], samples[1], equal_var=False)
    return {"t": float(result.statistic), "p": float(result.pvalue)}


def rop_lateral_fit(log: DrillingLog, interval) -> dict:
    """Linear fit ROP (m/h) = slope × lateral RMS (g) + intercept over a depth interval (m):
    {slope (m/h per g), intercept (m/h), r2, n}; CaseError when there is nothing to fit."""
    from scipy import stats

    top, bottom = _interval_pair(interval, "rop_interval")
    _need(log.frame, ("rop", "lateral_rms"), "ROP fit")
    rows = log.interval(top, bottom).frame[["lateral_rms", "rop"]].dropna()
    if len(rows) < 3:
        raise CaseError(
            f"rop_interval {top:g}–{bottom:g} m: {len(rows)} row(s) with both ROP and lateral "
            f"RMS — no data to fit (need at least 3)"
        )
    x = rows["lateral_rms"].to_numpy()
    if np.ptp(x) == 0:
        raise CaseError(f"rop_interval {top:g}–{bottom:g} m: lateral RMS is constant; no fit")
    fit = stats.linregress(x, rows["rop"].to_numpy() / M_PER_H)
    return {
        "slope": float(fit.slope),
        "intercept": float(fit.intercept),
        "r2": float(fit.rvalue**2),
        "n": len(rows),
    }
