"""Heavy libraries load only in the commands that use them (a correctness check, not a timing).

Each command runs in a fresh interpreter under ``-X importtime``, which writes one line per module
the process imports (its first import) to stderr; the test reads the module names from there.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from drillstem.examples import example_path

#: libraries only the commands that use them may import (sweeps on a cluster, the coupled run's
#: compiled kernels, interactive figures, the web server)
HEAVY = ("dask", "distributed", "numba", "plotly", "fastapi")


def imported_modules(*args: str) -> set[str]:
    """The modules a ``python -m drillstem.cli ARGS`` process imports (exit status 0 asserted)."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    done = subprocess.run(
        [sys.executable, "-X", "importtime", "-m", "drillstem.cli", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    names = set()
    for line in done.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            name = line.rsplit("|", 1)[1].strip()
            if name != "package":  # the header line
                names.add(name)
    return names


def top_level(modules: set[str]) -> set[str]:
    return {m.split(".")[0] for m in modules}


@pytest.mark.slow
def test_check_imports_pint_without_dask_and_no_other_heavy_library():
    # C5 Well A gives '600 gal/min' and '39.5 kN': pint is needed, and must come without dask
    modules = top_level(imported_modules("check", str(example_path("C5-A"))))
    assert "pint" in modules  # the unit strings were parsed
    assert not modules & set(HEAVY), sorted(modules & set(HEAVY))


@pytest.mark.slow
def test_help_and_torque_drag_import_no_heavy_library():
    assert not top_level(imported_modules("--help")) & set(HEAVY)
    modules = top_level(imported_modules("torque-drag", str(example_path("J-well"))))
    assert not modules & set(HEAVY), sorted(modules & set(HEAVY))
