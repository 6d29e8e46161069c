"""Field analysis of a drilling / vibration log (diss. 3.2; docs/analyses/field.md).

Stick-slip severity from the downhole rpm, severity classes (diss. Table 3.1), per-formation
statistics and box plots (diss. Fig. 3.1, 3.2), Welch's t-test between two depth intervals, and
ROP against lateral RMS acceleration with a linear fit (diss. Fig. 3.3). A log without
vibration curves still gets the statistics, MSE along depth (with the bit diameter) and the ROP
fit to WOB and rpm (``drilling``). A log of several sections is analysed per section
(``analyse_sections``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..case.errors import CaseError
from .field_plots import M_PER_H
from .field_summary import (
    _columns,
    _dropped,
    _mse_summary,
    _nonzero,
    _state_counts,
    _time_summary,
)
from .logs import DrillingLog, Formation
from .quantities import QUANTITIES, SI_UNITS
from .rig_state import DRILLING_STATES, STATES, RigStates, detect_rig_states
from .severity import (
    _RPM,
    SEVERITY,
    VIBRATION_INPUTS,
    Classes,
    _need,
    classify_series,
    delta_rpm,
    resolve_thresholds,
    stick_slip_severity,
)
from .stands import stand_statistics
from .tops import read_tops

#: quantities summarised per formation (SI_UNITS; stick_slip a ratio, delta_rpm in rpm)
_STAT_QUANTITIES = (
    *[q for q in QUANTITIES if q not in ("depth", "bit_depth", "block_position")],
    "stick_slip",
    "delta_rpm",
    "mse",
)


# ---------------------------------------------------------------- the analysis


@dataclass
class FieldAnalysis:
    """The field analysis of a log.

    ``stick_slip`` {mean, max, classes}, ``lateral_rms`` {mean, classes} (g),
    ``lateral_peak`` {max, classes} (g): classes are counts per label; a row missing the value
    is left out of that measure only; None where the log lacks the curve. ``missing``: rows
    missing any of the used quantities. ``formations``: per formation {name, top_m, bottom_m,
    rows, mean, median} with the means and medians in SI_UNITS. ``comparison``: Welch's t-test
    {t, p} of ``compare_quantity``; ``rop_fit``: ROP (m/h) = slope (m/h per g) × lateral RMS (g)
    + intercept, with r2 and n, or without lateral RMS the power law of ``drilling``
    (``against``: ``"lateral_rms"`` or ``"wob_rpm"``). ``mse``: {rows, median_mpa, mean_mpa, …}
    or None; ``rpm_check``: surface against downhole rpm medians; ``warnings`` and ``notes``:
    the reader's and the analysis's; ``units``: each quantity's unit in the file (the figures
    use them); ``section``: its number when the log has several. ``data``: the rows with
    stick_slip, delta_rpm, mse and the classes.
    """

    rows: int
    missing: int
    stick_slip: dict
    lateral_rms: dict
    lateral_peak: dict
    formations: list[dict]
    comparison: dict | None
    rop_fit: dict | None
    data: pd.DataFrame = field(repr=False)
    tops: list[Formation] = field(default_factory=list)
    classes: dict[str, Classes] = field(default_factory=lambda: dict(SEVERITY))
    compare_quantity: str = "lateral_rms"
    compare_intervals: tuple | None = None
    rop_interval: tuple[float, float] | None = None
    source: str = ""
    index: str = "depth"
    mse: dict | None = None
    rpm_check: dict | None = None
    missing_by_quantity: dict[str, int] = field(default_factory=dict)
    invalid_by_quantity: dict[str, int] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    units: dict[str, str] = field(default_factory=dict)
    section: int | None = None
    depth_range_m: tuple[float, float] | None = None
    rig_state: RigStates | None = None
    states: tuple[str, ...] = DRILLING_STATES
    columns: list[dict] = field(default_factory=list)
    dropped_rows: list[dict] = field(default_factory=list)
    time: dict | None = None
    stands: list[dict] | None = None

    @property
    def analysed(self) -> pd.DataFrame:
        """The rows in the selected rig states (``states``): those the statistics used."""
        if "analysed" not in self.data.columns:
            return self.data
        return self.data[self.data["analysed"].to_numpy(dtype=bool)]

    def to_dict(self) -> dict:
        """The summary as plain JSON data (no NaN or inf: those are None)."""
        rig = self.rig_state.to_dict() if self.rig_state is not None else None
        return {
            "section": self.section,
            "depth_range_m": _plain(self.depth_range_m),
            "index": self.index,
            "columns": _plain(self.columns),
            "dropped_rows": _plain(self.dropped_rows),
            "rig_state": _plain(rig),
            "states_analysed": list(self.states),
            "rows_analysed": int(len(self.analysed)),
            "time": _plain(self.time),
            "stands": _plain(self.stands),
            "rows": int(self.rows),
            "missing": int(self.missing),
            "missing_by_quantity": dict(self.missing_by_quantity),
            "invalid_by_quantity": dict(self.invalid_by_quantity),
            "stick_slip": _plain(self.stick_slip),
            "lateral_rms": _plain(self.lateral_rms),
            "lateral_peak": _plain(self.lateral_peak),
            "formations": [_plain(f) for f in self.formations],
            "comparison": _plain(self.comparison),
            "rop_fit": _plain(self.rop_fit),
            "mse": _plain(self.mse),
            "rpm_check": _plain(self.rpm_check),
            "warnings": list(self.warnings),
            "notes": list(self.notes),
        }

    def formations_frame(self) -> pd.DataFrame:
        """One row per formation: name, top_m, bottom_m, rows, then ``<q>_mean [unit]`` and
        ``<q>_median [unit]`` in SI_UNITS."""
        records = []
        for stats in self.formations:
            record = {k: stats[k] for k in ("name", "top_m", "bottom_m", "rows")}
            for q in _STAT_QUANTITIES:
                if q in stats["mean"]:
                    unit = _stat_unit(q)
                    record[f"{q}_mean [{unit}]"] = stats["mean"][q]
                    record[f"{q}_median [{unit}]"] = stats["median"][q]
            records.append(record)
        if not records:
            return pd.DataFrame(columns=["name", "top_m", "bottom_m", "rows"])
        return pd.DataFrame(records)

    def write_report(self, folder: str | Path) -> list[Path]:
        """Write summary.json, formations.csv, rop_fit.json (if fitted) and the figures
        (box plots per formation, depth tracks, ROP against lateral RMS) into ``folder``."""
        from .field_report import write_report

        return write_report(self, folder)

    # ------------------------------------------------------------ plots (field_plots)

    def plot_boxplot(self, quantity: str = "lateral_rms", path=None):
        """Box plot of ``quantity`` per formation (see ``field_plots.plot_boxplot``)."""
        from .field_plots import plot_boxplot

        return plot_boxplot(self, quantity, path)

    def plot_depth_tracks(self, path=None):
        """Depth tracks of the inputs, stick-slip and the classes (``field_plots``)."""
        from .field_plots import plot_depth_tracks

        return plot_depth_tracks(self, path)

    def plot_rop_vs_lateral(self, path=None):
        """ROP against lateral RMS with the fit (see ``field_plots.plot_rop_vs_lateral``)."""
        from .field_plots import plot_rop_vs_lateral

        return plot_rop_vs_lateral(self, path)


def _stat_unit(quantity: str) -> str:
    return {"stick_slip": "-", "delta_rpm": "rpm", "mse": "Pa"}.get(quantity) or SI_UNITS[quantity]


def _plain(value):
    """JSON-ready copy: numpy numbers to Python, NaN and inf to None."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, bool | str) or value is None:
        return value
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        number = float(value)
        return number if math.isfinite(number) else None
    return value


def _number(value) -> float | None:
    number = float(value)
    return number if math.isfinite(number) else None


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
    """The log's rows with depth_m, stick_slip, delta_rpm and the <measure>_class columns."""
    data = log.frame.copy()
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


def analyse_field(
    log: DrillingLog,
    tops: Sequence[Formation] | str | Path | None = None,
    thresholds: Mapping | None = None,
    compare=None,
    rop_interval=None,
    compare_quantity: str = "lateral_rms",
    bit_diameter=None,
    mse_efficiency: float = 0.35,
    states: Sequence[str] | None = None,
    rig_state: Mapping | None = None,
) -> FieldAnalysis:
    """Stick-slip, severity classes, per-formation statistics, and optionally Welch's t-test of
    ``compare_quantity`` (default lateral RMS acceleration, g) between ``compare`` =
    ((top, bottom), (top, bottom)) depth intervals in m, and the ROP fit over ``rop_interval`` =
    (top, bottom) m: against lateral RMS, or without it against WOB and rpm (``drilling``; on
    a log without vibration curves also over the whole log). ``tops``: formations or a tops
    CSV; ``thresholds``: overrides of SEVERITY (see ``resolve_thresholds``); ``bit_diameter``
    (m, or hole sections ((top, bottom, diameter), …) m; None: the log's bit size curve)
    and ``mse_efficiency`` (E_m): MSE along the log. Every row gets a rig state
    (``rig_state``: thresholds of ``RigStateThresholds``); the statistics, fits, MSE summary
    and severity classes use the rows in ``states`` (default the drilling states)."""
    from .drilling import mse_along, rop_drilling_fit, rpm_check

    selected = tuple(DRILLING_STATES if states is None else states)
    for name in selected:
        if name not in STATES:
            raise CaseError(f"states: {name!r} is not a rig state; expected {', '.join(STATES)}")
    rig = detect_rig_states(log.frame, log.index, rig_state)
    mask = rig.labels.isin(selected).to_numpy()
    full = log
    log = log if mask.all() else log._subset(mask)  # no copy when every row is analysed
    classes = resolve_thresholds(thresholds)
    formations = read_tops(tops) if isinstance(tops, str | Path) else list(tops or [])
    present = set(log.frame.columns)
    if not present:
        raise CaseError(
            f"{log.source}: no curve of the log is a known quantity; map them (--map) to "
            f"{', '.join(q for q in QUANTITIES if q != 'depth')}"
        )
    warnings, notes = list(getattr(log, "warnings", [])), list(getattr(log, "notes", []))
    vibration = set(_RPM) <= present or bool({"lateral_rms", "lateral_peak"} & present)
    vibration = vibration or {"rpm_downhole_p2p", "rpm_surface"} <= present
    vibration = vibration or "stick_slip_index" in present
    if not vibration:
        notes.append(
            "no vibration curves (lateral RMS or peak, downhole min and max rpm): statistics, "
            "MSE and the ROP fit only"
        )
    data = _build_data(full, classes)
    data["rig_state"] = rig.labels.array  # categorical: a byte a row
    data["analysed"] = mask
    depth = data["depth_m"].to_numpy(dtype=float) if "depth_m" in data.columns else None
    mse, mse_summary, mse_note = mse_along(full.frame, bit_diameter, mse_efficiency, depth)
    if mse is not None:
        data["mse"] = mse.to_numpy()
        mse_summary = _mse_summary(data.loc[mask, "mse"].to_numpy(float), mse_summary)
    used_data = data[mask]
    if mse_note and (not vibration or bit_diameter is not None):
        notes.append(mse_note)
    if (formations or compare is not None or rop_interval is not None) and (
        "depth_m" not in data.columns
    ):
        log.depths()  # raises: a time log without depth cannot be cut by depth
    comparison = welch_test(log, compare, compare_quantity) if compare is not None else None
    fit = None
    if rop_interval is not None and "lateral_rms" in present:
        fit = {"against": "lateral_rms", **rop_lateral_fit(log, rop_interval)}
    elif rop_interval is not None:
        interval = _interval_pair(rop_interval, "rop_interval")
        fit = rop_drilling_fit(log.frame, interval, log.depths())
    elif not vibration and {"wob", "rpm_surface", "rop"} <= present:
        try:
            fit = rop_drilling_fit(log.frame)
        except CaseError as exc:
            notes.append(str(exc))
    if fit is not None:
        fit["states"] = list(selected)
    rpm_summary, rpm_warning = rpm_check(log.frame)
    if rpm_warning:
        warnings.append(rpm_warning)
    used = [q for q in VIBRATION_INPUTS if q in present]
    if not vibration:
        used = [q for q in ("wob", "rpm_surface", "torque", "rop") if q in present]
    if compare is not None:
        used.append(compare_quantity)
    if rop_interval is not None:
        used.append("rop")
    if not mask.any():
        warnings.append(
            f"{full.source}: no row is in the rig states analysed ({', '.join(selected)}); "
            f"rows per state: {_nonzero(rig.counts)} — choose others with --states"
        )
    return FieldAnalysis(
        rows=len(data),
        missing=int(used_data[list(dict.fromkeys(used))].isna().any(axis=1).sum()),
        stick_slip=_measure(used_data, "stick_slip", ("mean", "max"), classes["stick_slip"]),
        lateral_rms=_measure(used_data, "lateral_rms", ("mean",), classes["lateral_rms"]),
        lateral_peak=_measure(used_data, "lateral_peak", ("max",), classes["lateral_peak"]),
        formations=[
            {**_formation_stats(used_data, f), "rig_state_counts": _state_counts(data, f)}
            for f in formations
        ],
        comparison=comparison,
        rop_fit=fit,
        data=data,
        tops=formations,
        classes=classes,
        compare_quantity=compare_quantity,
        compare_intervals=tuple(compare) if compare is not None else None,
        rop_interval=_interval_pair(rop_interval, "rop_interval") if rop_interval else None,
        source=log.source,
        index=log.index,
        mse=mse_summary,
        rpm_check=rpm_summary,
        missing_by_quantity=dict(log.missing),
        invalid_by_quantity=dict(getattr(log, "invalid", {})),
        warnings=warnings,
        notes=notes,
        units=dict(getattr(log, "units", {})),
        rig_state=rig,
        states=selected,
        columns=_columns(full, mask),
        dropped_rows=_dropped(full),
        time=_time_summary(full) if full.index == "time" else None,
        stands=stand_statistics(full.frame, rig.labels) if full.index == "time" else None,
    )
