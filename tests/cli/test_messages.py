"""Messages of refused values: they name the option and keep the value's quotes, cut a long
value to its start and its length, never pass on Python's own advice; torque-drag logs with
no data rows or unphysical hook loads are refused naming --log (no traceback, no infinity in
the JSON)."""

import json
import math

import pytest
from typer.testing import CliRunner

from drillstem.case.errors import plain_message, shown
from drillstem.cli.main import app
from drillstem.examples import example_path

runner = CliRunner()
WELL_A = str(example_path("C5-A"))
C7_LOG = str(example_path("c7_zone1.las"))


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.output
    assert "Traceback" not in result.output
    return result


def test_a_long_value_is_cut_to_its_start_and_length():
    assert shown("abc") == "'abc'"
    text = shown("9" * 7000)
    assert text == repr("9" * 80) + "… (7000 characters)"
    assert shown("x" * 100_000, 40).endswith("… (100000 characters)")


@pytest.mark.parametrize(
    ("args", "start"),
    [
        (["--bin", "nan"], "error: --bin: 'nan' is not finite"),
        (["--bin", "1 kg"], "error: --bin: '1 kg'"),
        (["--bit-diameter", "nan m"], "error: --bit-diameter: 'nan m' is not a number"),
        (["--bit-diameter", "9" * 7000], "error: --bit-diameter: '999"),
    ],
)
def test_field_options_are_named_with_their_quotes(args, start):
    result = run("field", C7_LOG, *args)
    assert result.exit_code == 2
    assert result.output.startswith(start), result.output
    assert "9" * 81 not in result.output


@pytest.mark.parametrize("size", [6000, 100_000])
def test_huge_option_values_are_not_echoed_whole(size):
    value = "9" * size
    for args in (
        ["field", C7_LOG, "--bin", value],
        ["campbell", WELL_A, "--rpm", value],
        ["critical-speeds", WELL_A, "--depths", f"{value}:1:1"],
        ["modal", WELL_A, "--theory", value],
        ["torque-drag", WELL_A, "--log-operation", value],
    ):
        result = run(*args)
        assert result.exit_code == 2, (args[0], result.output[-300:])
        assert len(result.output) < 1000, (args[0], len(result.output))
        assert f"({size} characters)" in result.output or "characters" in result.output


def test_thresholds_are_not_called_a_case_file(tmp_path):
    result = run("field", C7_LOG, "--thresholds", tmp_path / "nope.yaml")
    assert result.exit_code == 2
    assert "--thresholds:" in result.output and "case file" not in result.output
    result = run("field", C7_LOG, "--thresholds", tmp_path)
    assert result.exit_code == 2
    assert "--thresholds:" in result.output and "case file" not in result.output


def test_python_advice_on_integer_digits_is_put_plainly(tmp_path):
    advice = (
        "Exceeds the limit (4300 digits) for integer string conversion: value has 5000 "
        "digits; use sys.set_int_max_str_digits() to increase the limit"
    )
    assert plain_message(f"could not parse ({advice})") == (
        "could not parse (an integer of 5000 digits (at most 4300 are read))"
    )
    case = tmp_path / "big.yaml"
    case.write_text("name: x\nstring: " + "9" * 5000 + "\n")
    result = run("check", case)
    assert result.exit_code == 2
    assert "set_int_max_str_digits" not in result.output and "5000 digits" in result.output


def _log(tmp_path, rows: str):
    path = tmp_path / "td.csv"
    path.write_text("DEPTH,HKLD,TORQ\nm,kN,kN.m\n" + rows)
    return path


def test_torque_drag_log_with_only_a_header(tmp_path):
    for text in ("DEPTH,HKLD,TORQ\n", "DEPTH,HKLD,TORQ\nm,kN,kN.m\n"):
        path = tmp_path / "header.csv"
        path.write_text(text)
        for extra in ([], ["--calibrate"]):
            result = run("torque-drag", WELL_A, "--log", path, *extra)
            assert result.exit_code == 2, result.output
            assert result.output.startswith("error: --log:") and "no data rows" in result.output


@pytest.mark.parametrize("hook", ["1e300", "-1e300", "2e7"])  # ("inf": read as missing)
def test_torque_drag_calibration_with_unphysical_hook_loads(tmp_path, hook):
    """1e300 kN squared in the fit would overflow to infinity; 2e7 kN (2e10 N) is beyond the
    case files' bound on forces: such a row is no reading. It is counted aside with the reason
    (never fitted, never lost silently) and the JSON stays finite."""
    from drillstem.case.schema_base import MAX_FORCE_N

    path = _log(tmp_path, f"1300,{hook},5\n1400,700,6\n1500,720,7\n")
    result = run("torque-drag", WELL_A, "--log", path, "--calibrate", "--json")
    assert result.exit_code == 0, result.output[-500:]
    calibration = json.loads(result.stdout)["calibration"]
    assert sum(calibration["skipped_rows"].values()) == 1
    (reason,) = list(calibration["skipped_rows"])
    assert "hook load" in reason and "bound" in reason
    # the log reader names the value's bound (the case files' bound on forces) in its warning
    assert f"{MAX_FORCE_N:.0e}" in result.output


def test_torque_drag_calibration_json_is_finite_at_the_bound(tmp_path):
    """Hook loads just inside the bound (0.9 of it): the JSON holds only finite numbers."""
    from drillstem.case.schema_base import MAX_FORCE_N

    big = 0.9 * MAX_FORCE_N
    path = tmp_path / "td.csv"
    path.write_text(
        f"DEPTH,HKLD,TORQ\nm,N,N.m\n1300,{big:g},{big:g}\n1400,{-big:g},6\n1500,{big:g},7\n"
    )
    result = run("torque-drag", WELL_A, "--log", path, "--calibrate", "--json")
    assert result.exit_code == 0, result.output

    def finite(value):
        if isinstance(value, dict):
            return all(finite(v) for v in value.values())
        if isinstance(value, list):
            return all(finite(v) for v in value)
        return not isinstance(value, float) or math.isfinite(value)

    assert finite(json.loads(result.stdout))  # json.loads reads Infinity/NaN as floats


def test_torque_drag_refusals_name_the_option(tmp_path):
    result = run("torque-drag", WELL_A, "--depths", "0:99000:1000")
    assert result.exit_code == 2 and result.output.startswith("error: --depths: depth 0 m")
    result = run("torque-drag", WELL_A, "--log", tmp_path / "nope.csv")
    assert result.exit_code == 2 and result.output.startswith("error: --log:")
    path = _log(tmp_path, "1300,700,5\n")
    result = run("torque-drag", WELL_A, "--log", path, "--map", tmp_path / "nope.yaml")
    assert result.exit_code == 2 and result.output.startswith("error: --map:")


def test_a_non_finite_number_never_reaches_the_json(capsys):
    """The last guard: a result holding infinity is refused (exit 1) naming where, not
    printed as ``Infinity`` and not a traceback."""
    import typer

    from drillstem.cli.common import emit_json

    with pytest.raises(typer.Exit) as caught:
        emit_json({"calibration": {"rms_hook_load_n": float("inf")}, "points": [1.0]})
    assert caught.value.exit_code == 1
    captured = capsys.readouterr()
    assert captured.out == "" and "calibration.rms_hook_load_n" in captured.err


@pytest.mark.parametrize(
    "args",
    [
        ["critical-speeds", WELL_A, "--scheduler", "{v}"],
        ["study", WELL_A, "--vary", "{v}"],
        ["examples", "copy", "{v}", "x"],
        ["check", "{v}.yaml"],
        ["statics", WELL_A, "--plot", "{v}.png"],
        ["field", C7_LOG, "--tops", "{v}"],
        ["torque-drag", WELL_A, "--log", "{v}"],
        ["case", "from-tally", "{v}.csv", "-o", "a.yaml"],
    ],
)
def test_no_message_echoes_a_huge_value_whole(args):
    """Whatever option or argument holds 100 000 characters, the message shows its start and
    its length (the last guard, in every ``error:`` and ``warning:`` line)."""
    result = run(*[a.format(v="7" * 100_000) for a in args])
    assert result.exit_code == 2, result.output[-300:]
    assert len(result.output) < 1500 and "characters)" in result.output
