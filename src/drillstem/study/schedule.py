"""WOB and RPM plans against depth for sweeps: a constant, a table, or a curve of a log."""

from __future__ import annotations

import numpy as np

from ..case.errors import CaseError
from ..case.file_limits import MAX_WHOLE_LOG_BYTES, check_file_size, check_lines
from ..case.file_reference import case_file
from ..case.model import Case
from ..case.operating_point import OperatingPoint
from ..case.runs import LogSchedule, TableSchedule

DEPTH_NAMES = ("dept", "depth", "depth_m", "md")


def _log_curve(case: Case, schedule: LogSchedule, field: str) -> tuple[np.ndarray, np.ndarray]:
    path = case_file(case, f"sweep.{field}.log", schedule.log)
    check_file_size(path, MAX_WHOLE_LOG_BYTES, f"sweep.{field}.log")
    check_lines(path, f"sweep.{field}.log")
    if path.suffix.lower() == ".las":
        import lasio

        las = lasio.read(str(path))
        frame = las.df().reset_index()
    else:
        import pandas as pd

        frame = pd.read_csv(path)
    columns = {c.lower(): c for c in frame.columns}
    depth_col = next((columns[n] for n in DEPTH_NAMES if n in columns), None)
    if depth_col is None:
        raise CaseError(
            f"sweep.{field}.log: no depth column ({', '.join(DEPTH_NAMES)}) in {path.name}"
        )
    curve = columns.get(schedule.curve.lower())
    if curve is None:
        raise CaseError(f"sweep.{field}.curve: {schedule.curve!r} is not a curve of {path.name}")
    data = frame[[depth_col, curve]].dropna().to_numpy(dtype=float)
    if len(data) == 0:
        raise CaseError(f"sweep.{field}.curve: {schedule.curve!r} has no values in {path.name}")
    if np.any(np.diff(data[:, 0]) <= 0):
        raise CaseError(f"sweep.{field}.log: depth is not increasing in {path.name}")
    return data[:, 0], data[:, 1]


def schedule_values(case: Case, field: str, depths: np.ndarray) -> np.ndarray:
    """WOB (N) or RPM (rev/min) at each depth from ``case.sweep`` (default: ``operation``)."""
    sweep = case.sweep
    value = getattr(sweep, field) if sweep is not None else None
    if value is None:
        own = OperatingPoint.from_case(case)
        return np.full(len(depths), own.wob_n if field == "wob" else own.rpm, dtype=float)
    if isinstance(value, int | float):
        return np.full(len(depths), float(value))
    if isinstance(value, TableSchedule):
        table = np.asarray(value.table, dtype=float)
        if table.ndim != 2 or len(table) == 0 or np.any(np.diff(table[:, 0]) <= 0):
            raise CaseError(
                f"sweep.{field}.table: expected [[depth, value], ...] with increasing depths"
            )
        return np.interp(depths, table[:, 0], table[:, 1])
    x, y = _log_curve(case, value, field)
    return np.interp(depths, x, y)


def sweep_depths(case: Case, depths=None) -> np.ndarray:
    """Bit depths of a sweep (m): given, from ``sweep.depths``, or the case's own depth."""
    if depths is not None:
        return np.asarray(depths, dtype=float)
    if case.sweep is None:
        return np.array([case.total_length])
    spec = case.sweep.depths
    if isinstance(spec, list):
        return np.asarray(spec, dtype=float)
    if spec.stop < spec.start:
        raise CaseError("sweep.depths: stop is shallower than start")
    count = int(np.floor((spec.stop - spec.start) / spec.step + 1e-9)) + 1
    return spec.start + spec.step * np.arange(count)
