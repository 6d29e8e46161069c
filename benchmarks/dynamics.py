"""Speed of the time integrators on C4 (MODEL.md §10), as ratios in one process.

Simulated seconds per wall second for the C4 TVS run with Newmark (Δt = 1 ms), central
difference (Δt = 0.9 of its limit) and Runge–Kutta (RK45 through solve_ivp) on the same blocks;
target: at least 10 simulated seconds per wall second with Newmark at Δt = 1 ms.

Each rate is the median of three runs of ``simulate`` on an already loaded case, after one short
warm-up run; the first case load of a process (the unit registry) is timed and printed apart.

Run: ``python benchmarks/dynamics.py``; exits 1 if the target is missed.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # see benchmarks/modal.py

import copy  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

from drillstem.case import load_case, read_mapping  # noqa: E402
from drillstem.dynamics.simulation import simulate  # noqa: E402
from drillstem.examples import example_path  # noqa: E402

REPEATS = 3  # each rate is the median of this many runs


def rate(data: dict, repeats: int = REPEATS) -> tuple[float, float, int]:
    """Simulated s per wall s of ``simulate`` on the loaded case (the median of ``repeats``
    runs); the case is loaded (units, validation) before the clock starts."""
    case = load_case(data)
    walls = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = simulate(case)
        walls.append(time.perf_counter() - t0)
    return data["simulation"]["duration"] / statistics.median(walls), result.dt_s, result.steps


def main() -> int:
    base = read_mapping(example_path("C4"))
    base["simulation"].update(duration=6.0, spin_up=1.0, summary_start=3.0)
    t0 = time.perf_counter()
    load_case(copy.deepcopy(base))
    print(f"first case load (unit registry, validation): {time.perf_counter() - t0:.2f} s")
    warm = copy.deepcopy(base)
    warm["simulation"].update(duration=0.2, summary_start=0.1, spin_up=0.1)
    simulate(load_case(warm))  # first-call costs (lazy imports, LAPACK look-ups) out of the way
    rows = {}
    for label, changes in (
        ("newmark, dt 1 ms", {"method": "newmark", "dt": 0.001}),
        ("central difference, dt auto", {"method": "central-difference", "dt": "auto"}),
        ("runge-kutta RK45", {"method": "runge-kutta", "dt": 0.001}),
    ):
        data = copy.deepcopy(base)
        data["simulation"].update(changes)
        if label.startswith("runge"):  # about 50 wall s per simulated s: one short run
            data["simulation"].update(duration=0.5, spin_up=0.25, summary_start=0.25)
            rows[label] = rate(data, repeats=1)
        else:
            rows[label] = rate(data)
    newmark = rows["newmark, dt 1 ms"][0]
    for label, (speed, dt, steps) in rows.items():
        print(
            f"{label:30s} {speed:7.2f} simulated s per wall s (dt {dt:.3g} s, {steps} steps); "
            f"{speed / newmark:.2f}x Newmark"
        )
    ok = newmark >= 10.0
    print("target met" if ok else "TARGET MISSED (Newmark at 1 ms below 10 simulated s per s)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
