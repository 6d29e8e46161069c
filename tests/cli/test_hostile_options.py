"""Command-line numbers that are not finite or would make a huge grid: exit 2, no traceback."""

import pytest
from typer.testing import CliRunner

from drillstem.cli.main import app
from drillstem.examples import example_path

WELL_A = str(example_path("C5-A"))


@pytest.mark.parametrize(
    "args",
    [
        ["modal", WELL_A, "--rpm", "inf"],
        ["modal", WELL_A, "--rpm", "nan"],
        ["modal", WELL_A, "--rpm", "-5"],
        ["study", WELL_A, "--vary", "operation.wob=0:1:1", "--rpm", "nan"],
        ["campbell", WELL_A, "--rpm", "nan:1:1"],
        ["campbell", WELL_A, "--rpm", "0:inf:1"],
        ["campbell", WELL_A, "--rpm", "0:1e12:1e-3"],
        ["critical-speeds", WELL_A, "--depths", "485:nan:10"],
        ["critical-speeds", WELL_A, "--scheduler", "tcp://127.0.0.1:1", "--connect-timeout", "nan"],
        ["response", WELL_A, "--rpm", "0:1e6:1e5"],
    ],
)
def test_bad_numbers_on_the_command_line_exit_2(args):
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert "error:" in result.output
