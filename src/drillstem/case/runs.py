"""What a case asks to run: the time run, the depth sweep and the operating window."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    Discriminator,
    Field,
    Tag,
    field_validator,
    model_validator,
)

from .bounds import (
    MAX_DAMPING,
    MAX_OFFSET_M,
    MAX_TORQUE_N_M,
    MAX_TORSIONAL_STIFFNESS_N_M_RAD,
    BoundedTorque,
)
from .file_reference import FileName
from .schema_base import (
    MAX_FORCE_N,
    MAX_GRID_POINTS,
    MAX_LENGTH_M,
    MAX_RPM,
    MAX_SAMPLES,
    NonNegativeLength,
    PositiveLength,
    Speed,
    Strict,
)
from .units import (
    Force,
    Inertia,
    Length,
    Number,
    Pressure,
    RotarySpeed,
    Time,
    Torque,
    TorsionalDamping,
    TorsionalStiffness,
    Velocity,
)

#: a time run's duration, s: eleven and a half days of simulated drilling
MAX_DURATION_S = 1.0e6


class BitExcitation(Strict):
    amplitude: Annotated[Length, Field(ge=-MAX_OFFSET_M, le=MAX_OFFSET_M)]
    order: Annotated[float, Field(gt=0, le=1000)] = 3
    # displacement: a sin(order ψ) imposed on a fixed bit; force: WOB a sin(order ψ) on a spring
    # bit. None: chosen by boundary.bit.axial. A force on a fixed bit DOF is refused.
    type: Literal["displacement", "force"] | None = None


class BitTorqueExcitation(Strict):
    amplitude: Annotated[Torque, Field(ge=-MAX_TORQUE_N_M, le=MAX_TORQUE_N_M)]
    order: Annotated[float, Field(gt=0, le=1000)] = 1


class TorqueOnBit(Strict):
    model: Literal["constant", "velocity-weakening", "series"]
    value: Annotated[Torque, Field(ge=-MAX_TORQUE_N_M, le=MAX_TORQUE_N_M)] | None = None
    static_friction: Annotated[Number, Field(ge=0, le=10)] = 0.8
    dynamic_friction: Annotated[Number, Field(ge=0, le=10)] = 0.5
    decay_rpm: Annotated[RotarySpeed, Field(gt=0, le=MAX_RPM)] = 10.0
    regularization_rpm: Annotated[RotarySpeed, Field(gt=0, le=MAX_RPM)] = 0.1
    bit_radius: PositiveLength | None = None
    file: FileName | None = None


class RGDBitRock(Strict):
    """Richard–Germay–Detournay bit–rock law (docs/theory/wellbore.md, The bit–rock law; symbols
    in docs/model.md)."""

    model: Literal["rgd"]
    blades: Annotated[int, Field(ge=1, le=64)]  # n
    epsilon: Annotated[Pressure, Field(gt=0, le=1e10)]  # ε, intrinsic specific energy, Pa
    zeta: Annotated[Number, Field(gt=0, le=10)]  # ζ, cutting-face force ratio
    sigma: Annotated[Pressure, Field(ge=0, le=1e10)]  # σ, wear-flat contact stress, Pa
    gamma: Annotated[Number, Field(gt=0, le=10)]  # γ, bit geometry number
    mu: Annotated[Number, Field(ge=0, le=5)]  # μ, wear-flat friction coefficient
    contact_length: Annotated[Length, Field(ge=0, le=0.1)]  # ℓ, total wear-flat length, m
    bit_radius: PositiveLength | None = None  # a; default bit.diameter / 2
    # regularisation of the set-valued contact laws at V = 0 and Ω = 0
    velocity_regularisation: Annotated[Velocity, Field(gt=0, le=10)] = 1.0e-4  # m/s
    regularization_rpm: Annotated[RotarySpeed, Field(gt=0, le=MAX_RPM)] = 0.1

    @model_validator(mode="after")
    def _mu_gamma_zeta(self) -> RGDBitRock:
        if self.mu * self.gamma * self.zeta >= 1:
            raise ValueError(
                f"mu·gamma·zeta = {self.mu * self.gamma * self.zeta:.4g}; the law needs "
                "μγζ < 1 (else the bit drills faster under less weight)"
            )
        return self


class HookDrive(Strict):
    """The top of a coupled run with a free bit: driven at a speed (m/s, down) or held at a load
    (N); with neither, the speed is the steady rate of penetration of the static WOB."""

    speed: Annotated[Velocity, Field(ge=-10, le=10)] | None = None
    load: Annotated[Force, Field(ge=0, le=MAX_FORCE_N)] | None = None

    @model_validator(mode="after")
    def _one(self) -> HookDrive:
        if self.speed is not None and self.load is not None:
            raise ValueError("give the hook a speed or a load, not both")
        return self


class SpeedController(Strict):
    """PI speed loop of the top drive: kp (N·m·s/rad), ki (N·m/rad)."""

    kp: Annotated[TorsionalDamping, Field(ge=0, le=MAX_DAMPING)]
    ki: Annotated[TorsionalStiffness, Field(ge=0, le=MAX_TORSIONAL_STIFFNESS_N_M_RAD)] = 0.0


class TopDrive(Strict):
    """The surface drive as an inertia (kg·m²) under a PI speed loop (default: fixed speed)."""

    inertia: Annotated[Inertia, Field(gt=0, le=1e6)]
    controller: SpeedController


class Sensor(Strict):
    """A downhole sensor at ``radius`` (m) from the string axis, rotating with the string."""

    radius: Annotated[Length, Field(ge=0, le=1.0)]


class Simulation(Strict):
    # linear: the one-way coupled blocks about the static state; coupled: all DOFs together with
    # wall contact, friction and the bit–rock law (docs/model.md, The coupled time run)
    model: Literal["linear", "coupled"] = "linear"
    duration: Annotated[Time, Field(gt=0, le=MAX_DURATION_S)] = 10.0
    dt: Annotated[Time, Field(gt=0, le=MAX_DURATION_S)] | Literal["auto"] = "auto"
    method: Literal["central-difference", "newmark", "runge-kutta"] = "newmark"
    # runge-kutta only: scipy's solve_ivp method and tolerances (implicit ones for stick-slip)
    rk_method: Literal["RK45", "DOP853", "Radau", "BDF", "LSODA"] = "RK45"
    rtol: Annotated[float, Field(gt=0, lt=1)] = 1e-6
    atol: Annotated[float, Field(gt=0, le=1)] = 1e-9
    output_interval: Annotated[Time, Field(gt=0, le=MAX_DURATION_S)] = 0.01
    probes: list[NonNegativeLength] = []
    spin_up: Annotated[Time, Field(ge=0, le=MAX_DURATION_S)] = 0.0
    summary_start: Annotated[Time, Field(ge=0, le=MAX_DURATION_S)] | None = None
    bit_excitation: BitExcitation | None = None
    bit_torque_excitation: BitTorqueExcitation | None = None
    torque_on_bit: TorqueOnBit | None = None
    bit_rock: RGDBitRock | None = None  # coupled only
    hook: HookDrive | None = None  # coupled with a free bit only
    top_drive: TopDrive | None = None  # default: the top turns at operation.rpm
    sensor: Sensor | None = None
    # the torsional verdict: the bit is stalled below this share of operation.rpm
    stall_threshold: Annotated[float, Field(gt=0, lt=1)] = 0.05

    @model_validator(mode="after")
    def _coupled_only(self) -> Simulation:
        if self.model == "linear":
            for name in ("bit_rock", "hook", "top_drive"):
                if getattr(self, name) is not None:
                    raise ValueError(f"{name}: needs model: coupled (the linear run has none)")
        if self.bit_rock is not None and self.torque_on_bit is not None:
            raise ValueError(
                "bit_rock and torque_on_bit: give one bit law (the RGD law has its own torque)"
            )
        if self.hook is not None and self.bit_rock is None:
            raise ValueError("hook: drives the string only with a free bit (bit_rock: rgd)")
        return self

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

    start: Annotated[float, Field(ge=0, le=MAX_FORCE_N)]
    stop: Annotated[float, Field(ge=0, le=MAX_FORCE_N)]
    step: Annotated[float, Field(gt=0, le=MAX_FORCE_N)]

    @model_validator(mode="after")
    def _size(self) -> Range:
        _grid_size(self.start, self.stop, self.step)
        return self


class WobRange(Range):
    """A WOB grid, each bound a force (N, or a text with a unit: '10 klbf')."""

    start: Annotated[Force, Field(ge=0, le=MAX_FORCE_N)]
    stop: Annotated[Force, Field(ge=0, le=MAX_FORCE_N)]
    step: Annotated[Force, Field(gt=0, le=MAX_FORCE_N)]


class RpmRange(Range):
    """An rpm grid, each bound a rotary speed (rpm, or a text with a unit: '10 rad/s')."""

    start: Annotated[RotarySpeed, Field(ge=0, le=MAX_FORCE_N)]
    stop: Annotated[RotarySpeed, Field(ge=0, le=MAX_FORCE_N)]
    step: Annotated[RotarySpeed, Field(gt=0, le=MAX_FORCE_N)]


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

    table: list[
        tuple[
            Annotated[float, Field(ge=0, le=MAX_LENGTH_M)],
            Annotated[float, Field(ge=0, le=MAX_FORCE_N)],
        ]
    ]


class WobTable(TableSchedule):
    """(depth, WOB) pairs, each a number in SI or a text with a unit ('9000 ft', '20 klbf')."""

    table: list[tuple[NonNegativeLength, Annotated[Force, Field(ge=0, le=MAX_FORCE_N)]]]


class RpmTable(TableSchedule):
    """(depth, rpm) pairs, the depth in m or with a unit, the speed in rpm or with a unit."""

    table: list[tuple[NonNegativeLength, Speed]]


class LogSchedule(Strict):
    log: FileName
    curve: str


def _schedule_kind(value: Any) -> str:
    """Which form a WOB or rpm plan takes: a log curve (has ``log``), a table, or a value (so
    that a bad log name is reported once, not once per form)."""
    if isinstance(value, LogSchedule) or (isinstance(value, dict) and "log" in value):
        return "LogSchedule"
    if isinstance(value, TableSchedule | dict):
        return "TableSchedule"
    return "Value"


def _plan(value_type: Any, table_type: type[TableSchedule]) -> Any:
    return Annotated[
        Annotated[value_type, Tag("Value")]
        | Annotated[table_type, Tag("TableSchedule")]
        | Annotated[LogSchedule, Tag("LogSchedule")],
        Discriminator(_schedule_kind),
    ]


WobPlan = _plan(Annotated[Force, Field(ge=0, le=MAX_FORCE_N)], WobTable)
RpmPlan = _plan(Speed, RpmTable)


class Sweep(Strict):
    depths: DepthRange | list[PositiveLength]
    wob: WobPlan | None = None
    rpm: RpmPlan | None = None
    margin: Annotated[float, Field(gt=0, lt=1)] = 0.1
    mode_types: list[Literal["axial", "torsional", "lateral"]] = ["axial", "torsional", "lateral"]


class Zone(Strict):
    top: NonNegativeLength
    bottom: PositiveLength


class Window(Strict):
    zone: Zone | None = None
    log: FileName | None = None
    wob: WobRange | None = None
    rpm: RpmRange | None = None
    margin: Annotated[float, Field(gt=0, lt=1)] = 0.1
    rop_model: Literal["warren", "bourgoyne-young"] = "warren"
    rop_constants: dict[str, Any] | None = None
    ucs: dict[str, Any] | None = None
    mse_efficiency: Annotated[float, Field(gt=0, le=1)] = 0.35
    bit_wear: Annotated[float, Field(ge=0, le=8)] = 0.0  # IADC dull grade 0–8
    f_hyd: Annotated[float, Field(gt=0, le=100)] = 1.0
    bit_friction: Annotated[float, Field(gt=0, le=10)] = 0.5
    max_torque: BoundedTorque | None = None
    founder_wob: Annotated[Force, Field(ge=0, le=MAX_FORCE_N)] | None = None

    @field_validator("rop_constants", mode="after")
    @classmethod
    def _rop_constant_units(cls, value: dict | None) -> dict | None:
        """The quantities inside ``rop_constants`` in SI: ``calibrate.top`` / ``bottom``
        (length), ``pore_gradient`` (density, kg/m³), ``threshold_wob_per_in`` (N/m)."""
        if not value:
            return value
        constants = dict(value)
        calibrate = constants.get("calibrate")
        if isinstance(calibrate, dict):
            constants["calibrate"] = {
                k: _si_value(v, "length", f"rop_constants.calibrate.{k}")
                if k in ("top", "bottom")
                else v
                for k, v in calibrate.items()
            }
        for key, dimension in _ROP_CONSTANT_UNITS.items():
            if key in constants:
                constants[key] = _si_value(constants[key], dimension, f"rop_constants.{key}")
        return constants


#: rop_constants entries that hold a quantity, and its dimension
_ROP_CONSTANT_UNITS = {"pore_gradient": "density", "threshold_wob_per_in": "force_per_length"}


def _si_value(value: Any, dimension: str, name: str) -> float:
    """A number (SI) or a text with a unit, in SI; ValueError naming the field."""
    from .units import to_si

    try:
        return to_si(value, dimension)
    except ValueError as exc:
        raise ValueError(f"{name}: {exc}") from None
