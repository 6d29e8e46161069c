"""Loading cases from YAML / TOML / JSON files and dicts, and the helpers on ``Case``.

Contract: /work/shared/spec/CASEFILE.md.
"""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drillstem.case import Case, load_case

# ---------------------------------------------------------------------------------------------
# the same case written three ways

CASE_YAML = """\
name: three formats
description: same case in YAML, TOML and JSON
analysis:
  theory: timoshenko
  modes_per_type: 6
material:
  youngs_modulus: 2.0e11
  density: 7833
  poisson_ratio: 0.29
string:
  - kind: drill_pipe
    length: "9000 ft"
    od: "5 in"
    id: 0.1086
    linear_weight: "19.5 lbf/ft"
  - kind: heavy_weight_drill_pipe
    length: 34.3
    od: 0.171
    id: 0.071
    element_length: 1.0
  - kind: drill_collar
    length: 16.9
    od: "8 in"
    id: 0.071
    element_length: 0.5
stabilizers:
  - {depth: 2750.0}
  - {distance_from_bit: 1.7}
bit: {diameter: 0.3, type: roller-cone}
wellbore:
  diameter: 0.3
  casing: [{shoe_depth: 900, id: 0.445}]
fluid:
  density: "12.5 lb/gal"
  flow_rate: "600 gal/min"
  viscometer: {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
operation:
  wob: 100e3
  rpm: 120
damping:
  modal: {ratio: 0.02, frequencies_hz: [0.5, 20]}
"""

CASE_TOML = """\
name = "three formats"
description = "same case in YAML, TOML and JSON"

[analysis]
theory = "timoshenko"
modes_per_type = 6

[material]
youngs_modulus = 2.0e11
density = 7833
poisson_ratio = 0.29

[[string]]
kind = "drill_pipe"
length = "9000 ft"
od = "5 in"
id = 0.1086
linear_weight = "19.5 lbf/ft"

[[string]]
kind = "heavy_weight_drill_pipe"
length = 34.3
od = 0.171
id = 0.071
element_length = 1.0

[[string]]
kind = "drill_collar"
length = 16.9
od = "8 in"
id = 0.071
element_length = 0.5

[[stabilizers]]
depth = 2750.0

[[stabilizers]]
distance_from_bit = 1.7

[bit]
diameter = 0.3
type = "roller-cone"

[wellbore]
diameter = 0.3
casing = [{shoe_depth = 900, id = 0.445}]

[fluid]
density = "12.5 lb/gal"
flow_rate = "600 gal/min"
viscometer = {"3" = 8, "6" = 10, "100" = 32, "200" = 46, "300" = 58, "600" = 92}

[operation]
wob = 100e3
rpm = 120

[damping.modal]
ratio = 0.02
frequencies_hz = [0.5, 20]
"""

CASE_DICT = {
    "name": "three formats",
    "description": "same case in YAML, TOML and JSON",
    "analysis": {"theory": "timoshenko", "modes_per_type": 6},
    "material": {"youngs_modulus": 2.0e11, "density": 7833, "poisson_ratio": 0.29},
    "string": [
        {
            "kind": "drill_pipe",
            "length": "9000 ft",
            "od": "5 in",
            "id": 0.1086,
            "linear_weight": "19.5 lbf/ft",
        },
        {
            "kind": "heavy_weight_drill_pipe",
            "length": 34.3,
            "od": 0.171,
            "id": 0.071,
            "element_length": 1.0,
        },
        {"kind": "drill_collar", "length": 16.9, "od": "8 in", "id": 0.071, "element_length": 0.5},
    ],
    "stabilizers": [{"depth": 2750.0}, {"distance_from_bit": 1.7}],
    "bit": {"diameter": 0.3, "type": "roller-cone"},
    "wellbore": {"diameter": 0.3, "casing": [{"shoe_depth": 900, "id": 0.445}]},
    "fluid": {
        "density": "12.5 lb/gal",
        "flow_rate": "600 gal/min",
        # JSON keys are always strings: the contract allows rotor speeds as strings
        "viscometer": {"3": 8, "6": 10, "100": 32, "200": 46, "300": 58, "600": 92},
    },
    "operation": {"wob": 100e3, "rpm": 120},
    "damping": {"modal": {"ratio": 0.02, "frequencies_hz": [0.5, 20]}},
}


@pytest.fixture
def three_files(tmp_path):
    (tmp_path / "case.yaml").write_text(CASE_YAML, encoding="utf-8")
    (tmp_path / "case.toml").write_text(CASE_TOML, encoding="utf-8")
    (tmp_path / "case.json").write_text(json.dumps(CASE_DICT, indent=2), encoding="utf-8")
    return tmp_path


def test_yaml_toml_json_give_equal_models(three_files):
    from_yaml = load_case(three_files / "case.yaml")
    from_toml = load_case(str(three_files / "case.toml"))
    from_json = load_case(three_files / "case.json")
    assert isinstance(from_yaml, Case)
    assert from_yaml == from_toml == from_json
    assert from_yaml.model_dump() == from_toml.model_dump() == from_json.model_dump()
    # the dict gives the same numbers (only the source folder differs)
    assert load_case(CASE_DICT).model_dump() == from_yaml.model_dump()


def test_source_dir_is_the_files_folder(three_files):
    assert load_case(three_files / "case.yaml").source_dir == three_files.resolve()
    assert load_case(CASE_DICT).source_dir is None


def test_loaded_case_is_si(three_files):
    case = load_case(three_files / "case.yaml")
    pipe, hwdp, collar = case.string
    # exact unit definitions (ft = 0.3048 m, in = 0.0254 m): 1e-12 allows float rounding only
    assert pipe.length == pytest.approx(2743.2, rel=1e-12)
    assert pipe.od == pytest.approx(0.127, rel=1e-12)
    assert collar.od == pytest.approx(0.2032, rel=1e-12)
    assert hwdp.length == 34.3  # plain numbers are SI and pass through untouched
    # lbf = 0.45359237 kg × 9.80665 m/s², exact; 1e-12 is float rounding
    assert pipe.linear_weight == pytest.approx(19.5 * 0.45359237 * 9.80665 / 0.3048, rel=1e-12)
    # US gallon = 231 in³ exactly; 1e-12 is float rounding
    gallon = 231 * 0.0254**3
    assert case.fluid.density == pytest.approx(12.5 * 0.45359237 / gallon, rel=1e-12)
    assert case.fluid.flow_rate == pytest.approx(600 * gallon / 60, rel=1e-12)
    assert case.fluid.viscometer == {
        3.0: 8.0,
        6.0: 10.0,
        100.0: 32.0,
        200.0: 46.0,
        300.0: 58.0,
        600.0: 92.0,
    }


def test_yaml_12_numbers_are_floats(tmp_path):
    path = tmp_path / "numbers.yaml"
    path.write_text(
        "material: {youngs_modulus: 2.0e11}\n"
        "operation: {wob: 100e3, rpm: 1e2}\n"
        "string:\n"
        "  - {kind: drill_collar, length: 1e1, od: 0.2, id: 0.07}\n",
        encoding="utf-8",
    )
    case = load_case(path)
    # YAML 1.1 (PyYAML's default) would read 100e3 as the string '100e3': the type check matters
    assert type(case.operation.wob) is float and case.operation.wob == 100000.0
    assert type(case.material.youngs_modulus) is float and case.material.youngs_modulus == 2e11
    assert case.operation.rpm == 100.0
    assert case.string[0].length == 10.0


def test_yaml_12_reader_gives_numbers_not_strings(tmp_path):
    from drillstem.case import read_mapping

    path = tmp_path / "numbers.yaml"
    path.write_text("operation: {wob: 100e3}\nmaterial: {youngs_modulus: 2.0e11}\n", "utf-8")
    data = read_mapping(path)
    assert data["operation"]["wob"] == 100000.0 and isinstance(data["operation"]["wob"], float)
    assert data["material"]["youngs_modulus"] == 2e11
    assert isinstance(data["material"]["youngs_modulus"], float)


@pytest.mark.parametrize(
    "viscometer_yaml",
    [
        "{3: 8, 6: 10, 300: 58, 600: 92}",
        "{'3': 8, '6': 10, '300': 58, '600': 92}",
        '{"3": 8, 6: 10, "300": 58, 600: 92}',
        "{3.0: 8, 6: 10, 300: 58, '600': 92}",
    ],
)
def test_viscometer_keys_numbers_or_strings(tmp_path, viscometer_yaml):
    path = tmp_path / "visc.yaml"
    path.write_text(
        "string: [{kind: drill_collar, length: 10, od: 0.2, id: 0.07}]\n"
        f"fluid: {{density: 1200, viscometer: {viscometer_yaml}}}\n",
        encoding="utf-8",
    )
    case = load_case(path)
    assert case.fluid.viscometer == {3.0: 8.0, 6.0: 10.0, 300.0: 58.0, 600.0: 92.0}


def test_viscometer_string_keys_in_dict():
    case = load_case(
        {
            "string": [{"kind": "drill_collar", "length": 10, "od": 0.2, "id": 0.07}],
            "fluid": {"density": 1200, "viscometer": {"600": 92, 300: 58}},
        }
    )
    assert case.fluid.viscometer == {600.0: 92.0, 300.0: 58.0}


def test_case_passes_through():
    case = load_case(CASE_DICT)
    assert load_case(case) is case


def test_minimal_case_uses_documented_defaults():
    case = load_case({"string": [{"kind": "drill_collar", "length": 10, "od": 0.2}]})
    assert case.string[0].id == 0.0
    assert case.material.youngs_modulus == 2.0e11
    assert case.material.density == 7833.0
    assert case.material.poisson_ratio == 0.29
    assert case.material.shear_coefficient == pytest.approx(6 / 7, rel=1e-15)  # 6/7 in float
    assert case.analysis.theory == "euler-bernoulli"
    assert case.analysis.modes_per_type == 10
    assert case.analysis.bha_model.pipe_length == 28.0
    assert case.bit.type == "pdc"
    assert case.operation.wob == 0.0
    assert case.boundary.top.model_dump() == {
        "axial": "fixed",
        "lateral": "fixed",
        "slope": "fixed",
        "torsion": "fixed",
    }
    assert case.boundary.bit.model_dump() == {
        "axial": "fixed",
        "lateral": "fixed",
        "slope": "free",
        "torsion": "free",
    }
    assert case.boundary.stabilizer.lateral == "fixed"
    assert case.damping.coefficients() == (0.0, 0.0)


def test_tools_with_their_own_fields_load():
    case = load_case(
        {
            "string": [
                {
                    "kind": "torsional_vibration_sub",
                    "length": 3.0,
                    "od": 0.216,
                    "id": 0.054,
                    "torsional_stiffness": 7.2e6,
                    "torsional_damping": 1.0e4,
                },
                {
                    "kind": "imbalance_vibration_sub",
                    "length": 3.0,
                    "od": 0.203,
                    "id": 0.0605,
                    "unbalance_mass": 1500,
                    "offset_y": 0.03,
                    "offset_z": 0.01,
                },
                {
                    "kind": "shock_sub",
                    "length": 3.0,
                    "od": 0.203,
                    "id": 0.071,
                    "axial_stiffness": 4.205e6,
                    "axial_damping": 1.0e4,
                },
            ]
        }
    )
    tvs, ivs, shock = case.string
    assert tvs.torsional_stiffness == 7.2e6 and tvs.torsional_damping == 1.0e4
    assert ivs.unbalance_mass == 1500.0 and ivs.offset_y == 0.03 and ivs.offset_z == 0.01
    assert shock.axial_stiffness == 4.205e6 and shock.axial_damping == 1.0e4


# ---------------------------------------------------------------------------------------------
# helpers on Case


def _c(kind: str, length: float, od: float = 0.2, id: float = 0.07) -> dict:
    return {"kind": kind, "length": length, "od": od, "id": id}


def test_total_length():
    case = load_case(
        {
            "string": [
                _c("drill_pipe", 1000),
                _c("heavy_weight_drill_pipe", 90),
                _c("drill_collar", 16.5),
            ]
        }
    )
    # three float additions: 1e-12 allows rounding only
    assert case.total_length == pytest.approx(1106.5, rel=1e-12)


def test_bha_top_depth_below_lowest_drill_pipe():
    case = load_case(
        {
            "string": [
                _c("drill_pipe", 1000),
                _c("heavy_weight_drill_pipe", 90),
                _c("drill_pipe", 300),  # a second (lower) run of drill pipe
                _c("drill_collar", 50),
                _c("bit", 0.3),
            ]
        }
    )
    # sums of a few floats: 1e-12 allows rounding only
    assert case.bha_top_depth == pytest.approx(1390.0, rel=1e-12)


def test_bha_top_depth_zero_without_drill_pipe():
    case = load_case({"string": [_c("heavy_weight_drill_pipe", 90), _c("drill_collar", 50)]})
    assert case.bha_top_depth == 0.0


def test_bha_top_depth_only_drill_pipe():
    case = load_case({"string": [_c("drill_pipe", 500), _c("drill_pipe", 250)]})
    assert case.bha_top_depth == pytest.approx(750.0, rel=1e-12)  # float rounding only


def test_stabilizer_depths_convert_distance_from_bit():
    case = load_case(
        {
            "string": [_c("drill_pipe", 100), _c("drill_collar", 20)],
            "stabilizers": [
                {"depth": 3.8},
                {"distance_from_bit": 1.7},
                {"distance_from_bit": 0},
                {"depth": "10 ft"},
            ],
        }
    )
    # subtraction 120 − 1.7 in floats: an absolute 1e-12 m covers rounding only
    assert case.stabilizer_depths() == pytest.approx([3.8, 118.3, 120.0, 3.048], abs=1e-12)


def test_stabilizer_depths_empty():
    assert load_case({"string": [_c("drill_collar", 10)]}).stabilizer_depths() == []


def test_excitation_orders_defaults_and_roller_cone():
    pdc = load_case({"string": [_c("drill_collar", 10)]})
    assert pdc.excitation_orders() == {"lateral": [1.0], "axial": [1.0], "torsional": [1.0]}
    cone = load_case({"string": [_c("drill_collar", 10)], "bit": {"type": "roller-cone"}})
    assert cone.excitation_orders() == {"lateral": [1.0], "axial": [1.0, 3.0], "torsional": [1.0]}


def test_excitation_orders_given_explicitly_win():
    case = load_case(
        {
            "string": [_c("drill_collar", 10)],
            "bit": {"type": "roller-cone"},
            "analysis": {"excitation_orders": {"axial": [1, 6], "lateral": [1, 2]}},
        }
    )
    assert case.excitation_orders() == {
        "lateral": [1.0, 2.0],
        "axial": [1.0, 6.0],
        "torsional": [1.0],
    }


@pytest.mark.parametrize(
    "fluid, expected",
    [
        ({}, "none"),
        ({"density": 0}, "none"),
        ({"density": 1298}, "added-mass"),
        ({"density": "10.8 lb/gal"}, "added-mass"),
        ({"model": "none", "density": 1298}, "none"),
        ({"model": "reference", "density": 1298}, "reference"),
    ],
)
def test_fluid_resolved_model(fluid, expected):
    case = load_case({"string": [_c("drill_collar", 10)], "fluid": fluid})
    assert case.fluid.resolved_model == expected


def _zeta(alpha: float, beta: float, f_hz: float) -> float:
    w = 2 * math.pi * f_hz
    return alpha / (2 * w) + beta * w / 2


@pytest.mark.parametrize("ratio, f1, f2", [(0.02, 0.5, 20.0), (0.05, 1.0, 3.0), (0.1, 30.0, 2.0)])
def test_modal_damping_coefficients(ratio, f1, f2):
    case = load_case(
        {
            "string": [_c("drill_collar", 10)],
            "damping": {"modal": {"ratio": ratio, "frequencies_hz": [f1, f2]}},
        }
    )
    alpha, beta = case.damping.coefficients()
    assert alpha > 0 and beta > 0
    # closed form, a few float operations: 1e-12 allows rounding only
    assert _zeta(alpha, beta, f1) == pytest.approx(ratio, rel=1e-12)
    assert _zeta(alpha, beta, f2) == pytest.approx(ratio, rel=1e-12)


@settings(max_examples=60, deadline=None, database=None)
@given(
    ratio=st.floats(1e-4, 0.9),
    f1=st.floats(1e-2, 1e3),
    factor=st.floats(1.01, 1e3),
)
def test_modal_damping_matches_ratio_at_both_frequencies(ratio, f1, factor):
    f2 = f1 * factor
    case = load_case(
        {
            "string": [_c("drill_collar", 10)],
            "damping": {"modal": {"ratio": ratio, "frequencies_hz": [f1, f2]}},
        }
    )
    alpha, beta = case.damping.coefficients()
    # closed form evaluated in floats (products and sums of positive terms, no cancellation):
    # 1e-12 relative allows rounding only
    assert _zeta(alpha, beta, f1) == pytest.approx(ratio, rel=1e-12)
    assert _zeta(alpha, beta, f2) == pytest.approx(ratio, rel=1e-12)


def test_rayleigh_damping_coefficients_pass_through():
    case = load_case(
        {"string": [_c("drill_collar", 10)], "damping": {"rayleigh": {"alpha": 0.3, "beta": 1e-4}}}
    )
    assert case.damping.coefficients() == (0.3, 1e-4)
