"""The rig state of a calibration's log rows, by the one set of rules (``well.rig_state``).

The friction and ROP calibrations hold their rows as curves (arrays, SI); this module puts them
in the table ``detect_rig_states`` reads, so the calibrations and the ``field`` statistics label
a row alike, with the same thresholds (docs/model.md "Rig states"). It also names the
torque-and-drag operation of each state that has one.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .rig_state import STATES, RigStates, RigStateThresholds, detect_rig_states

#: the torque-and-drag operation of each state that has one (the others are not fitted)
STATE_OPERATION = {
    "tripping_out": "trip_out",
    "tripping_in": "trip_in",
    "rotating_off_bottom": "rotating_off_bottom",
    "rotary_drilling": "drilling",
}

#: the state taken for every row when the user names the operation (``--log-operation``)
OPERATION_STATE = {v: k for k, v in STATE_OPERATION.items()}

#: curve names of the calibrations → the log table's columns (``DrillingLog.frame``)
_COLUMNS = {
    "hole_depth": "hole_depth",
    "bit_depth": "bit_depth",
    "block_position": "block_position",
    "hook_load": "hook_load",
    "wob": "wob",
    "rpm": "rpm_surface",
    "flow": "flow_rate",
}


def classify(
    curves: dict,
    thresholds: RigStateThresholds | dict | None = None,
    block_weight_n: float | None = None,
    time=None,
) -> RigStates:
    """The rig states of rows given as ``curves``: any of ``hole_depth``, ``bit_depth``,
    ``block_position`` (m), ``hook_load``, ``wob`` (N), ``rpm`` (rev/min), ``flow`` (m³/s),
    each an array of the rows (NaN where not logged). ``time`` (s, one per row): the rows are
    a time log in that order, so the bit's movement tells tripping and reaming; None: rows by
    depth, which cannot tell them (docs/model.md "Rig states")."""
    columns = {_COLUMNS[k]: np.asarray(v, float) for k, v in curves.items() if v is not None}
    lengths = {len(v) for v in columns.values()}
    n = max(lengths) if lengths else 0
    columns = {k: v for k, v in columns.items() if v.shape == (n,)}
    if time is not None:
        index = pd.Index(np.asarray(time, float), name="time_s")
    else:
        index = pd.RangeIndex(n, name="row")
    frame = pd.DataFrame(columns, index=index)
    kind = "time" if time is not None else "depth"
    return detect_rig_states(frame, kind, thresholds, block_weight_n=block_weight_n)


def rig_states(
    curves: dict,
    thresholds: RigStateThresholds | dict | None = None,
    block_weight_n: float | None = None,
    time=None,
) -> np.ndarray:
    """One state (``STATES``) per row, as text (see ``classify``)."""
    return classify(curves, thresholds, block_weight_n, time).labels.astype(object).to_numpy()


def counts(states: np.ndarray) -> dict[str, int]:
    """Rows per state, states with rows only, in ``STATES`` order."""
    states = np.asarray(states, dtype=object)
    out = {s: int(np.sum(states == s)) for s in STATES}
    return {k: v for k, v in out.items() if v}
