"""The ``study`` subpackage and the parameter-study function no longer share a name."""

from __future__ import annotations

import subprocess
import sys

import drillstem


def test_subpackage_importable_after_top_level_import():
    """``import drillstem.study.sweep`` and attribute access work in a fresh interpreter."""
    code = (
        "import drillstem, drillstem.study.sweep, drillstem.study.vary, drillstem.study.api\n"
        "assert drillstem.study.api.critical_speeds is drillstem.critical_speeds\n"
        "assert drillstem.study.api.parameter_study is drillstem.parameter_study\n"
        "assert callable(drillstem.study.sweep.critical_speeds)\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_the_study_package_is_a_plain_package():
    """``drillstem.study`` is the subpackage only: not callable (the parameter study is
    ``drillstem.parameter_study``)."""
    assert not callable(drillstem.study)
    assert callable(drillstem.parameter_study)
