"""A BHA tally (CSV or .xlsx: description, OD, ID, length, weight per foot, with a units row)
turned into a case: components mapped to kinds, numbers kept with their units.

The sheet is read top to bottom as it is written; a sheet that starts with the bit (the usual
BHA listing, bit first) is turned over so that the case runs from the top to the bit. A
stabilizer row becomes a ``sub`` of its length, OD and ID with a stabilizer at its middle.
"""

from __future__ import annotations

import csv
import difflib
import io
import re
from pathlib import Path

from .errors import CaseError
from .units import to_si

#: kind -> words naming it in tallies (lower case, matched as whole words, first match wins)
COMPONENT_NAMES: tuple[tuple[str, tuple[str, ...]], ...] = (
    (
        "stabilizer",
        (
            "stabilizer",
            "stabiliser",
            "stab",
            "nbs",
            "near bit stab",
            "near bit stabilizer",
            "string stab",
            "string stabilizer",
        ),
    ),
    ("bit", ("bit", "pdc", "tricone", "roller cone", "drill bit")),
    ("heavy_weight_drill_pipe", ("hwdp", "heavy weight", "heavyweight", "heavy wall", "hw")),
    ("drill_pipe", ("drill pipe", "dp", "drillpipe")),
    ("drill_collar", ("drill collar", "collar", "dc", "nmdc", "spiral dc", "pony collar")),
    ("mwd", ("mwd", "lwd", "pulser", "telemetry", "gamma")),
    ("mud_motor", ("mud motor", "motor", "pdm", "turbine")),
    (
        "sub",
        (
            "sub",
            "crossover",
            "cross over",
            "x/o",
            "xo",
            "float",
            "jar",
            "jars",
            "accelerator",
            "bumper",
            "saver",
            "bit sub",
            "float sub",
            "reamer",
            "circulating",
            "filter",
        ),
    ),
)
COLUMNS = {
    "description": ("description", "component", "item", "name", "type"),
    "od": ("od", "outer diameter", "outside diameter", "o.d."),
    "id": ("id", "inner diameter", "inside diameter", "bore", "i.d."),
    "length": ("length", "len", "lg"),
    "weight": ("weight per foot", "weight", "linear weight", "wt", "ppf", "nominal weight"),
}
DEFAULT_UNITS = {"od": "in", "id": "in", "length": "ft", "weight": "lbf/ft"}
_UNIT_ALIASES = {
    "lb/ft": "lbf/ft",
    "lbs/ft": "lbf/ft",
    "ppf": "lbf/ft",
    "#/ft": "lbf/ft",
    "kg/m": "kgf/m",
    '"': "in",
    "'": "ft",
}


def component_kind(description: str, row: int) -> str:
    """The kind of a tally row from its description; a CaseError names the row otherwise."""
    text = " " + re.sub(r"[^a-z0-9/.]+", " ", description.lower()).strip() + " "
    phrases = sorted(
        ((w, kind) for kind, words in COMPONENT_NAMES for w in words), key=lambda p: -len(p[0])
    )
    for word, kind in phrases:  # the longest phrase wins: "bit sub" is a sub, not a bit
        if f" {word} " in text:
            return kind
    known = sorted({w for _, words in COMPONENT_NAMES for w in words})
    near = difflib.get_close_matches(description.lower().strip(), known, n=1)
    hint = f" — did you mean {near[0]!r}?" if near else ""
    raise CaseError(
        f"tally row {row}: component {description!r} is not a known kind{hint} "
        f"(expected a name such as drill pipe, HWDP, drill collar, stabilizer, MWD, mud motor, "
        f"jar, crossover sub or bit)"
    )


def read_rows(path: Path) -> list[list[str]]:
    """The sheet's cells as text, rows of an .xlsx (first sheet) or a CSV file."""
    if path.suffix.lower() in (".xlsx", ".xlsm"):
        try:
            import pandas as pd

            frame = pd.read_excel(path, header=None, dtype=str, engine="openpyxl")
        except ImportError:
            raise CaseError(
                f"{path}: reading .xlsx needs openpyxl (pip install 'drillstem[xlsx]'), or save "
                "the sheet as CSV"
            ) from None
        except Exception as exc:
            raise CaseError(f"{path}: not a readable .xlsx workbook ({exc})") from None
        return [["" if v is None or v != v else str(v) for v in row] for row in frame.values]
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise CaseError(f"{path}: cannot be read as a CSV text file ({exc})") from None
    dialect = csv.Sniffer().sniff(text[:2048], delimiters=",;\t") if text.strip() else "excel"
    return [row for row in csv.reader(io.StringIO(text), dialect) if any(c.strip() for c in row)]


def _header(cells: list[str], path: Path) -> dict[str, int]:
    found = {}
    for i, cell in enumerate(cells):
        name = re.sub(r"\s+", " ", re.sub(r"[\[\(].*?[\]\)]", "", cell.lower())).strip()
        for key, words in COLUMNS.items():
            if key not in found and name in words:
                found[key] = i
    missing = [k for k in ("description", "od", "length") if k not in found]
    if missing:
        raise CaseError(
            f"{path}: the header row has no {', '.join(missing)} column (found "
            f"{', '.join(repr(c) for c in cells)}; expected description, OD, ID, length, "
            "weight per foot)"
        )
    return found


def _unit(text: str) -> str:
    text = text.strip().strip("[]()").strip()
    return _UNIT_ALIASES.get(text.lower(), text)


def _quantity(cell: str, unit: str, dimension: str, row: int, column: str) -> str:
    value = cell.strip().replace(",", ".") if cell.count(",") == 1 and "." not in cell else cell
    try:
        number = float(value)
    except ValueError:
        raise CaseError(f"tally row {row}, {column}: {cell!r} is not a number") from None
    text = f"{number:g} {unit}"
    try:
        to_si(text, dimension)
    except ValueError as exc:
        raise CaseError(f"tally row {row}, {column}: {exc}") from None
    return text


def tally_to_case(path: str | Path, name: str | None = None) -> dict:
    """The case mapping (string top to bit, stabilizers, bit, hole) built from a tally."""
    path = Path(path)
    rows = read_rows(path)
    if not rows:
        raise CaseError(f"{path}: the tally is empty")
    columns = _header(rows[0], path)
    units = dict(DEFAULT_UNITS)
    body = rows[1:]
    for key, i in columns.items():  # units in the header cells: "OD [in]"
        match = re.search(r"[\[\(](.+?)[\]\)]", rows[0][i])
        if match and key != "description":
            units[key] = _unit(match.group(1))
    first = body[0] if body else []
    if first and not _looks_numeric(_cell(first, columns["length"])):  # a units row
        for key, i in columns.items():
            if key != "description" and _cell(first, i).strip():
                units[key] = _unit(_cell(first, i))
        body = body[1:]
        start = 3
    else:
        start = 2
    dimension = {"od": "length", "id": "length", "length": "length", "weight": "force_per_length"}
    items = []
    for offset, cells in enumerate(body):
        row = start + offset
        description = _cell(cells, columns["description"]).strip()
        if not description:
            raise CaseError(f"tally row {row}: no description")
        kind = component_kind(description, row)
        entry = {"kind": kind, "name": description}
        for key in ("length", "od", "id", "weight"):
            if key in columns and _cell(cells, columns[key]).strip():
                entry[key] = _quantity(
                    _cell(cells, columns[key]), units[key], dimension[key], row, key
                )
        for key in ("length", "od"):
            if key not in entry:
                raise CaseError(f"tally row {row} ({description}): no {key}")
        items.append((row, entry))
    if not items:
        raise CaseError(f"{path}: the tally has a header but no components")
    if items[0][1]["kind"] == "bit" and items[-1][1]["kind"] != "bit":
        items.reverse()  # listed from the bit up
    return _case(items, name or path.stem, units["length"])


def _case(items, name: str, length_unit: str) -> dict:
    string, stabilizers = [], []
    bit_od = None
    below = [to_si(e["length"], "length") for _, e in items]
    for k, (row, entry) in enumerate(items):
        kind = entry.pop("kind")
        component = {"kind": "sub" if kind == "stabilizer" else kind, **entry}
        if "weight" in component:
            component["linear_weight"] = component.pop("weight")
        if kind == "stabilizer":
            middle = sum(below[k + 1 :]) + below[k] / 2
            in_unit = to_si(f"1 {length_unit}", "length")
            distance = f"{middle / in_unit:.4g} {length_unit}"  # in the tally's unit
            stabilizers.append({"distance_from_bit": distance, "name": entry["name"]})
        if kind == "bit":
            bit_od = entry["od"]
            if k != len(items) - 1:
                raise CaseError(f"tally row {row}: the bit must be the last component (or first)")
        string.append(component)
    case: dict = {"name": name, "string": string}
    if stabilizers:
        case["stabilizers"] = stabilizers
    if bit_od is not None:
        case["bit"] = {"diameter": bit_od}
        case["wellbore"] = {"diameter": bit_od}
    return case


def _cell(cells: list[str], i: int) -> str:
    return cells[i] if i < len(cells) else ""


def _looks_numeric(text: str) -> bool:
    try:
        float(text.strip().replace(",", "."))
    except ValueError:
        return False
    return True
