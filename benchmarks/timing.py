"""Timing helper shared by the benchmarks."""

from __future__ import annotations

import statistics
import time


def median_time(action, runs: int = 5) -> float:
    """Median wall time of ``runs`` calls of ``action`` after one warm-up call, s."""
    action()
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        action()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)
