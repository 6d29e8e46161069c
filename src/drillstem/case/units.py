"""Quantities with units in case files, parsed with pint and converted to SI once."""

from __future__ import annotations

from functools import lru_cache
from typing import Annotated, Any

import pint
from pydantic import BeforeValidator

GRAVITY = 9.80665  # standard gravity, m/s²


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The package's unit registry (pint's defaults; ``rpm`` is revolutions per minute).

    Adds the drillers' tonne of force (``"7 tonne_force"``, ``"7 tf"``: 1000 kgf).
    """
    ureg = pint.UnitRegistry()
    ureg.define("tonne_force = 1000 * kilogram_force = tf")
    return ureg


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


def to_si(value: Any, dimension: str) -> float:
    """Convert a plain number (already SI) or a string with a unit to a float in SI.

    Raises ``ValueError`` with a message that names the value and what was expected.
    """
    dimensionality, si_unit, expected = DIMENSIONS[dimension]
    if isinstance(value, bool):
        raise ValueError(f"{value!r} is not a number; expected {expected}")
    if isinstance(value, int | float):
        return _finite(float(value), value, expected)
    if not isinstance(value, str):
        raise ValueError(f"{value!r} is not a number; expected {expected}")
    text = value.strip()
    try:
        return _finite(float(text), value, expected)
    except ValueError as exc:
        if "not finite" in str(exc):
            raise
    ureg = registry()
    try:
        quantity = ureg.Quantity(text)
    except Exception as exc:  # pint raises several types for unparsable text
        raise ValueError(
            f"{value!r} could not be read as a quantity ({exc}); expected {expected}"
        ) from None
    if dimension == "frequency" and _is_rotational(quantity):
        return _finite(float(quantity.to("revolution / second").magnitude), value, expected)
    target = ureg.Quantity(1, si_unit) if si_unit else ureg.Quantity(1)
    if quantity.dimensionality != target.dimensionality:
        raise ValueError(f"{value!r} has units of {quantity.dimensionality}; expected {expected}")
    return _finite(float(quantity.to(target.units).magnitude), value, expected)


def _finite(number: float, value: Any, expected: str) -> float:
    if number != number or number in (float("inf"), float("-inf")):
        raise ValueError(f"{value!r} is not finite; expected {expected}")
    return number


def _is_rotational(quantity: pint.Quantity) -> bool:
    """True when the unit names an angle (rad, deg, revolution, rpm); pint counts those as 1."""
    names = str(quantity.units)
    return any(word in names for word in ("radian", "degree", "revolution", "turn", "rpm"))


def rpm_value(value: Any) -> float:
    """A rotary speed in rpm: a plain number is rpm; a string may carry any angular speed unit."""
    if isinstance(value, bool):
        raise ValueError(f"{value!r} is not a rotary speed; expected rpm (e.g. 120 or '10 rad/s')")
    if isinstance(value, int | float):
        return float(value)
    if isinstance(value, str):
        text = value.strip()
        try:
            return float(text)
        except ValueError:
            pass
        ureg = registry()
        try:
            quantity = ureg.Quantity(text)
            if _is_rotational(quantity):
                return float(quantity.to("rpm").magnitude)
            # a plain frequency (Hz, 1/min) counts revolutions
            return float(quantity.to("1 / minute").magnitude)
        except Exception:
            pass
    raise ValueError(f"{value!r} is not a rotary speed; expected rpm (e.g. 120 or '10 rad/s')")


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
