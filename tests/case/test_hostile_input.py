"""Hostile case files (issue 15, items 1–8): every input is loaded or refused with a
``CaseError`` that names the field, within 10 s; never another exception, never a hang.

The known hangs (alias bomb, power expressions) run in a subprocess with a timeout, so a
regression fails the test instead of stalling the suite.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ruamel.yaml import YAML

from drillstem.case import CaseError, load_case, read_mapping

BASE = {
    "string": [
        {"kind": "drill_pipe", "length": 1000.0, "od": 0.127, "id": 0.108},
        {"kind": "drill_collar", "length": 50.0, "od": 0.2, "id": 0.07, "element_length": 1.0},
    ],
    "stabilizers": [{"distance_from_bit": 10.0}],
    "analysis": {"modes_per_type": 4, "excitation_orders": {"lateral": [1.0]}},
    "material": {"youngs_modulus": 2.0e11, "density": 7833.0},
    "fluid": {"density": 1200.0},
    "operation": {"wob": 50e3, "rpm": 120.0},
    "damping": {"rayleigh": {"alpha": 0.1, "beta": 1e-4}},
    "sweep": {"depths": [1050.0], "rpm": 100.0, "wob": 1e4},
    "simulation": {"duration": 1.0, "output_interval": 0.01, "probes": [1040.0]},
}
#: a message line starts with the field path, e.g. ``string[0].od: ...``
FIELD_LINE = re.compile(r"^(?:[a-z_]+|\[.*?\])(?:\.[A-Za-z_]\w*|\[.*?\])*: ")
BUDGET_S = 10.0


def _write(tmp_path: Path, name: str, content: str | bytes) -> Path:
    path = tmp_path / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path


def _refused(path_or_data) -> CaseError:
    with pytest.raises(CaseError) as info:
        load_case(path_or_data)
    return info.value


def _load_in_subprocess(path: Path, timeout: float = 20.0) -> subprocess.CompletedProcess:
    code = (
        "import sys\n"
        "from drillstem.case import CaseError, load_case\n"
        "try:\n"
        f"    load_case({str(path)!r})\n"
        "except CaseError as exc:\n"
        "    print(exc); sys.exit(2)\n"
    )
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout
    )


def _yaml_text(data) -> str:
    import io

    yaml = YAML(typ="safe", pure=True)
    stream = io.StringIO()
    yaml.dump(data, stream)
    return stream.getvalue()


# --- item 1: huge integers ----------------------------------------------------------------


def test_a_400_digit_integer_is_refused_by_name(tmp_path):
    text = _yaml_text(BASE).replace("od: 0.2", "od: 1" + "0" * 400)
    error = _refused(_write(tmp_path, "case.yaml", text))
    assert "string[1].od" in str(error) and "digits" in str(error)
    assert len(str(error)) < 400  # the number itself is not printed


@pytest.mark.parametrize("suffix", [".yaml", ".json", ".toml"])
def test_an_integer_past_python_s_digit_limit_is_a_parse_error(tmp_path, suffix):
    huge = "1" + "0" * 5000
    text = {
        ".yaml": f"string:\n  - {{kind: sub, length: {huge}, od: 0.1}}\n",
        ".json": f'{{"string": [{{"kind": "sub", "length": {huge}, "od": 0.1}}]}}',
        ".toml": f'[[string]]\nkind = "sub"\nlength = {huge}\nod = 0.1\n',
    }[suffix]
    error = _refused(_write(tmp_path, "case" + suffix, text))
    assert "could not parse" in str(error) or "string[0].length" in str(error)


def test_power_of_ten_strings_are_refused_at_once():
    for value in ("10**400 N", "1e400 N", "1e999"):
        data = json.loads(json.dumps(BASE))
        data["operation"]["wob"] = value
        error = _refused(data)
        assert str(error).startswith("operation.wob:")


# --- item 2: encodings ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "content",
    [
        "name: Bohrgestänge\n".encode("latin-1"),
        "name: x\nstring: []\n".encode("utf-16"),
        bytes(range(256)) * 4,
    ],
)
def test_text_that_is_not_utf8_is_refused(tmp_path, content):
    error = _refused(_write(tmp_path, "case.yaml", content))
    assert "not UTF-8" in str(error) or "NUL" in str(error)


def test_utf8_with_a_byte_order_mark_is_read(tmp_path):
    text = "\ufeff" + _yaml_text(BASE)
    assert load_case(_write(tmp_path, "case.yaml", text)).string[1].od == 0.2


# --- item 3: deep nesting ------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "name: " + "[" * 5000 + "]" * 5000 + "\n",
        "name: " + "{a: " * 5000 + "1" + "}" * 5000 + "\n",
        "".join(" " * i + "a:\n" for i in range(300)) + " " * 300 + "1\n",
    ],
)
def test_deep_nesting_is_refused_quickly(tmp_path, text):
    start = time.monotonic()
    error = _refused(_write(tmp_path, "case.yaml", text))
    assert "levels deep" in str(error)
    assert time.monotonic() - start < BUDGET_S


def test_deep_json_is_refused(tmp_path):
    error = _refused(_write(tmp_path, "case.json", '{"a": ' + "[" * 5000 + "]" * 5000 + "}"))
    assert "levels deep" in str(error)


def test_aliases_nested_by_reference_count_their_depth(tmp_path):
    lines = ["l0: &l0 [1]"] + [f"l{i}: &l{i} [*l{i - 1}]" for i in range(1, 100)]
    error = _refused(_write(tmp_path, "case.yaml", "\n".join(lines) + "\n"))
    assert "levels deep" in str(error)


# --- item 4: alias bomb --------------------------------------------------------------------

BILLION_LAUGHS = """\
a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]
b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
h: &h [*g,*g,*g,*g,*g,*g,*g,*g,*g]
i: &i [*h,*h,*h,*h,*h,*h,*h,*h,*h]
"""


def test_an_alias_bomb_under_an_unused_key_ends_at_once(tmp_path):
    text = (
        _yaml_text(BASE)
        + "unused:\n"
        + "".join("  " + line + "\n" for line in BILLION_LAUGHS.splitlines())
    )
    path = _write(tmp_path, "case.yaml", text)
    start = time.monotonic()
    result = _load_in_subprocess(path)
    assert time.monotonic() - start < BUDGET_S + 5  # a fresh interpreter's imports included
    assert result.returncode == 2, result.stderr
    assert "expands to more than" in result.stdout


def test_a_self_referring_alias_is_refused(tmp_path):
    error = _refused(_write(tmp_path, "case.yaml", "name: &a [1, *a]\n"))
    assert "refers to the node that contains it" in str(error)


def test_an_unknown_key_message_is_short():
    data = json.loads(json.dumps(BASE))
    data["unknown"] = {"x": ["lol" * 1000] * 1000}
    error = _refused(data)
    assert "unknown: unknown key" in str(error) and len(str(error)) < 300


# --- item 5: expressions in unit strings -----------------------------------------------------


@pytest.mark.parametrize("value", ["9**9**9 N", "2**2**2**2**2 N", "(9**9)**9 N", "9^9^9 N"])
def test_power_expressions_are_not_evaluated(tmp_path, value):
    data = json.loads(json.dumps(BASE))
    data["operation"]["wob"] = value
    path = _write(tmp_path, "case.json", json.dumps(data))
    result = _load_in_subprocess(path)
    assert result.returncode == 2, result.stderr
    assert "operation.wob" in result.stdout and "not a number followed by a unit" in result.stdout


@pytest.mark.parametrize(
    ("value", "si"),
    [("30 klbf", 30e3 * 4.4482216152605), ("10 tonne_force", 98066.5), ("2e4 N", 2e4)],
)
def test_ordinary_unit_strings_still_work(value, si):
    data = json.loads(json.dumps(BASE))
    data["operation"]["wob"] = value
    assert load_case(data).operation.wob == pytest.approx(si, rel=1e-12)


def test_units_with_powers_and_quotients_still_work():
    data = json.loads(json.dumps(BASE))
    data["fluid"]["density"] = "10 lb/gal"
    data["fluid"]["total_flow_area"] = "0.5 in**2"
    data["string"][0]["linear_weight"] = "19.5 lbf/ft"
    case = load_case(data)
    assert case.fluid.density == pytest.approx(1198.26, rel=1e-4)
    assert case.fluid.total_flow_area == pytest.approx(0.5 * 0.0254**2, rel=1e-12)


# --- item 6: finite and in range -------------------------------------------------------------


@pytest.mark.parametrize(
    ("path", "value", "named"),
    [
        (("operation", "rpm"), float("inf"), "operation.rpm"),
        (("operation", "rpm"), "inf", "operation.rpm"),
        (("operation", "rpm"), -5.0, "operation.rpm"),
        (("sweep", "rpm"), float("nan"), "sweep.rpm"),
        (("sweep", "rpm"), -10.0, "sweep.rpm"),
        (("sweep", "wob"), float("nan"), "sweep.wob"),
        (("sweep", "wob"), -1.0, "sweep.wob"),
        (("sweep", "wob"), {"table": [[0.0, -1.0]]}, "sweep.wob"),
        (("damping", "rayleigh", "alpha"), 1e300, "damping.rayleigh.alpha"),
        (("damping", "rayleigh", "beta"), float("inf"), "damping.rayleigh.beta"),
        (("material", "youngs_modulus"), 1e300, "material.youngs_modulus"),
        (("analysis", "excitation_orders", "lateral"), [float("nan")], "excitation_orders"),
        (("simulation", "output_interval"), 1e-300, "simulation.output_interval"),
    ],
)
def test_every_number_is_finite_and_in_range(path, value, named):
    data = json.loads(json.dumps(BASE))
    target = data
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    error = _refused(data)
    assert named in str(error), str(error)


def test_an_element_length_that_would_make_a_huge_mesh_is_refused():
    data = json.loads(json.dumps(BASE))
    data["string"][0]["element_length"] = 1e-6
    assert "elements" in str(_refused(data))


# --- item 7: duplicate keys and booleans -----------------------------------------------------


def test_json_duplicate_keys_are_refused(tmp_path):
    text = '{"string": [{"kind": "sub", "length": 1, "od": 0.1, "od": 0.2}]}'
    error = _refused(_write(tmp_path, "case.json", text))
    assert "duplicate key 'od'" in str(error)


def test_json_nan_constants_are_refused(tmp_path):
    text = '{"string": [{"kind": "sub", "length": NaN, "od": 0.1}]}'
    error = _refused(_write(tmp_path, "case.json", text))
    assert "string[0].length" in str(error) and "not finite" in str(error)


@pytest.mark.parametrize(
    ("path", "named"),
    [
        (("analysis", "modes_per_type"), "analysis.modes_per_type"),
        (("operation", "rpm"), "operation.rpm"),
        (("string", 0, "od"), "string[0].od"),
        (("damping", "rayleigh", "alpha"), "damping.rayleigh.alpha"),
        (("sweep", "depths"), "sweep.depths"),
    ],
)
def test_booleans_are_not_numbers(path, named):
    data = json.loads(json.dumps(BASE))
    target = data
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = True if path[-1] != "depths" else [True]
    error = _refused(data)
    assert named in str(error) and "boolean" in str(error), str(error)


def test_booleans_stay_valid_where_a_switch_is_expected():
    data = json.loads(json.dumps(BASE))
    data["analysis"]["gravity"] = False
    assert load_case(data).analysis.gravity is False


# --- the class: any input -------------------------------------------------------------------

HOSTILE_SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**450), max_value=10**450),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=40),
    st.sampled_from(
        [
            "9**9**9 N",
            "10**400 N",
            "1e999 ft",
            "nan",
            "-inf",
            "5 kg",
            "[mass]",
            "30 ft",
            "1/min",
            "3 in**2",
            "0x10",
            "1_000",
            "inf rpm",
            "1e308 tonne_force",
        ]
    ),
)
HOSTILE_VALUES = st.recursive(
    HOSTILE_SCALARS,
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=12,
)


def _paths(tree, prefix=()):
    yield prefix
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(tree, list):
        for index, value in enumerate(tree):
            yield from _paths(value, (*prefix, index))


ALL_PATHS = [p for p in _paths(BASE) if p]


def _mutated(changes) -> dict:
    data = json.loads(json.dumps(BASE))
    for path, value in changes:
        target = data
        try:
            for key in path[:-1]:
                target = target[key]
            target[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue  # an earlier change replaced a parent
    return data


def _assert_loaded_or_named(load) -> None:
    start = time.monotonic()
    try:
        load()
    except CaseError as exc:
        assert exc.messages, "a CaseError with no message"
        for line in exc.messages:
            # a field path, or (for text the YAML writer got wrong) the parser's line and column
            assert FIELD_LINE.match(line) or line.startswith(("… and", "could not parse")), line
        assert len(str(exc)) < 20_000
    assert time.monotonic() - start < BUDGET_S


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    changes=st.lists(
        st.tuples(
            st.sampled_from(ALL_PATHS)
            | st.tuples(st.sampled_from([p[0] for p in ALL_PATHS]), st.text(max_size=10)),
            HOSTILE_VALUES,
        ),
        min_size=1,
        max_size=4,
    ),
    form=st.sampled_from(["dict", "yaml", "json"]),
)
def test_any_mutated_case_loads_or_names_the_field(tmp_path_factory, changes, form):
    data = _mutated(changes)
    if form == "dict":
        _assert_loaded_or_named(lambda: load_case(data))
        return
    folder = tmp_path_factory.mktemp("case")
    if form == "json":
        path = folder / "case.json"
        try:
            path.write_text(json.dumps(data), encoding="utf-8")
        except (ValueError, TypeError):
            return  # not representable as JSON (e.g. non-string keys)
    else:
        path = folder / "case.yaml"
        try:
            path.write_text(_yaml_text(data), encoding="utf-8")
        except Exception:  # ruamel refuses some keys; the dict form covers those
            return
    _assert_loaded_or_named(lambda: load_case(path))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    content=st.binary(max_size=400) | st.text(max_size=400).map(str.encode),
    suffix=st.sampled_from([".yaml", ".json", ".toml", ".yml", ""]),
)
def test_any_bytes_parse_or_raise_a_case_error(tmp_path_factory, content, suffix):
    path = tmp_path_factory.mktemp("raw") / ("case" + suffix)
    path.write_bytes(content)
    start = time.monotonic()
    try:
        read_mapping(path)
    except CaseError as exc:
        assert exc.source == str(path) and exc.messages
    assert time.monotonic() - start < BUDGET_S


# --- item 8: the CLI prints messages as they are ----------------------------------------------


def test_the_cli_prints_unit_dimensions_and_exits_2(tmp_path):
    data = json.loads(json.dumps(BASE))
    data["string"][1]["od"] = "5 kg"
    path = _write(tmp_path, "case.json", json.dumps(data))
    result = subprocess.run(
        [sys.executable, "-m", "drillstem.cli", "check", str(path)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2
    assert "has units of [mass]" in result.stderr
    assert "Traceback" not in result.stderr


def test_the_cli_refuses_an_alias_bomb_with_exit_2(tmp_path):
    path = _write(tmp_path, "case.yaml", _yaml_text(BASE) + BILLION_LAUGHS)
    result = subprocess.run(
        [sys.executable, "-m", "drillstem.cli", "check", str(path)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2
    assert "expands to more than" in result.stderr and "Traceback" not in result.stderr


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    content=st.binary(max_size=300)
    | st.sampled_from([BILLION_LAUGHS, "a: " + "[" * 3000, "string: [{od: '9**9**9 N'}]"]).map(
        str.encode
    ),
    suffix=st.sampled_from([".yaml", ".json", ".toml"]),
)
def test_the_cli_check_ends_in_exit_0_or_2(tmp_path_factory, content, suffix):
    from typer.testing import CliRunner

    from drillstem.cli.main import app

    path = tmp_path_factory.mktemp("cli") / ("case" + suffix)
    path.write_bytes(content)
    start = time.monotonic()
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code in (0, 2), result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert time.monotonic() - start < BUDGET_S


def test_an_apostrophe_in_plain_text_does_not_hide_deep_brackets(tmp_path):
    text = "description: it's a BHA\nname: " + "[" * 3000 + "]" * 3000 + "\n"
    assert "levels deep" in str(_refused(_write(tmp_path, "case.yaml", text)))
