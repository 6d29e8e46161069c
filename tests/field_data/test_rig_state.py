"""Rig states on synthetic logs with known states; statistics on the drilling rows only.

The logs are generated here, segment by segment, each segment in one known state; the rig
states found must equal the states generated on every row further than the speed window
(10 s, the span of the centred difference that gives the bit's speed) from a change of state,
where the speed mixes both segments by construction.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from drillstem.case.errors import CaseError
from drillstem.cli.main import app
from drillstem.field_data.field import analyse_field
from drillstem.field_data.logs import read_log
from drillstem.field_data.stands import stand_statistics
from drillstem.field_data.tops import Formation
from drillstem.well.rig_state import (
    DRILLING_STATES,
    STATES,
    RigStateThresholds,
    detect_rig_states,
    parse_states,
)

runner = CliRunner()

#: (state, seconds, bit speed m/s (+ down), rpm, flow L/min, WOB kN, hook load kN)
SEGMENTS = [
    ("rotary_drilling", 300, 0.01, 120, 2500, 80, 1100),
    ("reaming", 40, -0.05, 60, 2500, 0, 1150),  # back-reaming 2 m off bottom
    ("rotating_off_bottom", 60, 0.0, 60, 2500, 0, 1150),
    ("circulating", 60, 0.0, 0, 2500, 0, 1150),
    ("in_slips", 120, 0.0, 0, 0, 0, 300),
    ("reaming", 40, 0.05, 60, 2500, 0, 1150),  # reaming down to bottom
    ("slide_drilling", 300, 0.005, 0, 2500, 60, 1100),
    ("tripping_out", 200, -0.5, 0, 0, 0, 1250),
    ("in_slips", 120, 0.0, 0, 0, 0, 300),
    ("tripping_in", 100, 0.5, 0, 0, 0, 1000),
]
START = 1_772_340_000.0  # epoch seconds (2026-03-01T04:40:00Z)


def synthetic_time_log(segments=SEGMENTS, hole0: float = 1000.0) -> tuple[pd.DataFrame, list]:
    """A 1 Hz log in SI with hole depth, bit depth, WOB, rpm, flow, ROP and hook load, and the
    state of every row."""
    rows, labels = [], []
    bit = hole = hole0
    t = START
    for state, seconds, speed, rpm, flow, wob, hook in segments:
        for _ in range(seconds):
            drilling = state in DRILLING_STATES
            rows.append(
                {
                    "time_s": t,
                    "depth": hole,
                    "bit_depth": bit,
                    "wob": wob * 1e3,
                    "rpm_surface": float(rpm),
                    "flow_rate": flow / 60000.0,
                    "rop": speed if drilling else 0.0,
                    "hook_load": hook * 1e3,
                }
            )
            labels.append(state)
            t += 1.0
            bit += speed
            hole = max(hole, bit)
    return pd.DataFrame(rows).set_index("time_s"), labels


def _away_from_changes(labels: list, margin: int = 10) -> np.ndarray:
    """Rows further than ``margin`` rows from a change of state."""
    change = np.flatnonzero(np.array(labels[1:], dtype=object) != np.array(labels[:-1]))
    keep = np.ones(len(labels), bool)
    for c in change:
        keep[max(0, c - margin + 1) : c + margin + 1] = False
    return keep


@pytest.mark.parametrize("slips_threshold", [None, 500e3])
def test_every_state_is_found_on_a_time_log_with_known_states(slips_threshold):
    frame, labels = synthetic_time_log()
    limits = RigStateThresholds(in_slips_hook_load_n=slips_threshold)
    states = detect_rig_states(frame, "time", limits)
    keep = _away_from_changes(labels)
    got = states.labels.astype(object).to_numpy()
    expected = np.array(labels, dtype=object)
    assert set(expected) == set(STATES) - {"unknown"}  # every state but unknown is tested
    mismatch = np.flatnonzero(keep & (got != expected))
    assert mismatch.size == 0, [(i, got[i], expected[i]) for i in mismatch[:5]]
    assert "bit_depth" in states.source and "depth" in states.source
    assert ("hook_load" in states.source) == (slips_threshold is not None)
    assert sum(states.counts.values()) == len(frame)


def test_a_still_string_above_the_slips_hook_load_is_not_in_slips():
    frame, _ = synthetic_time_log([("in_slips", 60, 0.0, 0, 0, 0, 900)])
    states = detect_rig_states(frame, "time", {"in_slips_hook_load": "500 kN"})
    assert states.counts["unknown"] == 60 and states.counts["in_slips"] == 0


def test_without_hole_depth_the_deepest_bit_depth_is_the_hole():
    frame, labels = synthetic_time_log()
    frame["depth"] = frame["bit_depth"]  # one column read as both
    states = detect_rig_states(frame, "time")
    keep = _away_from_changes(labels)
    got = states.labels.astype(object).to_numpy()
    assert np.all(got[keep] == np.array(labels, dtype=object)[keep])
    assert any("deepest bit depth" in note for note in states.indistinct)


def test_a_depth_log_uses_wob_rop_rpm_and_flow_and_says_what_it_cannot_tell():
    depth = np.arange(100.0, 110.0)
    frame = pd.DataFrame(
        {
            "wob": [80e3, 80e3, 60e3, 0, 0, 0, 80e3, 80e3, 0, np.nan],
            "rpm_surface": [120, 120, 0, 60, 0, 0, 120, 120, 0, np.nan],
            "flow_rate": [0.04, 0.04, 0.04, 0.04, 0.04, 0, 0.04, 0.04, 0, np.nan],
            "rop": [20 / 3600] * 3 + [0] * 3 + [20 / 3600, 0, 0, np.nan],
        },
        index=pd.Index(depth, name="depth_m"),
    )
    states = detect_rig_states(frame, "depth")
    assert list(states.labels.astype(object)) == [
        "rotary_drilling",
        "rotary_drilling",
        "slide_drilling",
        "rotating_off_bottom",
        "circulating",
        "in_slips",
        "rotary_drilling",
        "rotating_off_bottom",  # WOB but no ROP: not making hole
        "in_slips",
        "rotary_drilling",  # nothing logged: a depth log's row is new hole
    ]
    text = " ".join(states.indistinct)
    assert "reaming from rotating off bottom" in text and "tripping in, tripping out" in text
    assert states.source == ["rop", "wob", "rpm_surface", "flow_rate"]


def test_thresholds_from_a_rig_state_block_with_units():
    limits = RigStateThresholds.from_mapping(
        {"wob": "2 klbf", "flow": "50 gal/min", "on_bottom": "1 ft", "bit_speed": "100 ft/h"}
    )
    assert limits.wob_n == pytest.approx(2000 * 4.4482216152605, rel=1e-12)
    assert limits.flow_m3_per_s == pytest.approx(50 * 3.785411784e-3 / 60, rel=1e-12)
    assert limits.on_bottom_m == pytest.approx(0.3048, rel=1e-12)
    assert limits.bit_speed_m_per_s == pytest.approx(100 * 0.3048 / 3600, rel=1e-12)
    for bad, message in [
        ({"weight": 1}, "rig_state.weight: not a threshold"),
        ({"wob": "2 m"}, "rig_state.wob"),
        ({"rpm": -1}, "expected a finite value"),
        ({"rpm": True}, "expected a number"),
    ]:
        with pytest.raises(CaseError, match=message):
            RigStateThresholds.from_mapping(bad)


def test_parse_states():
    assert parse_states(None) == DRILLING_STATES
    assert parse_states("all") == STATES
    assert parse_states("rotary drilling, connection") == ("rotary_drilling", "in_slips")
    with pytest.raises(CaseError, match="'drillin' is not a rig state"):
        parse_states("drillin")


def test_stands_between_connections():
    frame, labels = synthetic_time_log(
        [
            ("rotary_drilling", 100, 0.01, 120, 2500, 80, 1100),
            ("in_slips", 60, 0.0, 0, 0, 0, 300),
            ("rotary_drilling", 200, 0.01, 120, 2500, 80, 1100),
            ("in_slips", 90, 0.0, 0, 0, 0, 300),
            ("slide_drilling", 50, 0.01, 0, 2500, 80, 1100),
        ]
    )
    stands = stand_statistics(frame, pd.Series(labels, index=frame.index))
    assert [s["connection_s"] for s in stands] == [60.0, 90.0, None]
    assert [s["drilling_rows"] for s in stands] == [100, 200, 50]
    # 0.01 m/s drilled: 99 steps of 1 s in the first stand (its first and last row)
    assert stands[0]["drilled_m"] == pytest.approx(0.99, rel=1e-9)
    assert stands[0]["rop_mean_m_per_h"] == pytest.approx(0.99 / 100 * 3600, rel=1e-9)
    assert stands[2]["slide_s"] == 49.0  # the last row has no time after it


def _write_time_csv(path, frame: pd.DataFrame, stamps: bool = True):
    out = pd.DataFrame(
        {
            "TIMESTAMP": pd.to_datetime(frame.index, unit="s", utc=True).strftime(
                "%Y-%m-%dT%H:%M:%SZ"
            )
            if stamps
            else frame.index,
            "Hole Depth [m]": frame["depth"],
            "Bit Depth [m]": frame["bit_depth"],
            "WOB [kN]": frame["wob"] / 1e3,
            "RPM [rpm]": frame["rpm_surface"],
            "FLOW [L/min]": frame["flow_rate"] * 60000,
            "ROP [m/h]": frame["rop"] * 3600,
            "HKLD [kN]": frame["hook_load"] / 1e3,
        }
    )
    out.to_csv(path, index=False)
    return path


def test_statistics_use_the_drilling_rows_by_default(tmp_path):
    drill = [("rotary_drilling", 300, 0.01, 120, 2500, 80, 1100)]
    trips = drill + [("tripping_out", 200, -0.5, 0, 0, 0, 1250)]
    frame, _ = synthetic_time_log(drill)
    frame["rop"] = np.linspace(10, 40, len(frame)) / 3600  # a spread to average
    longer, _ = synthetic_time_log(trips)
    longer.iloc[: len(frame), longer.columns.get_loc("rop")] = frame["rop"].to_numpy()
    longer.iloc[len(frame) :, longer.columns.get_loc("rop")] = 100 / 3600  # a rig's stale ROP
    tops = [Formation("all", 0.0, 5000.0)]
    means = []
    for name, data in (("drill", frame), ("trips", longer)):
        log = read_log(_write_time_csv(tmp_path / f"{name}.csv", data))
        result = analyse_field(log, tops=tops)
        means.append(result.formations[0]["mean"]["rop"])
        assert result.rig_state.counts["rotary_drilling"] >= 290
    # the same rows, read from the same text: the same mean to the last bits
    assert means[1] == means[0]
    assert means[0] == pytest.approx(25 / 3600, rel=1e-9)
    every = analyse_field(log, tops=tops, states=STATES).formations[0]["mean"]["rop"]
    assert every > means[0] * 2  # the tripping rows, when asked for, do change it


def _run_json(*args):
    result = runner.invoke(app, ["field", *map(str, args), "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def _check_section(section: dict):
    for key in ("columns", "rig_state", "dropped_rows", "section", "rows"):
        assert key in section
    for column in section["columns"]:
        assert set(column) >= {"column", "quantity", "unit", "rows_used"}
    assert set(section["rig_state"]["counts"]) == set(STATES)
    assert sum(section["rig_state"]["counts"].values()) == section["rows"]
    assert isinstance(section["rig_state"]["source"], list) and section["rig_state"]["source"]
    for row in section["dropped_rows"]:
        assert set(row) >= {"line", "depth", "reason"}


def test_field_json_has_the_same_shape_with_one_and_two_sections(tmp_path):
    lines = ["DEPTH [m],WOB [kN],RPM [rpm],ROP [m/h]"]
    lines += [f"{1000 + i},{40 + i},{100 + 2 * i},{10 + i}" for i in range(12)]
    one = tmp_path / "one.csv"
    one.write_text("\n".join(lines) + "\n")
    two = tmp_path / "two.csv"
    two.write_text("\n".join(lines + [f"{500 + i},0,0,0" for i in range(6)]) + "\n")
    first, second = _run_json(one), _run_json(two)
    assert len(first["sections"]) == 1 and len(second["sections"]) == 2
    for data in (first, second):
        for section in data["sections"]:
            _check_section(section)
    assert set(first["sections"][0]) == set(second["sections"][0]) == set(second["sections"][1])
    wob = next(c for c in first["sections"][0]["columns"] if c["quantity"] == "wob")
    # the readers' column table (unit_si, source, label besides)
    assert {k: wob[k] for k in ("column", "quantity", "unit", "rows_used")} == {
        "column": "WOB [kN]",
        "quantity": "wob",
        "unit": "kN",
        "rows_used": 12,
    }
    # the second section: no WOB, rpm or ROP, and no flow curve to tell circulating from in
    # slips: unknown, said so, and nothing analysed
    rig = second["sections"][1]["rig_state"]
    assert rig["counts"]["unknown"] == 6 and any("no flow" in n for n in rig["indistinct"])
    assert second["sections"][1]["rows_analysed"] == 0
    assert second["rig_state_counts"]["rotary_drilling"] == 12  # all in the first section


def test_field_command_on_a_time_log_with_states_and_a_rig_state_block(tmp_path):
    frame, labels = synthetic_time_log()
    path = _write_time_csv(tmp_path / "time.csv", frame)
    data = _run_json(path)
    (section,) = data["sections"]
    _check_section(section)
    counts = section["rig_state"]["counts"]
    expected = pd.Series(labels).value_counts()
    for state in STATES:  # within the rows next to a change (10 s each side of 9 changes)
        assert abs(counts[state] - expected.get(state, 0)) <= 2 * 10 * 9, state
    assert section["time"]["start"] == "2026-03-01T04:40:00Z"
    assert section["time"]["hole_depth_range_m"][0] == 1000.0
    assert section["rows_analysed"] == counts["rotary_drilling"] + counts["slide_drilling"]
    assert len(section["stands"]) == 3  # two connections
    trips = _run_json(path, "--states", "tripping_in,tripping_out")["sections"][0]
    assert trips["rows_analysed"] == counts["tripping_in"] + counts["tripping_out"]
    assert trips["states_analysed"] == ["tripping_in", "tripping_out"]
    mapping = tmp_path / "map.yaml"
    mapping.write_text("rig_state:\n  rpm: 200 rpm\n")  # nothing rotates above 200 rpm
    lifted = _run_json(path, "--map", mapping)["sections"][0]["rig_state"]
    assert lifted["counts"]["rotary_drilling"] == 0 and lifted["thresholds"]["rpm"] == 200.0
    report = tmp_path / "report"
    result = runner.invoke(app, ["field", str(path), "--report", str(report)])
    assert result.exit_code == 0, result.output
    assert (report / "depth_tracks.png").stat().st_size > 0
    for args, message in [
        (["--states", "flying"], "'flying' is not a rig state"),
        (["--map", str(tmp_path / "bad.yaml")], "rig_state.wobb"),
        (["--time-zone", "Mars/Olympus"], "--time-zone: 'Mars/Olympus'"),
    ]:
        (tmp_path / "bad.yaml").write_text("rig_state:\n  wobb: 1\n")
        result = runner.invoke(app, ["field", str(path), *args])
        assert result.exit_code == 2, (args, result.output)
        assert message in result.output and "Traceback" not in result.output
