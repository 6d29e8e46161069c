"""Display units of the report and the page: ``si`` or ``field`` (oilfield). Results stay SI;
only what is shown is converted."""

from __future__ import annotations

from dataclasses import dataclass

INCH = 0.0254
FOOT = 0.3048
LBF = 4.4482216152605
PSI = 6894.757293168
PPG = 119.8264273  # kg/m³ per lb/gal
GPM = 3.785411784e-3 / 60  # m³/s per US gal/min
LB_PER_FT = 0.45359237 / FOOT  # kg/m per lb/ft


@dataclass(frozen=True)
class Units:
    """Scale factors (SI value / factor = shown value) and labels of one unit system."""

    system: str
    length: tuple[float, str]
    diameter: tuple[float, str]
    force: tuple[float, str]
    pressure: tuple[float, str]
    density: tuple[float, str]
    flow: tuple[float, str]
    rop: tuple[float, str]
    linear_mass: tuple[float, str]

    def show(self, quantity: str, value: float | None, digits: int = 2) -> str:
        """``value`` (SI) as text in this system's unit, e.g. ``"1234.5 m"``; ``—`` for None."""
        if value is None:
            return "—"
        factor, unit = getattr(self, quantity)
        return f"{value / factor:.{digits}f} {unit}"

    def number(self, quantity: str, value: float) -> float:
        return value / getattr(self, quantity)[0]

    def label(self, quantity: str) -> str:
        return getattr(self, quantity)[1]


SI = Units(
    "si",
    length=(1.0, "m"),
    diameter=(1e-3, "mm"),
    force=(1e3, "kN"),
    pressure=(1e5, "bar"),
    density=(1.0, "kg/m³"),
    flow=(1e-3 / 60, "L/min"),
    rop=(1 / 3600, "m/h"),
    linear_mass=(1.0, "kg/m"),
)

FIELD = Units(
    "field",
    length=(FOOT, "ft"),
    diameter=(INCH, "in"),
    force=(1e3 * LBF, "klbf"),
    pressure=(PSI, "psi"),
    density=(PPG, "lb/gal"),
    flow=(GPM, "gal/min"),
    rop=(FOOT / 3600, "ft/h"),
    linear_mass=(LB_PER_FT, "lb/ft"),
)

SYSTEMS = {"si": SI, "field": FIELD}


def units(system: str) -> Units:
    """The unit system by name (``si`` or ``field``)."""
    try:
        return SYSTEMS[system]
    except KeyError:
        raise ValueError(f"--units: {system!r} — expected field or si") from None
