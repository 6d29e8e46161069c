"""Aligning the rows of a log on a common depth grid (``bin_m``).

Rig exports often interleave sources: the mud-logging unit writes a row every ~1 m with the
surface data, the MWD tool a row every ~0.2 m with the downhole data, and each row carries only
one of them. Binned on a grid of ``bin_m`` (bins ``[k b, (k + 1) b)`` from 0 m, per section),
each quantity is the median of its non-null values in the bin, the index the bin centre; a text
label is the first non-empty one in the bin. Bins without any row are left out; a quantity with
no value in an occupied bin is missing there and counted.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..case.errors import CaseError


def check_bin(bin_m: float | None) -> float | None:
    """A bin size in m, finite and > 0 (None: no binning)."""
    if bin_m is None:
        return None
    try:
        size = float(bin_m)
    except (TypeError, ValueError):
        raise CaseError(f"bin: {bin_m!r} — expected a depth bin size in m") from None
    if not (math.isfinite(size) and size > 0):
        raise CaseError(f"bin: {bin_m!r} — expected a finite depth bin size > 0 m")
    return size


def bin_rows(
    frame: pd.DataFrame, labels: pd.DataFrame, sections: np.ndarray, bin_m: float
) -> tuple[pd.DataFrame, pd.DataFrame, np.ndarray]:
    """(frame, labels, sections) with one row per occupied (section, bin), depth = bin centre."""
    depth = frame.index.to_numpy(dtype=float)
    bins = np.floor(depth / bin_m + 1e-9).astype(np.int64)
    keys = pd.MultiIndex.from_arrays([sections, bins], names=["section", "bin"])
    numbers = frame.set_axis(keys).groupby(level=[0, 1], sort=True).median()
    centres = (numbers.index.get_level_values("bin").to_numpy() + 0.5) * bin_m
    new_sections = numbers.index.get_level_values("section").to_numpy()
    index = pd.Index(centres, name=frame.index.name)
    binned = numbers.set_axis(index)
    if labels.shape[1]:
        text = labels.replace("", np.nan).set_axis(keys).groupby(level=[0, 1], sort=True).first()
        text = text.reindex(numbers.index).fillna("").set_axis(index)
    else:
        text = pd.DataFrame(index=index)
    return binned, text, new_sections
