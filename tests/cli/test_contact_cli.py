"""``statics`` with the wall on the bundled J-well variants (issue 11): JSON, plot, bad input."""

import json

import pytest
from ruamel.yaml import YAML
from typer.testing import CliRunner

from drillstem.cli.main import app
from drillstem.examples import copy_example

runner = CliRunner()
CONTACT_KEYS = {
    "points",
    "tangency_md_m",
    "bit_side_force_n",
    "bit_side_force_magnitude_n",
    "bit_tilt_deg",
    "max_penetration_m",
}


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.mark.parametrize(
    "name, tendency", [("J-well-packed", "build"), ("J-well-pendulum", "drop")]
)
def test_statics_json_and_plot_with_the_wall(name, tendency, tmp_path):
    case = copy_example(name, tmp_path)
    result = run("statics", case, "--json", "--plot", tmp_path / "bha.png")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    statics = data.get("statics", data)
    assert statics["support"] == "contact" and statics["buckled"] is False
    contact = statics["contact"]
    assert CONTACT_KEYS <= set(contact)
    assert contact["tendency"] == tendency
    assert (contact["bit_side_force_n"] > 0) == (tendency == "build")
    assert contact["bit_side_force_magnitude_n"] >= abs(contact["bit_side_force_n"])
    assert all({"md_m", "force_n", "component"} <= set(p) for p in contact["points"])
    assert contact["tangency_md_m"] < 3000.0
    assert (tmp_path / "bha.png").stat().st_size > 10_000


def test_gauge_larger_than_the_hole_exits_2(tmp_path):
    case = copy_example("J-well-pendulum", tmp_path)
    yaml = YAML()
    data = yaml.load(case.read_text())
    data["stabilizers"][0]["gauge"] = "8.75 in"
    with case.open("w") as f:
        yaml.dump(data, f)
    result = run("statics", case)
    assert result.exit_code == 2
    assert "stabilizers[0].gauge" in result.output and "Traceback" not in result.output


def test_contact_stiffness_zero_exits_2(tmp_path):
    case = copy_example("J-well-pendulum", tmp_path)
    yaml = YAML()
    data = yaml.load(case.read_text())
    data["wellbore"]["contact"]["stiffness"] = 0
    with case.open("w") as f:
        yaml.dump(data, f)
    result = run("statics", case)
    assert result.exit_code == 2
    assert "wellbore.contact.stiffness" in result.output
