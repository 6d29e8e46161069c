"""The examples in the docstrings run, on the bundled cases, and every public function has one.

The doctests of ``src/drillstem`` run here, one test per docstring, as
``pytest --doctest-modules src/drillstem/...`` runs them (the same option flags: the
``doctest_optionflags`` of pyproject.toml). Only the modules whose source holds an example are
imported, so a module with heavy optional imports (the web page, Dask) costs nothing unless it
has one. Where an example claims a number, its expected value is a closed form worked out in the
example itself or a published number (the C6 bit pressure drop); elsewhere it shows structure
(names, counts, shapes), never a number copied from the package's own output.

The public functions are the names at the top of the package (``drillstem.__all__``), the well
package's doors (``drillstem.well.api``) and the functions the API reference pages list
(``::: name`` in docs/reference/*.md).
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import io
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
REFERENCE = ROOT / "docs" / "reference"

#: the time runs: quick once numba's compiled kernels are cached, but compiling them on a cold
#: cache takes a minute or more, so they run with the end-to-end checks (``pytest -m slow``)
SLOW_MODULES = {"drillstem.dynamics.simulation", "drillstem.dynamics.coupled"}

#: as pyproject.toml's ``doctest_optionflags`` (checked below)
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules_with_examples() -> list[str]:
    """Dotted names of the modules under src/drillstem whose source holds a ``>>>`` line."""
    names = []
    for path in sorted((SRC / "drillstem").rglob("*.py")):
        if re.search(r"^\s*>>> ", path.read_text(encoding="utf-8"), re.M):
            parts = path.relative_to(SRC).with_suffix("").parts
            names.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return names


def _doctests(module_name: str) -> list[doctest.DocTest]:
    module = importlib.import_module(module_name)
    tests = doctest.DocTestFinder(exclude_empty=True).find(module, module_name)
    return sorted((t for t in tests if t.examples), key=lambda t: t.name)


def _params():
    params = []
    for name in _modules_with_examples():
        marks = [pytest.mark.slow] if name in SLOW_MODULES else []
        for test in _doctests(name):
            params.append(pytest.param(test, id=test.name, marks=marks))
    return params


@pytest.mark.parametrize("test", _params())
def test_docstring_examples_run(test: doctest.DocTest):
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    report = io.StringIO()
    outcome = runner.run(test, out=report.write, clear_globs=True)
    assert outcome.failed == 0, report.getvalue()


def _public_functions() -> dict[str, object]:
    """Name -> function of every public door (see the module docstring)."""
    import drillstem
    import drillstem.well.api as well_api

    found = {}
    for name in drillstem.__all__:
        obj = getattr(drillstem, name)
        if inspect.isfunction(obj):
            found[f"drillstem.{name}"] = obj
    for name, obj in vars(well_api).items():
        if inspect.isfunction(obj) and obj.__module__ == well_api.__name__ and name[0] != "_":
            found[f"{well_api.__name__}.{name}"] = obj
    for page in sorted(REFERENCE.glob("*.md")):
        for target in re.findall(r"^::: ([\w.]+)", page.read_text(encoding="utf-8"), re.M):
            obj = _resolve(target)
            if inspect.isfunction(obj):
                found[target] = obj
    return found


def _resolve(dotted: str):
    """The object a mkdocstrings identifier names (a module, or an attribute of one)."""
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for attr in parts[cut:]:
            obj = getattr(obj, attr)
        return obj
    raise ImportError(dotted)


def test_every_public_function_has_an_example_that_runs_here():
    functions = _public_functions()
    assert len(functions) >= 15  # the doors of today: load_case … coupled_run, the hydraulics
    without = sorted(name for name, f in functions.items() if ">>> " not in (f.__doc__ or ""))
    assert not without, f"public functions without an example in their docstring: {without}"
    run_here = set(_modules_with_examples())
    not_run = sorted(name for name, f in functions.items() if f.__module__ not in run_here)
    assert not not_run, f"examples that this test file does not run: {not_run}"


def test_pytest_doctest_flags_match_the_ones_used_here():
    """``pytest --doctest-modules src/drillstem/...`` reads the flags from pyproject.toml."""
    import tomllib

    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    flags = config["tool"]["pytest"]["ini_options"]["doctest_optionflags"].split()
    assert sum(doctest.OPTIONFLAGS_BY_NAME[f] for f in flags) == FLAGS
