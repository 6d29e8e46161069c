"""Inclined and curved-hole buckling limits (WELLBORE.md §3) and Mitchell's wall force."""

import numpy as np
import pytest

import drillstem as ds
from drillstem.case.loader import load_case
from drillstem.case.units import GRAVITY
from drillstem.well.buckling import (
    buckling_sections,
    chen_cheatham,
    dawson_paslay,
    he_kyllingstad,
    vertical_limits,
)
from drillstem.well.grid import string_grid
from drillstem.well.torque_drag import torque_drag

PIPE_OD, PIPE_ID, HOLE = 0.127, 0.1086, 0.2159
EI = 2.0e11 * np.pi / 64 * (PIPE_OD**4 - PIPE_ID**4)
W = GRAVITY * (7833 - 1100) * np.pi / 4 * (PIPE_OD**2 - PIPE_ID**2)
R = (HOLE - PIPE_OD) / 2


def horizontal_case(wob=0.0, survey=None):
    survey = survey or [[0, 0, 0], [500, 0, 0], [500 + 573 * np.pi / 2, 90, 0], [4000, 90, 0]]
    return load_case(
        {
            "string": [{"kind": "drill_pipe", "length": 4000.0, "od": PIPE_OD, "id": PIPE_ID}],
            "bit": {"diameter": HOLE},
            "fluid": {"density": 1100.0},
            "operation": {"wob": wob},
            "wellbore": {"survey": survey},
        }
    )


def test_closed_forms():
    a = np.radians(60)
    assert dawson_paslay(EI, W, R, a) == pytest.approx(2 * np.sqrt(EI * W * np.sin(a) / R))
    assert chen_cheatham(EI, W, R, a) == pytest.approx(np.sqrt(2) * dawson_paslay(EI, W, R, a))
    s, h = vertical_limits(EI, W)
    assert s == pytest.approx(1.94 * (EI * W**2) ** (1 / 3))
    assert h == pytest.approx(5.55 * (EI * W**2) ** (1 / 3))


def test_curved_limit_tends_to_dawson_paslay_and_build_beats_drop():
    a = np.radians(45)
    straight = dawson_paslay(EI, W, R, a)
    for build in (True, False):
        assert he_kyllingstad(EI, W, R, a, 1e-9, build) == pytest.approx(straight, rel=1e-6)
    kappa = np.radians(3) / 30
    assert he_kyllingstad(EI, W, R, a, kappa, True) > straight
    assert he_kyllingstad(EI, W, R, a, kappa, False) < straight
    # the build value solves F² − (8 EI κ / r) F − 4 EI w sin α / r ... in He–Kyllingstad's form
    f = he_kyllingstad(EI, W, R, a, kappa, True)
    assert f == pytest.approx(
        4 * EI * kappa / R * (1 + np.sqrt(1 + R * W * np.sin(a) / (4 * EI * kappa**2)))
    )


def test_sections_of_a_horizontal_well():
    case = horizontal_case()
    sections = buckling_sections(case, string_grid(case))
    criteria = [s.criterion for s in sections]
    assert criteria[0] == "vertical"
    assert "he-kyllingstad-build" in criteria
    horizontal = sections[-1]
    assert horizontal.criterion == "dawson-paslay" and horizontal.applies
    assert horizontal.sinusoidal_n == pytest.approx(2 * np.sqrt(EI * W / R), rel=1e-9)
    assert horizontal.helical_n == pytest.approx(2 * np.sqrt(2) * np.sqrt(EI * W / R), rel=1e-9)


def test_statics_reports_the_buckled_section():
    limit = 2 * np.sqrt(2) * np.sqrt(EI * W / R)
    state = ds.statics(horizontal_case(wob=1.5 * limit))
    tail = state.buckling_sections[-1]
    assert tail.state == "helical"
    assert tail.max_compression_n == pytest.approx(1.5 * limit, rel=1e-6)
    assert any("helical buckling in the hole" in w for w in state.warnings)
    assert state.to_dict()["buckling"][-1]["state"] == "helical"
    calm = ds.statics(horizontal_case(wob=0.5 * 2 * np.sqrt(EI * W / R)))
    assert calm.buckling_sections[-1].state == "none"


def test_mitchell_force_in_a_helically_buckled_horizontal_section():
    # drilling (rotating) with WOB above the helical limit: N = w + r F² / (4 EI) at the bit
    limit = 2 * np.sqrt(2) * np.sqrt(EI * W / R)
    wob = 2.0 * limit
    result = torque_drag(horizontal_case(wob=wob), ("drilling",))
    side = result.operations["drilling"].side_force_n_per_m
    assert side[-1] == pytest.approx(W + R * wob**2 / (4 * EI), rel=1e-9)
