"""The rig state of a calibration's rows (``log_states``, the rules of ``well.rig_state``): each
rule on hand-made rows whose state is known."""

import numpy as np

from drillstem.well.log_states import classify, counts, rig_states
from drillstem.well.rig_state import SLIPS_BLOCK_FACTOR, RigStateThresholds


def _rows(**curves):
    return {k: np.asarray(v, float) for k, v in curves.items()}


#: rows 10 s apart (a recorder's slow rate): the bit's speed is its change since the previous
#: row, 1 m in 10 s = 0.1 m/s, five times the 0.02 m/s of the rules
TIME = 10.0 * np.arange(9)


def test_each_rule_on_time_ordered_rows():
    # rows in time order: drill, slide, pick up, slack off, rotate still, circulate, slips,
    # back-ream, ream
    bit = [1000.0, 1001.0, 999.0, 1000.0, 1000.0, 1000.0, 1000.0, 999.0, 1000.0]
    hole = [1000.0, 1001.0, 1001.0, 1001.0, 1001.0, 1001.0, 1001.0, 1001.0, 1001.0]
    block = [20.0, 19.0, 21.0, 20.0, 20.0, 20.0, 27.0, 28.0, 27.0]
    wob = [80e3, 80e3, 0, 0, 0, 0, 0, 0, 0]
    rpm = [120, 0, 0, 0, 120, 0, 0, 60, 60]
    flow = [0.03, 0.03, 0, 0, 0.03, 0.03, 0, 0.03, 0.03]
    hook = [900e3, 900e3, 1100e3, 950e3, 1000e3, 1000e3, 300e3, 1050e3, 980e3]
    curves = _rows(
        bit_depth=bit,
        hole_depth=hole,
        block_position=block,
        wob=wob,
        rpm=rpm,
        flow=flow,
        hook_load=hook,
    )
    states = rig_states(curves, time=TIME)
    # the one vocabulary of the rules: ``reaming`` is reaming down or back-reaming up
    assert list(states) == [
        "rotary_drilling",
        "slide_drilling",
        "tripping_out",
        "tripping_in",
        "rotating_off_bottom",
        "circulating",
        "in_slips",
        "reaming",
        "reaming",
    ]
    assert counts(states)["in_slips"] == 1
    assert classify(curves, time=TIME).source[:3] == ["time", "bit_depth", "depth"]


def test_in_slips_from_the_hook_load_and_a_known_block_weight():
    # the string still and nothing turning or pumping: in slips, unless the hook load says the
    # string hangs on the hook (above 1.2 × the block weight when that is known). The first
    # row has no previous row, so its motion (and state) is unknown; the others are compared.
    hook = np.array([1000e3, 300e3, 400e3, 1000e3, 1000e3, 1000e3])
    still = _rows(
        bit_depth=[1000.0] * 6, hole_depth=[1001.0] * 6, hook_load=hook, rpm=np.zeros(6),
        flow=np.zeros(6),
    )  # fmt: skip
    time = 10.0 * np.arange(6)
    assert list(rig_states(still, time=time)[1:]) == ["in_slips"] * 5  # hook load not used
    # with 300 kN given: at most 1.2 × 300 = 360 kN → only the first
    states = rig_states(still, block_weight_n=300e3, time=time)
    assert list(states[1:]) == ["in_slips"] + ["unknown"] * 4
    rig = classify(still, block_weight_n=300e3, time=time)
    assert rig.thresholds.in_slips_hook_load_n == SLIPS_BLOCK_FACTOR * 300e3
    # a threshold the user set wins over the block weight
    limits = RigStateThresholds(in_slips_hook_load_n=500e3)
    states = rig_states(still, limits, block_weight_n=300e3, time=time)
    assert list(states[1:]) == ["in_slips"] * 2 + ["unknown"] * 3


def test_a_depth_sorted_log_cannot_tell_pick_up_from_slack_off():
    bit = [999.0, 1000.0, 998.0]
    hole = [1001.0] * 3
    states = rig_states(_rows(bit_depth=bit, hole_depth=hole, rpm=[0, 0, 0], wob=[0, 0, 0]))
    assert list(states) == ["unknown"] * 3


def test_thresholds_are_settable():
    rows = _rows(wob=[3e3, 3e3], rpm=[120, 120])
    assert list(rig_states(rows)) == ["rotating_off_bottom"] * 2
    assert list(rig_states(rows, RigStateThresholds(wob_n=1e3))) == ["rotary_drilling"] * 2
    # or as the map file's rig_state block gives them, with units
    assert list(rig_states(rows, {"wob": "0.5 klbf"})) == ["rotary_drilling"] * 2
