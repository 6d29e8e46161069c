"""Preloaded by the jobs' fork server: imports the analyses and runs one small job (C2 modal),
so that the lazy set-up (unit registry, pandas, figure code) is done once and every forked job
process starts warm."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from ..examples import example_path
from .worker import execute


def warm_up() -> None:
    folder = Path(tempfile.mkdtemp(prefix="drillstem-warm-"))
    try:
        shutil.copyfile(example_path("C2"), folder / "case.yaml")
        execute(folder, "case.yaml", "modal", {}, "si", lambda kind, value: None)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


warm_up()
