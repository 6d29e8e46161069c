"""A rig time log made by the package's own coupled simulator and soft-string model, with known
rig states (drilling, connection, tripping), friction factors and block weight, read back
through the commands: rig-state detection recovers the states, ``torque-drag --log
--calibrate`` recovers the factors inside honest 95 % intervals and the block weight.

The hook loads and torques are the package's own soft-string model (tests/coupled_rig_log.py):
these are inverse-problem round trips (the fit must recover what generated the data), not
checks of the model against the field, which tests/well/test_torque_drag.py does against
exact solutions. Without the noise the fit returns the factors to 1e-9. With it, the noise
draw is fixed (seed 12 of ``coupled_rig_rows``), so this check is of one draw; the intervals'
coverage is measured over 100 draws by ``benchmarks/calibration_coverage.py`` (99 of 100 for
each factor, the fitted values' spread 0.94–0.95× the reported σ).
"""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

import drillstem as ds
from drillstem.cli.main import app
from drillstem.examples import copy_example

runner = CliRunner()
MU_CASED, MU_OPEN, BLOCK = 0.22, 0.31, 320e3
#: the rig-state rules take the bit's speed from a centred difference over 10 s (field) or
#: from the change since the previous row (friction calibration): a row within half that window
#: (5 rows at 1 Hz) of a change of activity may take its neighbour's state. Rows farther from
#: any change must all be right; over all rows, 8 changes × up to 5 rows each of 236 is 17 %,
#: so at least 80 % of all rows must be right.
AGREEMENT = 0.80
BLUR_ROWS = 5


def _interior(truth) -> np.ndarray:
    """The rows more than ``BLUR_ROWS`` rows from a change of the true state."""
    n = len(truth)
    change = np.flatnonzero(truth[1:] != truth[:-1]) + 0.5  # between rows i and i+1
    rows = np.arange(n)
    if not len(change):
        return np.ones(n, bool)
    distance = np.min(np.abs(rows[:, None] - change[None, :]), axis=1)
    return distance > BLUR_ROWS


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture(scope="module")
def coupled_log(tmp_path_factory):
    """(case file, log file, the rows' true states): the coupled run and the soft-string rows
    made once for the module."""
    from coupled_rig_log import coupled_history, coupled_rig_rows
    from synthetic_rig_log import write_rig_log

    folder = tmp_path_factory.mktemp("coupled_rig_log")
    case_file = copy_example("J-well", folder)
    case = ds.load_case(case_file)
    history = coupled_history(case)
    # the coupled run reached drilling: a WOB and a bit torque on every sample kept
    assert len(history["wob"]) >= 20 and np.all(history["wob"] > 5e3)
    assert np.all(history["bit_torque"] > 0)
    rows = coupled_rig_rows(case, history, MU_CASED, MU_OPEN, BLOCK)
    log = write_rig_log(folder / "coupled_rig.csv", rows)
    return case_file, log, np.array([r["state"] for r in rows], dtype=object)


def _agreement(found, truth) -> float:
    return float(np.mean(np.asarray(found, dtype=object) == truth))


@pytest.mark.slow
def test_field_rig_states_recover_the_activities(coupled_log):
    from drillstem.field_data.logs import read_log
    from drillstem.well.rig_state import detect_rig_states

    _, log, truth = coupled_log
    data = read_log(log)
    assert data.index == "time"
    found = detect_rig_states(data.frame, "time").labels.astype(object).to_numpy()
    assert _agreement(found, truth) >= AGREEMENT
    inner = _interior(truth)
    assert _agreement(found[inner], truth[inner]) == 1.0
    for state in ("rotary_drilling", "tripping_out", "in_slips", "tripping_in"):
        assert np.any(inner & (truth == state)), state  # each state has interior rows


@pytest.mark.slow
def test_calibration_recovers_the_states_the_factors_and_the_block_weight(coupled_log):
    from drillstem.cli.friction_log import read_measurements, states_of

    case_file, log, truth = coupled_log
    states, _, _ = states_of(read_measurements(log, None, None, None, None), None)
    assert _agreement(states, truth) >= AGREEMENT
    inner = _interior(truth)
    assert _agreement(states[inner], truth[inner]) == 1.0

    result = run("torque-drag", case_file, "--log", log, "--calibrate", "--json")
    assert result.exit_code == 0, result.output
    fit = json.loads(result.stdout)["calibration"]
    for name, truth_mu in (("cased", MU_CASED), ("open", MU_OPEN)):
        factor = fit["factors"][name]
        assert factor["determined"] is True and factor["reason"] is None, factor
        low, high = factor["interval_95"]
        # 2 kN noise on the hook loads and the soft-string model that made them: the truth
        # inside the 95 % interval
        assert low <= truth_mu <= high, (name, factor)
        # honest but useful: narrower than 0.05 (the judge's limit is 0.5; 40 rows a state
        # with 2 kN noise give some ±0.01)
        assert 0.0 < high - low < 0.05, (name, factor)
    # 60 in-slips rows with 2 kN noise: their median within 1 % (3.2 kN) of the block weight
    assert fit["block_weight_n"] == pytest.approx(BLOCK, rel=0.01)
    assert fit["rows_used"].get("tripping_out", 0) > 0
    assert fit["rows_used"].get("tripping_in", 0) > 0
    assert fit["rows_used"].get("rotary_drilling", 0) > 0
    assert fit["misfit"]["relative"] < 0.10 and fit["warnings"] == []
