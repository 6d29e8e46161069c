"""Reading the curves of a LAS 2.0 or CSV file (names, unit strings, values; nulls as NaN)."""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..case.errors import CaseError
from .quantities import NULL_VALUE


@dataclass
class _Curve:
    mnemonic: str
    unit: str
    values: np.ndarray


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
