"""Speed of ``modal`` on fine meshes and of its buckling-WOB search (one process, ratios).

1. ``modal`` of the 3000 m benchmark string of ``benchmarks/modal.py`` meshed to 3006, 6006 and
   9006 DOFs (6, 3 and 2 m elements): target, the 9006-DOF call ≤ 2× the 6006-DOF one.
2. At 9006 DOFs, the buckling WOB (and its mode) by the one eigen solve against the former route
   (bisection on WOB with ~39 Cholesky factorisations, then inverse iteration for the mode),
   and the former fallback where the factorisation just below the critical WOB failed by
   rounding (LAPACK's banded eigen solver with its vectors, O(n³)): the values agree to 1e-7.

Run: ``python benchmarks/modal_mesh.py``; prints the numbers, exits 1 if a target is missed.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # see benchmarks/modal.py
os.environ.setdefault("OMP_NUM_THREADS", "1")

import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import scipy.linalg as la  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))

import drillstem as ds  # noqa: E402
from drillstem.analysis import linear_buckling as lb  # noqa: E402
from drillstem.analysis.build import full_system  # noqa: E402
from drillstem.case import load_case  # noqa: E402
from modal import string_case  # noqa: E402
from timing import median_time  # noqa: E402


def main() -> int:
    times = {}
    for element, dofs in ((6.0, 3006), (3.0, 6006), (2.0, 9006)):
        case = load_case(string_case(element, element))
        times[dofs] = median_time(lambda case=case: ds.modal(case), runs=5)
        print(f"modal at {dofs} DOFs: {times[dofs] * 1e3:.0f} ms")
    ratio = times[9006] / times[6006]
    print(f"9006 / 6006 DOFs: {ratio:.2f}× (≤ 2×)")

    system = full_system(load_case(string_case(2.0, 2.0)))
    t_check = median_time(lambda: lb.buckling_check(system, 60e3), runs=5)
    new = lb.buckling_check(system, 60e3).buckling_wob
    _, k_zero, k_unit = lb.pencil(system)
    upper = system.buoyed_weight()

    def former():
        wob = lb.bisect_buckling_wob(k_zero, k_unit, upper)
        lb.lowest_mode((k_zero - (1 - 1e-6) * wob * k_unit).tocsr())
        return wob

    t_former = median_time(former, runs=3)
    old = former()
    ab = lb._banded((k_zero - (1 - 1e-6) * old * k_unit).tocsr())
    start = time.perf_counter()
    la.eig_banded(ab, lower=True, select="i", select_range=(0, 0))
    t_fallback = time.perf_counter() - start
    error = abs(new / old - 1)
    print(
        f"buckling WOB at 9006 DOFs: eigen solve {t_check * 1e3:.1f} ms (the whole check), "
        f"bisection + inverse iteration {t_former * 1e3:.1f} ms "
        f"({t_former / t_check:.1f}×), the former dense fallback {t_fallback:.2f} s; "
        f"{new:.1f} N against {old:.1f} N ({error:.1e} relative, ≤ 1e-7); "
        f"the check is {t_check / times[9006] * 100:.0f} % of the modal call"
    )
    ok = ratio <= 2.0 and error <= 1e-7
    print("targets met" if ok else "TARGET MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
