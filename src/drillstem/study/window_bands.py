"""Safe rotary-speed bands of an operating window at one WOB."""

from __future__ import annotations

import numpy as np


def safe_rpm_bands(result, wob_n: float) -> list[tuple[float, float]]:
    """The safe rpm intervals (grid points, first–last) on the WOB row nearest ``wob_n``."""
    i = int(np.argmin(np.abs(result.wob_n - wob_n)))
    safe = ~result.unsafe[i]
    bands, start = [], None
    for j, ok in enumerate(safe):
        if ok and start is None:
            start = j
        if start is not None and (not ok or j == len(safe) - 1):
            stop = j if ok else j - 1
            bands.append((float(result.rpm[start]), float(result.rpm[stop])))
            start = None
    return bands
