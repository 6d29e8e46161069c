"""Property test over the log reader (issue 15): any file ends in a DrillingLog or a CaseError
whose message names the file, within 10 s, never another exception; through the CLI, exit 0
or 2 without a traceback.

Inputs: raw bytes; CSV text from a small grammar (headers with units in brackets, parentheses,
trailing words or a units row, cells that are numbers, nulls, text, inf, huge exponents, power
expressions); LAS text with random curve lines, units, STEP and data rows; LAS 3.0 and WITSML
1.4.1.1 documents from the same cells, with rows of random width.
"""

from __future__ import annotations

import time

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from drillstem.case.errors import CaseError
from drillstem.cli.main import app
from drillstem.field_data.drilling_log import DrillingLog
from drillstem.field_data.logs import read_log

LIMIT_S = 10.0
SETTINGS = settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)

names = st.sampled_from(
    [
        "DEPT",
        "DEPTH",
        "MD",
        "WOB",
        "RPM",
        "TORQ",
        "ROP",
        "GR",
        "DT",
        "LATPK",
        "LATRMS",
        "FLOW",
        "DHRPM_MIN",
        "DHRPM_MAX",
        "TIME",
        "Weight on Bit",
        "Pass Name",
        "UCS",
        "X",
        "",
    ]
)
units = st.sampled_from(
    [
        "",
        "m",
        "ft",
        "klbf",
        "kkgf",
        "kN.m",
        "L/min",
        "m/s2",
        "gAPI",
        "kPa",
        "us/ft",
        "rpm",
        "m/h",
        "F/HR",
        "g",
        "9**9**9",
        "1e999 m",
        "unitless",
        "[mass]",
        "(",
        "m**99",
        "kg",
        "°C",
    ]
)
cells = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**30), 10**30).map(str),
    st.sampled_from(["", "nan", "-999.25", "abc", "1e999", "-1e-999", "Drilling", "0x10", " "]),
)


def _check(path):
    start = time.perf_counter()
    try:
        log = read_log(path)
    except CaseError as exc:
        assert str(path) in str(exc) or path.name in str(exc), str(exc)
    else:
        assert isinstance(log, DrillingLog)
        assert set(log.frame.columns) <= set(log.missing)
    assert time.perf_counter() - start < LIMIT_S


@st.composite
def csv_texts(draw):
    width = draw(st.integers(1, 5))
    header = []
    for _ in range(width):
        name, unit = draw(names), draw(units)
        style = draw(st.sampled_from(["[{}]", "({})", " {}", ""]))
        header.append(name + (style.format(unit) if unit and style else ""))
    lines = [",".join(header)]
    if draw(st.booleans()):
        lines.append(",".join(draw(units) for _ in range(width)))
    depth_kind = draw(st.sampled_from(["rising", "falling", "restart", "random"]))
    rows = draw(st.integers(0, 25))
    depths = {
        "rising": np.arange(rows, dtype=float),
        "falling": np.arange(rows, 0, -1, dtype=float),
        "restart": np.concatenate([np.arange(rows), np.arange(rows)]).astype(float),
        "random": np.array(draw(st.lists(st.floats(-1e3, 1e3), min_size=rows, max_size=rows))),
    }[depth_kind]
    for d in depths:
        row = [repr(float(d))] + [draw(cells) for _ in range(width - 1)]
        lines.append(",".join(row))
    return "\n".join(lines) + "\n"


@st.composite
def las_texts(draw):
    curves = [("DEPT", draw(st.sampled_from(["M", "FT", "", "S", "kg"])))]
    curves += [(draw(names) or "C", draw(units)) for _ in range(draw(st.integers(0, 4)))]
    step = draw(st.sampled_from(["0.5", "-0.5", "0", "abc", ""]))
    rows = draw(st.integers(0, 15))
    start = draw(st.floats(-100, 100))
    sign = -1 if step.startswith("-") else 1
    body = []
    for k in range(rows):
        body.append(
            " ".join([repr(start + sign * 0.5 * k)] + [draw(cells) or "x" for _ in curves[1:]])
        )
    curve_lines = "\n".join(f" {n}.{u} : curve" for n, u in curves)
    wrap = draw(st.sampled_from(["NO", "YES"]))
    return (
        f"~Version\n VERS. 2.0 : v\n WRAP. {wrap} : w\n~Well\n STEP.M {step} : s\n"
        f" NULL. -999.25 : n\n~Curve\n{curve_lines}\n~A\n" + "\n".join(body) + "\n"
    )


@SETTINGS
@given(data=st.binary(max_size=400), suffix=st.sampled_from([".las", ".csv", ".txt", ".xml"]))
def test_any_bytes(tmp_path, data, suffix):
    path = tmp_path / f"raw{suffix}"
    path.write_bytes(data)
    _check(path)


@SETTINGS
@given(text=csv_texts())
def test_any_csv(tmp_path, text):
    path = tmp_path / "log.csv"
    path.write_text(text, encoding="utf-8")
    _check(path)


@SETTINGS
@given(text=las_texts())
def test_any_las(tmp_path, text):
    path = tmp_path / "log.las"
    path.write_text(text, encoding="utf-8")
    _check(path)


@st.composite
def las3_texts(draw):
    curves = [("DEPT", draw(st.sampled_from(["M", "FT", "", "S"])))]
    curves += [(draw(names) or "C", draw(units)) for _ in range(draw(st.integers(0, 3)))]
    dlm = draw(st.sampled_from(["COMMA", "SPACE", "TAB", "PIPE", ""]))
    sep = {"COMMA": ", ", "TAB": "\t"}.get(dlm, " ")
    rows = []
    for k in range(draw(st.integers(0, 12))):
        width = draw(st.sampled_from([len(curves), len(curves), max(0, len(curves) - 1)]))
        rows.append(sep.join([repr(0.5 * k)] + [draw(cells) or '"t, x"' for _ in range(width - 1)]))
    definition = "\n".join(f"{n}.{u} : curve {{F}}" for n, u in curves)
    group = draw(st.sampled_from(["Log", "Drilling", "Core"]))
    return (
        f"~Version\nVERS. 3.0 : LAS 3\nWRAP. NO : w\nDLM . {dlm} : d\n~Well\n"
        f"NULL. {draw(st.sampled_from(['-999.25', 'abc', '']))} : n\n"
        f"~{group}_Definition\n{definition}\n~{group}_Data | {group}_Definition\n"
        + "\n".join(rows)
        + "\n"
    )


@st.composite
def witsml_texts(draw):
    mnemonics = [draw(st.sampled_from(["TIME", "MD", "DEPTH"]))]
    mnemonics += [draw(names) or "C" for _ in range(draw(st.integers(0, 3)))]
    unit_list = ",".join(draw(units) for _ in mnemonics)
    index = draw(st.sampled_from(["measured depth", "date time", "elapsed time", ""]))
    rows = []
    for k in range(draw(st.integers(0, 10))):
        first = draw(st.sampled_from([repr(float(k)), f"2026-05-01T12:00:{k:02d}Z", "x", ""]))
        width = draw(st.sampled_from([len(mnemonics), len(mnemonics) + 1]))
        rows.append(",".join([first] + [draw(cells) for _ in range(width - 1)]))
    data = "".join(f"<data>{r}</data>" for r in rows)
    return (
        '<?xml version="1.0"?><logs xmlns="http://www.witsml.org/schemas/1series" '
        f'version="1.4.1.1"><log uid="L"><indexType>{index}</indexType>'
        f"<logData><mnemonicList>{','.join(mnemonics)}</mnemonicList>"
        f"<unitList>{unit_list}</unitList>{data}</logData></log></logs>"
    )


@SETTINGS
@given(text=las3_texts())
def test_any_las3(tmp_path, text):
    path = tmp_path / "log3.las"
    path.write_text(text, encoding="utf-8")
    _check(path)


@SETTINGS
@given(text=witsml_texts())
def test_any_witsml(tmp_path, text):
    path = tmp_path / "log.xml"
    path.write_text(text, encoding="utf-8")
    _check(path)


@settings(
    max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(text=st.one_of(csv_texts(), las_texts()), bin_size=st.sampled_from([None, "1 m", "0 m"]))
def test_field_command_exits_0_or_2_without_traceback(tmp_path, text, bin_size):
    path = tmp_path / ("log.las" if text.startswith("~") else "log.csv")
    path.write_text(text, encoding="utf-8")
    args = ["field", str(path), "--json"] + (["--bin", bin_size] if bin_size else [])
    start = time.perf_counter()
    result = CliRunner().invoke(app, args)
    assert time.perf_counter() - start < LIMIT_S
    assert result.exit_code in (0, 2), (result.exit_code, result.output, result.exception)
    assert "Traceback" not in result.output
