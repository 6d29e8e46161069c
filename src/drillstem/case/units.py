"""Quantities with units in case files, parsed with pint and converted to SI once."""

from __future__ import annotations

import math
import re
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache
from typing import TYPE_CHECKING, Annotated, Any

from pydantic import BeforeValidator

from .errors import shown

if TYPE_CHECKING:  # pint is imported with the first unit string (plain numbers do without)
    import pint

GRAVITY = 9.80665  # standard gravity, m/s²


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The package's unit registry (pint's defaults; ``rpm`` is revolutions per minute).

    Adds the drillers' tonne of force (``"7 tonne_force"``, ``"7 tf"``: 1000 kgf). pint's
    definition cache (in the user's cache folder) makes the second start fast.
    """
    with _dask_hidden():
        import pint

    try:
        ureg = pint.UnitRegistry(cache_folder=":auto:")
    except Exception:  # no writable cache folder: parse the definitions each time
        ureg = pint.UnitRegistry()
    ureg.define("tonne_force = 1000 * kilogram_force = tf")
    return ureg


@contextmanager
def _dask_hidden() -> Iterator[None]:
    """Import pint without dask: pint looks for dask when it is imported (``pint.compat``:
    ``find_spec("dask")``, then ``from dask.base import ...``, some 0.2 s) to support dask arrays
    of quantities, which drillstem never makes. For the import, ``sys.modules["dask"]`` holds
    None, the import system's documented mark of a module that cannot be imported (``find_spec``
    then answers None), so pint takes dask as absent; the mark is removed at once, and dask
    imports normally afterwards for the sweeps that use it. A dask already imported is left as
    it is (pint then finds it, at no cost)."""
    if "dask" in sys.modules:
        yield
        return
    sys.modules["dask"] = None  # type: ignore[assignment]
    try:
        yield
    finally:
        if sys.modules.get("dask", 0) is None:
            del sys.modules["dask"]


#: dimension name -> (pint dimensionality, SI unit used inside the code, words for errors)
DIMENSIONS: dict[str, tuple[str, str, str]] = {
    "length": ("[length]", "m", "a length (e.g. 9.5 or '30 ft')"),
    "area": ("[length] ** 2", "m**2", "an area (e.g. '0.5 in**2' or m^2)"),
    "force": ("[force]", "N", "a force (e.g. 100e3 or '30 klbf')"),
    "force_per_length": ("[force] / [length]", "N/m", "a weight per length (e.g. '19.5 lbf/ft')"),
    "pressure": ("[pressure]", "Pa", "a pressure or modulus (e.g. 2.1e11 or '30 ksi')"),
    "density": ("[mass] / [length] ** 3", "kg/m**3", "a density (e.g. 1298 or '10.8 lb/gal')"),
    "mass": ("[mass]", "kg", "a mass (e.g. 1500 or '3300 lb')"),
    "inertia": ("[mass] * [length] ** 2", "kg*m**2", "a mass moment of inertia (e.g. 12 kg*m**2)"),
    "flow_rate": ("[length] ** 3 / [time]", "m**3/s", "a flow rate (e.g. 0.04 or '600 gal/min')"),
    "velocity": ("[length] / [time]", "m/s", "a velocity (e.g. 1.5 or '5 ft/s')"),
    "time": ("[time]", "s", "a time (e.g. 20 or '2 min')"),
    "frequency": ("1 / [time]", "Hz", "a frequency in Hz"),
    "stiffness": ("[force] / [length]", "N/m", "an axial stiffness (e.g. 4.2e6 N/m)"),
    "axial_damping": ("[force] * [time] / [length]", "N*s/m", "an axial damping (N·s/m)"),
    "torsional_stiffness": ("[force] * [length]", "N*m", "a torsional stiffness (N·m/rad)"),
    "torsional_damping": (
        "[force] * [length] * [time]",
        "N*m*s",
        "a torsional damping (N·m·s/rad)",
    ),
    "torque": ("[force] * [length]", "N*m", "a torque (e.g. 5000 or '3.7 kft*lbf')"),
    "viscosity": ("[pressure] * [time]", "Pa*s", "a viscosity (e.g. 0.034 or '34 cP')"),
    "angle": ("", "rad", "an angle (rad, or e.g. '30 deg')"),
    "dimensionless": ("", "", "a plain number"),
}


#: a quantity string is short: a number and a unit
MAX_QUANTITY_CHARS = 100
_NUMBER = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?"
_POWER = r"(?:\*\*|\^)\s*[+-]?\d{1,2}(?:\.\d{1,3})?"
_NAME = r"[^\W\d]\w*"
#: a unit: names (each with at most one small literal power), products, quotients, brackets;
#: no other number than a leading ``1/`` — so pint never evaluates an arithmetic expression
_UNIT = re.compile(
    rf"(?:1\s*/\s*)?(?:(?:{_NAME}|\))(?:\s*{_POWER})?|[\s*/(·])*",
)
_QUANTITY = re.compile(rf"\s*({_NUMBER})\s*(.*?)\s*")


def parse_quantity(value: str, expected: str) -> pint.Quantity:
    """``"30 ft"`` → a pint quantity: a decimal number, then a unit (names, ``*``, ``/``,
    brackets, small literal powers such as ``in**2`` or ``m^3``). Nothing is evaluated beyond
    that, so ``"9**9**9 N"`` or ``"10**400 N"`` is refused at once."""
    if len(value) > MAX_QUANTITY_CHARS:
        raise ValueError(
            f"{shown(value)} is longer than {MAX_QUANTITY_CHARS} characters; expected {expected}"
        )
    match = _QUANTITY.fullmatch(value)
    if match is None or not _UNIT.fullmatch(match.group(2)):
        raise ValueError(f"{shown(value)} is not a number followed by a unit; expected {expected}")
    number, unit = match.groups()
    magnitude = _finite(float(number), value, expected)
    ureg = registry()
    try:
        units = ureg.parse_units(unit.replace("·", "*")) if unit else ureg.dimensionless
    except Exception as exc:  # pint raises several types for unknown units
        raise ValueError(
            f"{shown(value)} could not be read as a quantity ({shown(str(exc), 100)}); "
            f"expected {expected}"
        ) from None
    return ureg.Quantity(magnitude, units)


def to_si(value: Any, dimension: str) -> float:
    """Convert a plain number (already SI) or a string with a unit to a finite float in SI.

    Raises ``ValueError`` with a message that names the value and what was expected.
    """
    dimensionality, si_unit, expected = DIMENSIONS[dimension]
    if isinstance(value, str):
        text = value.strip()
        try:
            return _finite(float(text), value, expected)
        except ValueError as exc:
            if "not finite" in str(exc):
                raise
        quantity = parse_quantity(text, expected)
        if dimension == "frequency" and _is_rotational(quantity):
            return _magnitude(quantity, "revolution / second", value, expected)
        ureg = registry()
        target = ureg.Quantity(1, si_unit) if si_unit else ureg.Quantity(1)
        if quantity.dimensionality != target.dimensionality:
            raise ValueError(
                f"{shown(value)} has units of {quantity.dimensionality}; expected {expected}"
            )
        return _magnitude(quantity, target.units, value, expected)
    return plain_number(value, expected)


def plain_number(value: Any, expected: str) -> float:
    """A number given without a unit (not a boolean), as a finite float."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{shown(value)} is not a number; expected {expected}")
    try:
        number = float(value)
    except OverflowError:
        raise ValueError(f"{shown(value)} is too large; expected {expected}") from None
    return _finite(number, value, expected)


def _magnitude(quantity: pint.Quantity, units: Any, value: Any, expected: str) -> float:
    try:
        number = float(quantity.to(units).magnitude)
    except (OverflowError, ZeroDivisionError):
        number = float("inf")
    return _finite(number, value, expected)


def _finite(number: float, value: Any, expected: str) -> float:
    if not math.isfinite(number):
        raise ValueError(f"{shown(value)} is not finite; expected {expected}")
    return number


def _is_rotational(quantity: pint.Quantity) -> bool:
    """True when the unit names an angle (rad, deg, revolution, rpm); pint counts those as 1."""
    names = str(quantity.units)
    return any(word in names for word in ("radian", "degree", "revolution", "turn", "rpm"))


_RPM_EXPECTED = "rpm (e.g. 120 or '10 rad/s')"


def rpm_value(value: Any) -> float:
    """A rotary speed in rpm: a plain number is rpm; a string may carry any angular speed unit."""
    if not isinstance(value, str):
        return plain_number(value, f"a rotary speed in {_RPM_EXPECTED}")
    text = value.strip()
    expected = f"a rotary speed in {_RPM_EXPECTED}"
    try:
        return _finite(float(text), value, expected)
    except ValueError as exc:
        if "not finite" in str(exc):
            raise
    quantity = parse_quantity(text, expected)
    try:
        if _is_rotational(quantity):
            return _magnitude(quantity, "rpm", value, expected)
        # a plain frequency (Hz, 1/min) counts revolutions
        return _magnitude(quantity, "1 / minute", value, expected)
    except Exception:  # pint.DimensionalityError: not a speed
        raise ValueError(
            f"{shown(value)} is not a rotary speed; expected {_RPM_EXPECTED}"
        ) from None


def _si(dimension: str) -> BeforeValidator:
    return BeforeValidator(lambda v: to_si(v, dimension))


Length = Annotated[float, _si("length")]
Area = Annotated[float, _si("area")]
Force = Annotated[float, _si("force")]
ForcePerLength = Annotated[float, _si("force_per_length")]
Pressure = Annotated[float, _si("pressure")]
Density = Annotated[float, _si("density")]
Mass = Annotated[float, _si("mass")]
Inertia = Annotated[float, _si("inertia")]
FlowRate = Annotated[float, _si("flow_rate")]
Velocity = Annotated[float, _si("velocity")]
Time = Annotated[float, _si("time")]
Frequency = Annotated[float, _si("frequency")]
Stiffness = Annotated[float, _si("stiffness")]
AxialDamping = Annotated[float, _si("axial_damping")]
TorsionalStiffness = Annotated[float, _si("torsional_stiffness")]
TorsionalDamping = Annotated[float, _si("torsional_damping")]
Torque = Annotated[float, _si("torque")]
Viscosity = Annotated[float, _si("viscosity")]
Angle = Annotated[float, _si("angle")]
Number = Annotated[float, _si("dimensionless")]
RotarySpeed = Annotated[float, BeforeValidator(rpm_value)]
