"""Critical-speed tables, assessments and operating windows save to JSON and load back
unchanged."""

from __future__ import annotations

import numpy as np

from drillstem.examples import example_path
from drillstem.study.api import assess, critical_speeds, operating_window
from saved_results import assert_round_trip


def test_critical_speeds(tmp_path):
    assert_round_trip(critical_speeds(example_path("C5-A"), [1200.0, 1295.0]), tmp_path)


def test_assess():
    result = assess(example_path("C5-A"), depths=[1295.0], time_run=False)
    back = assert_round_trip(result)
    assert [(i.what, i.verdict) for i in back.items] == [(i.what, i.verdict) for i in result.items]


def test_operating_window():
    assert_round_trip(operating_window(example_path("C7"), wob=np.arange(2e4, 2e5 + 1, 4e4)))


def test_parameter_study():
    from drillstem.study.api import parameter_study

    study = parameter_study(example_path("C3"), ["operation.wob=0:150000:150000"], rpm=0.0)
    assert_round_trip(study)
