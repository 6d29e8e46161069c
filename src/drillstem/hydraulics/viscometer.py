"""Fann 35 viscometer readings: their checks and the stress and shear rate they stand for.

A reading is a dial deflection θ (degrees) at a rotor speed N (rpm). With the R1-B1-F1 geometry
the wall shear stress is ``FANN_STRESS_PA · θ`` (Pa) and the shear rate ``FANN_SHEAR_RATE · N``
(1/s) (docs/theory/hydraulics.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from ..case.errors import CaseError

LBF_PER_100FT2_PA = 0.4788026  # Pa per lbf/100 ft²
FANN_STRESS_PA = 1.0678 * LBF_PER_100FT2_PA  # Pa per dial degree (≈ 0.51127)
FANN_SHEAR_RATE = 1.7034  # 1/s per rpm

_FIELD = "fluid.viscometer"


def _show(rpm: np.ndarray | list, dial: np.ndarray | list) -> str:
    """``{3: 8, 6: 10, ...}`` for messages."""
    return "{" + ", ".join(f"{r:g}: {d:g}" for r, d in zip(rpm, dial, strict=True)) + "}"


def _as_float(value: object, what: str, shown: str) -> float:
    """``value`` as a finite float, or a CaseError naming the readings."""
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise CaseError(f"{_FIELD}: {what} {value!r} in {shown} is not a number") from None
    if not math.isfinite(number):
        raise CaseError(f"{_FIELD}: {what} {value!r} in {shown} is not finite")
    return number


def check_readings(
    readings: Mapping[float | str, float], minimum: int = 2
) -> tuple[np.ndarray, np.ndarray]:
    """Rotor speeds (rpm) and dial readings (degrees), sorted by speed.

    Keys may be numbers or strings ("600"). CaseError (field ``fluid.viscometer``, naming the
    readings) if there are fewer than ``minimum``, a speed is not positive or repeated, a reading is
    negative, or the readings do not increase strictly with speed.
    """
    if not isinstance(readings, Mapping):
        raise CaseError(f"{_FIELD}: expected a mapping rpm → dial reading, not {readings!r}")
    shown = "{" + ", ".join(f"{k}: {v}" for k, v in readings.items()) + "}"
    pairs = [
        (_as_float(k, "speed", shown), _as_float(v, "reading", shown)) for k, v in readings.items()
    ]
    if len(pairs) < minimum:
        raise CaseError(f"{_FIELD}: {len(pairs)} reading(s) {shown}; at least {minimum} needed")
    pairs.sort()
    rpm = np.array([p[0] for p in pairs])
    dial = np.array([p[1] for p in pairs])
    shown = _show(rpm, dial)
    if np.any(rpm <= 0):
        raise CaseError(f"{_FIELD}: rotor speeds must be positive (rpm) in {shown}")
    if np.any(np.diff(rpm) == 0):
        raise CaseError(f"{_FIELD}: a rotor speed appears twice in {shown}")
    if np.any(dial < 0):
        raise CaseError(f"{_FIELD}: dial readings must not be negative in {shown}")
    drops = np.flatnonzero(np.diff(dial) <= 0)
    if drops.size:
        i = int(drops[0])
        raise CaseError(
            f"{_FIELD}: readings {shown} are not increasing with speed "
            f"({dial[i]:g} at {rpm[i]:g} rpm, {dial[i + 1]:g} at {rpm[i + 1]:g} rpm)"
        )
    return rpm, dial


def _dial_at(rpm: np.ndarray, dial: np.ndarray, speeds: tuple[float, ...], purpose: str) -> list:
    """The dial readings at ``speeds`` (rpm), or a CaseError saying which are missing."""
    found = []
    missing = []
    for speed in speeds:
        hit = np.flatnonzero(np.isclose(rpm, speed, rtol=1e-9, atol=0.0))
        if hit.size:
            found.append(float(dial[hit[0]]))
        else:
            missing.append(f"{speed:g}")
    if missing:
        need = ", ".join(f"{s:g}" for s in speeds)
        raise CaseError(
            f"{_FIELD}: {purpose} needs readings at {need} rpm; {_show(rpm, dial)} lacks "
            f"{', '.join(missing)} rpm"
        )
    return found


def _stress_and_rate(rpm: np.ndarray, dial: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shear rate (1/s) and shear stress (Pa) of each reading."""
    return FANN_SHEAR_RATE * rpm, FANN_STRESS_PA * dial


# --------------------------------------------------------------------------- Bingham, power law
