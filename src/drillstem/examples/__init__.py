"""Bundled example cases (the published cases of CASES.md)."""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path

#: example name -> file name
EXAMPLES = {
    "C1": "c1_analytical.yaml",
    "C2": "c2_payne.yaml",
    "C3": "c3_parametric.yaml",
    "C6": "c6_hydraulics.yaml",
}


def example_path(name: str) -> Path:
    """Path of a bundled example case by name (C1, C2, …; case-insensitive) or file name."""
    key = name.upper()
    file = EXAMPLES.get(key) or (name if name in EXAMPLES.values() else None)
    if file is None:
        known = ", ".join(EXAMPLES)
        raise KeyError(f"no example named {name!r}; expected one of {known}")
    return Path(str(resources.files(__package__) / file))


def copy_example(name: str, folder: str | Path) -> Path:
    """Copy a bundled example into ``folder`` (created if needed); returns the new file."""
    source = example_path(name)
    target_dir = Path(folder)
    target_dir.mkdir(parents=True, exist_ok=True)
    target = target_dir / source.name
    shutil.copyfile(source, target)
    return target
