"""The ``study`` subpackage and the parameter-study function no longer share a name."""

from __future__ import annotations

import subprocess
import sys

import pytest

import drillstem
from drillstem.examples import example_path


def test_subpackage_importable_after_top_level_import():
    """``import drillstem.study.sweep`` and attribute access work in a fresh interpreter."""
    code = (
        "import drillstem, drillstem.study.sweep, drillstem.study.vary, drillstem.study.api\n"
        "assert drillstem.study.api.critical_speeds is drillstem.critical_speeds\n"
        "assert drillstem.study.api.parameter_study is drillstem.parameter_study\n"
        "assert callable(drillstem.study.sweep.critical_speeds)\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_deprecated_study_call_forwards_with_a_warning():
    vary = ["operation.wob=0:150000:150000"]
    expected = drillstem.parameter_study(example_path("C3"), vary, all_lateral=True, rpm=0)
    with pytest.warns(DeprecationWarning, match="parameter_study"):
        old = drillstem.study(example_path("C3"), vary, all_lateral=True, rpm=0)
    assert old.to_frame().equals(expected.to_frame())
