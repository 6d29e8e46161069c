"""The log behind ``torque-drag --log``: its rows selected (section, MD, bin), each row's rig
state, and the options of the friction calibration (block weight, fixed factors)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .main import fail

#: standard gravity, m/s², for a block weight given as a mass (t, lb)
G = 9.80665


def parse_block_weight(text: str) -> float:
    """``--block-weight``: a force (``350 kN``, ``80 klbf``) or a mass (``35 t``, ``77 klb``)
    → N; a bare number is N."""
    from ..case.units import to_si

    try:
        return to_si(text, "force")
    except ValueError as force_error:
        try:
            return to_si(text, "mass") * G
        except ValueError:
            fail(f"--block-weight: {force_error}; or a mass such as '35 t'")


def parse_fix(items: list[str] | None) -> dict[str, float]:
    """``--fix cased=0.25`` (repeatable) → {"cased": 0.25}."""
    fixed: dict[str, float] = {}
    for item in items or []:
        name, _, value = item.partition("=")
        name = name.strip()
        if name not in ("cased", "open") or not value:
            fail(f"--fix: {item!r} — expected cased=VALUE or open=VALUE, e.g. --fix cased=0.25")
        try:
            number = float(value)
        except ValueError:
            fail(f"--fix: {item!r} — {value!r} is not a number")
        if not 0.0 <= number <= 2.0:
            fail(f"--fix: {item!r} — expected a friction factor from 0 to 2")
        fixed[name] = number
    return fixed


def parse_states(text: str | None) -> set[str] | None:
    """``--rig-state tripping_out,rotary_drilling`` (operation names accepted) → states."""
    from ..well.log_states import OPERATION_STATE, STATE_OPERATION

    if text is None:
        return None
    chosen = set()
    for word in (w.strip() for w in text.split(",")):
        state = OPERATION_STATE.get(word, word)
        if state not in STATE_OPERATION:
            names = ", ".join(list(STATE_OPERATION) + list(OPERATION_STATE))
            fail(f"--rig-state: {word!r} — expected states with an operation: {names}")
        chosen.add(state)
    return chosen


def read_measurements(
    log: Path,
    map_file: Path | None,
    bin_m: float | None,
    section: int | None,
    md_range: tuple[float, float] | None,
) -> dict:
    """The log's rows in SI: ``md_m`` (the bit depth where logged, else the log's depth), the
    curves the calibration and the rig states use, ``time_s`` (a time log's times), notes."""
    from ..case.errors import CaseError
    from ..field_data.log_map import read_map_section
    from ..field_data.logs import read_log

    data = read_log(log, map_file, bin_m=bin_m)
    if section is not None:
        data = data.section(section)
    frame = data.frame

    def column(name):
        return frame[name].to_numpy(float) if name in frame.columns else None

    hook, torque = column("hook_load"), column("torque")
    if hook is None and torque is None:
        raise CaseError(
            f"--log: {log} has neither a hook-load curve (HKLD, HKLA, …) nor a torque curve "
            "(TORQ, …); map them with --map"
        )
    depth = data.depths()
    bit = column("bit_depth")
    hole = column("hole_depth")
    md = depth if bit is None else np.where(np.isfinite(bit), bit, np.nan)
    measured = [v for v in (hook, torque) if v is not None]
    if not np.isfinite(md).any() or not any(np.isfinite(v).any() for v in measured):
        raise CaseError(f"--log: {log} has no data rows with a depth and a hook load or torque")
    out = {
        "md_m": md,
        "hook_load_n": hook,
        "torque_nm": torque,
        "wob_n": column("wob"),
        "bit_torque_nm": column("bit_torque"),
        "depth_m": depth,
        "curves": {
            "hole_depth": hole,
            "bit_depth": bit,
            "block_position": column("block_position"),
            "hook_load": hook,
            "wob": column("wob"),
            "rpm": column("rpm_surface"),
            "flow": column("flow_rate"),
        },
        # the rows' times (s) for a time log: the rig states read the bit's movement from them
        "time_s": frame.index.to_numpy(float) if data.index == "time" else None,
        "notes": list(data.warnings),
        # the map's rig_state block: the thresholds of the rig states, as for ``field``
        "thresholds": read_map_section(map_file, "rig_state"),
        # values the reader left out as no reading (infinite, or beyond the quantity's bound)
        "invalid": {q: n for q, n in data.invalid.items() if q in ("hook_load", "torque")},
    }
    if md_range is not None:
        top, bottom = md_range
        with np.errstate(invalid="ignore"):
            keep = (md >= top) & (md <= bottom)
        if not keep.any():
            raise CaseError(f"--md {top:g}:{bottom:g} m: no row of {log} has its bit depth there")
        _subset(out, keep)
    return out


def _subset(out: dict, keep: np.ndarray) -> None:
    keys = ("md_m", "depth_m", "hook_load_n", "torque_nm", "wob_n", "bit_torque_nm", "time_s")
    for key in keys:
        if out[key] is not None:
            out[key] = out[key][keep]
    for key, value in out["curves"].items():
        if value is not None:
            out["curves"][key] = value[keep]


def states_of(measured: dict, block_weight_n: float | None) -> tuple:
    """(rig state per row, or None where the log cannot tell any; which curves decided; per
    row whether it is away from a change of state, or None): the rules of ``field``
    (``well.rig_state``) on the rows' curves, with the map's ``rig_state`` thresholds."""
    from ..well.log_states import classify
    from ..well.rig_state import settled

    curves = dict(measured["curves"])
    if curves["hole_depth"] is None:  # the log's own depth stands for the hole depth
        curves["hole_depth"] = measured["depth_m"]
    given = {k for k, v in curves.items() if v is not None}
    if not {"bit_depth", "block_position", "wob", "rpm"} & given:
        return None, ", ".join(k for k in curves if k in given), None
    time = measured["time_s"]
    rig = classify(curves, measured.get("thresholds"), block_weight_n=block_weight_n, time=time)
    states = rig.labels.astype(object).to_numpy()
    away = None if time is None else settled(states, time, rig.thresholds.speed_window_s)
    return states, ", ".join(rig.source), away
