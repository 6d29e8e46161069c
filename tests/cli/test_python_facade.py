"""Every analysis of the command line has its Python function in ``drillstem``, and the
function's result gives the numbers ``drillstem NAME --json`` prints.

The second route is the CLI itself run through typer's runner (its own option parsing, range
grids, unit handling and JSON encoder); the Python side calls the door with the same inputs
in SI. Both JSON texts are parsed and compared exactly (same code below, same floats: any
difference is a door that computes something else).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

import drillstem
from drillstem.case.loader import read_mapping
from drillstem.case.output_units import output_units
from drillstem.cli.main import app
from drillstem.examples import example_path

runner = CliRunner()

#: commands that are no analysis of a case: a web server and two file helpers
NOT_ANALYSES = {"serve", "case", "examples"}


def cli_json(*args) -> dict:
    result = runner.invoke(app, [str(a) for a in args] + ["--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def plain(record: dict) -> dict:
    """A result's dict as ``--json`` prints it in SI: the keys of the fields a case names get
    their unit (``operation.wob`` → ``operation.wob_n``), tuples become lists."""
    return json.loads(json.dumps(output_units("si").convert_record(record), allow_nan=False))


def test_every_cli_analysis_has_its_python_function():
    commands = {c.name or c.callback.__name__ for c in app.registered_commands}
    commands |= {g.name for g in app.registered_groups}
    assert set(drillstem.CLI_FUNCTIONS) == commands - NOT_ANALYSES
    for name in drillstem.CLI_FUNCTIONS.values():
        assert name in drillstem.__all__
        function = getattr(drillstem, name)
        assert callable(function) and function.__doc__, name
        assert function.__module__.endswith(".api"), f"{name}: not a door ({function.__module__})"


def test_check():
    case = example_path("C3")
    assert cli_json("check", case) == plain(drillstem.check(case))


def test_check_takes_a_mapping_and_a_case():
    data = read_mapping(example_path("C3"))
    by_dict = drillstem.check(data)
    by_case = drillstem.check(drillstem.load_case(example_path("C3")))
    assert by_dict["components"] == by_case["components"]


def test_statics():
    case = example_path("C3")
    assert cli_json("statics", case) == plain(drillstem.statics(case).to_dict(profile=True))


def test_modal():
    case = example_path("C3")
    expected = drillstem.modal(case, rpm=60.0).to_dict()
    assert cli_json("modal", case, "--rpm", 60) == plain(expected)


def test_campbell():
    case = example_path("C3")
    expected = drillstem.campbell(case, np.arange(0.0, 121.0, 40.0)).to_dict()
    assert cli_json("campbell", case, "--rpm", "0:120:40") == plain(expected)


def test_hydraulics():
    case = example_path("C6")
    assert cli_json("hydraulics", case) == plain(drillstem.hydraulic_analysis(case).to_dict())


def test_critical_speeds():
    case = example_path("C5-A")
    expected = drillstem.critical_speeds(case, depths=[1200.0, 1295.0]).to_dict()
    assert cli_json("critical-speeds", case, "--depths", "1200:1295:95") == plain(expected)


def test_assess():
    case = example_path("C5-A")
    expected = drillstem.assess(case, depths=[1295.0], time_run=False).to_dict()
    got = cli_json("assess", case, "--depths", "1295:1295:1", "--no-time-run")
    assert got == plain(expected)


def test_harmonic_response():
    case = example_path("C4")
    expected = drillstem.harmonic_response(case, np.arange(20.0, 121.0, 20.0)).to_dict()
    assert cli_json("response", case, "--rpm", "20:120:20") == plain(expected)


def test_simulate(tmp_path):
    data = read_mapping(example_path("C4"))
    data["simulation"].update(duration=2.0, spin_up=0.5, summary_start=1.0)
    path = tmp_path / "c4.json"
    path.write_text(json.dumps(data))
    got = cli_json("simulate", path, "--out", tmp_path / "run.csv")
    expected = plain(drillstem.simulate(data).to_dict())
    for record in (got, expected):  # how long the run took: the only number that may differ
        record.pop("wall_time_s")
    assert got == expected


def test_field_analysis():
    log, tops = example_path("c7_zone1.las"), example_path("c7_tops.csv")
    expected = drillstem.field_analysis(log, tops=tops).to_dict()
    assert cli_json("field", log, "--tops", tops) == plain(expected)


def test_operating_window():
    case = example_path("C7")
    wob = np.arange(20000.0, 200001.0, 40000.0)
    expected = drillstem.operating_window(case, wob=wob).to_dict()
    assert cli_json("window", case, "--wob", "20000:200000:40000") == plain(expected)


def test_parameter_study():
    case, vary = example_path("C3"), ["operation.wob=0:150000:150000"]
    expected = drillstem.parameter_study(case, vary, rpm=0.0).to_dict()
    got = cli_json("study", case, "--vary", vary[0], "--rpm", 0)
    assert got == plain(expected)


def test_survey():
    case = example_path("J-well")
    assert cli_json("survey", case) == plain(drillstem.survey(case).to_dict())


def test_torque_drag():
    case = example_path("J-well")
    assert cli_json("torque-drag", case) == plain(drillstem.torque_drag(case).to_dict())


def test_verify_has_the_cli_checks():
    """``drillstem verify`` prints a table, no JSON: the door gives the same checks, all met."""
    result = runner.invoke(app, ["verify"])
    checks = drillstem.verify()
    assert result.exit_code == 0, result.output
    assert f"all {len(checks)} checks within their tolerances" in result.output
    assert all(c.ok for c in checks)


@pytest.mark.slow
def test_report(tmp_path):
    """Both routes write the same HTML but for the time it was made."""
    case = example_path("C3")
    by_cli = tmp_path / "cli.html"
    result = runner.invoke(app, ["report", str(case), "-o", str(by_cli), "--units", "si"])
    assert result.exit_code == 0, result.output
    by_python = drillstem.write_report(case, tmp_path / "py.html", units="si")

    def without_stamp(text: str) -> str:
        return "\n".join(line for line in text.splitlines() if " UTC" not in line)

    assert without_stamp(by_python.read_text()) == without_stamp(by_cli.read_text())
