"""Coverage of the friction calibration's 95 % intervals, by Monte Carlo.

The rig time log of ``tests/coupled_rig_log.py`` (the package's own coupled run and soft-string
model; known μ cased 0.22, open 0.31, a 320 kN block weight, 2 kN hook-load and 0.1 kN·m torque
noise) is drawn with N noise seeds; each draw goes through ``torque-drag --log --calibrate
--json`` as a user's log would. Per factor: how often the 95 % interval holds the truth (with
the Clopper–Pearson 95 % interval of that coverage), and the ratio of the empirical standard
deviation of the fitted values to the mean reported σ (half-width / t₀.₉₇₅, taken as 1.96).
A ratio near 1 and a coverage whose interval holds 0.95 mean the intervals are honest.

The coupled run (the slow part of the generator) is made once and its samples reused.

Measured (100 draws, 2-core CPU, some 5–9 minutes): with the inverse-variance covariance
applied to the RMS-scaled fit and the in-slips block weight taken as exact, the cased interval
held the truth 83/100 (CP [0.742, 0.898]), the open 87/100 ([0.788, 0.929]), the spread
1.37× / 1.32× the reported σ; with the fit's own (sandwich) covariance and the block weight's
variance carried in, 99/100 each ([0.946, 1.000]), the spread 0.94× / 0.95× the reported σ.

Run: ``python benchmarks/calibration_coverage.py [N]`` (default 60 draws); prints the numbers,
exits 1 when 0.95 lies outside the coverage's Clopper–Pearson interval for a factor.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import json  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from typer.testing import CliRunner  # noqa: E402

import drillstem as ds  # noqa: E402
from coupled_rig_log import coupled_history, coupled_rig_rows  # noqa: E402
from drillstem.cli.main import app  # noqa: E402
from drillstem.examples import copy_example  # noqa: E402
from synthetic_rig_log import write_rig_log  # noqa: E402

TRUTH = {"cased": 0.22, "open": 0.31}
BLOCK = 320e3


def clopper_pearson(k: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """Exact binomial interval of a proportion k/n (Clopper and Pearson 1934)."""
    a = (1 - level) / 2
    low = 0.0 if k == 0 else float(stats.beta.ppf(a, k, n - k + 1))
    high = 1.0 if k == n else float(stats.beta.ppf(1 - a, k + 1, n - k))
    return low, high


def main(n: int = 60) -> int:
    runner = CliRunner()
    folder = Path(tempfile.mkdtemp(prefix="calib_coverage_"))
    case_file = copy_example("J-well", folder)
    case = ds.load_case(case_file)
    started = time.perf_counter()
    history = coupled_history(case)
    print(f"coupled run: {time.perf_counter() - started:.1f} s")
    found = {name: [] for name in TRUTH}
    blocks = []
    started = time.perf_counter()
    for seed in range(1, n + 1):
        rows = coupled_rig_rows(case, history, TRUTH["cased"], TRUTH["open"], BLOCK, seed=seed)
        log = write_rig_log(folder / f"log_{seed}.csv", rows)
        result = runner.invoke(
            app, ["torque-drag", str(case_file), "--log", str(log), "--calibrate", "--json"]
        )
        if result.exit_code != 0:
            print(f"seed {seed}: exit {result.exit_code}: {result.output[-400:]}")
            return 2
        fit = json.loads(result.stdout)["calibration"]
        blocks.append(fit["block_weight_n"])
        for name in TRUTH:
            f = fit["factors"][name]
            found[name].append((f["value"], *(f["interval_95"] or (np.nan, np.nan))))
    print(f"{n} draws: {time.perf_counter() - started:.1f} s")
    status = 0
    for name, truth in TRUTH.items():
        v = np.array(found[name], float)
        value, low, high = v[:, 0], v[:, 1], v[:, 2]
        held = int(np.sum((low <= truth) & (truth <= high)))
        a, b = clopper_pearson(held, n)
        sd = float(np.std(value, ddof=1))
        sigma = float(np.mean((high - low) / 2)) / 1.96
        print(
            f"{name:6s} coverage {held}/{n} = {held / n:.3f} (95 % CP [{a:.3f}, {b:.3f}]); "
            f"mean {np.mean(value):.5f} (truth {truth}), sd {sd:.5f}, mean reported σ "
            f"{sigma:.5f}, ratio {sd / sigma:.2f}"
        )
        if not a <= 0.95 <= b:
            status = 1
    blocks = np.array(blocks, float)
    print(f"block weight: mean {blocks.mean() / 1e3:.2f} kN, sd {blocks.std(ddof=1) / 1e3:.3f} kN")
    return status


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 60))
