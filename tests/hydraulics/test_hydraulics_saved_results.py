"""Hydraulics results save to JSON and load back unchanged."""

from __future__ import annotations

import pytest

from drillstem.examples import example_path
from drillstem.hydraulics.api import hydraulic_analysis
from saved_results import assert_round_trip


@pytest.mark.parametrize("name", ["C6", "C5-A"])  # vertical; with a well path
def test_hydraulics(name, tmp_path):
    assert_round_trip(hydraulic_analysis(example_path(name)), tmp_path)
