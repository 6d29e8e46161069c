"""The case-file schema (CASEFILE.md) as pydantic models; every number is SI after validation."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    PrivateAttr,
    field_validator,
    model_validator,
)

from .errors import shown
from .units import (
    GRAVITY,
    Angle,
    Area,
    AxialDamping,
    Density,
    FlowRate,
    Force,
    ForcePerLength,
    Frequency,
    Inertia,
    Length,
    Mass,
    Number,
    Pressure,
    RotarySpeed,
    Stiffness,
    Time,
    Torque,
    TorsionalDamping,
    TorsionalStiffness,
    Velocity,
    Viscosity,
)

#: the only fields that take true/false
_BOOLEAN_FIELDS = frozenset({"rotary_inertia", "gravity", "greenhill"})


def _holds_boolean(value: Any) -> bool:
    """True for a boolean, or a list/tuple of values (one level deep) holding one."""
    if isinstance(value, bool):
        return True
    if isinstance(value, list | tuple):
        return any(
            isinstance(v, bool)
            or (isinstance(v, list | tuple) and any(isinstance(w, bool) for w in v))
            for v in value
        )
    return False


ComponentKind = Literal[
    "drill_pipe",
    "heavy_weight_drill_pipe",
    "drill_collar",
    "sub",
    "mwd",
    "mud_motor",
    "torsional_vibration_sub",
    "imbalance_vibration_sub",
    "shock_sub",
    "bit",
]
Fixity = Literal["fixed", "free"]
#: upper bounds that keep every later product finite and every mesh finite (docs/casefile.md)
MAX_LENGTH_M = 1.0e5  # 100 km: longer than any well
MAX_MODULUS_PA = 1.0e13  # fifty times steel's
MAX_DENSITY_KG_M3 = 1.0e5  # four times osmium's
MAX_RPM = 1.0e5
MAX_FORCE_N = 1.0e10
MAX_ELEMENTS = 200_000
MAX_GRID_POINTS = 100_000
MAX_SAMPLES = 10_000_000
PositiveLength = Annotated[Length, Field(gt=0, le=MAX_LENGTH_M)]
NonNegativeLength = Annotated[Length, Field(ge=0, le=MAX_LENGTH_M)]
Modulus = Annotated[Pressure, Field(gt=0, le=MAX_MODULUS_PA)]
SolidDensity = Annotated[Density, Field(gt=0, le=MAX_DENSITY_KG_M3)]
Speed = Annotated[RotarySpeed, Field(ge=0, le=MAX_RPM)]
Order = Annotated[float, Field(gt=0, le=1000)]

#: default element length per component kind, m (documented in docs/casefile.md)
DEFAULT_ELEMENT_LENGTH = {"drill_pipe": 10.0, "heavy_weight_drill_pipe": 5.0}
DEFAULT_ELEMENT_LENGTH_OTHER = 2.0


class Strict(BaseModel):
    """Base: unknown keys are an error; assignment is validated; every float is finite and no
    number is given as a boolean (pydantic would read ``true`` as 1)."""

    model_config = ConfigDict(
        extra="forbid", validate_assignment=True, frozen=False, allow_inf_nan=False
    )

    @model_validator(mode="before")
    @classmethod
    def _no_booleans_for_numbers(cls, data: Any) -> Any:
        if isinstance(data, dict):
            for key, value in data.items():
                if key in cls.model_fields and key not in _BOOLEAN_FIELDS and _holds_boolean(value):
                    raise ValueError(
                        f"{key}: {shown(value)} holds a boolean; expected a number or a name, "
                        "not true/false"
                    )
        return data


class ExcitationOrders(Strict):
    lateral: list[Order] = [1.0]
    axial: list[Order] | None = None  # None: [1], and 3 with roller-cone
    torsional: list[Order] = [1.0]


class BhaModel(Strict):
    pipe_length: NonNegativeLength = 28.0


class Analysis(Strict):
    theory: Literal["euler-bernoulli", "timoshenko"] = "euler-bernoulli"
    rotary_inertia: bool = True
    gravity: bool = True
    modes_per_type: Annotated[int, Field(ge=1, le=200)] = 10
    excitation_orders: ExcitationOrders = ExcitationOrders()
    bha_model: BhaModel = BhaModel()
    greenhill: bool = True  # the torque's lateral stiffness where a drilling torque is known

    @model_validator(mode="after")
    def _rotary_inertia_only_for_eb(self) -> Analysis:
        if self.theory == "timoshenko" and not self.rotary_inertia:
            raise ValueError(
                "rotary_inertia: false is for euler-bernoulli only (a Timoshenko beam keeps ρI)"
            )
        return self


ShearCoefficient = Annotated[float, Field(gt=0, le=1.0)] | Literal["cowper"]


class Material(Strict):
    youngs_modulus: Modulus = 2.0e11
    density: SolidDensity = 7833.0
    poisson_ratio: Annotated[Number, Field(gt=-1.0, lt=0.5)] = 0.29
    shear_coefficient: ShearCoefficient = 6.0 / 7.0


#: default spacing of tool joints (one joint of range-2 pipe), m
DEFAULT_TOOL_JOINT_SPACING = 9.14


class ToolJoint(Strict):
    """Tool joints of a pipe: outer diameter, length of each and joint spacing (m)."""

    od: PositiveLength
    length: PositiveLength
    spacing: PositiveLength = DEFAULT_TOOL_JOINT_SPACING

    @model_validator(mode="after")
    def _shorter(self) -> ToolJoint:
        if self.length >= self.spacing:
            raise ValueError(
                f"length: {self.length:g} m is not shorter than the spacing {self.spacing:g} m"
            )
        return self


class Component(Strict):
    """One string component, top to bit; tool fields only on their own kinds."""

    kind: ComponentKind
    length: PositiveLength
    od: PositiveLength
    id: NonNegativeLength = 0.0
    element_length: PositiveLength | None = None
    name: str | None = None
    youngs_modulus: Modulus | None = None
    density: SolidDensity | None = None
    poisson_ratio: Annotated[Number, Field(gt=-1.0, lt=0.5)] | None = None
    shear_coefficient: ShearCoefficient | None = None
    linear_weight: Annotated[ForcePerLength, Field(gt=0, le=1e7)] | None = None
    eccentricity: NonNegativeLength = 0.0
    eccentricity_phase: Angle = 0.0
    # tools (MODEL.md §9)
    torsional_stiffness: Annotated[TorsionalStiffness, Field(gt=0)] | None = None
    torsional_damping: Annotated[TorsionalDamping, Field(ge=0)] = 0.0
    axial_stiffness: Annotated[Stiffness, Field(gt=0)] | None = None
    axial_damping: Annotated[AxialDamping, Field(ge=0)] = 0.0
    unbalance_mass: Annotated[Mass, Field(ge=0, le=1e6)] | None = None
    offset_y: Annotated[Length, Field(ge=-10, le=10)] = 0.0
    offset_z: Annotated[Length, Field(ge=-10, le=10)] = 0.0
    tool_joint: ToolJoint | None = None

    @model_validator(mode="after")
    def _check(self) -> Component:
        if self.id >= self.od:
            raise ValueError(f"id: {self.id:g} m is not smaller than od {self.od:g} m")
        if self.tool_joint is not None:
            if self.kind not in ("drill_pipe", "heavy_weight_drill_pipe"):
                raise ValueError(
                    f"tool_joint belongs to drill_pipe or heavy_weight_drill_pipe, not {self.kind}"
                )
            if self.tool_joint.od <= self.od:
                raise ValueError(
                    f"tool_joint.od: {self.tool_joint.od:g} m is not larger than the pipe od "
                    f"{self.od:g} m"
                )
        if self.linear_weight is not None and self.density is not None:
            raise ValueError("give either density or linear_weight, not both")
        tool_fields = {
            "torsional_vibration_sub": ("torsional_stiffness",),
            "shock_sub": ("axial_stiffness",),
            "imbalance_vibration_sub": ("unbalance_mass",),
        }
        for kind, names in tool_fields.items():
            for name in names:
                given = getattr(self, name) is not None
                if given and self.kind != kind:
                    raise ValueError(
                        f"{name}: {getattr(self, name):g} belongs to a {kind}, not to a {self.kind}"
                    )
                if self.kind == kind and not given:
                    raise ValueError(f"a {kind} needs {name}")
        if self.kind != "torsional_vibration_sub" and self.torsional_damping:
            raise ValueError("torsional_damping belongs to a torsional_vibration_sub")
        if self.kind != "shock_sub" and self.axial_damping:
            raise ValueError("axial_damping belongs to a shock_sub")
        if self.kind != "imbalance_vibration_sub" and (self.offset_y or self.offset_z):
            raise ValueError("offset_y and offset_z belong to an imbalance_vibration_sub")
        return self

    @property
    def steel_area(self) -> float:
        """Cross-section of the body, m²."""
        return 0.7853981633974483 * (self.od**2 - self.id**2)

    def steel_density(self, material: Material) -> float:
        """Density of the body, kg/m³ (from ``linear_weight`` where it is given)."""
        if self.linear_weight is not None:
            return self.linear_weight / (GRAVITY * self.steel_area)
        return self.density or material.density

    def bending_stiffness(self, material: Material) -> float:
        """E I of the body, N·m²."""
        young = self.youngs_modulus or material.youngs_modulus
        return young * 0.04908738521234052 * (self.od**4 - self.id**4)

    def buoyed_weight_per_length(self, material: Material, fluid_density: float) -> float:
        """Weight per length in the fluid (pressure-area method), tool joints included, N/m.

        A given ``linear_weight`` counts as the adjusted weight (tool joints included).
        """
        joints = 0.0 if self.linear_weight is not None else self.tool_joint_area
        rho = self.steel_density(material)
        return GRAVITY * (rho - fluid_density) * (self.steel_area + joints)

    @property
    def contact_od(self) -> float:
        """Outer diameter that touches the wall: the tool joints' where given, else the OD, m."""
        return self.tool_joint.od if self.tool_joint is not None else self.od

    @property
    def tool_joint_area(self) -> float:
        """Tool-joint steel beyond the pipe body, smeared over the joint spacing, m²."""
        if self.tool_joint is None:
            return 0.0
        joint = self.tool_joint
        return 0.7853981633974483 * (joint.od**2 - self.od**2) * joint.length / joint.spacing

    @property
    def mesh_length(self) -> float:
        """Element length used to mesh this component, m."""
        if self.element_length is not None:
            return self.element_length
        return DEFAULT_ELEMENT_LENGTH.get(self.kind, DEFAULT_ELEMENT_LENGTH_OTHER)


class Stabilizer(Strict):
    depth: NonNegativeLength | None = None
    distance_from_bit: NonNegativeLength | None = None
    name: str | None = None
    gauge: PositiveLength | None = None  # blade diameter; None: full gauge (the hole's)
    stiffness: Annotated[Stiffness, Field(gt=0)] | None = None  # elastic blades; None: rigid

    @model_validator(mode="after")
    def _one_position(self) -> Stabilizer:
        if (self.depth is None) == (self.distance_from_bit is None):
            raise ValueError(
                f"give exactly one of depth or distance_from_bit (got depth={self.depth}, "
                f"distance_from_bit={self.distance_from_bit})"
            )
        return self


class LumpedMass(Strict):
    """A lumped mass at a depth (bit, MWD, motor): mass and inertias added at its node."""

    depth: NonNegativeLength | None = None
    distance_from_bit: NonNegativeLength | None = None
    mass: Annotated[Mass, Field(ge=0)] = 0.0
    polar_inertia: Annotated[Inertia, Field(ge=0)] = 0.0  # about the string axis, kg·m²
    transverse_inertia: Annotated[Inertia, Field(ge=0)] = 0.0  # about a diameter, kg·m²
    name: str | None = None

    @model_validator(mode="after")
    def _one_position(self) -> LumpedMass:
        if (self.depth is None) == (self.distance_from_bit is None):
            raise ValueError(
                f"give exactly one of depth or distance_from_bit (got depth={self.depth}, "
                f"distance_from_bit={self.distance_from_bit})"
            )
        return self


class Bit(Strict):
    diameter: PositiveLength | None = None
    type: Literal["pdc", "roller-cone"] = "pdc"
    blades: Annotated[int, Field(ge=1, le=100)] | None = None


FrictionFactor = Annotated[Number, Field(ge=0, le=2)]


class Casing(Strict):
    shoe_depth: PositiveLength
    id: PositiveLength
    friction: FrictionFactor | None = None  # None: wellbore.contact.friction.cased


class HoleInterval(Strict):
    """Open-hole diameter from the interval above down to ``md_bottom`` (MD, m)."""

    md_bottom: PositiveLength
    diameter: PositiveLength


class Caliper(Strict):
    """Open-hole diameter from a caliper curve of a log (LAS or CSV)."""

    log: str
    curve: str


class ContactFriction(Strict):
    cased: FrictionFactor = 0.25
    open: FrictionFactor = 0.30


class Contact(Strict):
    """The borehole wall, one block for torque and drag, contact statics and time runs."""

    friction: ContactFriction = ContactFriction()
    stiffness: Annotated[Stiffness, Field(gt=0)] | Literal["rigid"] = 1.0e8
    damping_ratio: Annotated[Number, Field(ge=0, lt=1)] = 0.1
    friction_regularisation: Annotated[Velocity, Field(gt=0)] = 0.01
    support: Literal["contact", "pinned"] = "contact"  # pinned: today's pins, no wall (issue 11)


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
                f"inclination: {self.inclination:g}° is outside 0–180° (md {self.md:g} m)"
            )
        return self


class Wellbore(Strict):
    diameter: PositiveLength | None = None
    casing: list[Casing] = []
    hole: list[HoleInterval] = []
    caliper: Caliper | None = None
    survey: list[SurveyStation] | None = None
    survey_file: str | None = None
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
        for i in range(1, len(self.hole)):
            if self.hole[i].md_bottom <= self.hole[i - 1].md_bottom:
                raise ValueError(
                    f"hole[{i}].md_bottom: {self.hole[i].md_bottom:g} m does not increase"
                )
        if self.hole and self.caliper is not None:
            raise ValueError("give either hole intervals or a caliper log, not both")
        return self


class HerschelBulkley(Strict):
    model: Literal["herschel-bulkley"]
    yield_stress: Annotated[Pressure, Field(ge=0)]
    consistency: Annotated[Number, Field(gt=0)]
    flow_index: Annotated[Number, Field(gt=0, le=2)]


class PowerLaw(Strict):
    model: Literal["power-law"]
    consistency: Annotated[Number, Field(gt=0)]
    flow_index: Annotated[Number, Field(gt=0, le=2)]


class Bingham(Strict):
    model: Literal["bingham"]
    plastic_viscosity: Annotated[Viscosity, Field(gt=0)]
    yield_point: Annotated[Pressure, Field(ge=0)]


class Newtonian(Strict):
    model: Literal["newtonian"]
    viscosity: Annotated[Viscosity, Field(gt=0)]


Rheology = Annotated[HerschelBulkley | PowerLaw | Bingham | Newtonian, Field(discriminator="model")]
FluidModel = Literal[
    "none", "added-mass", "reference", "dynamic-power-law", "dynamic-herschel-bulkley"
]


class Fluid(Strict):
    model: FluidModel | None = None  # None: added-mass when a density is given, else none
    density: Annotated[Density, Field(ge=0, le=MAX_DENSITY_KG_M3)] = 0.0
    flow_rate: Annotated[FlowRate, Field(ge=0)] | None = None
    annular_velocity: Annotated[Velocity, Field(ge=0)] | None = None
    pipe_velocity: Annotated[Velocity, Field(ge=0)] | None = None
    viscometer: dict[float, Annotated[float, Field(ge=0)]] | None = None
    rheology: Rheology | None = None
    friction_coefficient: Annotated[Number, Field(ge=0)] = 0.0125
    bit_nozzles: list[Annotated[float, Field(gt=0)]] | None = None
    total_flow_area: Annotated[Area, Field(gt=0)] | None = None
    discharge_coefficient: Annotated[Number, Field(gt=0, le=1)] = 0.95
    bit_pressure_load: Literal["effective-tension", "dissertation"] = "effective-tension"
    yield_stress_method: Literal["dissertation", "api", "least-squares"] = "dissertation"
    surface_pressure_loss: Annotated[Pressure, Field(ge=0)] = 0.0

    @field_validator("viscometer", mode="before")
    @classmethod
    def _keys_as_numbers(cls, value: Any) -> Any:
        if isinstance(value, dict):
            out = {}
            for key, reading in value.items():
                try:
                    speed = float(key)
                except (TypeError, ValueError, OverflowError):
                    speed = float("nan")
                if isinstance(key, bool) or not 0 < speed <= MAX_RPM:
                    raise ValueError(
                        f"viscometer speed {shown(key)} is not a rotor speed (rpm, above 0 and "
                        f"at most {MAX_RPM:g})"
                    )
                out[speed] = reading
            return out
        return value

    @model_validator(mode="after")
    def _check(self) -> Fluid:
        if self.annular_velocity is not None and self.flow_rate is not None:
            raise ValueError("give either flow_rate or annular_velocity, not both")
        if self.pipe_velocity is not None and self.annular_velocity is None:
            raise ValueError("pipe_velocity goes with annular_velocity only")
        if self.annular_velocity is not None and self.resolved_model != "reference":
            raise ValueError(
                f"annular_velocity is for the reference model only, not {self.resolved_model}"
            )
        if self.bit_nozzles is not None and self.total_flow_area is not None:
            raise ValueError("give either bit_nozzles or total_flow_area, not both")
        if self.resolved_model != "none" and self.density <= 0:
            raise ValueError(f"fluid model {self.resolved_model} needs a density > 0")
        return self

    @property
    def resolved_model(self) -> str:
        """The fluid model in force (the default depends on whether a density is given)."""
        if self.model is not None:
            return self.model
        return "added-mass" if self.density > 0 else "none"

    @property
    def effective_density(self) -> float:
        """Fluid density acting on the string, kg/m³ (0 for a dry string)."""
        return 0.0 if self.resolved_model == "none" else self.density


class Operation(Strict):
    wob: Annotated[Force, Field(ge=0, le=MAX_FORCE_N)] = 0.0
    rpm: Speed = 0.0
    bit_torque: Annotated[Torque, Field(ge=0, le=MAX_FORCE_N)] | None = None


class AxialSpring(Strict):
    spring: Annotated[Stiffness, Field(gt=0)]
    damping: Annotated[AxialDamping, Field(ge=0)] = 0.0


class TopBoundary(Strict):
    axial: Fixity = "fixed"
    lateral: Fixity = "fixed"
    slope: Fixity = "fixed"
    torsion: Fixity = "fixed"


class BitBoundary(Strict):
    axial: Fixity | AxialSpring = "fixed"
    lateral: Fixity = "fixed"
    slope: Fixity = "free"
    torsion: Fixity = "free"


class StabilizerBoundary(Strict):
    lateral: Fixity = "fixed"
    slope: Fixity = "free"


class Boundary(Strict):
    top: TopBoundary = TopBoundary()
    bit: BitBoundary = BitBoundary()
    stabilizer: StabilizerBoundary = StabilizerBoundary()


class Rayleigh(Strict):
    # 1e4 1/s and 10 s are hundreds of times critical damping at any drill-string frequency
    alpha: Annotated[float, Field(ge=0, le=1e4)] = 0.0
    beta: Annotated[float, Field(ge=0, le=10.0)] = 0.0


class ModalDamping(Strict):
    ratio: Annotated[float, Field(ge=0, lt=1)]
    frequencies_hz: Annotated[
        list[Annotated[Frequency, Field(gt=0, le=1e6)]], Field(min_length=2, max_length=2)
    ]

    @model_validator(mode="after")
    def _distinct(self) -> ModalDamping:
        if self.frequencies_hz[0] == self.frequencies_hz[1]:
            raise ValueError("frequencies_hz must be two different frequencies")
        return self


class Damping(Strict):
    rayleigh: Rayleigh | None = None
    modal: ModalDamping | None = None

    @model_validator(mode="after")
    def _one(self) -> Damping:
        if self.rayleigh is not None and self.modal is not None:
            raise ValueError("give either rayleigh or modal damping, not both")
        return self

    def coefficients(self) -> tuple[float, float]:
        """Rayleigh (α in 1/s, β in s) of ``C = α M + β K``."""
        if self.modal is not None:
            w1, w2 = (2 * 3.141592653589793 * f for f in self.modal.frequencies_hz)
            z = self.modal.ratio
            return 2 * z * w1 * w2 / (w1 + w2), 2 * z / (w1 + w2)
        if self.rayleigh is not None:
            return self.rayleigh.alpha, self.rayleigh.beta
        return 0.0, 0.0


class BitExcitation(Strict):
    amplitude: Length
    order: Annotated[float, Field(gt=0)] = 3
    # displacement: a sin(order ψ) imposed on a fixed bit; force: WOB a sin(order ψ) on a spring
    # bit. None: chosen by boundary.bit.axial. A force on a fixed bit DOF is refused.
    type: Literal["displacement", "force"] | None = None


class BitTorqueExcitation(Strict):
    amplitude: Torque
    order: Annotated[float, Field(gt=0)] = 1


class TorqueOnBit(Strict):
    model: Literal["constant", "velocity-weakening", "series"]
    value: Torque | None = None
    static_friction: Annotated[Number, Field(ge=0)] = 0.8
    dynamic_friction: Annotated[Number, Field(ge=0)] = 0.5
    decay_rpm: Annotated[RotarySpeed, Field(gt=0)] = 10.0
    regularization_rpm: Annotated[RotarySpeed, Field(gt=0)] = 0.1
    bit_radius: PositiveLength | None = None
    file: str | None = None


class Simulation(Strict):
    duration: Annotated[Time, Field(gt=0)] = 10.0
    dt: Annotated[Time, Field(gt=0)] | Literal["auto"] = "auto"
    method: Literal["central-difference", "newmark", "runge-kutta"] = "newmark"
    # runge-kutta only: scipy's solve_ivp method and tolerances (implicit ones for stick-slip)
    rk_method: Literal["RK45", "DOP853", "Radau", "BDF", "LSODA"] = "RK45"
    rtol: Annotated[float, Field(gt=0, lt=1)] = 1e-6
    atol: Annotated[float, Field(gt=0, le=1)] = 1e-9
    output_interval: Annotated[Time, Field(gt=0)] = 0.01
    probes: list[NonNegativeLength] = []
    spin_up: Annotated[Time, Field(ge=0)] = 0.0
    summary_start: Annotated[Time, Field(ge=0)] | None = None
    bit_excitation: BitExcitation | None = None
    bit_torque_excitation: BitTorqueExcitation | None = None
    torque_on_bit: TorqueOnBit | None = None

    @model_validator(mode="after")
    def _sample_count(self) -> Simulation:
        samples = self.duration / self.output_interval
        if samples > MAX_SAMPLES:
            raise ValueError(
                f"output_interval: {self.output_interval:g} s makes {samples:.3g} samples over "
                f"{self.duration:g} s; at most {MAX_SAMPLES:g}"
            )
        if self.dt != "auto" and self.duration / self.dt > 100 * MAX_SAMPLES:
            raise ValueError(
                f"dt: {self.dt:g} s makes {self.duration / self.dt:.3g} steps; "
                f"at most {100 * MAX_SAMPLES:g}"
            )
        return self


def _grid_size(start: float, stop: float, step: float) -> None:
    if stop < start:
        raise ValueError(f"stop: {stop:g} is below start {start:g}")
    if (stop - start) / step + 1 > MAX_GRID_POINTS:
        raise ValueError(
            f"step: {step:g} makes more than {MAX_GRID_POINTS} points from {start:g} to {stop:g}"
        )


class Range(Strict):
    """A WOB (N) or rpm grid: non-negative, stop included."""

    start: Annotated[float, Field(ge=0)]
    stop: Annotated[float, Field(ge=0)]
    step: Annotated[float, Field(gt=0)]

    @model_validator(mode="after")
    def _size(self) -> Range:
        _grid_size(self.start, self.stop, self.step)
        return self


class DepthRange(Strict):
    start: PositiveLength
    stop: PositiveLength
    step: PositiveLength

    @model_validator(mode="after")
    def _size(self) -> DepthRange:
        _grid_size(self.start, self.stop, self.step)
        return self


class TableSchedule(Strict):
    """(depth m, value) pairs; the value (WOB in N or rpm) is not negative."""

    table: list[tuple[Annotated[float, Field(ge=0)], Annotated[float, Field(ge=0)]]]


class LogSchedule(Strict):
    log: str
    curve: str


class Sweep(Strict):
    depths: DepthRange | list[PositiveLength]
    wob: Annotated[Force, Field(ge=0, le=MAX_FORCE_N)] | TableSchedule | LogSchedule | None = None
    rpm: Speed | TableSchedule | LogSchedule | None = None
    margin: Annotated[float, Field(gt=0, lt=1)] = 0.1
    mode_types: list[Literal["axial", "torsional", "lateral"]] = ["axial", "torsional", "lateral"]


class Zone(Strict):
    top: NonNegativeLength
    bottom: PositiveLength


class Window(Strict):
    zone: Zone | None = None
    log: str | None = None
    wob: Range | None = None
    rpm: Range | None = None
    margin: Annotated[float, Field(gt=0, lt=1)] = 0.1
    rop_model: Literal["warren", "bourgoyne-young"] = "warren"
    rop_constants: dict[str, Any] | None = None
    ucs: dict[str, Any] | None = None
    mse_efficiency: Annotated[float, Field(gt=0, le=1)] = 0.35
    bit_wear: Annotated[float, Field(ge=0)] = 0.0
    f_hyd: Annotated[float, Field(gt=0)] = 1.0
    bit_friction: Annotated[float, Field(gt=0)] = 0.5
    max_torque: Torque | None = None
    founder_wob: Force | None = None


class Case(Strict):
    """A whole case: string, hole, fluid, operating point and what to compute (SI)."""

    name: str = "unnamed case"
    description: str = ""
    analysis: Analysis = Analysis()
    material: Material = Material()
    string: Annotated[list[Component], Field(min_length=1)]
    stabilizers: list[Stabilizer] = []
    masses: list[LumpedMass] = []
    bit: Bit = Bit()
    wellbore: Wellbore = Wellbore()
    fluid: Fluid = Fluid()
    operation: Operation = Operation()
    boundary: Boundary = Boundary()
    damping: Damping = Damping()
    simulation: Simulation | None = None
    sweep: Sweep | None = None
    window: Window | None = None

    _source_dir: Path | None = PrivateAttr(default=None)
    _derived: dict = PrivateAttr(default_factory=dict)  # caches of derived objects (trajectory)

    @property
    def total_length(self) -> float:
        """Length of the string from the top node to the bit, m."""
        return float(sum(c.length for c in self.string))

    @property
    def bha_top_depth(self) -> float:
        """Depth of the top of the BHA (below the lowest drill pipe), m; 0 with no drill pipe."""
        depth = 0.0
        top = 0.0
        for component in self.string:
            depth += component.length
            if component.kind == "drill_pipe":
                top = depth
        return top

    @property
    def has_drill_pipe(self) -> bool:
        return any(c.kind == "drill_pipe" for c in self.string)

    def stabilizer_depths(self) -> list[float]:
        """Depths of the stabilizers from the top node, m, in the order given."""
        total = self.total_length
        return [
            s.depth if s.depth is not None else total - s.distance_from_bit
            for s in self.stabilizers
        ]

    def mass_depths(self) -> list[float]:
        """Depths of the lumped masses from the top node, m, in the order given."""
        total = self.total_length
        return [
            m.depth if m.depth is not None else total - m.distance_from_bit for m in self.masses
        ]

    def excitation_orders(self) -> dict[str, list[float]]:
        """Excitation orders per mode type (roller-cone bits add axial order 3)."""
        orders = self.analysis.excitation_orders
        axial = orders.axial
        if axial is None:
            axial = [1.0, 3.0] if self.bit.type == "roller-cone" else [1.0]
        return {
            "lateral": list(orders.lateral),
            "axial": list(axial),
            "torsional": list(orders.torsional),
        }

    @property
    def source_dir(self) -> Path | None:
        """Folder of the case file (relative paths in the case are read from here)."""
        return self._source_dir

    @model_validator(mode="after")
    def _check_positions(self) -> Case:
        total = self.total_length
        elements = sum(c.length / c.mesh_length for c in self.string)
        if elements > MAX_ELEMENTS:
            raise ValueError(
                f"string: the element lengths make about {elements:.3g} elements; at most "
                f"{MAX_ELEMENTS} (give longer element_length values)"
            )
        for i, stab in enumerate(self.stabilizers):
            key = "depth" if stab.depth is not None else "distance_from_bit"
            value = stab.depth if stab.depth is not None else stab.distance_from_bit
            if value > total + 1e-9:
                raise ValueError(
                    f"stabilizers[{i}].{key}: {value:g} m lies outside the string "
                    f"(expected 0 to {total:g} m)"
                )
        for i, lumped in enumerate(self.masses):
            key = "depth" if lumped.depth is not None else "distance_from_bit"
            value = lumped.depth if lumped.depth is not None else lumped.distance_from_bit
            if value > total + 1e-9:
                raise ValueError(
                    f"masses[{i}].{key}: {value:g} m lies outside the string "
                    f"(expected 0 to {total:g} m)"
                )
        if self.simulation is not None:
            for i, probe in enumerate(self.simulation.probes):
                if probe > total + 1e-9:
                    raise ValueError(
                        f"simulation.probes[{i}]: {probe:g} m lies outside the string "
                        f"(expected 0 to {total:g} m)"
                    )
        survey = self.wellbore.survey
        if survey is not None and survey[-1].md < total - 1e-6:
            raise ValueError(
                f"wellbore.survey: the last station is at md {survey[-1].md:g} m, above the bit "
                f"at {total:g} m (the survey must reach the bit)"
            )
        return self
