"""Field logs that should not be analysed as they are: no data rows, a repeated WOB curve,
overflowing or infinite values."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from drillstem.case.errors import CaseError
from drillstem.cli.main import app
from drillstem.field_data.field import analyse_field
from drillstem.field_data.logs import read_log
from drillstem.field_data.quantities import PLAUSIBLE_MAX

LAS_HEAD = """~Version
VERS. 2.0:
WRAP. NO:
~Well
NULL. -999.25:
~Curve
"""


def _las(tmp_path, curves: list[str], rows: list[str]):
    text = LAS_HEAD + "".join(f"{c} :\n" for c in curves) + "~A\n" + "\n".join(rows) + "\n"
    path = tmp_path / "log.las"
    path.write_text(text)
    return path


def test_a_log_with_a_header_and_no_rows_is_refused(tmp_path):
    path = tmp_path / "empty.csv"
    path.write_text("DEPTH [m],WOB [kN],RPM,LATPK [g]\n")
    with pytest.raises(CaseError, match="no data rows"):
        read_log(path)
    result = CliRunner().invoke(app, ["field", str(path), "--json"])
    assert result.exit_code == 2 and "no data rows" in result.output
    assert '"rows": 0' not in result.output


def test_an_empty_las_data_section_is_refused(tmp_path):
    path = _las(tmp_path, ["DEPT.M", "WOB.KN"], [])
    with pytest.raises(CaseError, match="no data rows"):
        read_log(path)


def test_a_repeated_wob_curve_takes_the_first_and_names_both(tmp_path):
    # lasio renames the repeat WOB:1, WOB:2; the WOB was silently dropped
    path = _las(
        tmp_path,
        ["DEPT.M", "WOB.KN", "RPM.RPM", "WOB.KN"],
        ["1000 100 120 90", "1001 110 120 95"],
    )
    log = read_log(path)
    assert log.frame["wob"].tolist() == [100e3, 110e3]  # the first column, kN → N exactly
    (warning,) = [w for w in log.warnings if "answer to wob" in w]
    assert "WOB:1 (column 2)" in warning and "WOB:2 (column 4)" in warning


def test_a_repeated_csv_column_is_named_too(tmp_path):
    path = tmp_path / "dup.csv"
    path.write_text("DEPTH [m],WOB [kN],RPM,WOB [kN]\n1000,100,120,90\n1001,110,120,95\n")
    log = read_log(path)
    assert log.frame["wob"].tolist() == [100e3, 110e3]
    assert any("column 2" in w and "column 4" in w for w in log.warnings)


def test_overflowing_and_infinite_values_are_invalid_not_severe(tmp_path):
    # 1e308 kN overflows to infinity in N; 1e308 g is finite but beyond any sensor; inf and
    # 1e400 are infinite in the file
    path = tmp_path / "big.csv"
    path.write_text(
        "DEPTH [m],WOB [kN],RPM,LATPK [g],LATRMS [g]\n"
        "1000,1e308,120,5,1\n"
        "1001,100,120,1e308,1\n"
        "1002,100,120,inf,1\n"
        "1003,100,120,10,1e400\n"
        "1004,100,120,-999.25,1\n"
    )
    log = read_log(path)
    assert log.invalid == {"wob": 1, "lateral_peak": 2, "lateral_rms": 1}
    assert log.missing["lateral_peak"] == 1  # the null, counted apart from the invalid ones
    assert np.isnan(log.frame["wob"].iloc[0])
    assert all(np.isfinite(v) or np.isnan(v) for v in log.frame.to_numpy().ravel())
    assert any("lateral_peak" in w and "2 invalid" in w for w in log.warnings)
    result = analyse_field(log).to_dict()
    assert result["invalid_by_quantity"] == log.invalid
    classes = result["lateral_peak"]["classes"]
    assert classes.get("severe", 0) == 0 and sum(classes.values()) == 2  # 5 g and 10 g
    assert result["lateral_peak"]["max"] == 10.0


def test_a_value_at_the_bound_is_kept(tmp_path):
    path = tmp_path / "edge.csv"
    bound_g = PLAUSIBLE_MAX["lateral_peak"]
    path.write_text(f"DEPTH [m],LATPK [g]\n1000,{bound_g:g}\n1001,{bound_g * 1.01:g}\n")
    log = read_log(path)
    assert log.frame["lateral_peak"].iloc[0] == bound_g and log.invalid == {"lateral_peak": 1}


def test_an_infinite_depth_is_refused_with_its_row(tmp_path):
    path = tmp_path / "depth.csv"
    path.write_text("DEPTH [m],WOB [kN]\n1000,1\n1e308,1\n")
    with pytest.raises(CaseError, match="row 2"):
        read_log(path)


def test_field_json_never_holds_an_infinity(tmp_path):
    path = tmp_path / "big.csv"
    path.write_text("DEPTH [m],WOB [kN],RPM,TORQUE [kN.m],ROP [m/h]\n1000,1e308,120,10,20\n")
    result = CliRunner().invoke(app, ["field", str(path), "--json"])
    assert result.exit_code == 0, result.output
    (data,) = json.loads(result.stdout)["sections"]  # one section: a list of one
    assert data["invalid_by_quantity"] == {"wob": 1}
    assert "Infinity" not in result.stdout and "NaN" not in result.stdout


# ---------------------------------------------------------------- size limits


def test_a_log_above_the_size_limit_is_refused_before_it_is_read(tmp_path):
    from drillstem.case.file_limits import MAX_CSV_LOG_FILE_BYTES

    path = tmp_path / "huge.csv"
    with open(path, "w") as handle:
        handle.write("DEPTH [m],WOB [kN]\n")
        handle.truncate(MAX_CSV_LOG_FILE_BYTES + 1)  # sparse: no disk used
    with pytest.raises(CaseError, match="at most 2048 MiB"):
        read_log(path)


def test_a_las_log_above_its_size_limit_is_refused_before_it_is_read(tmp_path):
    # a LAS 2.0 file keeps every curve: its limit stays below the CSV one
    from drillstem.case.file_limits import MAX_LOG_FILE_BYTES

    path = tmp_path / "huge.las"
    with open(path, "w") as handle:
        handle.write("~Version\n VERS. 2.0 :\n")
        handle.truncate(MAX_LOG_FILE_BYTES + 1)  # sparse: no disk used
    with pytest.raises(CaseError, match="at most 256 MiB"):
        read_log(path)


def test_a_4_mb_las_line_is_refused_with_its_number(tmp_path):
    path = _las(tmp_path, ["DEPT.M", "WOB.KN"], ["1000 " + "1" * 4_000_000, "1001 2"])
    with pytest.raises(CaseError, match="line 10 is longer than 65536 bytes"):
        read_log(path)


def test_a_3000_curve_las_is_refused_with_the_limit(tmp_path):
    curves = ["DEPT.M"] + [f"C{i}.G" for i in range(2999)]
    path = _las(tmp_path, curves, [" ".join(["1"] * 3000)])
    with pytest.raises(CaseError, match="3000 curves; at most 1000"):
        read_log(path)


def test_a_3000_column_csv_is_refused_with_the_limit(tmp_path):
    path = tmp_path / "wide.csv"
    path.write_text(",".join(["DEPTH"] + [f"C{i}" for i in range(2999)]) + "\n")
    with pytest.raises(CaseError, match="3000 curves; at most 1000"):
        read_log(path)


def test_a_streamed_csv_keeps_text_columns_and_every_row(tmp_path):
    # a column that turns to text after 70 000 rows (past one block of 65 536) keeps its cells
    # exactly, the numbers stay numbers
    rows = [f"{1000 + i * 0.1:.1f},{i % 7},{'A' if i < 70_000 else 'B-2'}" for i in range(70_010)]
    path = tmp_path / "long.csv"
    path.write_text("DEPTH [m],WOB [kN],PASS\n" + "\n".join(rows) + "\n")
    log = read_log(path)
    assert len(log.frame) == 70_010 and log.frame["wob"].iloc[8] == 1000.0
    assert log.labels["PASS"].iloc[0] == "A" and log.labels["PASS"].iloc[-1] == "B-2"


def test_a_las_read_in_blocks_equals_lasio_reading_it_whole(tmp_path):
    import lasio

    # 70 000 rows (past one block), nulls and a repeated mnemonic: every value as lasio reads it
    rng = np.random.default_rng(1)
    rows = [
        f"{1000 + 0.1 * i:.1f} {rng.uniform(50, 150):.3f} "
        f"{-999.25 if i % 97 == 0 else rng.uniform(0, 40):.3f} {rng.uniform(1, 9):.2f}"
        for i in range(70_000)
    ]
    path = _las(tmp_path, ["DEPT.M", "WOB.KN", "LATPK.G", "WOB.KN"], rows)
    log = read_log(path)
    whole = lasio.read(str(path))
    expected_wob = np.asarray(whole.curves[1].data) * 1000.0  # kN → N
    expected_peak = np.asarray(whole.curves[2].data)
    assert len(log.frame) == 70_000
    assert np.array_equal(log.frame["wob"].to_numpy(), expected_wob)
    assert np.array_equal(log.frame["lateral_peak"].to_numpy(), expected_peak, equal_nan=True)
    assert log.missing["lateral_peak"] == sum(i % 97 == 0 for i in range(70_000))


def test_a_las_with_text_cells_is_still_read(tmp_path):
    path = _las(tmp_path, ["DEPT.M", "WOB.KN", "PASS."], ["1000 10 A", "1001 11 B"])
    log = read_log(path)
    assert log.frame["wob"].tolist() == [10e3, 11e3] and log.labels["PASS"].tolist() == ["A", "B"]
