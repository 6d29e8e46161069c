"""Rig and MWD exports as they are written (issue 16): units in header words, text columns,
several sections, interleaved surface/MWD rows; LAS with text cells and a negative STEP.

Every fixture is built here (no real well data). Converted values are checked against exact
unit definitions written out independently of the module (kgf = 9.80665 N, L = 1e-3 m³, psi =
6894.757293168361 Pa, g = 9.80665 m/s²): rel 1e-12, float rounding only.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstem.case.errors import CaseError
from drillstem.field_data.logs import read_log

G = 9.80665  # m/s² per g; N per kgf
PSI = 0.45359237 * G / 0.0254**2  # Pa
EXACT = 1e-12


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _las(curves: str, rows: str, step: str = "") -> str:
    return (
        "~Version Information\n VERS. 2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0\n"
        " WRAP. NO : one line per depth\n~Well Information\n"
        f"{step} NULL. -999.25 : NULL VALUE\n~Curve Information\n{curves}\n~A\n{rows}\n"
    )


WITSML_CSV = """\
Measured Depth m,Weight on Bit kkgf,Average Surface Torque kN.m,Mud Flow In L/min,\
MWD Shock Peak m/s2,Rate of Penetration m/h,Average Rotary Speed rpm,\
MWD Gamma Ray (API BH corrected) gAPI,Pass Name unitless
1000.0,10.0,5.0,2000,64.0,12.0,120,80,Drilling
1000.5,12.0,6.5,2100,32.0,15.0,130,90,Drilling
1001.0,8.0,4.0,1900,9.80665,9.0,110,70,Reaming
"""


def test_trailing_word_units_and_parentheses_in_the_name(tmp_path):
    log = read_log(_write(tmp_path, "witsml.csv", WITSML_CSV))
    f = log.frame
    assert f.index.tolist() == [1000.0, 1000.5, 1001.0]
    assert f["wob"].to_numpy() == pytest.approx(np.array([10, 12, 8]) * 1000 * G, rel=EXACT)
    assert f["torque"].to_numpy() == pytest.approx([5000, 6500, 4000], rel=EXACT)
    assert f["flow_rate"].to_numpy() == pytest.approx(np.array([2000, 2100, 1900]) / 6e4, EXACT)
    # 64 m/s² is 6.53 g, not 64 g (which the old reader reported)
    assert f["lateral_peak"].to_numpy() == pytest.approx([64 / G, 32 / G, 1.0], rel=EXACT)
    assert f["rop"].to_numpy() == pytest.approx(np.array([12, 15, 9]) / 3600, rel=EXACT)
    assert f["gamma_ray"].tolist() == [80, 90, 70]
    assert log.units["wob"] == "kkgf" and log.units["gamma_ray"] == "gAPI"
    # the text column is a label, not an error
    assert log.labels["Pass Name"].tolist() == ["Drilling", "Drilling", "Reaming"]
    assert log.warnings == []


def test_brackets_parentheses_and_other_spellings(tmp_path):
    text = (
        "DEPTH [ft],WOB (tf),TORQUE [kft.lbf],ROP (ft/hr),FLOW (gpm),UCS [psi],Hole Depth (TVD)\n"
    )
    text += "1000,10,20,50,600,10000,990\n1001,11,21,60,610,12000,991\n"
    log = read_log(_write(tmp_path, "b.csv", text))
    f = log.frame
    assert f.index.to_numpy() == pytest.approx([304.8, 305.1048], rel=EXACT)
    assert f["wob"].iloc[0] == pytest.approx(10_000 * G, rel=EXACT)
    lbf = 0.45359237 * G
    assert f["torque"].iloc[1] == pytest.approx(21_000 * 0.3048 * lbf, rel=EXACT)
    assert f["rop"].iloc[0] == pytest.approx(50 * 0.3048 / 3600, rel=EXACT)
    assert f["flow_rate"].iloc[0] == pytest.approx(600 * 3.785411784e-3 / 60, rel=EXACT)
    assert f["ucs"].to_numpy() == pytest.approx([10000 * PSI, 12000 * PSI], rel=EXACT)


def test_units_row_with_oilfield_spellings(tmp_path):
    text = "DEPTH,WOB,TORQUE,UCS,LATPK,FLOW\nm,kgf,kN-m,kPa,g,m3/min\n100,5000,3,50000,2,2\n"
    text += "101,6000,4,60000,3,2.5\n"
    f = read_log(_write(tmp_path, "c.csv", text)).frame
    assert f["wob"].tolist() == pytest.approx([5000 * G, 6000 * G], rel=EXACT)
    assert f["torque"].tolist() == pytest.approx([3000, 4000], rel=EXACT)
    assert f["ucs"].tolist() == pytest.approx([5e7, 6e7], rel=EXACT)
    assert f["flow_rate"].tolist() == pytest.approx([2 / 60, 2.5 / 60], rel=EXACT)


def test_a_curve_without_unit_is_never_taken_as_si_silently(tmp_path):
    text = "DEPTH m,Weight,RPM\n100,10,120\n101,12,130\n"
    path = _write(tmp_path, "d.csv", text)
    mapping = {"wob": "Weight"}
    log = read_log(path, mnemonic_map=mapping)
    assert log.frame["wob"].tolist() == [10, 12]
    assert len(log.warnings) == 1 and "Weight (wob) has no unit" in log.warnings[0]
    assert "taken as N" in log.warnings[0]
    # the map gives the unit: converted, no warning
    log = read_log(path, mnemonic_map={"wob": {"curve": "Weight", "unit": "kkgf"}})
    assert log.frame["wob"].tolist() == pytest.approx([10_000 * G, 12_000 * G], rel=EXACT)
    assert log.warnings == [] and log.units["wob"] == "kkgf"


def test_map_unit_overrides_the_file_with_a_warning(tmp_path):
    path = _write(tmp_path, "e.csv", "DEPTH m,WOB [klbf]\n100,10\n101,12\n")
    log = read_log(path, mnemonic_map={"wob": {"curve": "WOB", "unit": "tf"}})
    assert log.frame["wob"].iloc[0] == pytest.approx(10_000 * G, rel=EXACT)
    assert "map's unit 'tf' is used instead of the file's 'klbf'" in log.warnings[0]


@pytest.mark.parametrize(
    ("entry", "message"),
    [
        ({"wob": {"curve": "WOB", "unit": 3}}, r"map\.wob\.unit: 3"),
        ({"wob": {"name": "WOB"}}, r"map\.wob: .*expected \{curve: NAME, unit: UNIT\}"),
        ({"wob": {"curve": "WOB", "unit": "9**9**9 N"}}, r"map\.wob\.unit"),
    ],
)
def test_bad_map_entries_are_named(tmp_path, entry, message):
    path = _write(tmp_path, "f.csv", "DEPTH m,WOB [klbf]\n100,10\n101,12\n")
    with pytest.raises(CaseError, match=message):
        read_log(path, mnemonic_map=entry)


def test_text_in_a_used_curve_names_file_curve_and_row(tmp_path):
    path = _write(tmp_path, "g.csv", "DEPTH m,WOB klbf,Pass Name\n100,10,a\n101,heavy,b\n")
    with pytest.raises(CaseError, match=r"g\.csv: curve WOB, data row 2: 'heavy'"):
        read_log(path)


# ---------------------------------------------------------------- sections


def _two_sections_csv() -> str:
    rows = ["DEPTH m,WOB kN,RPM rpm"]
    rows += [f"{d:g},{10 + i},{100 + i}" for i, d in enumerate(np.arange(600.0, 634.0, 1.0))]
    rows += [f"{d:g},{50 + i},{150 + i}" for i, d in enumerate(np.arange(0.0, 20.0, 2.0))]
    return "\n".join(rows) + "\n"


def test_depth_restart_gives_sections(tmp_path):
    log = read_log(_write(tmp_path, "s.csv", _two_sections_csv()))
    assert log.section_numbers == [1, 2]
    first, second = log.section(1), log.section(2)
    assert first.depths().min() == 600 and first.depths().max() == 633 and len(first.frame) == 34
    assert second.depths().tolist() == list(np.arange(0.0, 20.0, 2.0))
    assert second.frame["wob"].iloc[0] == pytest.approx(50_000, rel=EXACT)
    assert any("2 sections analysed separately" in n for n in log.notes)
    with pytest.raises(CaseError, match=r"section 3: .* has section\(s\) 1, 2"):
        log.section(3)


def test_depth_back_and_forth_within_a_section_is_refused(tmp_path):
    depths = [100, 101, 102, 101.5, 103, 104, 105, 106, 107]
    text = "DEPTH m,WOB kN\n" + "".join(f"{d},{i}\n" for i, d in enumerate(depths))
    with pytest.raises(CaseError, match=r"row 4: 101\.5 m after 102 m.*within each section"):
        read_log(_write(tmp_path, "h.csv", text))


# ---------------------------------------------------------------- interleaved rows


def _interleaved_csv() -> tuple[str, dict]:
    """Surface rows every 1 m (WOB, RPM) and MWD rows every 0.2 m (shock, collar rpm) between
    them, each row carrying one source only, as a WITSML export writes them."""
    lines = [
        "Measured Depth m,Weight on Bit kkgf,Average Rotary Speed rpm,MWD Shock Peak g,"
        "MWD Collar RPM rpm"
    ]
    for k in range(10):
        depth = 1000.0 + k
        lines.append(f"{depth + 0.05:.2f},{10 + k},{120 + k},,")
        for j in range(1, 5):
            lines.append(f"{depth + 0.2 * j:.2f},,,{k + 0.1 * j:.3f},{118 + k + j}")
    expected = {
        "wob_kkgf": 10 + np.arange(10.0),
        "shock_g": np.arange(10.0) + 0.25,  # median of k + 0.1, 0.2, 0.3, 0.4
        "collar": 118 + np.arange(10.0) + 2.5,
    }
    return "\n".join(lines) + "\n", expected


def test_interleaved_rows_are_aligned_on_a_depth_grid(tmp_path):
    text, expected = _interleaved_csv()
    path = _write(tmp_path, "mix.csv", text)
    raw = read_log(path)
    assert len(raw.frame) == 50 and raw.frame.isna().any(axis=1).all()
    assert any("--bin 1 m" in w for w in raw.warnings)
    log = read_log(path, bin_m=1.0)
    f = log.frame
    assert f.index.to_numpy() == pytest.approx(1000.5 + np.arange(10), rel=EXACT)
    assert f["wob"].to_numpy() == pytest.approx(expected["wob_kkgf"] * 1000 * G, rel=EXACT)
    assert f["lateral_peak"].to_numpy() == pytest.approx(expected["shock_g"], rel=1e-12)
    assert f["rpm_downhole"].to_numpy() == pytest.approx(expected["collar"], rel=EXACT)
    assert log.missing == {"wob": 0, "rpm_surface": 0, "lateral_peak": 0, "rpm_downhole": 0}
    assert not any("--bin" in w for w in log.warnings)
    assert any("50 rows aligned on a 1 m depth grid: 10 bins" in n for n in log.notes)


def test_binning_allows_repeated_depths_and_keeps_labels(tmp_path):
    text = "DEPTH m,WOB kN,Pass\n100.1,10,a\n100.1,20,a\n100.7,30,\n101.2,40,b\n"
    kept = read_log(_write(tmp_path, "r.csv", text))
    assert len(kept.frame) == 4 and any("repeat the depth" in n for n in kept.notes)
    log = read_log(_write(tmp_path, "r.csv", text), bin_m=0.5)
    assert log.frame["wob"].tolist() == pytest.approx([15_000, 30_000, 40_000], rel=EXACT)
    assert log.frame.index.tolist() == pytest.approx([100.25, 100.75, 101.25], rel=EXACT)
    assert log.labels["Pass"].tolist() == ["a", "", "b"]


@pytest.mark.parametrize("size", [0, -1, float("nan"), float("inf"), "x"])
def test_bad_bin_size_is_named(tmp_path, size):
    with pytest.raises(CaseError, match=r"bin: .*expected a (finite )?depth bin size"):
        read_log(_write(tmp_path, "i.csv", "DEPTH m,WOB kN\n1,2\n2,3\n"), bin_m=size)


# ---------------------------------------------------------------- LAS (issue 15, items 9–10)


def test_las_text_cell_names_file_curve_and_row(tmp_path):
    curves = " DEPT.M : d\n WOB .KLBF : w\n PASS. : pass name"
    rows = " 100 10 drill\n 101 abc drill\n 102 12 ream"
    path = _write(tmp_path, "t.las", _las(curves, rows))
    with pytest.raises(CaseError, match=r"t\.las: curve WOB, data row 2: 'abc' — expected a num"):
        read_log(path)


def test_las_text_column_kept_as_label(tmp_path):
    curves = " DEPT.M : d\n WOB .KLBF : w\n PASS. : pass name"
    rows = " 100 10 drill\n 101 11 drill\n 102 12 ream"
    log = read_log(_write(tmp_path, "u.las", _las(curves, rows)))
    assert log.labels["PASS"].tolist() == ["drill", "drill", "ream"]
    assert log.frame["wob"].iloc[2] == pytest.approx(12_000 * 0.45359237 * G, rel=EXACT)


def test_las_negative_step_is_sorted_with_a_note(tmp_path):
    step = " STRT.M 103 : start\n STOP.M 100 : stop\n STEP.M -1 : step\n"
    curves = " DEPT.M : d\n WOB .KN : w"
    rows = " 103 4\n 102 3\n 101 2\n 100 1"
    log = read_log(_write(tmp_path, "n.las", _las(curves, rows, step)))
    assert log.frame.index.tolist() == [100, 101, 102, 103]
    assert log.frame["wob"].tolist() == [1000, 2000, 3000, 4000]
    assert any("negative STEP" in n and "sorted" in n for n in log.notes)


def test_las_non_monotonic_depth_is_refused(tmp_path):
    curves = " DEPT.M : d\n WOB .KN : w"
    rows = " 100 1\n 102 2\n 101 3\n 103 4\n 104 5"
    with pytest.raises(CaseError, match=r"DEPT, row 3: 101 m after 102 m"):
        read_log(_write(tmp_path, "m.las", _las(curves, rows)))


def test_kilo_decanewton_spellings(tmp_path):
    """pint has no kilo-deca prefix: kdaN = 10 kN is scaled explicitly."""
    text = "DEPTH m,WOB kdaN,TORQUE (kdaN.m)\n100,2.5,1.5\n101,3,2\n"
    f = read_log(_write(tmp_path, "k.csv", text)).frame
    assert f["wob"].tolist() == pytest.approx([25_000, 30_000], rel=EXACT)
    assert f["torque"].tolist() == pytest.approx([15_000, 20_000], rel=EXACT)
