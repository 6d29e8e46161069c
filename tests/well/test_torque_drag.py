"""Soft-string torque and drag against exact solutions (straight hole, capstan, vertical)."""

import numpy as np
import pytest

from drillstem.analysis.statics import statics
from drillstem.case.loader import load_case
from drillstem.case.units import GRAVITY
from drillstem.well.grid import string_grid
from drillstem.well.torque_drag import torque_drag, trip_tension
from drillstem.well.trajectory import DEG

PIPE = {"kind": "drill_pipe", "length": 1500.0, "od": 0.127, "id": 0.1086}
COLLAR = {"kind": "drill_collar", "length": 150.0, "od": 0.2032, "id": 0.0714}


def case_with(survey, **extra):
    data = {
        "name": "t&d",
        "string": [dict(PIPE), dict(COLLAR)],
        "bit": {"diameter": 0.311},
        "fluid": {"density": 1200.0},
        "wellbore": {"survey": survey, "contact": {"friction": {"cased": 0.2, "open": 0.3}}},
    }
    for key, value in extra.items():
        data[key] = value
    return load_case(data)


def buoyed(component, rho_f=1200.0, rho_s=7833.0):
    area = np.pi / 4 * (component["od"] ** 2 - component["id"] ** 2)
    return GRAVITY * (rho_s - rho_f) * area


@pytest.mark.parametrize("inclination", [0.0, 25.0, 60.0, 90.0])
def test_straight_inclined_hole_is_exact(inclination):
    # a hole inclined from the surface: T = T_bit + Σ w L (cos α ± μ sin α), exactly
    case = case_with([[0, inclination, 45.0], [2000, inclination, 45.0]], operation={"wob": 0})
    result = torque_drag(case)
    a, mu = inclination * DEG, 0.3
    w_l = [buoyed(PIPE) * PIPE["length"], buoyed(COLLAR) * COLLAR["length"]]
    up = sum(w * (np.cos(a) + mu * np.sin(a)) for w in w_l)
    down = sum(w * (np.cos(a) - mu * np.sin(a)) for w in w_l)
    assert result.operations["trip_out"].hook_load_n == pytest.approx(up, rel=1e-9)
    if down > 0:
        assert result.operations["trip_in"].hook_load_n == pytest.approx(down, rel=1e-9)
    else:
        assert result.operations["trip_in"].locked_up
    rotating = result.operations["rotating_off_bottom"]
    assert rotating.hook_load_n == pytest.approx(sum(w * np.cos(a) for w in w_l), rel=1e-9)
    # torque: μ w sin α r_c L of each component
    torque = mu * np.sin(a) * (w_l[0] * PIPE["od"] / 2 + w_l[1] * COLLAR["od"] / 2)
    assert rotating.surface_torque_nm == pytest.approx(torque, rel=1e-9, abs=1e-6)
    side = rotating.side_force_n_per_m
    assert side[1] == pytest.approx(buoyed(PIPE) * np.sin(a), rel=1e-9, abs=1e-9)


def test_capstan_law_for_a_weightless_string_around_an_arc():
    # weightless string pulled around a 60° arc: T_top = T_bit exp(μ β) (and exp(−μβ) running in)
    radius = 30 / (3 * DEG)
    arc = radius * 60 * DEG
    survey = [[0, 0, 0], [200, 0, 0], [200 + arc, 60, 0], [1700, 60, 0]]
    case = case_with(survey, analysis={"gravity": False})
    grid = string_grid(case)
    pull = 1.0e5
    beta = 60 * DEG
    out = trip_tension(grid, "trip_out", pull)
    assert out[0] == pytest.approx(pull * np.exp(0.3 * beta), rel=1e-9)
    run_in = trip_tension(grid, "trip_in", pull)
    assert run_in[0] == pytest.approx(pull * np.exp(-0.3 * beta), rel=1e-9)


def test_capstan_with_a_turn_in_a_tilted_plane():
    # build and walk at once: the law holds for the total dogleg of the arc
    survey = [[0, 0, 0], [100, 0, 0], [100.0001, 1e-6, 0], [700, 50, 80], [1700, 50, 80]]
    case = case_with(survey, analysis={"gravity": False})
    grid = string_grid(case)
    path = grid.path
    beta = float(np.sum(path.dogleg))
    out = trip_tension(grid, "trip_out", 5.0e4)
    assert out[0] == pytest.approx(5.0e4 * np.exp(0.3 * beta), rel=1e-8)


def test_vertical_hole_matches_the_statics_hook_load():
    data = {
        "name": "vertical",
        "string": [dict(PIPE), dict(COLLAR)],
        "bit": {"diameter": 0.311},
        "fluid": {"density": 1200.0},
        "operation": {"wob": 80e3},
    }
    case = load_case(data)
    state = statics(case)
    result = torque_drag(case)
    for name in ("drilling",):
        assert result.operations[name].hook_load_n == pytest.approx(state.hook_load_n, rel=1e-12)
    weight = buoyed(PIPE) * PIPE["length"] + buoyed(COLLAR) * COLLAR["length"]
    for name in ("trip_out", "trip_in", "rotating_off_bottom"):
        assert result.operations[name].hook_load_n == pytest.approx(weight, rel=1e-12)
        assert result.operations[name].surface_torque_nm == pytest.approx(0.0, abs=1e-9)


def test_drilling_with_bit_torque_and_inclined_statics_agree():
    survey = [[0, 0, 0], [300, 0, 0], [900, 40, 120], [2000, 40, 120]]
    case = case_with(survey, operation={"wob": 60e3, "bit_torque": "8 kN*m"})
    result = torque_drag(case)
    drilling = result.operations["drilling"]
    # the axial force without friction is the statics' effective tension
    assert drilling.hook_load_n == pytest.approx(statics(case).hook_load_n, rel=1e-9)
    assert drilling.torque_nm[-1] == pytest.approx(8000.0)
    assert drilling.surface_torque_nm > result.operations["rotating_off_bottom"].surface_torque_nm
    # pick-up > rotating > slack-off in a deviated hole
    ops = result.operations
    assert ops["trip_out"].hook_load_n > ops["rotating_off_bottom"].hook_load_n
    assert ops["rotating_off_bottom"].hook_load_n > ops["trip_in"].hook_load_n


def test_no_bit_torque_is_zero_with_a_note():
    case = case_with([[0, 0, 0], [2000, 10, 0]], operation={"wob": 30e3})
    result = torque_drag(case)
    assert result.bit_torque_nm == 0.0
    assert any("no bit torque" in n for n in result.notes)


def test_tool_joints_carry_the_torque_and_add_weight():
    survey = [[0, 30, 0], [2000, 30, 0]]
    plain = torque_drag(case_with(survey))
    pipe = dict(PIPE, tool_joint={"od": 0.168, "length": 0.5})
    data = {
        "string": [pipe, dict(COLLAR)],
        "bit": {"diameter": 0.311},
        "fluid": {"density": 1200.0},
        "wellbore": {"survey": survey, "contact": {"friction": {"open": 0.3}}},
    }
    joints = torque_drag(load_case(data))
    extra = np.pi / 4 * (0.168**2 - 0.127**2) * 0.5 / 9.14 * GRAVITY * (7833 - 1200) * 1500
    a = 30 * DEG
    rot_plain = plain.operations["rotating_off_bottom"]
    rot_joint = joints.operations["rotating_off_bottom"]
    assert rot_joint.hook_load_n - rot_plain.hook_load_n == pytest.approx(
        extra * np.cos(a), rel=1e-9
    )
    w_pipe = buoyed(PIPE) * 1500 + extra
    torque = 0.3 * np.sin(a) * (w_pipe * 0.168 / 2 + buoyed(COLLAR) * 150 * COLLAR["od"] / 2)
    assert rot_joint.surface_torque_nm == pytest.approx(torque, rel=1e-9)


def test_cased_and_open_hole_friction():
    survey = [[0, 45, 0], [2000, 45, 0]]
    case = case_with(
        survey,
        wellbore={
            "survey": survey,
            "casing": [{"shoe_depth": 1000.0, "id": 0.315}],
            "contact": {"friction": {"cased": 0.1, "open": 0.4}},
        },
    )
    result = torque_drag(case)
    a = 45 * DEG
    wp, wc = buoyed(PIPE), buoyed(COLLAR)
    up = (
        wp * 1000 * (np.cos(a) + 0.1 * np.sin(a))
        + wp * 500 * (np.cos(a) + 0.4 * np.sin(a))
        + wc * 150 * (np.cos(a) + 0.4 * np.sin(a))
    )
    assert result.operations["trip_out"].hook_load_n == pytest.approx(up, rel=1e-9)


def test_helical_buckling_adds_mitchell_force_and_can_lock_up():
    # a long horizontal section slacked off: compression grows, buckles helically, locks up
    survey = [[0, 0, 0], [300, 0, 0], [300 + 573 * np.pi / 2, 90, 0], [6000, 90, 0]]
    data = {
        "string": [
            {"kind": "drill_pipe", "length": 5800.0, "od": 0.0889, "id": 0.0703},
            {"kind": "drill_collar", "length": 100.0, "od": 0.12, "id": 0.05},
        ],
        "bit": {"diameter": 0.2159},
        "fluid": {"density": 1100.0},
        "wellbore": {"survey": survey, "contact": {"friction": {"open": 0.4}}},
    }
    result = torque_drag(load_case(data))
    slack = result.operations["trip_in"]
    assert slack.locked_up
    assert slack.hook_load_n is None
    assert any("lock-up" in n for n in result.notes)
    assert result.to_dict()["operations"]["trip_in"]["lock_up"]["md_m"] >= 0.0
