"""The well in the case file: survey stations, hole intervals, caliper, casing, the wall contact."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    BeforeValidator,
    Field,
    model_validator,
)

from .bounds import (
    MAX_AZIMUTH_DEG,
    HoleDiameter,
    InnerDiameter,
    Offset,
    SpringStiffness,
    check_stations,
)
from .file_reference import FileName
from .schema_base import (
    NonNegativeLength,
    PositiveLength,
    Strict,
)
from .units import (
    Number,
    Velocity,
)

FrictionFactor = Annotated[Number, Field(ge=0, le=2)]


class Casing(Strict):
    """A casing string from the surface to its shoe (MD, m): inner diameter, optionally its
    outer and drift diameters (m; the drift defaults to API 5CT's, ``api_drift``)."""

    shoe_depth: PositiveLength
    id: HoleDiameter
    od: InnerDiameter | None = None
    drift: HoleDiameter | None = None
    friction: FrictionFactor | None = None  # None: wellbore.contact.friction.cased

    @model_validator(mode="after")
    def _diameters(self) -> Casing:
        if self.od is not None and self.od <= self.id:
            raise ValueError(f"od: {self.od:.5g} m is not larger than the id {self.id:.5g} m")
        if self.drift is not None and self.drift > self.id:
            raise ValueError(f"drift: {self.drift:.5g} m is larger than the id {self.id:.5g} m")
        return self

    @property
    def drift_diameter(self) -> float:
        """The drift (m): the given one, else API 5CT's for the size (``api_drift``)."""
        return self.drift if self.drift is not None else api_drift(self.id, self.od)


def api_drift(inner: float, outer: float | None = None) -> float:
    """API 5CT drift diameter (m) of a casing: the ID less 1/8 in below 9 5/8 in OD, 5/32 in
    from 9 5/8 to 13 3/8 in, 3/16 in above. Without the OD the size is judged by the ID (up to
    8.2 in: 8 5/8 in casing and smaller; up to 13.0 in: to 13 3/8 in)."""
    inch = 0.0254
    if outer is not None:
        size, small, medium = outer, 9.625 - 1e-6, 13.375
    else:
        size, small, medium = inner, 8.2, 13.0
    if size < small * inch:
        return inner - inch / 8
    if size <= medium * inch + 1e-9:
        return inner - 5 * inch / 32
    return inner - 3 * inch / 16


class HoleInterval(Strict):
    """Open-hole diameter from the interval above down to ``md_bottom`` (MD, m)."""

    md_bottom: PositiveLength
    diameter: HoleDiameter


class Caliper(Strict):
    """Open-hole diameter from a caliper curve of a log (LAS or CSV). ``beyond``: what the open
    hole is where the log has no reading (above its first or below its last): ``refuse`` (the
    default: an open-hole interval of the string without a reading is an error naming it) or
    ``nominal`` (``wellbore.diameter``, else the bit's)."""

    log: FileName
    curve: str
    beyond: Literal["refuse", "nominal"] = "refuse"


class ContactFriction(Strict):
    cased: FrictionFactor = 0.25
    open: FrictionFactor = 0.30


class Contact(Strict):
    """The borehole wall, one block for torque and drag, contact statics and time runs."""

    friction: ContactFriction = ContactFriction()
    stiffness: SpringStiffness | Literal["rigid"] = 1.0e8
    damping_ratio: Annotated[Number, Field(ge=0, lt=1)] = 0.1
    friction_regularisation: Annotated[Velocity, Field(gt=0, le=10)] = 0.01
    support: Literal["contact", "pinned"] = "contact"  # pinned: stabilizers pinned, no wall
    # normal law of the time run: linear k δ (stiffness in N/m) or Hertz-type k δ^1.5 (N/m^1.5);
    # statics and modes use the linear law with the same number
    law: Literal["linear", "hertz"] = "linear"
    # modes about the contact state: a node holds its linearised contact (normal stiffness k)
    # only where its static wall force is at least k × this vibration amplitude (m); below, the
    # wall adds its preload over the amplitude (F / a); 0: the tangent everywhere
    reference_amplitude: Offset = 1.0e-3  # at most 1 m, half the largest diameter


def _survey_angle(value: Any) -> float:
    """An angle in degrees: a plain number is degrees, a string may carry a unit."""
    if isinstance(value, bool):
        raise ValueError(f"{value!r} is not an angle; expected degrees (e.g. 30 or '0.5 rad')")
    if isinstance(value, int | float):
        number = float(value)
    else:
        from .units import to_si

        if isinstance(value, str):
            text = value.strip()
            try:
                number = float(text)
            except ValueError:
                number = to_si(text, "angle") * 180.0 / 3.141592653589793
        else:
            raise ValueError(f"{value!r} is not an angle; expected degrees (e.g. 30 or '0.5 rad')")
    if number != number or number in (float("inf"), float("-inf")):
        raise ValueError(f"{value!r} is not finite; expected an angle in degrees")
    return number


SurveyAngle = Annotated[float, BeforeValidator(_survey_angle)]


class SurveyStation(Strict):
    """One survey station: measured depth (m), inclination and azimuth (degrees)."""

    md: NonNegativeLength
    inclination: SurveyAngle
    azimuth: SurveyAngle

    @model_validator(mode="before")
    @classmethod
    def _from_triple(cls, value: Any) -> Any:
        if isinstance(value, list | tuple):
            if len(value) != 3:
                raise ValueError(
                    f"{list(value)!r}: a station is [md, inclination, azimuth] (3 values)"
                )
            return {"md": value[0], "inclination": value[1], "azimuth": value[2]}
        return value

    @model_validator(mode="after")
    def _range(self) -> SurveyStation:
        if not 0.0 <= self.inclination <= 180.0:
            raise ValueError(
                f"inclination: {self.inclination:.6g}° is outside 0–180° (md {self.md:.6g} m)"
            )
        if not abs(self.azimuth) <= MAX_AZIMUTH_DEG:
            raise ValueError(
                f"azimuth: {self.azimuth:.6g}° is outside ±{MAX_AZIMUTH_DEG:g}° (md "
                f"{self.md:.6g} m); expected degrees from north, e.g. 0–360"
            )
        return self


class Wellbore(Strict):
    diameter: HoleDiameter | None = None
    casing: list[Casing] = []
    hole: list[HoleInterval] = []
    caliper: Caliper | None = None
    survey: list[SurveyStation] | None = None
    survey_file: FileName | None = None
    contact: Contact = Contact()

    @model_validator(mode="after")
    def _check(self) -> Wellbore:
        if self.survey is not None and self.survey_file is not None:
            raise ValueError("give either survey or survey_file, not both")
        if self.survey is not None:
            if len(self.survey) == 0:
                raise ValueError("survey: expected at least one station [md, inc, azi]")
            for i in range(1, len(self.survey)):
                if self.survey[i].md <= self.survey[i - 1].md:
                    raise ValueError(
                        f"survey[{i}].md: {self.survey[i].md:g} m does not increase (station "
                        f"{i - 1} is at {self.survey[i - 1].md:g} m)"
                    )
            rows = self.survey
            check_stations(
                [r.md for r in rows],
                [r.inclination for r in rows],
                [r.azimuth for r in rows],
                "survey",
            )
        for i in range(1, len(self.hole)):
            if self.hole[i].md_bottom <= self.hole[i - 1].md_bottom:
                raise ValueError(
                    f"hole[{i}].md_bottom: {self.hole[i].md_bottom:g} m does not increase"
                )
        if self.hole and self.caliper is not None:
            raise ValueError("give either hole intervals or a caliper log, not both")
        return self
