"""Field analysis per section of a log, and the report files (tables, JSON, figures).

A log whose depth restarts holds several sections (``DrillingLog.sections``); each is analysed
on its own, and its report (summary, formations, figures: its own track set) goes into
``section_N/`` of the report folder. One section: the report is written straight into it.
"""

from __future__ import annotations

import errno
import json
from pathlib import Path

import numpy as np

from .._atomic import (
    OutputError,
    all_or_nothing,
    write_atomically,
    write_text_atomically,
)
from ..case.errors import CaseError
from ..case.output_units import active_units
from .drilling_log import DrillingLog
from .field import analyse_field
from .field_result import FieldAnalysis, _plain


def analyse_sections(
    log: DrillingLog, section: int | None = None, md=None, **options
) -> list[FieldAnalysis]:
    """``analyse_field`` on each section of ``log`` (or only section ``section``, 1-based), each
    cut to the measured-depth range ``md`` = (top, bottom) m when given (sections with no row
    there are left out). ``options`` go to ``analyse_field``."""
    numbers = log.section_numbers
    if section is not None:
        numbers = [log.section(int(section)).section_numbers[0]]
    several = len(log.section_numbers) > 1
    results = []
    for number in numbers:
        part = log.section(number) if several else log
        if md is not None:
            top, bottom = md
            depth = part.depths()
            if not ((depth >= top) & (depth <= bottom)).any():
                continue
            part = part.interval(top, bottom)
        result = analyse_field(part, **options)
        result.section = number
        depth = part.depths() if part.index == "depth" or "depth" in part.frame.columns else None
        if depth is not None and np.isfinite(depth).any():
            result.depth_range_m = (float(np.nanmin(depth)), float(np.nanmax(depth)))
        results.append(result)
    if not results:
        raise CaseError(f"--md {md[0]:g}:{md[1]:g}: no section of {log.source} has rows there")
    return results


def sections_to_dict(results: list[FieldAnalysis]) -> dict:
    """{"sections": [summary, …]} with one section or several (the same shape either way),
    and the rows per rig state over all of them (``rig_state_counts``)."""
    totals: dict[str, int] = {}
    for result in results:
        if result.rig_state is not None:
            for state, rows in result.rig_state.counts.items():
                totals[state] = totals.get(state, 0) + rows
    return {"sections": [r.to_dict() for r in results], "rig_state_counts": totals}


def write_reports(results: list[FieldAnalysis], folder: str | Path) -> list[Path]:
    """The report of each analysis: into ``folder``, or ``folder/section_N`` for several.
    All or nothing: a failure (disk full, read-only folder) leaves none of the files."""
    written = []
    with all_or_nothing(folder):
        if len(results) == 1:
            return write_report(results[0], folder)
        for result in results:
            written += write_report(result, Path(folder) / f"section_{result.section}")
    return written


def write_report(analysis: FieldAnalysis, folder: str | Path) -> list[Path]:
    """summary.json, formations.csv, rop_fit.json (if fitted) and the figures (box plots per
    formation, depth tracks, ROP against lateral RMS) in ``folder``."""
    out = Path(folder)
    if out.exists() and not out.is_dir():  # the folder itself is made by the first file
        raise OutputError(errno.ENOTDIR, "it is a file; expected a folder", str(out))
    units = active_units()  # --units field: the files in oilfield units, keys renamed
    summary = analysis.to_dict()
    summary = units.convert_record(summary) if units.is_field else summary
    text = json.dumps(summary, indent=2, allow_nan=False) + "\n"
    written = [write_text_atomically(out / "summary.json", text)]
    frame = _formations_in_units(analysis.formations_frame(), units)
    written.append(write_atomically(out / "formations.csv", lambda p: frame.to_csv(p, index=False)))
    if analysis.rop_fit is not None:
        fit = _plain(analysis.rop_fit)
        fit = units.convert_record({"rop_fit": fit})["rop_fit"] if units.is_field else fit
        fit_text = json.dumps(fit, indent=2, allow_nan=False) + "\n"
        written.append(write_text_atomically(out / "rop_fit.json", fit_text))
    data = analysis.data
    for quantity, name in (("lateral_rms", "box_lateral_rms"), ("delta_rpm", "box_delta_rpm")):
        if quantity in data.columns and data[quantity].notna().any():
            path = out / f"{name}.png"
            analysis.plot_boxplot(quantity, path)
            written.append(path)
    analysis.plot_depth_tracks(out / "depth_tracks.png")
    written.append(out / "depth_tracks.png")
    if {"rop", "lateral_rms"} <= set(data.columns):
        analysis.plot_rop_vs_lateral(out / "rop_vs_lateral_rms.png")
        written.append(out / "rop_vs_lateral_rms.png")
    return written


#: log quantity of a formations column -> output quantity under --units field
_COLUMN_QUANTITY = {"wob": "force", "torque": "torque", "rop": "rop", "flow_rate": "flow_rate"}


def _formations_in_units(frame, units):
    """The formations table with ``<q>_mean [unit]`` columns in the output units."""
    if not units.is_field:
        return frame
    frame = units.convert_frame(frame)  # top_m, bottom_m
    renames = {}
    for column in frame.columns:
        quantity = _COLUMN_QUANTITY.get(str(column).split("_mean")[0].split("_median")[0])
        if quantity and "[" in str(column):
            frame[column] = units.to(frame[column].to_numpy(float), quantity, display=False)
            head = str(column).split("[")[0].strip()
            renames[column] = f"{head} [{units.label(quantity, display=False)}]"
    return frame.rename(columns=renames)
