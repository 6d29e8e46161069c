"""Drilling and vibration logs (LAS 2.0 or CSV) read into SI, and formation tops.

A log is read once: each curve is matched to a quantity by its mnemonic (``DEFAULT_MNEMONICS``
or a user map), its unit is converted to ``SI_UNITS`` with pint, nulls (−999.25 or the file's
``NULL``) become NaN and are counted. Oilfield unit spellings (``KLBF``, ``F/HR``, ``KFT.LBF``,
``GPM``, ``GAPI``, ``US/F``, …) are mapped to pint expressions first. A curve without a unit is
taken to be in ``SI_UNITS`` already.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..case.errors import CaseError
from .log_files import _Curve, _read_csv, _read_las
from .log_units import unit_factor
from .quantities import DEFAULT_MNEMONICS, QUANTITIES, TIME_MNEMONICS


@dataclass
class DrillingLog:
    """A log in SI: ``frame`` is indexed by depth in m (``depth_m``) or time in s (``time_s``);
    its columns are the quantities present, in ``SI_UNITS``; ``missing`` counts the nulls of
    each quantity; ``index`` is ``"depth"`` or ``"time"``."""

    frame: pd.DataFrame
    missing: dict[str, int]
    source: str
    index: str

    def depths(self) -> np.ndarray:
        """Measured depth of every row, m (the index, or the depth curve of a time log)."""
        if self.index == "depth":
            return self.frame.index.to_numpy(dtype=float)
        if "depth" not in self.frame.columns:
            raise CaseError(
                f"{self.source}: the log is indexed by time and has no depth curve "
                f"(tried {', '.join(DEFAULT_MNEMONICS['depth'])}); a depth interval needs one"
            )
        return self.frame["depth"].to_numpy(dtype=float)

    def interval(self, top_m: float, bottom_m: float) -> DrillingLog:
        """The rows with ``top_m ≤ depth ≤ bottom_m`` (m); CaseError if there are none."""
        top, bottom = float(top_m), float(bottom_m)
        if not (math.isfinite(top) and not math.isnan(bottom) and bottom >= top):
            raise CaseError(
                f"interval {top_m}–{bottom_m} m: expected a finite top above a bottom ≥ top"
            )
        depth = self.depths()
        mask = (depth >= top) & (depth <= bottom)
        if not mask.any():
            span = _span(depth)
            raise CaseError(
                f"{self.source}: interval {top:g}–{bottom:g} m has no rows of the log "
                f"(its depths span {span})"
            )
        frame = self.frame.loc[mask].copy()
        return DrillingLog(frame, _missing_counts(frame), self.source, self.index)


@dataclass(frozen=True)
class Formation:
    """A formation between its top and its bottom, measured depth in m."""

    name: str
    top_m: float
    bottom_m: float


def _span(depth: np.ndarray) -> str:
    finite = depth[np.isfinite(depth)]
    if finite.size == 0:
        return "no depths"
    return f"{finite.min():g}–{finite.max():g} m"


# ---------------------------------------------------------------- mnemonic map


def read_mnemonic_map(source: Mapping[str, str] | str | Path | None) -> dict[str, str]:
    """A quantity → mnemonic map, given as a dict or a YAML file; CaseError for unknown keys."""
    if source is None:
        return {}
    if isinstance(source, str | Path):
        data = _read_yaml(Path(source))
    else:
        data = dict(source)
    if not isinstance(data, dict):
        raise CaseError(f"mnemonic map {source}: expected a mapping quantity → mnemonic")
    known = (*QUANTITIES, "time")
    result = {}
    for key, value in data.items():
        if key not in known:
            raise CaseError(
                f"mnemonic map: {key!r} is not a quantity; expected one of {', '.join(known)}"
            )
        if not isinstance(value, str) or not value.strip():
            raise CaseError(f"mnemonic map.{key}: {value!r} — expected a curve mnemonic (text)")
        result[key] = value.strip()
    return result


def _read_yaml(path: Path) -> object:
    from ruamel.yaml import YAML

    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise CaseError(f"mnemonic map {path}: cannot be read ({exc.strerror})") from None
    try:
        data = YAML(typ="safe", pure=True).load(text)
    except Exception as exc:  # ruamel raises several error types
        raise CaseError(f"mnemonic map {path}: not valid YAML ({exc})") from None
    return {} if data is None else data


def _find(curves: list[_Curve], names: Iterable[str]) -> _Curve | None:
    by_name = {c.mnemonic.strip().upper(): c for c in reversed(curves)}
    for name in names:
        if name.upper() in by_name:
            return by_name[name.upper()]
    return None


# ---------------------------------------------------------------- read_log


def read_log(
    path: str | Path,
    mnemonic_map: Mapping[str, str] | str | Path | None = None,
    required: Iterable[str] = (),
) -> DrillingLog:
    """Read a LAS 2.0 (``.las``) or CSV log into SI (see ``SI_UNITS``).

    ``mnemonic_map`` (dict or YAML file, quantity → mnemonic) overrides ``DEFAULT_MNEMONICS``;
    ``required`` lists quantities that must be present. The index is time (s) when the first
    curve is TIME/ETIM, else depth (m), which must rise strictly. CaseError names the curve.
    """
    file = Path(path)
    if not file.is_file():
        raise CaseError(f"{file}: no such log file")
    mapping = read_mnemonic_map(mnemonic_map)
    required = tuple(required)
    for name in required:
        if name not in QUANTITIES:
            raise CaseError(f"required: {name!r} is not a quantity; expected one of {QUANTITIES}")
    curves = _read_las(file) if _is_las(file) else _read_csv(file)
    found = _match_quantities(curves, mapping, required, file)
    index_kind, index_curve = _index_curve(curves, found, mapping, file)
    index_values = _index_values(index_kind, index_curve, file)
    columns = {}
    for quantity, curve in found.items():
        if index_kind == "depth" and quantity == "depth":
            continue
        columns[quantity] = curve.values * unit_factor(quantity, curve.unit, curve.mnemonic)
    name = "depth_m" if index_kind == "depth" else "time_s"
    frame = pd.DataFrame(columns, index=pd.Index(index_values, name=name))
    frame = frame[[q for q in QUANTITIES if q in frame.columns]]
    return DrillingLog(frame, _missing_counts(frame), str(file), index_kind)


def _is_las(file: Path) -> bool:
    if file.suffix.lower() == ".las":
        return True
    if file.suffix.lower() == ".csv":
        return False
    with open(file, encoding="utf-8", errors="replace") as handle:
        return handle.read(200).lstrip().startswith("~")


def _match_quantities(
    curves: list[_Curve], mapping: dict[str, str], required: tuple[str, ...], file: Path
) -> dict[str, _Curve]:
    """The curve of each quantity present; CaseError for a mapped or required one missing."""
    available = ", ".join(c.mnemonic for c in curves)
    found = {}
    for quantity in QUANTITIES:
        tried = (mapping[quantity],) if quantity in mapping else DEFAULT_MNEMONICS[quantity]
        curve = _find(curves, tried)
        if curve is None and quantity in mapping:
            raise CaseError(
                f"{file}: curve {mapping[quantity]!r} mapped to {quantity} is not in the log "
                f"(curves: {available})"
            )
        if curve is None and quantity in required:
            raise CaseError(
                f"{file}: required quantity {quantity} not found; tried mnemonics "
                f"{', '.join(tried)} (curves: {available})"
            )
        if curve is not None:
            found[quantity] = curve
    return found


def _index_curve(
    curves: list[_Curve], found: dict[str, _Curve], mapping: dict[str, str], file: Path
) -> tuple[str, _Curve]:
    """("time", curve) when the first curve is a time index, else ("depth", depth curve)."""
    time_names = (mapping["time"],) if "time" in mapping else TIME_MNEMONICS
    first = curves[0]
    if first.mnemonic.strip().upper() in {n.upper() for n in time_names}:
        return "time", first
    if "depth" not in found:
        tried = (mapping["depth"],) if "depth" in mapping else DEFAULT_MNEMONICS["depth"]
        raise CaseError(
            f"{file}: no depth curve (tried {', '.join(tried)}) and the first curve "
            f"{first.mnemonic!r} is not a time index ({', '.join(time_names)})"
        )
    return "depth", found["depth"]


def _index_values(kind: str, curve: _Curve, file: Path) -> np.ndarray:
    """The index in m or s; CaseError naming the curve and row if null or not rising."""
    values = curve.values * unit_factor(kind, curve.unit, curve.mnemonic)
    unit = "m" if kind == "depth" else "s"
    bad = np.flatnonzero(np.isnan(values))
    if bad.size:
        raise CaseError(
            f"{file}: {kind} curve {curve.mnemonic}, row {bad[0] + 1}: null — expected a value"
        )
    steps = np.diff(values)
    bad = np.flatnonzero(steps <= 0)
    if bad.size:
        r = bad[0] + 1
        raise CaseError(
            f"{file}: {kind} curve {curve.mnemonic}, row {r + 1}: {values[r]:g} {unit} after "
            f"{values[r - 1]:g} {unit} — expected strictly increasing {kind}"
        )
    return values


def _missing_counts(frame: pd.DataFrame) -> dict[str, int]:
    return {str(q): int(frame[q].isna().sum()) for q in frame.columns}
