"""Statics, modal, Campbell and response results save to JSON and load back unchanged."""

from __future__ import annotations

import pytest

from drillstem.analysis.api import campbell, harmonic_response, modal, statics
from drillstem.analysis.modes import ModalResult
from drillstem.analysis.statics import StaticsResult
from drillstem.examples import example_path
from saved_results import assert_round_trip


@pytest.mark.parametrize("name", ["C3", "J-well"])  # pinned; the string on the wall (contact)
def test_statics(name, tmp_path):
    result = statics(example_path(name))
    back = assert_round_trip(result, tmp_path)
    assert back.support == result.support
    if result.contact is not None:  # computed on first use, kept by the saved result
        assert back.contact.wall_buckling_wob_n == result.contact.wall_buckling_wob_n


@pytest.mark.parametrize("name", ["C3", "J-well"])
def test_modal(name):
    assert_round_trip(modal(example_path(name)))


def test_campbell():
    assert_round_trip(campbell(example_path("C3"), [0.0, 60.0, 120.0]))


def test_harmonic_response():
    assert_round_trip(harmonic_response(example_path("C4"), [20.0, 60.0, 100.0]))


def test_a_saved_result_loads_only_as_its_own_class():
    text = statics(example_path("C3")).to_json()
    with pytest.raises(ValueError, match="holds a StaticsResult, not a ModalResult"):
        ModalResult.from_json(text)
    with pytest.raises(ValueError, match="not a saved drillstem result"):
        StaticsResult.from_json('{"case": "C3"}')
