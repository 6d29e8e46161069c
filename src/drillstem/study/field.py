"""Field analysis of a drilling / vibration log (MODEL.md §12, diss. 3.2).

Stick-slip severity from the downhole rpm, severity classes (diss. Table 3.1), per-formation
statistics and box plots (diss. Fig. 3.1, 3.2), Welch's t-test between two depth intervals, and
ROP against lateral RMS acceleration with a linear fit (diss. Fig. 3.3).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .._atomic import write_atomically, write_text_atomically
from .._plotting import new_figure, save_figure
from ..case.errors import CaseError
from .logs import QUANTITIES, SI_UNITS, DrillingLog, Formation, read_tops

Classes = tuple[tuple[float, str], ...]

#: (upper bound, label) per measure, diss. Table 3.1; a value on a bound is in the higher class
SEVERITY: dict[str, Classes] = {
    "lateral_peak": ((15.0, "normal"), (35.0, "moderate"), (math.inf, "severe")),  # g
    "lateral_rms": ((2.5, "normal"), (math.inf, "severe")),  # g
    "stick_slip": ((0.5, "low"), (1.0, "moderate"), (math.inf, "severe")),  # ratio
}

M_PER_H = 1.0 / 3600.0  # m/s in one m/h

#: inputs of the vibration measures; a row missing one of those present is counted as missing
VIBRATION_INPUTS = (
    "rpm_surface",
    "rpm_downhole_min",
    "rpm_downhole_max",
    "lateral_rms",
    "lateral_peak",
)
_RPM = ("rpm_surface", "rpm_downhole_min", "rpm_downhole_max")

#: quantities summarised per formation (SI_UNITS; stick_slip a ratio, delta_rpm in rpm)
_STAT_QUANTITIES = (*[q for q in QUANTITIES if q != "depth"], "stick_slip", "delta_rpm")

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
}

_CLASS_COLOURS = {"normal": "C2", "low": "C2", "moderate": "C1", "severe": "C3"}


# ---------------------------------------------------------------- per-row measures


def _frame(log: DrillingLog | pd.DataFrame) -> pd.DataFrame:
    return log.frame if isinstance(log, DrillingLog) else log


def _need(frame: pd.DataFrame, quantities: Iterable[str], what: str) -> None:
    absent = [q for q in quantities if q not in frame.columns]
    if absent:
        raise CaseError(f"{what}: the log has no {', '.join(absent)} curve; it needs them")


def stick_slip_severity(log: DrillingLog | pd.DataFrame) -> pd.Series:
    """Stick-slip severity per row, (max − min downhole rpm) / surface rpm (a ratio; × 100 for
    %), MODEL.md §12, diss. Eq. 51.

    NaN where an input is missing, the surface rpm is not positive, or max < min downhole.
    """
    frame = _frame(log)
    _need(frame, _RPM, "stick-slip severity")
    surface = frame["rpm_surface"].where(frame["rpm_surface"] > 0)
    spread = frame["rpm_downhole_max"] - frame["rpm_downhole_min"]
    return (spread.where(spread >= 0) / surface).rename("stick_slip")


def delta_rpm(log: DrillingLog | pd.DataFrame) -> pd.Series:
    """Downhole rpm fluctuation per row, max − min downhole rpm (rpm); NaN where max < min."""
    frame = _frame(log)
    _need(frame, _RPM[1:], "downhole delta rpm")
    spread = frame["rpm_downhole_max"] - frame["rpm_downhole_min"]
    return spread.where(spread >= 0).rename("delta_rpm")


def check_classes(classes: Sequence[tuple[float, str]], name: str = "classes") -> Classes:
    """``classes`` as a tuple of (upper bound, label), bounds rising, the last +inf."""
    try:
        spec = tuple((float(upper), str(label)) for upper, label in classes)
    except (TypeError, ValueError):
        raise CaseError(f"{name}: {classes!r} — expected (upper bound, label) pairs") from None
    uppers = [u for u, _ in spec]
    if not spec or any(math.isnan(u) for u in uppers):
        raise CaseError(f"{name}: {classes!r} — expected (upper bound, label) pairs")
    if any(b <= a for a, b in zip(uppers, uppers[1:], strict=False)):
        raise CaseError(f"{name}: bounds {uppers} — expected strictly increasing bounds")
    if uppers[-1] != math.inf:
        raise CaseError(f"{name}: last bound {uppers[-1]} — expected inf (the top class is open)")
    return spec


def classify_series(values, classes: Sequence[tuple[float, str]]) -> pd.Series:
    """The class label of each value (ordered categorical); a value equal to a bound is in the
    higher class; NaN stays missing. ``classes``: (upper bound, label) pairs, as in SEVERITY."""
    spec = check_classes(classes)
    series = values if isinstance(values, pd.Series) else pd.Series(np.asarray(values, float))
    numbers = series.to_numpy(dtype=float)
    uppers = np.array([u for u, _ in spec])
    codes = np.searchsorted(uppers, numbers, side="right").clip(max=len(spec) - 1)
    codes = np.where(np.isnan(numbers), -1, codes)
    labels = [label for _, label in spec]
    categorical = pd.Categorical.from_codes(codes, categories=labels, ordered=True)
    return pd.Series(categorical, index=series.index, name=series.name)


def resolve_thresholds(thresholds: Mapping | None) -> dict[str, Classes]:
    """SEVERITY with overrides: per measure (upper, label) pairs, or the bounds alone (a list
    of numbers, one fewer than the classes), which keep the default labels."""
    result = dict(SEVERITY)
    for name, spec in (thresholds or {}).items():
        if name not in SEVERITY:
            raise CaseError(f"thresholds: {name!r} — expected one of {', '.join(SEVERITY)}")
        items = list(spec)
        if items and all(isinstance(v, int | float) for v in items):
            labels = [label for _, label in SEVERITY[name]]
            if len(items) != len(labels) - 1:
                raise CaseError(
                    f"thresholds.{name}: {items} — expected {len(labels) - 1} bound(s) "
                    f"between the classes {', '.join(labels)}"
                )
            items = [*zip([*items, math.inf], labels, strict=True)]
        result[name] = check_classes(items, f"thresholds.{name}")
    return result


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
    + intercept, with r2 and n. ``data``: the rows with stick_slip, delta_rpm and the classes.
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

    def to_dict(self) -> dict:
        """The summary as plain JSON data (no NaN or inf: those are None)."""
        return {
            "rows": int(self.rows),
            "missing": int(self.missing),
            "stick_slip": _plain(self.stick_slip),
            "lateral_rms": _plain(self.lateral_rms),
            "lateral_peak": _plain(self.lateral_peak),
            "formations": [_plain(f) for f in self.formations],
            "comparison": _plain(self.comparison),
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
        out = Path(folder)
        out.mkdir(parents=True, exist_ok=True)
        text = json.dumps(self.to_dict(), indent=2, allow_nan=False) + "\n"
        written = [write_text_atomically(out / "summary.json", text)]
        frame = self.formations_frame()
        written.append(
            write_atomically(out / "formations.csv", lambda p: frame.to_csv(p, index=False))
        )
        if self.rop_fit is not None:
            fit_text = json.dumps(_plain(self.rop_fit), indent=2, allow_nan=False) + "\n"
            written.append(write_text_atomically(out / "rop_fit.json", fit_text))
        for quantity, name in (("lateral_rms", "box_lateral_rms"), ("delta_rpm", "box_delta_rpm")):
            if quantity in self.data.columns and self.data[quantity].notna().any():
                path = out / f"{name}.png"
                self.plot_boxplot(quantity, path)
                written.append(path)
        self.plot_depth_tracks(out / "depth_tracks.png")
        written.append(out / "depth_tracks.png")
        if {"rop", "lateral_rms"} <= set(self.data.columns):
            self.plot_rop_vs_lateral(out / "rop_vs_lateral_rms.png")
            written.append(out / "rop_vs_lateral_rms.png")
        return written

    # ------------------------------------------------------------ plots

    def plot_boxplot(self, quantity: str = "lateral_rms", path=None):
        """Box plot of ``quantity`` per formation (diss. Fig. 3.1: lateral RMS; Fig. 3.2:
        delta rpm); the whole log as one box without tops."""
        if quantity not in self.data.columns:
            raise CaseError(f"box plot: the analysis has no {quantity}")
        factor, unit = _DISPLAY.get(quantity, (1.0, SI_UNITS.get(quantity, "")))
        groups, names = [], []
        for formation in self.tops or [Formation("whole log", -math.inf, math.inf)]:
            values = self._in_formation(formation)[quantity].dropna().to_numpy() * factor
            if values.size:
                groups.append(values)
                names.append(formation.name)
        fig, (ax,) = new_figure(1, max(4.0, 1.2 * len(names) + 2), 4.5)
        if groups:
            ax.boxplot(groups, tick_labels=names)
        ax.set_ylabel(f"{_label(quantity)}, {unit}")
        ax.set_title(f"{_label(quantity)} per formation — {Path(self.source).name}")
        if quantity in self.classes:
            self._threshold_lines(ax, quantity, horizontal=True)
        return save_figure(fig, path)

    def plot_depth_tracks(self, path=None):
        """Depth tracks of the inputs, stick-slip and the severity classes (depth down)."""
        tracks = self._tracks()
        fig, axes = new_figure(len(tracks) + 1, 2.0 * (len(tracks) + 1), 9.0, sharey=True)
        y = self.data.index.to_numpy(dtype=float)
        for ax, (title, quantities) in zip(axes, tracks, strict=False):
            for q in quantities:
                factor, unit = _DISPLAY.get(q, (1.0, "rpm"))
                ax.plot(self.data[q].to_numpy() * factor, y, lw=0.7, label=_label(q))
                if q in self.classes:
                    self._threshold_lines(ax, q, horizontal=False)
            ax.set_xlabel(f"{title}, {unit}", fontsize=8)
            if len(quantities) > 1:
                ax.legend(fontsize=6)
        self._class_track(axes[-1], y)
        finite = y[np.isfinite(y)]
        if finite.size:
            axes[0].set_ylim(finite.max(), finite.min())
        axes[0].set_ylabel("depth, m" if self.index == "depth" else "time, s")
        for ax in axes:
            ax.tick_params(labelsize=7)
            self._top_lines(ax)
        fig.suptitle(f"Field log — {Path(self.source).name}")
        return save_figure(fig, path)

    def plot_rop_vs_lateral(self, path=None):
        """ROP (m/h) against lateral RMS (g), in the fit interval when one was given, with the
        linear fit (diss. Fig. 3.3b)."""
        data = self.data
        if self.rop_interval is not None:
            depth = self._depth()
            data = data[(depth >= self.rop_interval[0]) & (depth <= self.rop_interval[1])]
        fig, (ax,) = new_figure(1, 6.0, 4.5)
        ax.plot(data["lateral_rms"], data["rop"] / M_PER_H, "o", ms=3, alpha=0.6)
        if self.rop_fit is not None:
            x = np.linspace(np.nanmin(data["lateral_rms"]), np.nanmax(data["lateral_rms"]), 2)
            fit = self.rop_fit
            label = f"ROP = {fit['slope']:.2f} × RMS + {fit['intercept']:.2f}, R² = {fit['r2']:.2f}"
            ax.plot(x, fit["slope"] * x + fit["intercept"], "k-", label=label)
            ax.legend(fontsize=8)
        where = ""
        if self.rop_interval is not None:
            where = f" {self.rop_interval[0]:g}–{self.rop_interval[1]:g} m"
        ax.set_xlabel("lateral RMS acceleration, g")
        ax.set_ylabel("ROP, m/h")
        ax.set_title(f"ROP against lateral vibration{where}")
        return save_figure(fig, path)

    # ------------------------------------------------------------ plot helpers

    def _depth(self) -> np.ndarray:
        return self.data["depth_m"].to_numpy(dtype=float)

    def _in_formation(self, formation: Formation) -> pd.DataFrame:
        if not math.isfinite(formation.top_m) and not math.isfinite(formation.bottom_m):
            return self.data
        depth = self._depth()
        return self.data[(depth >= formation.top_m) & (depth < formation.bottom_m)]

    def _tracks(self) -> list[tuple[str, tuple[str, ...]]]:
        candidates = [
            ("WOB", ("wob",)),
            ("rotary speed", ("rpm_surface", "rpm_downhole_min", "rpm_downhole_max")),
            ("torque", ("torque",)),
            ("ROP", ("rop",)),
            ("gamma ray", ("gamma_ray",)),
            ("sonic", ("sonic",)),
            ("lateral RMS", ("lateral_rms",)),
            ("lateral peak", ("lateral_peak",)),
            ("stick-slip", ("stick_slip",)),
        ]
        present = set(self.data.columns)
        tracks = []
        for title, quantities in candidates:
            shown = tuple(q for q in quantities if q in present and self.data[q].notna().any())
            if shown:
                tracks.append((title, shown))
        return tracks

    def _class_track(self, ax, y: np.ndarray) -> None:
        names = [n for n in self.classes if f"{n}_class" in self.data.columns]
        for k, name in enumerate(names):
            labels = self.data[f"{name}_class"]
            for label in labels.cat.categories:
                rows = (labels == label).to_numpy()
                colour = _CLASS_COLOURS.get(label, "C7")
                ax.scatter(np.full(rows.sum(), k), y[rows], s=4, marker="s", lw=0, color=colour)
        ax.set_xticks(range(len(names)), [_label(n) for n in names], rotation=90, fontsize=7)
        ax.set_xlim(-0.5, max(len(names), 1) - 0.5)
        ax.set_xlabel("classes (green/orange/red)", fontsize=8)

    def _threshold_lines(self, ax, quantity: str, horizontal: bool) -> None:
        for upper, _ in self.classes[quantity][:-1]:
            line = ax.axhline if horizontal else ax.axvline
            line(upper, color="C3", lw=0.6, ls="--")

    def _top_lines(self, ax) -> None:
        if self.index != "depth":
            return
        for formation in self.tops:
            ax.axhline(formation.top_m, color="0.5", lw=0.5, ls=":")


_LABELS = {
    "wob": "WOB",
    "rpm_surface": "surface rpm",
    "rpm_downhole_min": "downhole rpm min",
    "rpm_downhole_max": "downhole rpm max",
    "rop": "ROP",
    "lateral_rms": "lateral RMS",
    "stick_slip": "stick-slip",
    "delta_rpm": "downhole ΔRPM (max − min)",
}


def _label(quantity: str) -> str:
    return _LABELS.get(quantity, quantity.replace("_", " "))


def _stat_unit(quantity: str) -> str:
    return {"stick_slip": "-", "delta_rpm": "rpm"}.get(quantity) or SI_UNITS[quantity]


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


def _measure(data: pd.DataFrame, name: str, stats: tuple[str, ...], classes: Classes) -> dict:
    """{stat: value or None, "classes": counts} of one measure (None where absent)."""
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
    if set(_RPM[1:]) <= set(data.columns):
        data["delta_rpm"] = delta_rpm(data)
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
) -> FieldAnalysis:
    """Stick-slip, severity classes, per-formation statistics, and optionally Welch's t-test of
    ``compare_quantity`` (default lateral RMS acceleration, g) between ``compare`` =
    ((top, bottom), (top, bottom)) depth intervals in m, and the ROP-against-lateral-RMS fit over
    ``rop_interval`` = (top, bottom) m. ``tops``: formations or a tops CSV; ``thresholds``:
    overrides of SEVERITY (see ``resolve_thresholds``)."""
    classes = resolve_thresholds(thresholds)
    formations = read_tops(tops) if isinstance(tops, str | Path) else list(tops or [])
    present = set(log.frame.columns)
    if not (set(_RPM) <= present or {"lateral_rms", "lateral_peak"} & present):
        raise CaseError(
            f"{log.source}: no vibration data; expected lateral_rms, lateral_peak or the three "
            f"rpm curves (surface, downhole min and max) — the log has {', '.join(present)}"
        )
    data = _build_data(log, classes)
    if (formations or compare is not None or rop_interval is not None) and (
        "depth_m" not in data.columns
    ):
        log.depths()  # raises: a time log without depth cannot be cut by depth
    comparison = welch_test(log, compare, compare_quantity) if compare is not None else None
    fit = rop_lateral_fit(log, rop_interval) if rop_interval is not None else None
    used = [q for q in VIBRATION_INPUTS if q in present]
    if compare is not None:
        used.append(compare_quantity)
    if rop_interval is not None:
        used.append("rop")
    return FieldAnalysis(
        rows=len(data),
        missing=int(data[list(dict.fromkeys(used))].isna().any(axis=1).sum()),
        stick_slip=_measure(data, "stick_slip", ("mean", "max"), classes["stick_slip"]),
        lateral_rms=_measure(data, "lateral_rms", ("mean",), classes["lateral_rms"]),
        lateral_peak=_measure(data, "lateral_peak", ("max",), classes["lateral_peak"]),
        formations=[_formation_stats(data, f) for f in formations],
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
    )
