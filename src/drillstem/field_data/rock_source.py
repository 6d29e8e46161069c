"""Where the rock strength of a zone comes from, for the ROP model of the operating window.

``window.ucs`` (or ``--rock-strength``) chooses the source, and the result says which was used:

- ``{correlation: horsrud, …}`` or ``{source: sonic, correlation: …}``: UCS from the sonic log
  (diss. Eq. 118; docs/theory/performance.md, Rock strength from sonic logs;
  ``rock_strength.ucs_from_sonic``);
- ``{source: curve}``: a UCS curve of the log (quantity ``ucs``, any pressure unit);
- ``{value: 50 MPa}`` (``{source: constant, value: …}``): one strength for the whole zone;
- ``{source: inverted}``: inverted from the drilling data with Warren's model (the "inverted
  ROP" of Hareland–Nygaard; docs/theory/performance.md), which needs Warren's a, b, c given, since
  calibrating them needs an independent strength. Rows where the inversion is undefined (ROP
  at or above the c-term limit, or not drilling) are left out and counted.

Without ``window.ucs``: the sonic log with Horsrud's correlation when there is a sonic curve,
else a UCS curve, else an error naming the choices.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..case.errors import CaseError

CHOICES = (
    "window.ucs {correlation: horsrud} (sonic log), {source: curve} (a UCS curve), "
    "{value: '50 MPa'} (a constant) or {source: inverted} (from the drilling data, with "
    "Warren's a, b, c given)"
)


@dataclass
class RockStrength:
    """UCS per row of a log frame, Pa (``rows``), and what it came from (``describe``)."""

    source: str
    rows: Callable[[pd.DataFrame], np.ndarray]
    detail: str
    correlation: str | None = None

    def describe(self, zone_median_pa: float, undefined: int = 0) -> str:
        text = f"rock strength: {self.detail}, median {zone_median_pa / 1e6:.1f} MPa"
        if undefined:
            text += f" ({undefined} row(s) where it is undefined left out)"
        return text


def rock_strength(
    spec: Mapping | None,
    columns: set[str],
    warren: tuple[float, float, float] | None,
    bit_diameter: float,
    wear: float,
    f_hyd: float,
) -> RockStrength:
    """The rock-strength source of ``spec`` (``window.ucs``) for a log with ``columns``;
    ``warren``: Warren's (a, b, c) when given (None when they are to be calibrated)."""
    spec = dict(spec or {})
    source = spec.pop("source", None)
    if source is None:
        if "value" in spec:
            source = "constant"
        elif "correlation" in spec or "sonic" in columns:
            source = "sonic"
        elif "ucs" in columns:
            source = "curve"
        else:
            raise CaseError(
                f"window.log: no sonic (DT) or UCS curve for the rock strength; {CHOICES}"
            )
    if source == "sonic":
        return _sonic(spec, columns)
    if source == "curve":
        _no_more(spec, "curve")
        if "ucs" not in columns:
            raise CaseError(f"window.ucs: source curve, but the log has no UCS curve; {CHOICES}")
        return RockStrength(
            "curve", lambda f: f["ucs"].to_numpy(dtype=float), "UCS curve of the log"
        )
    if source == "constant":
        value = _strength(spec.pop("value", None))
        _no_more(spec, "constant")
        return RockStrength(
            "constant", lambda f: np.full(len(f), value), f"constant {value / 1e6:g} MPa"
        )
    if source == "inverted":
        _no_more(spec, "inverted")
        return _inverted(warren, bit_diameter, wear, f_hyd)
    raise CaseError(f"window.ucs.source: {source!r} — expected sonic, curve, constant or inverted")


def _sonic(spec: dict, columns: set[str]) -> RockStrength:
    from .rock_strength import ucs_from_sonic

    correlation = spec.pop("correlation", "horsrud")
    if "sonic" not in columns:
        raise CaseError(f"window.log: the log has no sonic (DT) curve; {CHOICES}")
    constants = dict(spec)
    ucs_from_sonic(np.array([100.0]), correlation, **constants)  # checks the constants now

    def rows(frame: pd.DataFrame) -> np.ndarray:
        return np.asarray(ucs_from_sonic(frame["sonic"].to_numpy(), correlation, **constants))

    return RockStrength("sonic", rows, f"{correlation} from the sonic log", correlation)


def _inverted(warren, bit_diameter: float, wear: float, f_hyd: float) -> RockStrength:
    from .rop_models import warren_rock_strength

    if warren is None:
        raise CaseError(
            "window.ucs: rock strength inverted from the drilling data needs Warren's a, b, c "
            "given (window.rop_constants {a, b, c}); calibrating them needs an independent "
            "strength (sonic, a UCS curve or a constant)"
        )
    a, b, c = warren

    def rows(frame: pd.DataFrame) -> np.ndarray:
        values = {q: frame[q].to_numpy(dtype=float).copy() for q in ("rop", "wob", "rpm_surface")}
        with np.errstate(invalid="ignore"):
            for v in values.values():
                v[~(v > 0)] = np.nan  # not drilling: no strength from that row
        s = warren_rock_strength(
            values["rop"], values["wob"], values["rpm_surface"], bit_diameter, a, b, c, wear, f_hyd
        )
        return np.ma.filled(np.ma.asarray(s, dtype=float), np.nan)

    detail = "inverted from the drilling data (Warren / Hareland–Nygaard, given a, b, c)"
    return RockStrength("inverted", rows, detail)


def _strength(value) -> float:
    from ..case.units import to_si

    if value is None:
        raise CaseError("window.ucs.value: give the rock strength, e.g. '50 MPa'")
    try:
        strength = to_si(value, "pressure")
    except ValueError as exc:
        raise CaseError(f"window.ucs.value: {exc}") from None
    if not strength > 0:
        raise CaseError(f"window.ucs.value: {value!r} — expected a strength > 0")
    return strength


def _no_more(spec: dict, source: str) -> None:
    if spec:
        raise CaseError(f"window.ucs: {', '.join(map(str, spec))} — not used by source {source}")


def parse_rock_option(text: str) -> dict:
    """``--rock-strength``: ``sonic``, ``sonic:lal``, ``curve``, ``inverted`` or a strength
    with its unit (``50 MPa``) → a ``window.ucs`` mapping."""
    word = text.strip()
    if word.lower() in ("curve", "inverted"):
        return {"source": word.lower()}
    if word.lower().startswith("sonic"):
        _, _, correlation = word.partition(":")
        return {"source": "sonic", "correlation": correlation.strip() or "horsrud"}
    return {"source": "constant", "value": word}
