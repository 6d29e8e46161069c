"""Survey files, case validation of wells, and the vertical well left exactly as it was."""

import json
import os

import numpy as np
import pytest

import drillstem as ds
from drillstem.case.errors import CaseError
from drillstem.case.loader import load_case
from drillstem.well.survey_io import portable_mapping, read_survey_file, trajectory

BASE = {
    "name": "well",
    "string": [
        {"kind": "drill_pipe", "length": 900.0, "od": 0.127, "id": 0.1086},
        {"kind": "drill_collar", "length": 100.0, "od": 0.2032, "id": 0.0714},
    ],
    "bit": {"diameter": 0.311},
    "stabilizers": [{"distance_from_bit": 20.0}],
    "fluid": {"density": 1200.0},
    "operation": {"wob": 40e3, "rpm": 100},
}


def with_wellbore(**wellbore):
    data = json.loads(json.dumps(BASE))
    data["wellbore"] = wellbore
    return data


def messages(data) -> str:
    with pytest.raises(CaseError) as info:
        load_case(data)
    return "\n".join(info.value.messages)


def test_csv_with_units_row_and_feet(tmp_path):
    file = tmp_path / "s.csv"
    file.write_text("MD,INC,AZI\nft,deg,deg\n0,0,0\n1000,0,0\n3280.84,30,45\n")
    md, inc, azi = read_survey_file(file)
    assert md == pytest.approx([0.0, 304.8, 1000.0], abs=1e-3)
    assert inc.tolist() == [0.0, 0.0, 30.0]


def test_csv_units_in_headers_and_las_mnemonics(tmp_path):
    file = tmp_path / "s.csv"
    file.write_text("DEPT (m),DEVI [rad],HAZI\n0,0,0\n500,0.1,10\n")
    md, inc, azi = read_survey_file(file)
    assert inc[1] == pytest.approx(np.degrees(0.1))
    assert azi[1] == 10.0


def test_las_survey(tmp_path):
    import lasio

    las = lasio.LASFile()
    las.append_curve("DEPT", [0.0, 500.0, 1500.0], unit="M")
    las.append_curve("INCL", [0.0, 10.0, 40.0], unit="DEG")
    las.append_curve("AZIM", [0.0, 90.0, 90.0], unit="DEG")
    file = tmp_path / "s.las"
    las.write(str(file))
    md, inc, azi = read_survey_file(file)
    assert md.tolist() == [0.0, 500.0, 1500.0] and inc[-1] == 40.0


def test_survey_file_errors_name_the_field(tmp_path):
    file = tmp_path / "s.csv"
    file.write_text("md,inc,azi\n0,0,0\n100,abc,0\n")
    with pytest.raises(CaseError, match="wellbore.survey_file.*'abc'"):
        read_survey_file(file)
    file.write_text("md,inc,azi\n0,0,0\n100,5,0\n50,5,0\n")
    with pytest.raises(CaseError, match="does not increase"):
        read_survey_file(file)
    file.write_text("depth,angle\n0,0\n")
    with pytest.raises(CaseError, match="no inclination column"):
        read_survey_file(file)


def test_survey_file_that_ends_above_the_bit(tmp_path):
    (tmp_path / "s.csv").write_text("md,inc,azi\n0,0,0\n600,10,0\n")
    data = with_wellbore(survey_file="s.csv")
    (tmp_path / "case.json").write_text(json.dumps(data))
    case = load_case(tmp_path / "case.json")
    with pytest.raises(CaseError, match="last station is at md 600 m, above the bit at 1000 m"):
        ds.statics(case)


@pytest.mark.parametrize(
    ("wellbore", "expected"),
    [
        (
            {"survey": [[0, 0, 0], [500, 5, 0], [400, 6, 0]]},
            "survey[2].md: 400 m does not increase",
        ),
        ({"survey": [[0, 0, 0], [1200, 190, 0]]}, "inclination: 190° is outside 0–180°"),
        ({"survey": [[0, 0, 0], [800, 10, 0]]}, "the last station is at md 800 m, above the bit"),
        ({"contact": {"friction": {"open": -0.1}}}, "friction.open"),
        ({"survey": [[0, 0]]}, "a station is [md, inclination, azimuth]"),
        ({"contact": {"stiffness": 0}}, "contact.stiffness"),
    ],
)
def test_bad_wells_are_refused_with_the_field(wellbore, expected):
    assert expected in messages(with_wellbore(**wellbore))


def test_tool_joint_smaller_than_its_pipe_is_refused():
    data = with_wellbore()
    data["string"][0]["tool_joint"] = {"od": 0.1, "length": 0.5}
    assert "string[0].tool_joint.od: 0.1 m is not larger than the pipe od 0.127 m" in messages(data)
    data["string"][0]["tool_joint"] = {"od": 0.16, "length": 0.5}
    data["string"][1]["tool_joint"] = {"od": 0.25, "length": 0.5}
    assert "tool_joint belongs to drill_pipe" in messages(data)


def test_angles_with_units_and_degrees_by_default():
    case = load_case(with_wellbore(survey=[[0, 0, 0], ["3500 ft", "0.5 rad", "90 deg"]]))
    station = case.wellbore.survey[1]
    assert station.md == pytest.approx(1066.8)
    assert station.inclination == pytest.approx(np.degrees(0.5))
    assert station.azimuth == pytest.approx(90.0)


def test_a_vertical_survey_changes_nothing():
    # no survey and an explicitly vertical survey: the same numbers to round-off
    plain = load_case(with_wellbore())
    vertical = load_case(with_wellbore(survey=[[0, 0, 0], [1000, 0, 0]]))
    a, b = ds.modal(plain), ds.modal(vertical)
    fa = np.array([m.frequency_hz for m in a.modes])
    fb = np.array([m.frequency_hz for m in b.modes])
    assert np.allclose(fa, fb, rtol=1e-9, atol=0)
    assert ds.statics(plain).hook_load_n == pytest.approx(ds.statics(vertical).hook_load_n, 1e-12)


def test_inclined_hole_lowers_the_axial_weight_by_cos_inclination():
    # a hole inclined 30° from the surface: hook load at zero WOB = buoyed weight · cos 30°
    plain = load_case({**with_wellbore(), "operation": {"wob": 0}})
    tilted = load_case(
        {**with_wellbore(survey=[[0, 30, 0], [1000, 30, 0]]), "operation": {"wob": 0}}
    )
    assert ds.statics(tilted).hook_load_n == pytest.approx(
        ds.statics(plain).hook_load_n * np.cos(np.radians(30)), rel=1e-12
    )
    tvd = ds.statics(tilted).to_frame()["tvd_m"].to_numpy()
    assert tvd[-1] == pytest.approx(1000 * np.cos(np.radians(30)), rel=1e-12)


def test_portable_mapping_carries_the_survey_file_as_stations(tmp_path):
    (tmp_path / "s.csv").write_text("md,inc,azi\n0,0,0\n1500,20,10\n")
    (tmp_path / "case.json").write_text(json.dumps(with_wellbore(survey_file="s.csv")))
    case = load_case(tmp_path / "case.json")
    data = portable_mapping(case)
    assert "survey_file" not in data["wellbore"]
    again = load_case(data)
    assert np.allclose(trajectory(again).md, trajectory(case).md)


def test_the_path_is_a_value_of_its_survey_not_state_on_the_case(tmp_path):
    """The well path is derived from the survey's value (the stations, or the file's version):
    two cases with one survey share one path, and a survey file rewritten gives the new path,
    with nothing stored on the case."""
    stations = [[0, 0, 0], [500, 0, 0], [1000, 20, 45]]
    a = load_case(with_wellbore(survey=stations))
    b = load_case(with_wellbore(survey=stations))
    assert trajectory(a) is trajectory(b)
    file = tmp_path / "s.csv"
    file.write_text("MD,INC,AZI\n0,0,0\n500,0,0\n1000,20,45\n")
    (tmp_path / "case.json").write_text(json.dumps(with_wellbore(survey_file="s.csv")))
    case = load_case(tmp_path / "case.json")
    first = trajectory(case)
    np.testing.assert_array_equal(first.md, trajectory(a).md)
    file.write_text("MD,INC,AZI\n0,0,0\n500,0,0\n1000,30,45\n")
    os.utime(file, ns=(1, 1))  # a new version of the file even within the clock's resolution
    second = trajectory(case)
    assert second is not first
    assert second.inclination[-1] == pytest.approx(np.radians(30.0), rel=1e-15)  # rounding only
    assert not hasattr(case, "_derived")
