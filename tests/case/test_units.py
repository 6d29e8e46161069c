"""Numbers with units in case files (CASEFILE.md: plain numbers are SI, strings carry a unit)."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drillstem.case import CaseError, load_case

# exact definitions (NIST SP 811): used to build reference values independently of pint
INCH = 0.0254
FOOT = 0.3048
POUND = 0.45359237  # kg
G0 = 9.80665  # m/s², standard gravity (lbf = lb × g0)
LBF = POUND * G0
GALLON = 231 * INCH**3  # US liquid gallon, m³


def _case(**sections) -> dict:
    data = {"string": [{"kind": "drill_collar", "length": 10.0, "od": 0.2, "id": 0.07}]}
    data.update(sections)
    return data


def _component(**fields) -> dict:
    base = {"kind": "drill_pipe", "length": 100.0, "od": 0.127, "id": 0.1}
    base.update(fields)
    return base


def _load_component(**fields):
    return load_case({"string": [_component(**fields)]}).string[0]


def test_od_in_inches():
    # 6.75 × 0.0254 = 0.17145 exactly in decimal; 1e-12 allows float rounding only
    assert _load_component(od="6.75 in").od == pytest.approx(0.17145, rel=1e-12)


def test_mud_weight_lb_per_gal():
    density = load_case(_case(fluid={"density": "12.5 lb/gal"})).fluid.density
    # the brief's 1497.83 has 6 significant figures: rel 1e-5 covers that rounding
    assert density == pytest.approx(1497.83, rel=1e-5)
    # against the exact definitions: 1e-12 allows float rounding only
    assert density == pytest.approx(12.5 * POUND / GALLON, rel=1e-12)


def test_flow_rate_gal_per_min():
    flow = load_case(_case(fluid={"flow_rate": "600 gal/min"})).fluid.flow_rate
    # 0.0378541 is given to 6 significant figures: rel 1e-6 covers that rounding
    assert flow == pytest.approx(0.0378541, rel=1e-6)
    assert flow == pytest.approx(600 * GALLON / 60, rel=1e-12)  # exact definitions: rounding only


def test_wob_klbf():
    wob = load_case(_case(operation={"wob": "30 klbf"})).operation.wob
    # 133446.6 is given to 7 significant figures: rel 1e-6 covers that rounding
    assert wob == pytest.approx(133446.6, rel=1e-6)
    assert wob == pytest.approx(30e3 * LBF, rel=1e-12)  # exact definitions: rounding only


def test_length_in_feet():
    # 9000 × 0.3048 = 2743.2 exactly in decimal; 1e-12 allows float rounding only
    assert _load_component(length="9000 ft").length == pytest.approx(2743.2, rel=1e-12)


def test_rpm_from_rad_per_s():
    rpm = load_case(_case(operation={"rpm": "10 rad/s"})).operation.rpm
    # 95.493 has 5 significant figures: rel 1e-5 covers that rounding
    assert rpm == pytest.approx(95.493, rel=1e-5)
    assert rpm == pytest.approx(10 * 60 / (2 * math.pi), rel=1e-12)  # closed form: rounding only


@pytest.mark.parametrize("value", [120, 120.0, "120", "120 rpm", " 120 rpm "])
def test_rpm_plain_number_is_rpm(value):
    # a plain rotary speed is rpm, not rad/s (the one documented exception to "plain is SI")
    # 1e-12: pint's rpm → rpm conversion may multiply by 1.0 in floats; rounding only
    assert load_case(_case(operation={"rpm": value})).operation.rpm == pytest.approx(120, rel=1e-12)


def test_rpm_from_revolutions_per_second():
    rpm = load_case(_case(operation={"rpm": "2 revolution/s"})).operation.rpm
    assert rpm == pytest.approx(120.0, rel=1e-12)  # exact factor 60: rounding only


def test_linear_weight_lbf_per_ft():
    weight = _load_component(linear_weight="19.5 lbf/ft").linear_weight
    # 284.58 has 5 significant figures: rel 1e-5 covers that rounding
    assert weight == pytest.approx(284.58, rel=1e-5)
    assert weight == pytest.approx(19.5 * LBF / FOOT, rel=1e-12)  # exact definitions: rounding


@pytest.mark.parametrize("text, value", [("0.127", 0.127), (" 0.127 ", 0.127), ("1e-1", 0.1)])
def test_numeric_string_without_unit_is_si(text, value):
    assert _load_component(od=text, id=0.05).od == value  # float("0.127") is the SI number itself


def test_plain_numbers_are_si():
    component = _load_component(length=9000, od=0.17145, id=0)
    assert (component.length, component.od, component.id) == (9000.0, 0.17145, 0.0)
    assert isinstance(component.length, float)


def test_material_units():
    material = load_case(
        _case(material={"youngs_modulus": "30e6 psi", "density": "490 lb/ft**3"})
    ).material
    # psi = lbf/in², lb/ft³: exact definitions, 1e-12 allows float rounding only
    assert material.youngs_modulus == pytest.approx(30e6 * LBF / INCH**2, rel=1e-12)
    assert material.density == pytest.approx(490 * POUND / FOOT**3, rel=1e-12)


def test_tool_units():
    case = load_case(
        {
            "string": [
                {
                    "kind": "shock_sub",
                    "length": "10 ft",
                    "od": "8 in",
                    "id": "2.8 in",
                    "axial_stiffness": "24000 lbf/in",
                },
                {
                    "kind": "imbalance_vibration_sub",
                    "length": 3,
                    "od": 0.203,
                    "id": 0.0605,
                    "unbalance_mass": "3300 lb",
                    "offset_y": "1.2 in",
                },
            ]
        }
    )
    shock, imbalance = case.string
    # exact definitions: 1e-12 allows float rounding only
    assert shock.axial_stiffness == pytest.approx(24000 * LBF / INCH, rel=1e-12)
    assert imbalance.unbalance_mass == pytest.approx(3300 * POUND, rel=1e-12)
    assert imbalance.offset_y == pytest.approx(1.2 * INCH, rel=1e-12)


def test_angle_in_degrees():
    component = _load_component(eccentricity=0.001, eccentricity_phase="90 deg")
    assert component.eccentricity_phase == pytest.approx(math.pi / 2, rel=1e-12)  # rounding only


@pytest.mark.parametrize(
    "section, field, text",
    [
        ("string[0]", "length", "10 kg"),
        ("string[0]", "od", "5 psi"),
        ("operation", "wob", "30 ft"),
        ("fluid", "density", "12 lb"),
        ("fluid", "flow_rate", "600 gal"),
        ("material", "youngs_modulus", "2e11 kg"),
        ("operation", "rpm", "10 m"),
    ],
)
def test_wrong_dimension_is_rejected(section, field, text):
    if section.startswith("string"):
        data = {"string": [_component(**{field: text})]}
    else:
        data = _case(**{section: {field: text}})
    with pytest.raises(CaseError) as info:
        load_case(data)
    messages = info.value.messages
    assert any(m.startswith(f"{section}.{field}:") and text in m for m in messages), messages


def test_unknown_unit_is_rejected():
    with pytest.raises(CaseError) as info:
        load_case({"string": [_component(length="10 furlongz")]})
    assert any(
        m.startswith("string[0].length:") and "10 furlongz" in m for m in info.value.messages
    ), info.value.messages


# ---------------------------------------------------------------------------------------------
# properties


@settings(max_examples=50, deadline=None, database=None)
@given(feet=st.floats(min_value=1e-3, max_value=1e5, allow_nan=False))
def test_any_length_in_feet(feet):
    length = _load_component(length=f"{feet!r} ft").length
    # one multiplication by 0.3048 in floats (pint may do it in two steps): rel 1e-12 is rounding
    assert length == pytest.approx(feet * FOOT, rel=1e-12)


@settings(max_examples=50, deadline=None, database=None)
@given(value=st.floats(min_value=1e-6, max_value=1e5, allow_nan=False))
def test_any_numeric_string_is_si(value):
    # (lengths are bounded at 100 km since issue 15; the round trip is checked up to there)
    # repr round-trips a float exactly, so the string and the number must give the same float
    assert _load_component(length=repr(value)).length == value
    assert _load_component(length=value).length == value


def test_window_grids_tables_and_rop_constants_take_units():
    # every field that holds a quantity takes a unit: the window's WOB and rpm grids, the
    # calibration interval and the Bourgoyne–Young inputs, the sweep's schedule tables
    case = load_case(
        _case(
            window={
                "wob": {"start": "10 klbf", "stop": "30 klbf", "step": "5 klbf"},
                "rpm": {"start": "1 revolution/s", "stop": 120, "step": "10 rpm"},
                "rop_constants": {
                    "calibrate": {"top": "5000 ft", "bottom": "5100 ft"},
                    "pore_gradient": "8.6 lb/gal",
                    "threshold_wob_per_in": "1 klbf/in",
                },
            },
            sweep={
                "depths": [100.0],
                "wob": {"table": [["1000 ft", "20 klbf"], [500.0, 1e5]]},
                "rpm": {"table": [["1000 ft", "2 revolution/s"]]},
            },
        )
    )
    window = case.window
    assert window.wob.start == pytest.approx(10e3 * LBF, rel=1e-12)
    assert window.wob.step == pytest.approx(5e3 * LBF, rel=1e-12)
    assert window.rpm.start == pytest.approx(60.0, rel=1e-12)
    calibrate = window.rop_constants["calibrate"]
    assert calibrate == {"top": pytest.approx(5000 * FOOT), "bottom": pytest.approx(5100 * FOOT)}
    assert window.rop_constants["pore_gradient"] == pytest.approx(8.6 * POUND / GALLON, rel=1e-9)
    assert window.rop_constants["threshold_wob_per_in"] == pytest.approx(1e3 * LBF / INCH, rel=1e-9)
    assert case.sweep.wob.table[0] == (pytest.approx(1000 * FOOT), pytest.approx(20e3 * LBF))
    assert case.sweep.rpm.table[0] == (pytest.approx(1000 * FOOT), pytest.approx(120.0))


@pytest.mark.parametrize(
    ("window", "message"),
    [
        ({"wob": {"start": "10 m", "stop": 1, "step": 1}}, "wob.start"),
        ({"rop_constants": {"calibrate": {"top": "5000 klbf"}}}, "rop_constants.calibrate.top"),
        ({"rop_constants": {"pore_gradient": "8.6 ft"}}, "rop_constants.pore_gradient"),
    ],
)
def test_window_quantities_with_the_wrong_unit_are_refused(window, message):
    with pytest.raises(CaseError, match=message):
        load_case(_case(window=window))


def test_rayleigh_damping_takes_units():
    case = load_case(_case(damping={"rayleigh": {"alpha": "2 1/s", "beta": "1 ms"}}))
    assert case.damping.rayleigh.alpha == pytest.approx(2.0, rel=1e-12)
    assert case.damping.rayleigh.beta == pytest.approx(1e-3, rel=1e-12)


def test_the_registry_is_built_without_dask_and_dask_still_imports_afterwards():
    # pint looks for dask at import; the registry hides it for that import only
    code = (
        "import sys\n"
        "from drillstem.case.units import registry, to_si\n"
        "assert abs(to_si('1 ft', 'length') - 0.3048) < 1e-15\n"
        "assert 'dask' not in sys.modules, 'pint imported dask'\n"
        "import pint.compat\n"
        "assert not pint.compat.HAS_DASK\n"
        "import dask\n"  # the mark is gone: the sweeps can still import dask
        "print(dask.__name__)\n"
    )
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "dask"
