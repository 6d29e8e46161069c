"""What a case asks to run: the time run, the depth sweep and the operating window."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    Field,
    model_validator,
)

from .schema_base import (
    MAX_FORCE_N,
    MAX_GRID_POINTS,
    MAX_SAMPLES,
    NonNegativeLength,
    PositiveLength,
    Speed,
    Strict,
)
from .units import (
    Force,
    Length,
    Number,
    RotarySpeed,
    Time,
    Torque,
)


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
