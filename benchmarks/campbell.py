"""Speed of ``modal`` and ``campbell`` on C5 Well A (issue 15), as ratios.

1. ``modal`` with the first-order BHA problem by shift-invert Arnoldi against the former dense
   QZ of the same matrices (``FIRST_ORDER_DENSE_LIMIT`` raised back to 400), in one process
   (target ≥ 5×).
2. A 31-speed Campbell diagram (0:300:10 rpm) against one ``modal`` call, each timed in a fresh
   process after a warm-up on another case (C1); best of three (target ≤ 3×).
3. The Campbell diagram in its checked modal basis against the full solve at every speed:
   lateral frequencies and critical speeds within 1e-6 relative.
4. The same two checks on the J-well (``jwell_directional.yaml``: lateral modes about the
   wall-contact state, with Greenhill's torque), whose Campbell diagram also runs in the checked
   basis: 31 speeds ≤ 3× one ``modal``, critical speeds within 1e-6 of the full solve.

Run: ``python benchmarks/campbell.py``; prints the numbers, exits 1 if a target is missed.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # see benchmarks/modal.py
os.environ.setdefault("OMP_NUM_THREADS", "1")

import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import drillstem as ds  # noqa: E402
from drillstem.analysis import eigen  # noqa: E402
from drillstem.examples import example_path  # noqa: E402

SPEEDS = "np.arange(0, 301, 10.0)"
FRESH = """
import os, time
import numpy as np
import drillstem as ds
from drillstem.examples import example_path
warm = ds.load_case(example_path("C1"))
ds.modal(warm); ds.campbell(warm, np.arange(0, 301, 100.0))
case = ds.load_case(example_path("{name}"))
start = time.perf_counter()
{call}
print(time.perf_counter() - start)
"""


def fresh(call: str, name: str = "C5-A") -> float:
    """Best of three fresh processes, each timing ``call`` on example ``name`` after the
    warm-up (a fresh case: its contact statics, if any, are solved inside the timing)."""
    times = []
    for _ in range(3):
        out = subprocess.run(
            [sys.executable, "-c", FRESH.format(call=call, name=name)],
            capture_output=True,
            text=True,
            check=True,
        )
        times.append(float(out.stdout.split()[-1]))
    return min(times)


def best(function, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> int:
    ok = True
    case = ds.load_case(example_path("C5-A"))
    ds.modal(case)
    new = best(lambda: ds.modal(case), repeat=9)
    limit = eigen.FIRST_ORDER_DENSE_LIMIT
    eigen.FIRST_ORDER_DENSE_LIMIT = 400  # the former dense QZ up to 2n = 400
    try:
        old = best(lambda: ds.modal(case))
    finally:
        eigen.FIRST_ORDER_DENSE_LIMIT = limit
    print(f"modal C5-A: dense QZ {old:.3f} s, shift-invert {new:.3f} s: {old / new:.1f}× (≥ 5×)")
    ok &= old / new >= 5

    t_modal = fresh("ds.modal(case)")
    t_campbell = fresh(f"ds.campbell(case, {SPEEDS})")
    ratio = t_campbell / t_modal
    print(
        f"fresh process: modal {t_modal:.3f} s, 31-speed campbell {t_campbell:.3f} s: "
        f"{ratio:.2f}× one modal (≤ 3×)"
    )
    ok &= ratio <= 3

    ok &= against_full_solve(case)

    jwell = "jwell_directional.yaml"
    t_modal = fresh("ds.modal(case)", jwell)
    t_campbell = fresh(f"ds.campbell(case, {SPEEDS})", jwell)
    ratio = t_campbell / t_modal
    print(
        f"J-well, fresh process: modal {t_modal:.3f} s, 31-speed campbell {t_campbell:.3f} s: "
        f"{ratio:.2f}× one modal (≤ 3×)"
    )
    ok &= ratio <= 3
    ok &= against_full_solve(ds.load_case(example_path(jwell)))
    return 0 if ok else 1


def against_full_solve(case) -> bool:
    """The diagram in its checked basis against the full solve at every speed (≤ 1e-6)."""
    speeds = np.arange(0, 301, 10.0)
    reduced = ds.campbell(case, speeds)
    start = time.perf_counter()
    full = ds.campbell(case, speeds, full_solve=True)
    t_full = time.perf_counter() - start
    freq = np.concatenate([b.frequency_hz for b in reduced.branches if b.type == "lateral"])
    freq_full = np.concatenate([b.frequency_hz for b in full.branches if b.type == "lateral"])
    crit = np.array([c["rpm"] for c in reduced.crossings])
    crit_full = np.array([c["rpm"] for c in full.crossings])
    same = len(crit) == len(crit_full)
    f_err = float(np.max(np.abs(freq / freq_full - 1)))
    c_err = float(np.max(np.abs(crit / crit_full - 1))) if same and len(crit) else 0.0
    print(
        f"{case.name}: campbell against the full solve at every speed ({t_full:.2f} s): "
        f"lateral frequencies {f_err:.1e}, {len(crit)} critical speeds {c_err:.1e} relative "
        "(≤ 1e-6)"
    )
    return same and f_err <= 1e-6 and c_err <= 1e-6


if __name__ == "__main__":
    sys.exit(main())
