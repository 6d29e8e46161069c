"""Drilling and vibration logs (LAS 2.0 or CSV) read into SI, and formation tops.

A log is read once: each curve is matched to a quantity by its mnemonic (``DEFAULT_MNEMONICS``
or a user map), its unit is converted to ``SI_UNITS`` with pint, nulls (−999.25 or the file's
``NULL``) become NaN and are counted. Oilfield unit spellings (``KLBF``, ``F/HR``, ``KFT.LBF``,
``GPM``, ``GAPI``, ``US/F``, …) are mapped to pint expressions first. A curve without a unit is
taken to be in ``SI_UNITS`` already.
"""

from __future__ import annotations

import csv
import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..case.errors import CaseError
from ..case.units import registry, rpm_value

QUANTITIES = (
    "depth",
    "wob",
    "rpm_surface",
    "rpm_downhole_min",
    "rpm_downhole_max",
    "torque",
    "rop",
    "gamma_ray",
    "sonic",
    "lateral_rms",
    "lateral_peak",
    "flow_rate",
    "hook_load",
)

#: units of the columns of ``DrillingLog.frame`` (sonic stays in µs/ft, gamma ray in API units)
SI_UNITS = {
    "depth": "m",
    "wob": "N",
    "rpm_surface": "rpm",
    "rpm_downhole_min": "rpm",
    "rpm_downhole_max": "rpm",
    "torque": "N*m",
    "rop": "m/s",
    "gamma_ray": "API",
    "sonic": "us/ft",
    "lateral_rms": "g",
    "lateral_peak": "g",
    "flow_rate": "m**3/s",
    "hook_load": "N",
}

#: common mnemonics per quantity, tried in this order (case-insensitive)
DEFAULT_MNEMONICS: dict[str, tuple[str, ...]] = {
    "depth": ("DEPT", "DEPTH", "MD", "BITDEPTH", "DBTM"),
    "wob": ("WOB", "SWOB", "WOBA"),
    "rpm_surface": ("RPM", "SRPM", "RPMA", "TOPDRIVE_RPM"),
    "rpm_downhole_min": ("DHRPM_MIN", "RPMMIN"),
    "rpm_downhole_max": ("DHRPM_MAX", "RPMMAX"),
    "torque": ("TORQ", "TQA", "STOR"),
    "rop": ("ROP", "ROPA", "ROP5"),
    "gamma_ray": ("GR", "GRC"),
    "sonic": ("DT", "DTC", "AC"),
    "lateral_rms": ("LATRMS", "LAT_RMS"),
    "lateral_peak": ("LATPK", "LAT_PEAK"),
    "flow_rate": ("FLOW", "FLWI", "GPM"),
    "hook_load": ("HKLD", "HKLA", "HOOKLOAD", "HKL", "HKLX"),
}

#: mnemonics of the index curve of a time-based log (seconds)
TIME_MNEMONICS = ("TIME", "ETIM", "ETIME")

NULL_VALUE = -999.25

#: what each quantity's unit must be: (pint target unit, words for errors)
_TARGETS = {
    "depth": ("m", "a length (m, ft)"),
    "time": ("s", "a time (s, min, h)"),
    "wob": ("N", "a force (klbf, kN, tf, N)"),
    "rpm_surface": ("rpm", "a rotary speed (rpm)"),
    "rpm_downhole_min": ("rpm", "a rotary speed (rpm)"),
    "rpm_downhole_max": ("rpm", "a rotary speed (rpm)"),
    "torque": ("N*m", "a torque (kft*lbf, kN*m, N*m)"),
    "rop": ("m/s", "a rate of penetration (m/h, ft/h, m/s)"),
    "gamma_ray": ("API", "gamma-ray API units (API, GAPI)"),
    "sonic": ("us/ft", "a sonic slowness (us/ft, us/m)"),
    "lateral_rms": ("standard_gravity", "an acceleration (g, m/s**2)"),
    "lateral_peak": ("standard_gravity", "an acceleration (g, m/s**2)"),
    "flow_rate": ("m**3/s", "a flow rate (gal/min, L/min, m**3/s)"),
    "hook_load": ("N", "a force (klbf, kN, tf, N)"),
}


def _aliases(pint_unit: str, *spellings: str) -> dict[str, str]:
    return {s: pint_unit for s in spellings}


#: oilfield spellings (upper case, spaces removed) → pint expressions
UNIT_ALIASES: dict[str, str] = {
    **_aliases("m", "M", "METER", "METERS", "METRE", "METRES"),
    **_aliases("ft", "F", "FT", "FEET", "FOOT"),
    **_aliases("s", "S", "SEC", "SECS", "SECOND", "SECONDS"),
    **_aliases("ms", "MS", "MSEC"),
    **_aliases("min", "MIN", "MINS"),
    **_aliases("h", "H", "HR", "HRS", "HOUR", "HOURS"),
    **_aliases("klbf", "KLBF", "KLB", "KLBS", "KIP", "KIPS", "1000LBF", "1000LB", "KLBF(1000)"),
    **_aliases("lbf", "LBF", "LB", "LBS"),
    **_aliases("kN", "KN"),
    **_aliases("N", "N", "NEWTON", "NEWTONS"),
    **_aliases("daN", "DAN"),
    **_aliases("kdaN", "KDAN"),
    **_aliases("tf", "T", "TF", "TON", "TONS", "TONNE", "TONNES", "MT", "TONNE_FORCE"),
    **_aliases("kgf", "KGF"),
    **_aliases("rpm", "RPM", "REV/MIN", "R/MIN", "RPMS", "C/MIN"),
    **_aliases("1/min", "1/MIN"),
    **_aliases(
        "kft*lbf",
        "KFT.LBF",
        "KFT*LBF",
        "KFT-LBF",
        "KFTLBF",
        "KFT.LB",
        "KFT*LB",
        "KFT-LB",
        "KFTLB",
        "KFTLBS",
        "KLBF.FT",
        "KLBF*FT",
        "KLBF-FT",
        "KLB.FT",
        "KLB-FT",
        "KLBFT",
        "KFLB",
        "KFT.LBS",
    ),
    **_aliases(
        "ft*lbf",
        "FT.LBF",
        "FT*LBF",
        "FT-LBF",
        "FTLBF",
        "FT.LB",
        "FT-LB",
        "FTLB",
        "FTLBS",
        "LBF.FT",
        "LBF*FT",
        "LB.FT",
        "LB-FT",
        "LBFT",
    ),
    **_aliases("kN*m", "KN.M", "KN*M", "KNM", "KN-M"),
    **_aliases("N*m", "N.M", "N*M", "NM", "N-M"),
    **_aliases("daN*m", "DAN.M", "DAN*M", "DANM"),
    **_aliases("ft/h", "F/HR", "FT/HR", "FT/H", "F/H", "FPH", "FT/HOUR"),
    **_aliases("m/h", "M/HR", "M/H", "M/HOUR"),
    **_aliases("m/min", "M/MIN"),
    **_aliases("ft/min", "F/MIN", "FT/MIN", "FPM"),
    **_aliases("m/s", "M/S"),
    **_aliases("API", "API", "GAPI", "API-GR", "APIGR", "GAMMA_API"),
    **_aliases("us/ft", "US/F", "US/FT", "USEC/FT", "USEC/F", "MICROSEC/FT", "μS/FT", "µS/FT"),
    **_aliases("us/m", "US/M", "USEC/M", "μS/M", "µS/M"),
    **_aliases("standard_gravity", "G", "GS", "G'S", "GN", "G_ACC", "GRAV", "G0", "GEE"),
    **_aliases("m/s**2", "M/S2", "M/S**2", "M/S^2", "M/SEC2"),
    **_aliases("gal/min", "GPM", "GAL/MIN", "USGPM", "USGAL/MIN"),
    **_aliases("L/min", "L/MIN", "LPM", "LITRE/MIN", "LITER/MIN", "LIT/MIN"),
    **_aliases("m**3/s", "M3/S", "M^3/S", "M**3/S"),
    **_aliases("m**3/min", "M3/MIN", "M^3/MIN"),
    **_aliases("m**3/h", "M3/H", "M3/HR", "M^3/H"),
    **_aliases("bbl/min", "BPM", "BBL/MIN", "BBLS/MIN"),
}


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


@dataclass
class _Curve:
    mnemonic: str
    unit: str
    values: np.ndarray


# ---------------------------------------------------------------- units


def _span(depth: np.ndarray) -> str:
    finite = depth[np.isfinite(depth)]
    if finite.size == 0:
        return "no depths"
    return f"{finite.min():g}–{finite.max():g} m"


def pint_unit(text: str) -> str:
    """The pint expression for a unit as written in a log (``"KLBF"`` → ``"klbf"``)."""
    raw = text.strip()
    key = raw.upper().replace(" ", "")
    if key in UNIT_ALIASES:
        return UNIT_ALIASES[key]
    # LAS writes products with "." or "-" (kft.lbf, klbf-ft): make them pint products
    return re.sub(r"(?<=[A-Za-z])[.\-](?=[A-Za-z])", "*", raw)


def unit_factor(quantity: str, unit: str, curve: str) -> float:
    """Factor from ``unit`` (as written in the log) to the quantity's unit of ``SI_UNITS``.

    An empty unit means the values are already in ``SI_UNITS``. CaseError names the curve, the
    unit and what was expected when the unit is unreadable or does not fit the quantity.
    """
    target, expected = _TARGETS[quantity]
    text = unit.strip()
    if not text:
        return 1.0
    expression = pint_unit(text)
    if quantity == "gamma_ray":
        if expression == "API":
            return 1.0
        raise CaseError(f"curve {curve} ({quantity}): unit {unit!r} — expected {expected}")
    ureg = registry()
    quantity_1 = _parse_quantity(ureg, expression, unit, curve, quantity, expected)
    if quantity.startswith("rpm_"):
        return _rpm_factor(expression, unit, curve, quantity, expected)
    goal = ureg.Quantity(1, target)
    if quantity_1.dimensionality != goal.dimensionality:
        raise CaseError(
            f"curve {curve} ({quantity}): unit {unit!r} has dimensions "
            f"{quantity_1.dimensionality}, expected {expected}"
        )
    return float(quantity_1.to(goal.units).magnitude)


def _parse_quantity(ureg, expression: str, unit: str, curve: str, quantity: str, expected: str):
    """``1 expression`` as a pint quantity (also tried in lower case); CaseError if neither."""
    for candidate in dict.fromkeys((expression, expression.lower())):
        try:
            return ureg.Quantity(1, candidate)
        except Exception:  # pint raises several error types for unknown units
            continue
    raise CaseError(
        f"curve {curve} ({quantity}): unit {unit!r} is not a known unit; expected {expected}"
    )


def _rpm_factor(expression: str, unit: str, curve: str, quantity: str, expected: str) -> float:
    """rpm per unit; a plain frequency (1/min, Hz) counts revolutions, as in the case files."""
    for candidate in dict.fromkeys((expression, expression.lower())):
        try:
            return rpm_value(f"1 {candidate}")
        except ValueError:
            continue
    raise CaseError(f"curve {curve} ({quantity}): unit {unit!r} — expected {expected}")


# ---------------------------------------------------------------- file readers


def _read_las(path: Path) -> list[_Curve]:
    """The curves of a LAS 2.0 file (wrapped or not) with their unit strings; nulls → NaN."""
    import lasio

    try:
        with open(path, encoding="utf-8", errors="replace") as handle:
            head = handle.read(20000)
        wrapped = re.search(r"^\s*WRAP\s*\.\s*YES", head, re.IGNORECASE | re.MULTILINE)
        engine = "normal" if wrapped else "numpy"  # lasio's fast engine cannot read wrapped data
        las = lasio.read(str(path), ignore_header_errors=False, engine=engine)
    except Exception as exc:  # lasio raises many types for malformed files
        raise CaseError(f"{path}: not a readable LAS file ({exc})") from None
    null = _las_null(las)
    curves = []
    for curve in las.curves:
        values = np.asarray(curve.data, dtype=float).copy()
        values[_is_null(values, null)] = np.nan
        curves.append(_Curve(str(curve.mnemonic), str(curve.unit or ""), values))
    if not curves:
        raise CaseError(f"{path}: the LAS file has no curves (~Curve section empty)")
    return curves


def _las_null(las) -> float | None:
    try:
        return float(las.well["NULL"].value)
    except Exception:  # no NULL line, or not a number
        return None


def _is_null(values: np.ndarray, null: float | None) -> np.ndarray:
    """True where a value is the file's null (or −999.25) or not a number."""
    mask = ~np.isfinite(values) | np.isclose(values, NULL_VALUE, rtol=0, atol=1e-9)
    if null is not None:
        mask |= np.isclose(values, null, rtol=0, atol=1e-9)
    return mask


_HEADER = re.compile(r"^\s*(?P<name>[^\[\(]*?)\s*(?:[\[\(]\s*(?P<unit>[^\]\)]*?)\s*[\]\)])?\s*$")


def _split_header(cell: str) -> tuple[str, str]:
    """``"WOB[klbf]"`` or ``"WOB (klbf)"`` → ``("WOB", "klbf")``; ``"WOB"`` → ``("WOB", "")``."""
    match = _HEADER.match(cell)
    if match is None:
        return cell.strip(), ""
    return match["name"], match["unit"] or ""


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _read_csv(path: Path) -> list[_Curve]:
    """The columns of a CSV log: a header row, units in a second header row or in the names."""
    with open(path, newline="", encoding="utf-8-sig") as handle:
        rows = [row for row in csv.reader(handle) if any(cell.strip() for cell in row)]
    if not rows:
        raise CaseError(f"{path}: the CSV file is empty; expected a header row of curve names")
    names, units = zip(*(_split_header(c) for c in rows[0]), strict=True)
    body = rows[1:]
    if body and _is_units_row(body[0]):
        second = [c.strip() for c in body[0]] + [""] * (len(names) - len(body[0]))
        units = tuple(second[i] or units[i] for i in range(len(names)))
        body = body[1:]
    return [
        _Curve(name, unit, _csv_column(path, name, i, body))
        for i, (name, unit) in enumerate(zip(names, units, strict=True))
    ]


_NULL_TEXT = ("", "nan", "null", "na")


def _is_units_row(row: list[str]) -> bool:
    """A second header row: some cells filled, none a number or a null written as text."""
    cells = [c.strip() for c in row if c.strip()]
    return bool(cells) and all(not _is_number(c) and c.lower() not in _NULL_TEXT for c in cells)


def _csv_column(path: Path, name: str, column: int, body: list[list[str]]) -> np.ndarray:
    """One column as floats; empty cells, nan and −999.25 → NaN; text is an error naming it."""
    values = np.full(len(body), np.nan)
    for r, row in enumerate(body):
        cell = row[column].strip() if column < len(row) else ""
        if cell.lower() in _NULL_TEXT:
            continue
        try:
            values[r] = float(cell)
        except ValueError:
            raise CaseError(
                f"{path}: curve {name}, data row {r + 1}: {cell!r} — expected a number"
            ) from None
    values[_is_null(values, None)] = np.nan
    return values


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


# ---------------------------------------------------------------- formation tops


def read_tops(path: str | Path) -> list[Formation]:
    """Formation tops from a CSV with columns ``name``, ``top`` [, ``bottom``], depths in m.

    A unit may follow a column name (``top [ft]``). A blank or absent bottom is the next
    formation's top (the last one: +inf). Tops must increase; formations must not overlap.
    """
    file = Path(path)
    try:
        with open(file, newline="", encoding="utf-8-sig") as handle:
            rows = [row for row in csv.reader(handle) if any(c.strip() for c in row)]
    except OSError as exc:
        raise CaseError(f"{file}: formation tops cannot be read ({exc.strerror})") from None
    if not rows:
        raise CaseError(f"{file}: empty; expected a header row with name, top [, bottom]")
    columns = _tops_columns(rows[0], file)
    entries = [_tops_entry(row, r, columns, file) for r, row in enumerate(rows[1:], start=1)]
    if not entries:
        raise CaseError(f"{file}: no formations below the header row")
    return _tops_formations(entries, file)


def _tops_columns(header: list[str], file: Path) -> dict[str, tuple[int, float]]:
    """Column index and factor to m of name, top and bottom."""
    columns: dict[str, tuple[int, float]] = {}
    for i, cell in enumerate(header):
        name, unit = _split_header(cell)
        key = name.strip().lower().removesuffix("_m")
        if key in ("name", "formation"):
            columns["name"] = (i, 1.0)
        elif key in ("top", "bottom", "base"):
            factor = unit_factor("depth", unit, f"{file.name}:{name}")
            columns["bottom" if key == "base" else key] = (i, factor)
    for needed in ("name", "top"):
        if needed not in columns:
            raise CaseError(
                f"{file}: no {needed!r} column (header {', '.join(header)}); "
                f"expected columns name, top [, bottom]"
            )
    return columns


def _tops_entry(
    row: list[str], r: int, columns: dict[str, tuple[int, float]], file: Path
) -> tuple[str, float, float | None]:
    """(name, top m, bottom m or None) of one data row of a tops file."""

    def cell(key: str) -> str:
        i = columns[key][0]
        return row[i].strip() if i < len(row) else ""

    name = cell("name")
    if not name:
        raise CaseError(f"{file}: row {r}: formation name is empty")
    top = _tops_number(cell("top"), f"{name}.top", file) * columns["top"][1]
    bottom = None
    if "bottom" in columns and cell("bottom"):
        bottom = _tops_number(cell("bottom"), f"{name}.bottom", file) * columns["bottom"][1]
    return name, top, bottom


def _tops_number(text: str, field: str, file: Path) -> float:
    try:
        value = float(text)
    except ValueError:
        raise CaseError(f"{file}: {field}: {text!r} — expected a depth in m") from None
    if not math.isfinite(value):
        raise CaseError(f"{file}: {field}: {text!r} — expected a finite depth in m")
    return value


def _tops_formations(entries: list[tuple[str, float, float | None]], file: Path) -> list[Formation]:
    """Formations with the bottoms filled in; CaseError for tops out of order or overlaps."""
    formations = []
    for k, (name, top, bottom) in enumerate(entries):
        following = entries[k + 1][1] if k + 1 < len(entries) else math.inf
        if following <= top:
            raise CaseError(
                f"{file}: {entries[k + 1][0]}.top: {following:g} m is not below "
                f"{name}.top {top:g} m — expected tops in increasing depth"
            )
        if bottom is None:
            bottom = following
        if bottom <= top:
            raise CaseError(
                f"{file}: {name}.bottom: {bottom:g} m — expected below its top {top:g} m"
            )
        if bottom > following:
            raise CaseError(
                f"{file}: {name}.bottom: {bottom:g} m — expected at or above the next top "
                f"{following:g} m ({entries[k + 1][0]})"
            )
        formations.append(Formation(name, float(top), float(bottom)))
    return formations
