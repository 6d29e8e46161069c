"""Time-run results (linear and coupled) save to JSON and load back unchanged."""

from __future__ import annotations

import pytest

from drillstem.case.loader import read_mapping
from drillstem.dynamics.api import simulate
from drillstem.examples import example_path
from saved_results import assert_round_trip


def test_linear_time_run(tmp_path):
    data = read_mapping(example_path("C4"))
    data["simulation"].update(duration=2.0, spin_up=0.5, summary_start=1.0)
    back = assert_round_trip(simulate(data), tmp_path)
    assert back.summary_mask.any()  # the summary window comes back with the series


@pytest.mark.slow
def test_coupled_time_run():
    data = read_mapping(example_path("C5-A-coupled"))
    data["simulation"].update(duration=1.0, spin_up=0.2, summary_start=0.5)
    assert_round_trip(simulate(data))
