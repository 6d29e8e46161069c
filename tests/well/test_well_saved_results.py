"""Torque-and-drag and broomstick results save to JSON and load back unchanged."""

from __future__ import annotations

from drillstem.examples import example_path
from drillstem.well.api import broomstick, torque_drag
from saved_results import assert_round_trip


def test_torque_drag(tmp_path):
    assert_round_trip(torque_drag(example_path("J-well")), tmp_path)


def test_broomstick():
    assert_round_trip(broomstick(example_path("J-well"), [1000.0, 2000.0]))
