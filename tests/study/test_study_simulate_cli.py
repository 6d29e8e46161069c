"""``drillstem study --simulate`` end to end: table, CSV, JSON and map; bad input exits 2
without a traceback; serial and two Dask workers write the same bytes; Ctrl-C keeps the rows."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time

import pytest
from short_runs import short_run
from typer.testing import CliRunner

from drillstem.cli.main import app
from drillstem.examples import example_path

runner = CliRunner()
VARY = ["--vary", "operation.wob=20:60:40 kN", "--vary", "operation.rpm=60,120"]


def _cli(*args, timeout=300):
    env = {k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}
    return subprocess.run(
        [sys.executable, "-m", "drillstem.cli", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
    )


def test_table_csv_map_and_json(tmp_path, short_case_file):
    table, figure = tmp_path / "map.csv", tmp_path / "map.png"
    result = runner.invoke(
        app,
        [
            "study",
            str(short_case_file),
            *VARY,
            "--simulate",
            "--out",
            str(table),
            "--plot",
            str(figure),
        ],
    )
    assert result.exit_code == 0, result.output
    assert "stick_slip_class" in result.output and "operation.wob_n" in result.output
    assert figure.stat().st_size > 10_000
    rows = list(csv.DictReader(table.open()))
    assert [(r["operation.wob_n"], r["operation.rpm"]) for r in rows] == [
        ("20000.0", "60.0"),
        ("20000.0", "120.0"),
        ("60000.0", "60.0"),
        ("60000.0", "120.0"),
    ]
    for column in ("depth_m", "lateral_rms_g", "lateral_peak_g", "stick_slip", "dt_s", "error"):
        assert column in rows[0]
    assert all(r["error"] == "" for r in rows)

    shown = runner.invoke(app, ["study", str(short_case_file), *VARY, "--simulate", "--json"])
    assert shown.exit_code == 0, shown.output
    payload = json.loads(shown.stdout)
    assert payload["fields"] == ["operation.wob", "operation.rpm"] and not payload["interrupted"]
    assert [r["stick_slip"] for r in payload["rows"]] == [float(r["stick_slip"]) for r in rows]
    field = runner.invoke(
        app, ["study", str(short_case_file), *VARY, "--simulate", "--json", "--units", "field"]
    )
    first = json.loads(field.stdout)["rows"][0]
    assert first["operation.wob_klbf"] == pytest.approx(20000.0 / 4448.2216152605, rel=1e-9)
    assert first["depth_ft"] == pytest.approx(1280.0 / 0.3048, rel=1e-12)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--vary", "operation.wbo=1,2", "--simulate"], "did you mean `wob`"),
        (["--vary", "operation.wob=a:b", "--simulate"], "expected FIELD=START:STOP:STEP"),
        (["--vary", "string[9].length=1,2", "--simulate"], "index 9 is outside string"),
        (["--vary", "operation.rpm=60", "--simulate", "--rpm", "90"], "--rpm: not with"),
        (["--vary", "operation.rpm=60", "--simulate", "--all-lateral"], "--all-lateral: not"),
        (["--vary", "operation.rpm=60", "--workers", "2"], "--workers: only with --simulate"),
        (["--vary", "operation.rpm=60", "--simulate", "--workers", "0"], "expected at least 1"),
        (["--vary", "operation.rpm=60", "--simulate", "--out", "x.txt"], "ending in .csv"),
        (
            ["--vary", "a=1", "--vary", "b=1", "--vary", "c=1", "--simulate", "--plot", "m.png"],
            "one or two --vary fields",
        ),
        (
            [
                "--vary",
                "operation.rpm=60",
                "--simulate",
                "--scheduler",
                "tcp://127.0.0.1:9",
                "--connect-timeout",
                "2",
            ],
            "cannot reach the scheduler",
        ),
    ],
)
def test_bad_input_exits_2_without_a_traceback(short_case_file, extra, message):
    result = runner.invoke(app, ["study", str(short_case_file), *extra])
    assert result.exit_code == 2, result.output
    assert message in " ".join(result.output.split())
    assert "Traceback" not in result.output


def test_a_case_without_a_simulation_section_exits_2():
    result = runner.invoke(
        app, ["study", str(example_path("C3")), "--vary", "operation.rpm=60", "--simulate"]
    )
    assert result.exit_code == 2 and "no simulation section" in result.output


def _without_timings(path):
    """The CSV's text with the wall-clock timing columns removed (every other byte kept)."""
    rows = list(csv.reader(path.open(newline="")))
    keep = [i for i, name in enumerate(rows[0]) if not name.endswith("wall_time_s")]
    return [[row[i] for i in keep] for row in rows]


def test_serial_and_two_workers_write_the_same_csv_bytes(tmp_path, short_case_file):
    serial, parallel = tmp_path / "serial.csv", tmp_path / "workers.csv"
    first = _cli("study", short_case_file, *VARY, "--simulate", "--out", serial)
    second = _cli(
        "study", short_case_file, *VARY, "--simulate", "--out", parallel, "--workers", "2"
    )
    assert first.returncode == 0 and second.returncode == 0, first.stderr + second.stderr
    # the same bytes except the machine timings (columns ending in wall_time_s differ run to run)
    assert _without_timings(serial) == _without_timings(parallel)
    header = serial.read_text().splitlines()[0].split(",")
    assert any(name.endswith("wall_time_s") for name in header)
    assert len(serial.read_bytes().splitlines()) == 5


def test_ctrl_c_writes_the_rows_done_and_exits_130(tmp_path):
    case = tmp_path / "c4.json"
    case.write_text(json.dumps(short_run(duration=2.0)))  # about 0.2 s a point
    table = tmp_path / "partial.csv"
    args = [
        sys.executable,
        "-m",
        "drillstem.cli",
        "study",
        str(case),
        "--vary",
        "operation.rpm=40:199:1",
        "--simulate",
        "--out",
        str(table),
    ]
    start = time.monotonic()
    assert _cli("check", case).returncode == 0
    startup = time.monotonic() - start
    process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(startup + 3)
    assert process.poll() is None, "the study ended before the signal"
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    assert "Traceback" not in stderr and "interrupted:" in stderr
    rows = list(csv.DictReader(table.open()))
    assert len(rows) == 160
    done = [r for r in rows if r["error"] == ""]
    assert done and len(done) < 160
    assert all(r["error"] == "interrupted" for r in rows[len(done) :])  # the rows run in order
    assert all(float(r["stick_slip"]) >= 0 for r in done)
