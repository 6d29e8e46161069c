"""Start-up of the everyday commands (issue 15): heavy libraries load only where used.

1. ``drillstem --help`` against ``python -c "import numpy"`` (target: ≤ 5×).
2. ``drillstem check`` on C5 Well A against ``python -c "import pint"`` (target: ≤ 1 s more).

Each is the best of five fresh processes, run here one after the other. Run:
``python benchmarks/startup.py``; prints the numbers, exits 1 if a target is missed.
"""

from __future__ import annotations

import subprocess
import sys
import time

from drillstem.examples import example_path

RUNS = 5
CLI = [sys.executable, "-m", "drillstem.cli"]


def best(command: list[str]) -> float:
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> int:
    subprocess.run([*CLI, "check", str(example_path("C5-A"))], check=True, capture_output=True)
    numpy = best([sys.executable, "-c", "import numpy"])
    help_ = best([*CLI, "--help"])
    pint = best([sys.executable, "-c", "import pint"])
    check = best([*CLI, "check", str(example_path("C5-A"))])
    print(
        f"drillstem --help {help_:.3f} s, import numpy {numpy:.3f} s: {help_ / numpy:.1f}× (≤ 5×)"
    )
    print(f"drillstem check {check:.3f} s, import pint {pint:.3f} s: +{check - pint:.2f} s (≤ 1 s)")
    return 0 if help_ <= 5 * numpy and check - pint <= 1.0 else 1


if __name__ == "__main__":
    sys.exit(main())
