"""Start-up of the everyday commands (issue 15): heavy libraries load only where used.

1. ``drillstem --help`` against ``python -c "import numpy"`` (target: ≤ 5×).
2. ``drillstem check`` on a case written with unit strings (so pint's registry is built; from
   its definition cache after the first run) against ``python -c "import pint"`` (target: ≤ 1 s
   more).
3. ``drillstem check`` on C5 Well A (SI numbers and two unit strings, '600 gal/min' and
   '39.5 kN') against ``python -c "import numpy"`` (target: ≤ 0.6 s more; pint is imported
   without dask).

Each is the best of five fresh processes, run here one after the other. Run:
``python benchmarks/startup.py``; prints the numbers, exits 1 if a target is missed.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from drillstem.examples import example_path

RUNS = 5
UNITS_CASE = """\
string:
  - {kind: drill_pipe, length: "9000 ft", od: "5 in", id: "4.276 in", linear_weight: "19.5 lbf/ft"}
  - {kind: drill_collar, length: "90 ft", od: "8 in", id: "2.8125 in", element_length: 1.0}
fluid: {density: "10 lb/gal"}
operation: {wob: "30 klbf", rpm: "120 rpm"}
"""
CLI = [sys.executable, "-m", "drillstem.cli"]


def best(command: list[str]) -> float:
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> int:
    with tempfile.TemporaryDirectory() as folder:
        units = Path(folder) / "units.yaml"
        units.write_text(UNITS_CASE, encoding="utf-8")
        subprocess.run([*CLI, "check", str(units)], check=True, capture_output=True)  # the cache
        numpy = best([sys.executable, "-c", "import numpy"])
        help_ = best([*CLI, "--help"])
        pint = best([sys.executable, "-c", "import pint"])
        check = best([*CLI, "check", str(units)])
        plain = best([*CLI, "check", str(example_path("C5-A"))])
    print(
        f"drillstem --help {help_:.3f} s, import numpy {numpy:.3f} s: {help_ / numpy:.1f}× (≤ 5×)"
    )
    print(
        f"drillstem check (unit strings) {check:.3f} s, import pint {pint:.3f} s: "
        f"+{check - pint:.2f} s (≤ 1 s)"
    )
    print(
        f"drillstem check C5-A {plain:.3f} s, import numpy {numpy:.3f} s: "
        f"+{plain - numpy:.2f} s, {plain / numpy:.1f}× (≤ +0.6 s)"
    )
    ok = help_ <= 5 * numpy and check - pint <= 1.0 and plain - numpy <= 0.6
    print("targets met" if ok else "TARGET MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
